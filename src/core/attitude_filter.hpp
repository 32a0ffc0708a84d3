#pragma once
/// Orientation from a gyroscope and an accelerometer (and a magnetometer): one interface over
/// the filters of madgwick.hpp, mahony.hpp, fusion_ahrs.hpp, vqf.hpp and ekf_attitude.hpp, the
/// initial orientation
/// from gravity (and the magnetic field), and the world frame of the output. Conventions:
/// q_world_body (body to world); the filters run in north-west-up (z up, x toward magnetic north),
/// and the output is re-expressed in the chosen world frame:
///   q_frame_body = q_frame_nwu (x) q_nwu_body.
/// Batch semantics (ahrs 0.4's loop): sample 0 gives the initial orientation; sample k >= 1
/// (its gyroscope, accelerometer and magnetometer) drives the step from k-1 to k, dt = t_k -
/// t_{k-1}. vqf differs (its own batch loop): sample 0 is VQF's first update too, at the nominal
/// step (start()), so that the filter's state starts from it as VQF's does.
#include <optional>

#include "ekf_attitude.hpp"
#include "fusion_ahrs.hpp"
#include "gyro_offset.hpp"
#include "mahony.hpp"
#include "types.hpp"
#include "vqf.hpp"

namespace rotkit {

enum class AttitudeMethod { ekf, fusion, madgwick, mahony, vqf };
/// The world frame: north-west-up (Madgwick's and Fusion's default), east-north-up, north-east-
/// down; "north" is magnetic north with a magnetometer, the initial heading without one.
enum class WorldFrame { nwu, enu, ned };

/// q_frame_nwu: NWU coordinates to the frame's (ENU: +90 deg about z; NED: 180 deg about x).
Quat frame_from_nwu(WorldFrame frame);

/// The orientation q_nwu_body that gravity (the accelerometer's reading, +g upward at rest)
/// alone gives: roll and pitch, heading 0 (yaw of ZYX Euler angles 0); with a magnetometer the
/// heading puts magnetic north on x: the rows of R are north = west x up, west =
/// normalize(up x m), up = a/|a| (Fusion's FusionCompass, NWU). nullopt when the accelerometer
/// is all zero, or the magnetometer is zero or parallel to gravity (within 1e-12 rad) (a null
/// `mag_body`: IMU).
std::optional<Quat> orientation_from_gravity(const Vec3& accel_body, const Vec3* mag_body);

struct AttitudeFilterOptions {
  AttitudeMethod method = AttitudeMethod::fusion;
  bool magnetometer = false;  ///< MARG (gyroscope, accelerometer, magnetometer)
  WorldFrame frame = WorldFrame::nwu;
  /// madgwick: beta; fusion: the gain; unset: the method's default.
  std::optional<double> gain;
  double kp = kMahonyKp;   ///< mahony
  double ki = kMahonyKi;   ///< mahony
  EkfVariances variances;  ///< ekf
  /// fusion: track the gyroscope offset at rest (gyro_offset.hpp) before the filter.
  bool track_gyro_offset = true;
  /// vqf: the nominal sample time of its coefficients and timers (vqf.hpp). Precondition: > 0.
  double nominal_dt_s = 0.0;
  /// vqf: the accelerometer's unit in m/s^2 (9.80665 for g): its rest threshold is in m/s^2.
  double accel_m_s2_per_unit = 1.0;
};

class AttitudeFilter {
 public:
  /// q_frame_body_initial: the orientation at sample 0 in options.frame (fusion then skips its
  /// startup phase: the orientation is known).
  AttitudeFilter(const AttitudeFilterOptions& options, const Quat& q_frame_body_initial,
                 bool initial_known);

  /// Sample 0 (rates corrected for bias and unit, rad/s): vqf runs its first update with it at
  /// the nominal step (its tilt from this accelerometer, 9D its heading from this magnetometer)
  /// and, when the initial orientation is known, re-expresses its output in the world frame in
  /// which sample 0 is that orientation: q_frame_body_k = A (x) q_vqf_body_k, A = q_frame_body_0
  /// (x) q_vqf_body_0^-1 (a constant rotation of the world frame; VQF's state is not changed).
  /// ekf takes its magnetic reference from sample 0's magnetometer at the initial orientation
  /// (ekf_magnetic_reference). The other methods do nothing: their initial orientation is given.
  void start(const Vec3& omega_body_rad_s, const Vec3& accel_body, const Vec3& mag_body);

  /// The step to the next sample (rates corrected for bias and unit, rad/s). `mag_body` is read
  /// with options.magnetometer only. Precondition: dt_s > 0, finite inputs.
  void update(const Vec3& omega_body_rad_s, const Vec3& accel_body, const Vec3& mag_body,
              double dt_s);

  /// The orientation in options.frame.
  Quat q_frame_body() const;

 private:
  /// vqf: its output, body to its earth frame (6D: z up, the initial heading on x, taken as
  /// NWU; 9D: ENU).
  Quat q_vqf_body() const;

  AttitudeFilterOptions options_;
  Quat q_frame_nwu_;
  double gain_ = 0.0;
  MahonyState mahony_;  ///< madgwick keeps its orientation here too (no bias)
  EkfState ekf_;
  Vec3 ekf_mag_nwu_ = Vec3::Zero();  ///< ekf: the magnetic reference (start())
  std::optional<FusionAhrs> fusion_;
  std::optional<GyroOffsetTracker> offset_;
  std::optional<Vqf> vqf_;
  Quat q_frame_vqf_ = Quat::Identity();  ///< vqf: A (start()), its earth frame to options.frame
  Quat q_frame_body_initial_ = Quat::Identity();
  bool initial_known_ = false;
};

}  // namespace rotkit
