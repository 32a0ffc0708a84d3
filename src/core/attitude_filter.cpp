#include "attitude_filter.hpp"

#include <cmath>
#include <numbers>

#include "madgwick.hpp"

namespace rotkit {

Quat frame_from_nwu(WorldFrame frame) {
  const double h = std::numbers::sqrt2 / 2.0;
  switch (frame) {
    case WorldFrame::enu:
      return Quat(h, 0.0, 0.0, h);  // north (NWU x) -> ENU y
    case WorldFrame::ned:
      return Quat(0.0, 1.0, 0.0, 0.0);
    case WorldFrame::nwu:
      break;
  }
  return Quat::Identity();
}

std::optional<Quat> orientation_from_gravity(const Vec3& accel_body, const Vec3* mag_body) {
  const double a_norm = accel_body.norm();
  if (!(a_norm > 0.0)) return std::nullopt;
  const Vec3 up = accel_body / a_norm;
  if (!mag_body) {
    const double roll = std::atan2(up.y(), up.z());
    const double pitch = std::atan2(-up.x(), std::hypot(up.y(), up.z()));
    return Quat(Eigen::AngleAxisd(pitch, Vec3::UnitY()) * Eigen::AngleAxisd(roll, Vec3::UnitX()));
  }
  const Vec3 west_unnormalized = up.cross(*mag_body);
  const double w_norm = west_unnormalized.norm();
  // Parallel within rounding (sin of the angle below 1e-12): no heading.
  if (!(w_norm > 1e-12 * mag_body->norm())) return std::nullopt;
  const Vec3 west = west_unnormalized / w_norm;
  const Vec3 north = west.cross(up);
  Mat3 world_R_body;
  world_R_body.row(0) = north;
  world_R_body.row(1) = west;
  world_R_body.row(2) = up;
  return Quat(world_R_body).normalized();
}

AttitudeFilter::AttitudeFilter(const AttitudeFilterOptions& options,
                               const Quat& q_frame_body_initial, bool initial_known)
    : options_(options), q_frame_nwu_(frame_from_nwu(options.frame)) {
  const Quat q_nwu_body = (q_frame_nwu_.conjugate() * q_frame_body_initial).normalized();
  mahony_.q_world_body = q_nwu_body;
  switch (options.method) {
    case AttitudeMethod::madgwick:
      gain_ = options.gain.value_or(options.magnetometer ? kMadgwickGainMarg : kMadgwickGainImu);
      break;
    case AttitudeMethod::mahony:
      break;
    case AttitudeMethod::ekf:
      ekf_.q_world_body = q_nwu_body;
      break;
    case AttitudeMethod::vqf:
      vqf_.emplace(VqfParams{}, options.nominal_dt_s);
      q_frame_body_initial_ = q_frame_body_initial;
      initial_known_ = initial_known;
      break;
    case AttitudeMethod::fusion: {
      FusionAhrsSettings settings;
      settings.gain = options.gain.value_or(settings.gain);
      settings.startup = !initial_known;
      settings.no_magnetometer = !options.magnetometer;
      fusion_.emplace(settings, q_nwu_body);
      if (options.track_gyro_offset) offset_.emplace();
      break;
    }
  }
}

void AttitudeFilter::start(const Vec3& omega_body_rad_s, const Vec3& accel_body,
                           const Vec3& mag_body) {
  if (options_.method == AttitudeMethod::ekf && options_.magnetometer)
    ekf_mag_nwu_ = ekf_magnetic_reference(ekf_.q_world_body, mag_body);
  if (!vqf_) return;
  update(omega_body_rad_s, accel_body, mag_body, options_.nominal_dt_s);
  // VQF's earth frame: 6D taken as NWU (x the initial heading), 9D ENU.
  const Quat q_nwu_vqf =
      options_.magnetometer ? frame_from_nwu(WorldFrame::enu).conjugate() : Quat::Identity();
  q_frame_vqf_ = (q_frame_nwu_ * q_nwu_vqf).normalized();
  if (initial_known_)
    q_frame_vqf_ = (q_frame_body_initial_ * q_vqf_body().conjugate()).normalized();
}

void AttitudeFilter::update(const Vec3& omega_body_rad_s, const Vec3& accel_body,
                            const Vec3& mag_body, double dt_s) {
  const bool marg = options_.magnetometer;
  switch (options_.method) {
    case AttitudeMethod::madgwick:
      mahony_.q_world_body =
          marg ? madgwick_marg_step(mahony_.q_world_body, omega_body_rad_s, accel_body, mag_body,
                                    gain_, dt_s)
               : madgwick_imu_step(mahony_.q_world_body, omega_body_rad_s, accel_body, gain_, dt_s);
      break;
    case AttitudeMethod::mahony:
      mahony_step(mahony_, omega_body_rad_s, accel_body, marg ? &mag_body : nullptr, options_.kp,
                  options_.ki, dt_s);
      break;
    case AttitudeMethod::ekf: {
      // Without a reference (sample 0's magnetometer all zero) the IMU step.
      const bool mag = marg && ekf_mag_nwu_ != Vec3::Zero();
      ekf_step(ekf_, omega_body_rad_s, accel_body, mag ? &mag_body : nullptr, ekf_mag_nwu_,
               options_.variances, dt_s);
      break;
    }
    case AttitudeMethod::vqf:
      vqf_->update_gyro(omega_body_rad_s, dt_s);
      vqf_->update_accel(accel_body * options_.accel_m_s2_per_unit);
      if (marg) vqf_->update_mag(mag_body);
      break;
    case AttitudeMethod::fusion: {
      const Vec3 omega = offset_ ? offset_->update(omega_body_rad_s, dt_s) : omega_body_rad_s;
      fusion_->update(omega, accel_body, marg ? mag_body : Vec3::Zero(), dt_s);
      break;
    }
  }
}

Quat AttitudeFilter::q_vqf_body() const {
  return options_.magnetometer ? vqf_->q_earth9d_body() : vqf_->q_earth6d_body();
}

Quat AttitudeFilter::q_frame_body() const {
  if (vqf_) return q_frame_vqf_ * q_vqf_body();
  const Quat& q_nwu_body = options_.method == AttitudeMethod::fusion ? fusion_->q_world_body()
                           : options_.method == AttitudeMethod::ekf  ? ekf_.q_world_body
                                                                     : mahony_.q_world_body;
  return q_frame_nwu_ * q_nwu_body;
}

}  // namespace rotkit
