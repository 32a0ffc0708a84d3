#include "mrp.hpp"

#include "quaternion.hpp"

namespace rotkit {

Quat quat_from_mrp(const Vec3& p) {
  const double p2 = p.squaredNorm();
  const double d = 1.0 + p2;
  return Quat((1.0 - p2) / d, 2.0 * p.x() / d, 2.0 * p.y() / d, 2.0 * p.z() / d);
}

Vec3 mrp_from_quat(const Quat& q_in) {
  const Quat q = canonical(q_in);
  return q.vec() / (1.0 + q.w());
}

}  // namespace rotkit
