// The attitude filters (madgwick.hpp, mahony.hpp, fusion_ahrs.hpp, ekf_attitude.hpp,
// gyro_offset.hpp, attitude_filter.hpp): every case of tests/reference/fuse_reference.json (the
// published update equations in numpy, gen_fuse_reference.py) step by step to 1e-9 rad, and
// properties: the initial orientation from gravity and the field, the world frames, convergence at
// rest, the free-fall and zero-field rules, bias estimation, Fusion's rejection and offset
// tracking.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/attitude_filter.hpp"
#include "core/fusion_ahrs.hpp"
#include "core/gyro_offset.hpp"
#include "core/madgwick.hpp"
#include "core/mahony.hpp"
#include "core/quaternion.hpp"
#include "support/constants.hpp"
#include "support/reference.hpp"

using namespace rotkit;

namespace {

using rotkit::testing::kDeg;

using Sample = rotkit::testing::ImuSample;

Quat parse_wxyz(const std::string& text) {
  std::stringstream s(text);
  double w = 0, x = 0, y = 0, z = 0;
  s >> w >> x >> y >> z;
  return Quat(w, x, y, z);
}

/// Up (world z) seen in the body: R^T e_z.
Vec3 up_in_body(const Quat& q_world_body) {
  return q_world_body.conjugate() * Vec3::UnitZ();
}

}  // namespace

TEST_CASE("attitude filters: every reference case step by step", "[fuse][reference]") {
  const nlohmann::json& doc = rotkit::testing::reference("fuse_reference.json");
  const std::vector<Sample> log =
      rotkit::testing::reference_imu_log(doc["input"].get<std::string>());
  REQUIRE(log.size() == 750);
  const Quat q0 = rotkit::testing::quat_wxyz(doc["initial_wxyz"]);
  REQUIRE(doc["cases"].size() == 12);
  for (const auto& c : doc["cases"]) {
    AttitudeFilterOptions options;
    const std::string method = c["method"];
    options.method = method == "madgwick" ? AttitudeMethod::madgwick
                     : method == "mahony" ? AttitudeMethod::mahony
                     : method == "ekf"    ? AttitudeMethod::ekf
                                          : AttitudeMethod::fusion;
    options.magnetometer = c["marg"];
    if (c.contains("gain")) options.gain = c["gain"].get<double>();
    if (c.contains("kp")) options.kp = c["kp"];
    if (c.contains("ki")) options.ki = c["ki"];
    if (c.contains("variances")) {
      // "G,A,M"
      std::stringstream text(c["variances"].get<std::string>());
      char comma;
      text >> options.variances.gyro >> comma >> options.variances.accel >> comma >>
          options.variances.mag;
      REQUIRE(text);
    }
    const bool known = c.contains("initial_known") ? c["initial_known"].get<bool>() : true;
    AttitudeFilter filter(options, q0, known);
    filter.start(log[0].gyro, log[0].accel, log[0].mag);  // ekf: its magnetic reference
    const auto& expected = c["q_wxyz"];
    REQUIRE(expected.size() == log.size());
    double worst = 0.0;
    for (size_t k = 0; k < log.size(); ++k) {
      if (k > 0) filter.update(log[k].gyro, log[k].accel, log[k].mag, log[k].t - log[k - 1].t);
      worst = std::max(
          worst, angle_between(filter.q_frame_body(), parse_wxyz(expected[k].get<std::string>())));
    }
    INFO(c["name"].get<std::string>());
    CHECK(worst <= 1e-9);
  }
}

TEST_CASE("initial orientation from gravity and the magnetic field", "[fuse]") {
  const Quat truth = Quat(Eigen::AngleAxisd(0.7, Vec3(0.3, -0.5, 0.8).normalized()));
  const Vec3 accel = up_in_body(truth) * 9.81;
  // NWU, the field pointing north and down (dip 60 deg).
  const Vec3 field_world(std::cos(60 * kDeg), 0.0, -std::sin(60 * kDeg));
  const Vec3 mag = truth.conjugate() * (48.0 * field_world);
  const auto marg = orientation_from_gravity(accel, &mag);
  REQUIRE(marg);
  CHECK(angle_between(*marg, truth) <= 1e-14);
  const auto imu = orientation_from_gravity(accel, nullptr);
  REQUIRE(imu);
  // Roll and pitch from gravity; heading 0: x of the body projects onto the world's x-z plane.
  CHECK((up_in_body(*imu) - accel.normalized()).norm() <= 1e-15);
  CHECK(std::abs((*imu * Vec3::UnitX()).y()) <= 1e-15);
  // Level and at rest: the identity.
  CHECK(angle_between(*orientation_from_gravity(Vec3(0, 0, 1), nullptr), Quat::Identity()) == 0.0);
  // Upside down (roll of pi): still exactly determined.
  CHECK(angle_between(*orientation_from_gravity(Vec3(0, 0, -1), nullptr),
                      Quat(0.0, 1.0, 0.0, 0.0)) <= 1e-15);
  CHECK_FALSE(orientation_from_gravity(Vec3::Zero(), nullptr));
  const Vec3 along_gravity = accel * 3.0;
  CHECK_FALSE(orientation_from_gravity(accel, &along_gravity));
}

TEST_CASE("world frames: ENU and NED re-express the NWU orientation", "[fuse]") {
  CHECK((frame_from_nwu(WorldFrame::enu) * Vec3::UnitX() - Vec3::UnitY()).norm() <= 1e-15);
  CHECK((frame_from_nwu(WorldFrame::enu) * Vec3::UnitZ() - Vec3::UnitZ()).norm() <= 1e-15);
  CHECK((frame_from_nwu(WorldFrame::ned) * Vec3::UnitX() - Vec3::UnitX()).norm() == 0.0);
  CHECK((frame_from_nwu(WorldFrame::ned) * Vec3::UnitZ() + Vec3::UnitZ()).norm() == 0.0);
  // The same motion through each frame gives the same orientation re-expressed.
  for (AttitudeMethod m : {AttitudeMethod::mahony, AttitudeMethod::madgwick, AttitudeMethod::fusion,
                           AttitudeMethod::ekf}) {
    AttitudeFilterOptions nwu_options, ned_options;
    nwu_options.method = ned_options.method = m;
    ned_options.frame = WorldFrame::ned;
    const Quat q_nwu(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()));
    AttitudeFilter nwu(nwu_options, q_nwu, true);
    AttitudeFilter ned(ned_options, frame_from_nwu(WorldFrame::ned) * q_nwu, true);
    for (int k = 0; k < 200; ++k) {
      const Vec3 w(0.3, -0.2, 0.5), a(0.5, 0.2, 9.7);
      nwu.update(w, a, Vec3::Zero(), 0.01);
      ned.update(w, a, Vec3::Zero(), 0.01);
    }
    CHECK(angle_between(frame_from_nwu(WorldFrame::ned) * nwu.q_frame_body(), ned.q_frame_body()) <=
          1e-12);
  }
}

TEST_CASE("madgwick: converges to gravity at rest, gyroscope alone in free fall", "[fuse]") {
  Quat q(Eigen::AngleAxisd(20 * kDeg, Vec3::UnitX()));  // 20 deg of roll, the sensor level
  for (int k = 0; k < 3000; ++k)
    q = madgwick_imu_step(q, Vec3::Zero(), Vec3(0, 0, 9.81), kMadgwickGainImu, 0.01);
  CHECK((up_in_body(q) - Vec3::UnitZ()).norm() <= 1e-3);
  // beta bounds the correction's rate: |qdot| = beta, a rotation of at most 2 beta rad/s.
  Quat q1(Eigen::AngleAxisd(20 * kDeg, Vec3::UnitX()));
  for (int k = 0; k < 100; ++k)
    q1 = madgwick_imu_step(q1, Vec3::Zero(), Vec3(0, 0, 9.81), kMadgwickGainImu, 0.01);
  const double moved = angle_between(q1, Quat(Eigen::AngleAxisd(20 * kDeg, Vec3::UnitX())));
  CHECK(moved <= 2.0 * kMadgwickGainImu * 1.0 * (1.0 + 1e-9));
  CHECK(moved >= 0.9 * 2.0 * kMadgwickGainImu * 1.0);
  // Free fall: q + 1/2 q (x) [0, w] dt, normalized.
  const Quat q2(Eigen::AngleAxisd(0.3, Vec3::UnitY()));
  const Vec3 w(0.1, 0.2, -0.3);
  const Quat d = q2 * Quat(0.0, w.x(), w.y(), w.z());
  const Quat expected = Quat(q2.w() + 0.005 * d.w(), q2.x() + 0.005 * d.x(), q2.y() + 0.005 * d.y(),
                             q2.z() + 0.005 * d.z())
                            .normalized();
  CHECK(angle_between(madgwick_imu_step(q2, w, Vec3::Zero(), 0.1, 0.01), expected) <= 1e-16);
  CHECK(angle_between(madgwick_marg_step(q2, w, Vec3::Zero(), Vec3(1, 0, 0), 0.1, 0.01),
                      expected) <= 1e-16);
  // A zero field: the IMU step.
  CHECK(angle_between(madgwick_marg_step(q2, w, Vec3(1, 2, 9), Vec3::Zero(), 0.1, 0.01),
                      madgwick_imu_step(q2, w, Vec3(1, 2, 9), 0.1, 0.01)) == 0.0);
}

TEST_CASE("mahony: the integral estimates a constant gyroscope bias", "[fuse]") {
  MahonyState s;
  const Vec3 bias(0.02, -0.015, 0.0);  // horizontal: observable from gravity at rest
  for (int k = 0; k < 20000; ++k)
    mahony_step(s, bias, Vec3(0, 0, 9.81), nullptr, kMahonyKp, kMahonyKi, 0.01);
  CHECK((s.bias_rad_s - bias).norm() <= 1e-6);
  CHECK((up_in_body(s.q_world_body) - Vec3::UnitZ()).norm() <= 1e-6);
  // With the magnetometer the vertical axis is observable too.
  MahonyState m;
  const Vec3 bias3(0.02, -0.015, 0.01);
  const Vec3 field(std::cos(1.0), 0.0, -std::sin(1.0));
  for (int k = 0; k < 40000; ++k)
    mahony_step(m, bias3, Vec3(0, 0, 9.81), &field, kMahonyKp, kMahonyKi, 0.01);
  CHECK((m.bias_rad_s - bias3).norm() <= 1e-6);
  // Free fall: no correction, the bias estimate still subtracted and kept.
  MahonyState f = s;
  mahony_step(f, bias, Vec3::Zero(), nullptr, kMahonyKp, kMahonyKi, 0.01);
  CHECK(f.bias_rad_s == s.bias_rad_s);
  CHECK(angle_between(f.q_world_body, s.q_world_body) <= 1e-7);
}

TEST_CASE("fusion: acceleration rejection after startup, recovery after the timeout", "[fuse]") {
  FusionAhrsSettings settings;
  settings.startup = false;
  FusionAhrs ahrs(settings, Quat::Identity());
  const Vec3 tilted(std::sin(30 * kDeg), 0.0, std::cos(30 * kDeg));  // 30 deg off: rejected
  ahrs.update(Vec3::Zero(), tilted, Vec3::Zero(), 0.01);
  CHECK(ahrs.accelerometer_ignored());
  CHECK(angle_between(ahrs.q_world_body(), Quat::Identity()) == 0.0);
  // 5 s of rejection, then the recovery uses the accelerometer again.
  int used_at = -1;
  for (int k = 1; k < 700 && used_at < 0; ++k) {
    ahrs.update(Vec3::Zero(), tilted, Vec3::Zero(), 0.01);
    if (!ahrs.accelerometer_ignored()) used_at = k;
  }
  CHECK(used_at >= 499);
  CHECK(used_at <= 501);
  // 8 deg off is within the 10 deg rejection: used at once.
  FusionAhrs near(settings, Quat::Identity());
  near.update(Vec3::Zero(), Vec3(std::sin(8 * kDeg), 0.0, std::cos(8 * kDeg)), Vec3::Zero(), 0.01);
  CHECK_FALSE(near.accelerometer_ignored());
  // In startup nothing is rejected, and the gain ramps from 10 to 0.5 over 3 s.
  FusionAhrsSettings start;
  FusionAhrs s(start, Quat::Identity());
  s.update(Vec3::Zero(), tilted, Vec3::Zero(), 0.01);
  CHECK_FALSE(s.accelerometer_ignored());
  for (int k = 0; k < 320; ++k)
    s.update(Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero(), 0.01);
  CHECK_FALSE(s.in_startup());
  CHECK((up_in_body(s.q_world_body()) - Vec3::UnitZ()).norm() <= 1e-6);
}

TEST_CASE("fusion: the gyroscope offset is tracked after 3 s at rest", "[fuse]") {
  GyroOffsetTracker tracker;
  const Vec3 offset(0.01, -0.02, 0.015);  // below 3 deg/s: at rest
  for (int k = 0; k < 299; ++k)
    tracker.update(offset, 0.01);
  CHECK(tracker.offset_rad_s() == Vec3::Zero());
  for (int k = 0; k < 6000; ++k)
    tracker.update(offset, 0.01);
  // A high-pass of time constant 1 / (2 pi 0.02 Hz) = 8 s: after 57 s, within e^-7 of it.
  CHECK((tracker.offset_rad_s() - offset).norm() <= 1e-3 * offset.norm());
  CHECK((tracker.offset_rad_s() - offset).norm() >= 1e-5 * offset.norm());
  // Motion (above 3 deg/s) resets the timer: no update for the next 3 s.
  GyroOffsetTracker moving;
  for (int k = 0; k < 1000; ++k)
    moving.update(k % 200 == 0 ? Vec3(0.1, 0, 0) : offset, 0.01);
  CHECK(moving.offset_rad_s() == Vec3::Zero());
}

TEST_CASE("ekf: converges to gravity at rest, the prediction alone in free fall", "[fuse]") {
  // Tilted 40 degrees, level truth: the correction pulls the tilt away, heading untouched.
  EkfState state;
  state.q_world_body = Quat(Eigen::AngleAxisd(40 * kDeg, Vec3::UnitX()));
  for (int k = 0; k < 3000; ++k)
    ekf_step(state, Vec3::Zero(), Vec3(0, 0, 9.81), nullptr, Vec3::Zero(), EkfVariances{}, 0.01);
  CHECK((up_in_body(state.q_world_body) - Vec3::UnitZ()).norm() <= 1e-6);
  // The covariance stays symmetric and positive.
  CHECK((state.covariance - state.covariance.transpose()).norm() <= 1e-12);
  CHECK(state.covariance.diagonal().minCoeff() > 0.0);
  // An all-zero accelerometer: q + dt/2 q (x) [0, w], normalized (ahrs would keep q).
  EkfState fall;
  fall.q_world_body = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
  const Vec3 w(0.4, -0.3, 0.2);
  const Quat& q = fall.q_world_body;
  const Quat d = q * Quat(0.0, w.x(), w.y(), w.z());
  Eigen::Vector4d expected(q.w() + 0.005 * d.w(), q.x() + 0.005 * d.x(), q.y() + 0.005 * d.y(),
                           q.z() + 0.005 * d.z());
  expected /= expected.norm();
  ekf_step(fall, w, Vec3::Zero(), nullptr, Vec3::Zero(), EkfVariances{}, 0.01);
  CHECK(angle_between(fall.q_world_body,
                      Quat(expected[0], expected[1], expected[2], expected[3])) <= 1e-15);
  // The field's reference fixes the heading: a yawed start turns to put north on x.
  const Vec3 field_world(std::cos(60 * kDeg), 0.0, -std::sin(60 * kDeg));
  EkfState marg;
  marg.q_world_body = Quat(Eigen::AngleAxisd(30 * kDeg, Vec3::UnitZ()));
  for (int k = 0; k < 5000; ++k) {
    const Vec3 mag_body = field_world;  // the truth: the identity
    ekf_step(marg, Vec3::Zero(), Vec3(0, 0, 9.81), &mag_body, field_world, EkfVariances{}, 0.01);
  }
  CHECK(angle_between(marg.q_world_body, Quat::Identity()) <= 1e-6);
  CHECK((ekf_magnetic_reference(Quat::Identity(), 48.0 * field_world) - field_world).norm() <=
        1e-15);
}
