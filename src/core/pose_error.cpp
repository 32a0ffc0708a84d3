#include "pose_error.hpp"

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

}  // namespace rotkit
