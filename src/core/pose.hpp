#pragma once
/// A rigid motion acting on points and directions, and the relative motion between two poses.
/// Names follow Sophus and manif: a_T_b maps coordinates in frame b to frame a, p_a = a_T_b p_b;
/// `between(a, b)` is a^-1 b. The pose type, its product (composition, `a * b`) and its inverse
/// are in types.hpp. Every rotation goes through `rotate`, so no intermediate product overflows
/// where the rotated vector fits in a double.
#include "types.hpp"

namespace rotkit {

/// A point of frame b in frame a: p_a = R p_b + t (manif's `act`). inf only when R p_b or the
/// sum itself is beyond the range of a double.
inline Vec3 transform_point(const Pose& a_T_b, const Vec3& p_b) {
  return rotate(a_T_b.rotation, p_b) + a_T_b.translation;
}

/// A direction (velocity, normal, gravity) of frame b in frame a: d_a = R d_b. The translation
/// does not act on directions.
inline Vec3 transform_direction(const Pose& a_T_b, const Vec3& d_b) {
  return rotate(a_T_b.rotation, d_b);
}

/// The inverse action on a point: p_b = R^T (p_a - t), so that
/// inverse_transform_point(T, transform_point(T, p)) = p up to rounding. Computed as written,
/// without forming inverse(a_T_b) and its translation -R^T t.
inline Vec3 inverse_transform_point(const Pose& a_T_b, const Vec3& p_a) {
  return rotate(a_T_b.rotation.conjugate(), Vec3(p_a - a_T_b.translation));
}

/// The inverse action on a direction: d_b = R^T d_a.
inline Vec3 inverse_transform_direction(const Pose& a_T_b, const Vec3& d_a) {
  return rotate(a_T_b.rotation.conjugate(), d_a);
}

/// Whether every coefficient of the pose (its translation and its quaternion) is finite.
inline bool all_finite(const Pose& pose) {
  return pose.translation.allFinite() && pose.rotation.coeffs().allFinite();
}

/// The relative motion a^-1 b (manif's `between`): for poses world_T_a and world_T_b, the pose
/// a_T_b of b in the frame of a, so that a * between(a, b) = b up to rounding. Computed as
/// inverse(a) * b.
inline Pose between(const Pose& world_T_a, const Pose& world_T_b) {
  return inverse(world_T_a) * world_T_b;
}

}  // namespace rotkit
