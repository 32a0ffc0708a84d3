#pragma once
/// Basic types of the rotation core. Conventions used everywhere in src/core:
/// - rotations are active: they rotate points, p' = R p;
/// - quaternions are Hamilton (i j = k), stored as Eigen::Quaterniond: its constructor takes
///   (w, x, y, z), its coeffs() are in the order (x, y, z, w);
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

/// q v q*: the vector v rotated by the unit quaternion q, without overflow inside the product.
/// Eigen's q * v forms 2 w (u x v) and the like, up to 3 |v|: for |v| beyond about 6e307 that
/// overflows although the rotated vector fits. Such a vector is scaled by 2^-64 before and 2^64
/// after, which is exact, so the result has the bits of q * v wherever q * v does not overflow
/// (and every vector below 2^1000 takes the plain product). The result is inf only when the
/// rotated vector itself is beyond the range of a double.
inline Vec3 rotate(const Quat& q, const Vec3& v) {
  if (!(v.cwiseAbs().maxCoeff() > 0x1p1000)) return q * v;
  return (q * (v * 0x1p-64)) * 0x1p64;
}

/// Composition a * b: applies b first, then a (T = T2 * T1 with a = T2, b = T1).
inline Pose operator*(const Pose& a, const Pose& b) {
  return Pose{a.rotation * b.rotation, rotate(a.rotation, b.translation) + a.translation};
}

/// Inverse of a rigid motion: R^T, -R^T t.
inline Pose inverse(const Pose& p) {
  const Quat q_inv = p.rotation.conjugate();
  return Pose{q_inv, -rotate(q_inv, p.translation)};
}

}  // namespace rotkit
