#include "pose_error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quaternion.hpp"

namespace rotkit {

double pose_error(const Pose& e, PoseRelation relation) {
  switch (relation) {
    case PoseRelation::translation:
      return e.translation.norm();
    case PoseRelation::rotation:
      return 2.0 * std::numbers::sqrt2 * e.rotation.vec().norm();
    case PoseRelation::full: {
      const double r = 2.0 * std::numbers::sqrt2 * e.rotation.vec().norm();
      return std::hypot(r, e.translation.norm());
    }
    case PoseRelation::angle:
      return rotation_angle(e.rotation);
  }
  return 0.0;
}

double distance_error(const Vec3& ref_delta, const Vec3& est_delta) {
  return std::abs(ref_delta.norm() - est_delta.norm());
}

double trace_angle_rad(const Quat& q) {
  const Mat3 r = q.toRotationMatrix();
  const double d = 0.5 * (r(0, 0) + r(1, 1) + r(2, 2) - 1.0);
  return std::acos(std::clamp(d, -1.0, 1.0));
}

std::optional<double> distance_error_ratio(const Vec3& ref_delta, const Vec3& est_delta) {
  const double ref_distance = ref_delta.norm();
  if (ref_distance == 0.0) return std::nullopt;
  return std::abs(ref_distance - est_delta.norm()) / ref_distance * 100.0;
}

}  // namespace rotkit
