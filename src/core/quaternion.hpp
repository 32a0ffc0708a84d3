#pragma once
/// Hamilton unit quaternions: canonical sign, angle between rotations.
/// Hamilton convention: i j = k, q = w + x i + y j + z k, p' = q p q* rotates points actively.
/// The JPL convention (Trawny & Roumeliotis 2005) of the same rotation is the conjugate
/// quaternion; conversion between the two happens only in representation.cpp.
#include <cmath>

#include "types.hpp"

namespace rotkit {

/// The one place where the quaternion sign is fixed: returns q or -q so that w > 0, or, when
/// w == 0, the first non-zero of x, y, z is positive (scipy's `canonical=True` rule).
/// Precondition: none (zero stays zero).
inline Quat canonical(const Quat& q) {
  const double c[4] = {q.w(), q.x(), q.y(), q.z()};
  for (double v : c) {
    if (v > 0) return q;
    if (v < 0) return Quat(-q.w(), -q.x(), -q.y(), -q.z());
  }
  return q;
}

/// Angle in [0, pi] of the rotation q1^-1 q2, computed with atan2 so that it keeps full relative
/// precision for tiny angles (acos of a dot product loses half the digits there).
/// Precondition: q1, q2 unit.
inline double angle_between(const Quat& q1, const Quat& q2) {
  const Quat d = q1.conjugate() * q2;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

/// Rotation angle in [0, pi] of a unit quaternion.
inline double rotation_angle(const Quat& q) {
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

/// Hamilton product with explicit components, used in the kinematics where q (x) [0, w] appears.
inline Quat pure(const Vec3& v) {
  return Quat(0.0, v.x(), v.y(), v.z());
}

}  // namespace rotkit
