#include "ekf_attitude.hpp"

#include <cmath>

#include <Eigen/LU>

namespace rotkit {

namespace {

using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;

/// ahrs's Omega(x): the 4x4 matrix with Omega(x) q = q (x) [0, x], q in w x y z.
Mat4 omega_matrix(const Vec3& x) {
  Mat4 m;
  m << 0.0, -x.x(), -x.y(), -x.z(),  //
      x.x(), 0.0, x.z(), -x.y(),     //
      x.y(), -x.z(), 0.0, x.x(),     //
      x.z(), x.y(), -x.x(), 0.0;
  return m;
}

/// R(q)^T v: the world vector v in the body, for q in w x y z, R the rotation matrix of q / |q|
/// (ahrs's Quaternion(q).to_DCM(): the predicted quaternion is not unit).
Vec3 world_to_body(const Vec4& q, const Vec3& v) {
  const Vec4 u = q / q.norm();
  const double a = u[0], b = u[1], c = u[2], d = u[3];
  Mat3 r;
  r << 1.0 - 2.0 * (c * c + d * d), 2.0 * (b * c - a * d), 2.0 * (b * d + a * c),  //
      2.0 * (b * c + a * d), 1.0 - 2.0 * (b * b + d * d), 2.0 * (c * d - a * b),   //
      2.0 * (b * d - a * c), 2.0 * (a * b + c * d), 1.0 - 2.0 * (b * b + c * c);
  return r.transpose() * v;
}

/// dh/dq of R(q)^T v at q (w x y z), 3x4: ahrs's dhdq ('normal' mode) for one reference v.
Eigen::Matrix<double, 3, 4> jacobian(const Vec4& q, const Vec3& v) {
  const double qw = q[0], qx = q[1], qy = q[2], qz = q[3];
  Eigen::Matrix<double, 3, 4> h;
  h << v[0] * qw + v[1] * qz - v[2] * qy, v[0] * qx + v[1] * qy + v[2] * qz,
      -v[0] * qy + v[1] * qx - v[2] * qw, -v[0] * qz + v[1] * qw + v[2] * qx,  //
      -v[0] * qz + v[1] * qw + v[2] * qx, v[0] * qy - v[1] * qx + v[2] * qw,
      v[0] * qx + v[1] * qy + v[2] * qz, -v[0] * qw - v[1] * qz + v[2] * qy,  //
      v[0] * qy - v[1] * qx + v[2] * qw, v[0] * qz - v[1] * qw - v[2] * qx,
      v[0] * qw + v[1] * qz - v[2] * qy, v[0] * qx + v[1] * qy + v[2] * qz;
  return 2.0 * h;
}

/// The correction with n stacked references (3 or 6 rows).
template <int N>
void correct(EkfState& state, const Vec4& q_t, const Mat4& p_t,
             const Eigen::Matrix<double, N, 1>& z, const Vec3 refs[],
             const EkfVariances& variances) {
  Eigen::Matrix<double, N, 1> y;
  Eigen::Matrix<double, N, 4> h;
  Eigen::Matrix<double, N, N> r = Eigen::Matrix<double, N, N>::Zero();
  for (int k = 0; k < N / 3; ++k) {
    y.template segment<3>(3 * k) = world_to_body(q_t, refs[k]);
    h.template block<3, 4>(3 * k, 0) = jacobian(q_t, refs[k]);
    const double var = k == 0 ? variances.accel : variances.mag;
    r.template block<3, 3>(3 * k, 3 * k) = var * Mat3::Identity();
  }
  const Eigen::Matrix<double, N, 1> innovation = z - y;
  const Eigen::Matrix<double, N, N> s = h * p_t * h.transpose() + r;
  const Eigen::Matrix<double, 4, N> gain = p_t * h.transpose() * s.inverse();
  state.covariance = (Mat4::Identity() - gain * h) * p_t;
  Vec4 q = q_t + gain * innovation;
  q /= q.norm();
  state.q_world_body = Quat(q[0], q[1], q[2], q[3]);
}

}  // namespace

void ekf_step(EkfState& state, const Vec3& omega_body_rad_s, const Vec3& accel_body,
              const Vec3* mag_body, const Vec3& mag_world, const EkfVariances& variances,
              double dt_s) {
  const Quat& q0 = state.q_world_body;
  const Vec4 q(q0.w(), q0.x(), q0.y(), q0.z());
  // Prediction.
  const Vec4 q_t = (Mat4::Identity() + 0.5 * dt_s * omega_matrix(omega_body_rad_s)) * q;
  const Mat4 f = Mat4::Identity() + omega_matrix(0.5 * dt_s * omega_body_rad_s);
  Eigen::Matrix<double, 4, 3> w;
  w.row(0) = -q.tail<3>().transpose();
  w.bottomRows<3>() << q[0], -q[3], q[2],  //
      q[3], q[0], -q[1],                   //
      -q[2], q[1], q[0];
  w *= 0.5 * dt_s;
  const Mat4 p_t = f * state.covariance * f.transpose() + variances.gyro * (w * w.transpose());
  const double a_norm = accel_body.norm();
  if (!(a_norm > 0.0)) {
    state.covariance = p_t;
    const Vec4 qn = q_t / q_t.norm();
    state.q_world_body = Quat(qn[0], qn[1], qn[2], qn[3]);
    return;
  }
  const double m_norm = mag_body ? mag_body->norm() : 0.0;
  if (m_norm > 0.0) {
    Eigen::Matrix<double, 6, 1> z;
    z << accel_body / a_norm, *mag_body / m_norm;
    const Vec3 refs[2] = {Vec3::UnitZ(), mag_world};
    correct<6>(state, q_t, p_t, z, refs, variances);
  } else {
    const Eigen::Matrix<double, 3, 1> z = accel_body / a_norm;
    const Vec3 refs[1] = {Vec3::UnitZ()};
    correct<3>(state, q_t, p_t, z, refs, variances);
  }
}

Vec3 ekf_magnetic_reference(const Quat& q_world_body, const Vec3& mag_body) {
  const Vec3 h = q_world_body.toRotationMatrix() * mag_body;
  const Vec3 b(std::hypot(h.x(), h.y()), 0.0, h.z());
  const double n = b.norm();
  return n > 0.0 ? Vec3(b / n) : Vec3::Zero();
}

}  // namespace rotkit
