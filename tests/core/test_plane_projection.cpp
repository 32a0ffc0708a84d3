// project_to_plane (evo's PosePath3D.project): the coordinate along the normal dropped, the
// rotation reduced to its extrinsic xyz Euler angle about the normal.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "core/euler.hpp"
#include "core/plane_projection.hpp"
#include "core/pose.hpp"
#include "core/quaternion.hpp"
#include "core/rotvec.hpp"

using namespace rotkit;

namespace {

Quat about(int axis, double angle) {
  return quat_from_axis_angle(Vec3::Unit(axis), angle);
}

}  // namespace

TEST_CASE("project_to_plane keeps the angle about the normal of R = Rz(c) Ry(b) Rx(a)",
          "[plane_projection]") {
  const double a = 0.1, b = -0.2, c = 0.3;
  const Pose pose{about(2, c) * about(1, b) * about(0, a), Vec3(1.5, -2.0, 0.75)};
  struct Case {
    ProjectionPlane plane;
    int normal;
    double angle;
  };
  for (const Case& k : {Case{ProjectionPlane::xy, 2, c}, Case{ProjectionPlane::xz, 1, b},
                        Case{ProjectionPlane::yz, 0, a}}) {
    INFO("normal " << k.normal);
    const Pose p = project_to_plane(pose, k.plane);
    for (int i = 0; i < 3; ++i)
      CHECK(p.translation[i] == (i == k.normal ? 0.0 : pose.translation[i]));
    CHECK(angle_between(p.rotation, about(k.normal, k.angle)) < 1e-15);
    // A rotation about the normal only: the normal is fixed.
    CHECK((rotate(p.rotation, Vec3::Unit(k.normal)) - Vec3::Unit(k.normal)).norm() < 1e-15);
    // Projecting again changes nothing.
    const Pose again = project_to_plane(p, k.plane);
    CHECK(again.translation == p.translation);
    CHECK(angle_between(again.rotation, p.rotation) < 1e-15);
  }
}

TEST_CASE("project_to_plane: identity, a pure yaw, and gimbal lock", "[plane_projection]") {
  const Pose identity;
  for (ProjectionPlane plane : {ProjectionPlane::xy, ProjectionPlane::xz, ProjectionPlane::yz}) {
    const Pose p = project_to_plane(identity, plane);
    CHECK(p.translation == Vec3::Zero());
    CHECK(p.rotation.coeffs() == Quat::Identity().coeffs());
  }
  // A yaw of 3 rad (beyond pi/2) survives xy and vanishes from xz and yz.
  const Pose yaw{about(2, 3.0), Vec3(0, 0, 2)};
  CHECK(angle_between(project_to_plane(yaw, ProjectionPlane::xy).rotation, about(2, 3.0)) < 1e-15);
  CHECK(angle_between(project_to_plane(yaw, ProjectionPlane::xz).rotation, Quat::Identity()) <
        1e-15);
  CHECK(project_to_plane(yaw, ProjectionPlane::xy).translation == Vec3::Zero());
  // Pitch +pi/2: the yaw is 0 (scipy's and evo's choice at gimbal lock), the pitch kept.
  const Pose locked{about(2, 0.4) * about(1, std::numbers::pi / 2), Vec3::Zero()};
  CHECK(angle_between(project_to_plane(locked, ProjectionPlane::xy).rotation, Quat::Identity()) <
        1e-15);
  CHECK(angle_between(project_to_plane(locked, ProjectionPlane::xz).rotation,
                      about(1, std::numbers::pi / 2)) < 1e-15);
}

TEST_CASE("parse_projection_plane", "[plane_projection]") {
  CHECK(parse_projection_plane("xy") == ProjectionPlane::xy);
  CHECK(parse_projection_plane("xz") == ProjectionPlane::xz);
  CHECK(parse_projection_plane("yz") == ProjectionPlane::yz);
  CHECK_FALSE(parse_projection_plane("yx"));
  CHECK_FALSE(parse_projection_plane("XY"));
  CHECK_FALSE(parse_projection_plane(""));
}
