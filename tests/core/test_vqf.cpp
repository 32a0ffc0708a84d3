// VQF (vqf.hpp) against its authors' pyvqf on tests/reference/vqf/imu.csv
// (vqf_reference.json, gen_vqf_reference.py) step by step to 1e-9 rad, through Vqf and through
// AttitudeFilter (frames, --initial), and properties: the filters' DC gain and averaging start,
// the first tilt from the accelerometer, the strapdown step with its own dt, the ignored
// all-zero samples, the bias at rest.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/attitude_filter.hpp"
#include "core/quaternion.hpp"
#include "core/vqf.hpp"
#include "support/constants.hpp"
#include "support/reference.hpp"

using namespace rotkit;

namespace {

using rotkit::testing::kDeg;

using Sample = rotkit::testing::ImuSample;

std::vector<Sample> read_vqf_log(const std::string& name = "vqf/imu.csv") {
  return rotkit::testing::reference_imu_log(name);
}

Vec3 vec3(const nlohmann::json& v) {
  return Vec3(v[0], v[1], v[2]);
}

Vec3 up_in_body(const Quat& q_world_body) {
  return q_world_body.conjugate() * Vec3::UnitZ();
}

}  // namespace

TEST_CASE("vqf: pyvqf's quaternions, bias and flags step by step", "[fuse][vqf][reference]") {
  const nlohmann::json& doc = rotkit::testing::reference("vqf_reference.json");
  const std::vector<Sample> log = read_vqf_log();
  REQUIRE(log.size() == 2400);
  REQUIRE(doc["quat6d"].size() == log.size());
  const double ts = doc["sample_time_s"];
  Vqf vqf(VqfParams{}, ts);
  double worst6 = 0.0, worst9 = 0.0, worst_bias = 0.0;
  size_t flag_mismatches = 0;
  for (size_t k = 0; k < log.size(); ++k) {
    vqf.update_gyro(log[k].gyro, ts);
    vqf.update_accel(log[k].accel);
    vqf.update_mag(log[k].mag);
    worst6 = std::max(
        worst6, angle_between(vqf.q_earth6d_body(), rotkit::testing::quat_wxyz(doc["quat6d"][k])));
    worst9 = std::max(
        worst9, angle_between(vqf.q_earth9d_body(), rotkit::testing::quat_wxyz(doc["quat9d"][k])));
    worst_bias = std::max(worst_bias, (vqf.bias_rad_s() - vec3(doc["bias_rad_s"][k])).norm());
    flag_mismatches += vqf.rest_detected() != (doc["rest_detected"][k].get<int>() == 1);
    flag_mismatches +=
        vqf.mag_disturbance_detected() != (doc["mag_disturbance_detected"][k].get<int>() == 1);
  }
  CAPTURE(worst6, worst9, worst_bias);
  CHECK(worst6 <= 1e-9);
  CHECK(worst9 <= 1e-9);
  CHECK(worst_bias <= 1e-12);
  CHECK(flag_mismatches == 0);
  // The log exercises what it is for: rest, a bias estimate, a rejected disturbance.
  CHECK(std::count(doc["rest_detected"].begin(), doc["rest_detected"].end(), 1) > 100);
  CHECK(std::abs(vqf.bias_rad_s().x() - 0.5 * kDeg) < 0.05 * kDeg);
}

TEST_CASE("vqf through AttitudeFilter: frames and --initial", "[fuse][vqf][reference]") {
  const nlohmann::json& doc = rotkit::testing::reference("vqf_reference.json");
  const std::vector<Sample> log = read_vqf_log();
  const double ts = doc["sample_time_s"];
  struct Case {
    bool marg;
    WorldFrame frame;
    const char* key;
    Quat q_ref_frame;  // the reference's earth frame in `frame`
  };
  const double h = std::numbers::sqrt2 / 2.0;
  const std::vector<Case> cases = {
      {false, WorldFrame::nwu, "quat6d", Quat::Identity()},
      {true, WorldFrame::enu, "quat9d", Quat::Identity()},
      {true, WorldFrame::nwu, "quat9d", Quat(h, 0.0, 0.0, -h)},  // ENU east is NWU -y
  };
  for (const Case& c : cases) {
    AttitudeFilterOptions options;
    options.method = AttitudeMethod::vqf;
    options.magnetometer = c.marg;
    options.frame = c.frame;
    options.nominal_dt_s = ts;
    AttitudeFilter filter(options, Quat::Identity(), false);
    double worst = 0.0;
    for (size_t k = 0; k < log.size(); ++k) {
      if (k == 0)
        filter.start(log[k].gyro, log[k].accel, log[k].mag);
      else
        filter.update(log[k].gyro, log[k].accel, log[k].mag, ts);
      const Quat expected = c.q_ref_frame * rotkit::testing::quat_wxyz(doc[c.key][k]);
      worst = std::max(worst, angle_between(filter.q_frame_body(), expected));
    }
    CAPTURE(c.key, worst);
    CHECK(worst <= 1e-9);
  }
  // --initial: row 0 is the given orientation, every row the reference's in that rotated frame.
  const Quat q_initial = Quat(Eigen::AngleAxisd(0.4, Vec3(0.2, 0.9, -0.3).normalized()));
  AttitudeFilterOptions options;
  options.method = AttitudeMethod::vqf;
  options.nominal_dt_s = ts;
  AttitudeFilter filter(options, q_initial, true);
  filter.start(log[0].gyro, log[0].accel, log[0].mag);
  CHECK(angle_between(filter.q_frame_body(), q_initial) <= 1e-15);
  const Quat a = q_initial * rotkit::testing::quat_wxyz(doc["quat6d"][0]).conjugate();
  double worst = 0.0;
  for (size_t k = 1; k < log.size(); ++k) {
    filter.update(log[k].gyro, log[k].accel, log[k].mag, ts);
    worst = std::max(worst, angle_between(filter.q_frame_body(),
                                          a * rotkit::testing::quat_wxyz(doc["quat6d"][k])));
  }
  CHECK(worst <= 1e-9);
}

TEST_CASE("vqf with irregular steps: the strapdown step over each sample's dt",
          "[fuse][vqf][reference]") {
  const nlohmann::json& doc = rotkit::testing::reference("vqf_reference.json")["irregular"];
  const std::vector<Sample> log = read_vqf_log(doc["log"]);
  REQUIRE(log.size() == doc["quat6d"].size());
  const double ts = log[1].t - log[0].t;
  CHECK(ts == doc["sample_time_s"].get<double>());
  for (const bool marg : {false, true}) {
    AttitudeFilterOptions options;
    options.method = AttitudeMethod::vqf;
    options.magnetometer = marg;
    options.frame = WorldFrame::enu;
    options.nominal_dt_s = ts;
    AttitudeFilter filter(options, Quat::Identity(), false);
    const Quat q_enu_nwu(std::numbers::sqrt2 / 2.0, 0.0, 0.0, std::numbers::sqrt2 / 2.0);
    double worst = 0.0;
    for (size_t k = 0; k < log.size(); ++k) {
      if (k == 0)
        filter.start(log[k].gyro, log[k].accel, log[k].mag);
      else
        filter.update(log[k].gyro, log[k].accel, log[k].mag, log[k].t - log[k - 1].t);
      // 6D: VQF's frame is taken as NWU, so --frame enu turns it by +90 deg about z.
      const Quat expected = marg ? rotkit::testing::quat_wxyz(doc["quat9d"][k])
                                 : q_enu_nwu * rotkit::testing::quat_wxyz(doc["quat6d"][k]);
      worst = std::max(worst, angle_between(filter.q_frame_body(), expected));
    }
    CAPTURE(marg, worst);
    CHECK(worst <= 1e-9);
  }
}

TEST_CASE("vqf: low-pass filters", "[fuse][vqf]") {
  for (double tau : {0.05, 0.5, 3.0, 9.0}) {
    const Butterworth2 f = butterworth2(tau, 0.01);
    // Unit gain at DC, poles inside the unit circle.
    CHECK((f.b.sum()) / (1.0 + f.a.sum()) == Approx(1.0).epsilon(1e-9));
    CHECK(std::abs(f.a[1]) < 1.0);
  }
  const Butterworth2 pass = butterworth2(0.004, 0.01);  // tau < ts / 2
  CHECK(pass.b == Eigen::Vector3d(1.0, 0.0, 0.0));
  CHECK(pass.a == Eigen::Vector2d::Zero());
  // The first tau / ts samples are averaged; then a constant input stays constant.
  AveragingLowPass<2> lp;
  const Butterworth2 f = butterworth2(0.05, 0.01);
  CHECK(lp.step(Eigen::Vector2d(1.0, 4.0), 0.05, 0.01, f) == Eigen::Vector2d(1.0, 4.0));
  CHECK(lp.step(Eigen::Vector2d(3.0, 0.0), 0.05, 0.01, f) == Eigen::Vector2d(2.0, 2.0));
  for (int i = 0; i < 3; ++i)
    lp.step(Eigen::Vector2d(2.0, 2.0), 0.05, 0.01, f);  // the fifth sample starts the filter
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector2d y = lp.step(Eigen::Vector2d(2.0, 2.0), 0.05, 0.01, f);
    CHECK((y - Eigen::Vector2d(2.0, 2.0)).norm() <= 1e-14);
  }
}

TEST_CASE("vqf: first tilt, strapdown dt, ignored zero samples, bias at rest", "[fuse][vqf]") {
  const Quat truth = Quat(Eigen::AngleAxisd(0.6, Vec3(0.4, -0.7, 0.2).normalized()));
  const Vec3 accel = up_in_body(truth) * 9.81;
  {
    Vqf vqf(VqfParams{}, 0.01);
    vqf.update_gyro(Vec3::Zero(), 0.01);
    vqf.update_accel(accel);
    // The first sample's tilt is the accelerometer's, exactly (its low-pass starts from it).
    CHECK((up_in_body(vqf.q_earth6d_body()) - accel.normalized()).norm() <= 1e-15);
  }
  {
    // Level, turning about z: the tilt correction has nothing to do, the heading is omega dt
    // with the sample's own dt (0.03 s here, against a nominal 0.01 s).
    Vqf vqf(VqfParams{}, 0.01);
    const Vec3 omega(0.0, 0.0, 0.5);
    for (int k = 0; k < 10; ++k) {
      vqf.update_gyro(omega, 0.03);
      vqf.update_accel(Vec3(0.0, 0.0, 9.81));
    }
    const Quat expected(Eigen::AngleAxisd(10 * 0.5 * 0.03, Vec3::UnitZ()));
    CHECK(angle_between(vqf.q_earth6d_body(), expected) <= 1e-14);
    // An all-zero accelerometer and magnetometer leave the state to the gyroscope alone.
    const Quat before = vqf.q_earth9d_body();
    vqf.update_accel(Vec3::Zero());
    vqf.update_mag(Vec3::Zero());
    CHECK(vqf.q_earth9d_body().coeffs() == before.coeffs());
  }
  {
    // At rest with a constant gyroscope bias: rest is detected after 1.5 s and the bias found.
    Vqf vqf(VqfParams{}, 0.01);
    const Vec3 bias(0.3 * kDeg, -0.6 * kDeg, 0.4 * kDeg);
    for (int k = 0; k < 1500; ++k) {
      vqf.update_gyro(bias, 0.01);
      vqf.update_accel(accel);
      if (k == 140) CHECK_FALSE(vqf.rest_detected());
    }
    CHECK(vqf.rest_detected());
    CHECK((vqf.bias_rad_s() - bias).norm() <= 0.01 * kDeg);
    CHECK((up_in_body(vqf.q_earth6d_body()) - accel.normalized()).norm() <= 1e-4);
  }
}
