#pragma once
/// A quaternion extended Kalman filter of the orientation (state q_world_body, covariance P 4x4),
/// in the form of the ahrs package 0.4's EKF (ahrs.filters.EKF.update; Sabatini 2006, "Quaternion-
/// based extended Kalman filter for determining orientation by inertial and magnetic sensing",
/// IEEE Trans. Biomed. Eng. 53(7)): the gyroscope drives the prediction, the directions of the
/// accelerometer (and the magnetometer) correct it against their references in the world frame.
/// Conventions: as mahony.hpp (q_world_body; the world north-west-up, z up: the accelerometer
/// reads +g upward at rest, so the gravity reference is +z; with a magnetometer the field's
/// reference m_world, fixed for the run). ahrs's EKF takes the references from its `frame`
/// (NED: a_ref (0, 0, 1), m_ref from a dip angle or a world magnetic model); the computation
/// below is its update for any pair of references, so ahrs's EKF with a_ref = (0, 0, 1) and
/// magnetic_ref = m_world is this filter. Rates in rad/s, dt in seconds.
#include <Eigen/Core>

#include "types.hpp"

namespace rotkit {

/// ahrs 0.4's default noise variances: gyroscope 0.3^2, accelerometer 0.5^2, magnetometer 0.8^2
/// (of the unit directions; the process noise is the gyroscope's).
inline constexpr double kEkfVarGyro = 0.3 * 0.3;
inline constexpr double kEkfVarAccel = 0.5 * 0.5;
inline constexpr double kEkfVarMag = 0.8 * 0.8;

struct EkfVariances {
  double gyro = kEkfVarGyro;
  double accel = kEkfVarAccel;
  double mag = kEkfVarMag;
};

/// The filter's state between steps: the orientation and its covariance (in the components
/// w x y z; ahrs starts from the identity matrix).
struct EkfState {
  Quat q_world_body = Quat::Identity();
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity();
};

/// One step, ahrs's update: prediction q_t = (I + dt/2 Omega(omega)) q (= q + dt/2 q (x) [0,
/// omega]), F = I + Omega(dt/2 omega), W = dt/2 [-q_v^T; q_w I + [q_v]x], P_t = F P F^T + var_gyro
/// W W^T; correction with z = a/|a| (and m/|m|), h(q_t) = R(q_t)^T refs, H = dh/dq at q_t,
/// S = H P_t H^T + R, K = P_t H^T S^-1, q = normalize(q_t + K (z - h)), P = (I - K H) P_t.
/// An all-zero accelerometer (free fall) leaves out the correction: the prediction alone (ahrs
/// returns q unchanged, without its prediction); `mag_body` null or all-zero: the IMU step.
/// `mag_world`: the unit reference of the magnetic field (read with a magnetometer only).
/// Precondition: q unit, inputs finite, dt_s > 0.
void ekf_step(EkfState& state, const Vec3& omega_body_rad_s, const Vec3& accel_body,
              const Vec3* mag_body, const Vec3& mag_world, const EkfVariances& variances,
              double dt_s);

/// The magnetic reference of a run from its first sample: the field seen by the magnetometer at
/// the initial orientation, in the world, its horizontal part turned onto x (north): normalize
/// (hypot(h_x, h_y), 0, h_z) for h = R(q_world_body) m (Madgwick's b, fixed for the run). The
/// zero vector when `mag_body` is all zero.
Vec3 ekf_magnetic_reference(const Quat& q_world_body, const Vec3& mag_body);

}  // namespace rotkit
