#pragma once
/// Rotation vectors (theta * unit axis) and axis-angle: the exponential and logarithm maps of
/// SO(3) on unit quaternions (Sola 2017, sections 4.4 and 4.5).
#include "types.hpp"

namespace rotkit {

/// Exp(r) = [cos(theta/2), sin(theta/2) r/theta], theta = |r|. Small-angle branch: below
/// 1e-4 rad, sin(theta/2)/theta = 1/2 - theta^2/48 + theta^4/3840 (error < 1e-22).
Quat quat_from_rotvec(const Vec3& rotvec);

/// Log(q) as a rotation vector with angle in [0, pi]: the sign of q is chosen with w >= 0 first.
/// Uses theta = 2 atan2(|v|, w). Small-angle branch: for |v| < 1e-6 w, theta/|v| =
/// (2/w) (1 - |v|^2/(3 w^2)) from the series of atan. At theta = pi the axis sign follows
/// canonical(q). Precondition: |q| = 1.
Vec3 rotvec_from_quat(const Quat& q);

/// Axis-angle (unit axis, angle in [0, pi]); the identity gives axis (1, 0, 0) and angle 0.
struct AxisAngle {
  Vec3 axis = Vec3::UnitX();
  double angle = 0.0;
};

/// Precondition: |q| = 1.
AxisAngle axis_angle_from_quat(const Quat& q);

/// Precondition: axis of unit length (the caller normalizes or rejects); any angle.
Quat quat_from_axis_angle(const Vec3& unit_axis, double angle_rad);

}  // namespace rotkit
