#include "mrp.hpp"

#include <cmath>

#include "quaternion.hpp"

namespace rotkit {

Quat quat_from_mrp(const Vec3& p) {
  const double p2 = p.squaredNorm();
  if (!std::isfinite(p2)) {
    // |p| above 1e154: the shadow set -p / |p|^2 (|p_s| < 1) is the same rotation, -q.
    const double n = p.stableNorm();
    const Vec3 s = -(p / n) / n;
    const double s2 = s.squaredNorm(), ds = 1.0 + s2;
    return Quat(-(1.0 - s2) / ds, -2.0 * s.x() / ds, -2.0 * s.y() / ds, -2.0 * s.z() / ds);
  }
  const double d = 1.0 + p2;
  return Quat((1.0 - p2) / d, 2.0 * p.x() / d, 2.0 * p.y() / d, 2.0 * p.z() / d);
}

Vec3 mrp_from_quat(const Quat& q_in) {
  const Quat q = canonical(q_in);
  return q.vec() / (1.0 + q.w());
}

}  // namespace rotkit
