#include "plane_projection.hpp"

#include "euler.hpp"
#include "rotvec.hpp"

namespace rotkit {

std::optional<ProjectionPlane> parse_projection_plane(std::string_view text) {
  if (text == "xy") return ProjectionPlane::xy;
  if (text == "xz") return ProjectionPlane::xz;
  if (text == "yz") return ProjectionPlane::yz;
  return std::nullopt;
}

Pose project_to_plane(const Pose& world_T_body, ProjectionPlane plane) {
  const int normal = plane == ProjectionPlane::xy ? 2 : plane == ProjectionPlane::xz ? 1 : 0;
  // Extrinsic xyz (transforms3d's sxyz, evo's choice): angles (a, b, c) about x, y and z.
  EulerSequence xyz;
  xyz.axes = {0, 1, 2};
  xyz.intrinsic = false;
  const double angle = euler_from_quat(xyz, world_T_body.rotation).angles_rad[normal];
  Pose projected;
  projected.translation = world_T_body.translation;
  projected.translation[normal] = 0.0;
  projected.rotation = quat_from_axis_angle(Vec3::Unit(normal), angle);
  return projected;
}

}  // namespace rotkit
