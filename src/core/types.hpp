#pragma once
/// Basic types of the rotation core. Conventions used everywhere in src/core:
/// - rotations are active: they rotate points, p' = R p;
/// - quaternions are Hamilton (i j = k), stored as Eigen::Quaterniond (w, x, y, z);
/// - products compose right to left: R = R2 * R1 applies R1 first.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rotkit {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;
using Quat = Eigen::Quaterniond;

/// A rigid motion x' = q x q* + t (rotation first, then translation), the element of SE(3)
/// that a 4x4 homogeneous matrix [R t; 0 1] or a pose (t, q) describes.
/// `rotation` is a unit Hamilton quaternion; its sign is not significant.
struct Pose {
  Quat rotation = Quat::Identity();
  Vec3 translation = Vec3::Zero();
};

/// Composition a * b: applies b first, then a (T = T2 * T1 with a = T2, b = T1).
inline Pose operator*(const Pose& a, const Pose& b) {
  return Pose{a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

/// Inverse of a rigid motion: R^T, -R^T t.
inline Pose inverse(const Pose& p) {
  const Quat q_inv = p.rotation.conjugate();
  return Pose{q_inv, -(q_inv * p.translation)};
}

}  // namespace rotkit
