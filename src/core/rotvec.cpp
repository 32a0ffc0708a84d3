#include "rotvec.hpp"

#include <cmath>

#include "quaternion.hpp"

namespace rotkit {

Quat quat_from_rotvec(const Vec3& rotvec) {
  // stableNorm: no overflow for components above 1e154.
  const double theta = rotvec.stableNorm();
  double k;  // sin(theta/2) / theta
  if (theta < 1e-4) {
    const double t2 = theta * theta;
    k = 0.5 - t2 / 48.0 + t2 * t2 / 3840.0;
  } else {
    k = std::sin(0.5 * theta) / theta;
  }
  return Quat(std::cos(0.5 * theta), k * rotvec.x(), k * rotvec.y(), k * rotvec.z());
}

Vec3 rotvec_from_quat(const Quat& q_in) {
  const Quat q = canonical(q_in);
  const double n = q.vec().norm();
  const double w = q.w();
  double k;  // theta / |v|
  if (n < 1e-6 * w) {
    const double x2 = (n / w) * (n / w);
    k = (2.0 / w) * (1.0 - x2 / 3.0);
  } else {
    k = 2.0 * std::atan2(n, w) / n;
  }
  return k * q.vec();
}

AxisAngle axis_angle_from_quat(const Quat& q_in) {
  const Quat q = canonical(q_in);
  const double n = q.vec().norm();
  AxisAngle aa;
  if (n == 0.0) return aa;
  aa.axis = q.vec() / n;
  aa.angle = 2.0 * std::atan2(n, q.w());
  return aa;
}

Quat quat_from_axis_angle(const Vec3& unit_axis, double angle_rad) {
  const double s = std::sin(0.5 * angle_rad);
  return Quat(std::cos(0.5 * angle_rad), s * unit_axis.x(), s * unit_axis.y(), s * unit_axis.z());
}

}  // namespace rotkit
