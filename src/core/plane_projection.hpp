#pragma once
/// Projecting poses into a coordinate plane before comparing trajectories (evo's
/// PosePath3D.project, `evo_ape --project_to_plane`): a 2-D evaluation of a 3-D trajectory, e.g.
/// the xy plane of a ground robot, whose height and tilt then count for nothing.
#include <optional>
#include <string_view>

#include "types.hpp"

namespace rotkit {

/// A coordinate plane of the world frame; its normal is the third axis (xy: z).
enum class ProjectionPlane { xy, xz, yz };

/// "xy", "xz" or "yz"; nullopt otherwise.
std::optional<ProjectionPlane> parse_projection_plane(std::string_view text);

/// `world_T_body` projected into `plane`, as evo projects it: the position's coordinate along
/// the plane's normal set to 0, and the rotation replaced by the rotation about the normal by
/// the angle about that axis among the extrinsic xyz Euler angles of the rotation (R = Rz(c)
/// Ry(b) Rx(a): for xy the yaw c, for xz the pitch b, in [-pi/2, pi/2], for yz the roll a). At
/// gimbal lock (b = +-pi/2) the yaw is 0, as in scipy and evo's euler_from_matrix. Projecting
/// twice gives the same pose.
Pose project_to_plane(const Pose& world_T_body, ProjectionPlane plane);

}  // namespace rotkit
