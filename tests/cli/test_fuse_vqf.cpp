// rotkit fuse --method vqf through the real main path: pyvqf's quaternions (vqf_reference.json,
// gen_vqf_reference.py) through the CLI to 1e-9 rad, 6D and 9D, the time copied byte for byte;
// --initial, --rate, --accel-unit g, the first row held for the nominal step, and the usage
// and data errors of vqf.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/quaternion.hpp"
#include "core/types.hpp"
#include "io/number.hpp"
#include "support/output_rows.hpp"
#include "support/reference.hpp"
#include "support/run_rotkit.hpp"

using namespace rotkit;
using namespace rotkit::testing;

namespace {

std::string read_vqf_log(const std::string& name = "vqf/imu.csv") {
  return reference_text(name);
}

/// The largest angle between the rows and the reference's quaternions under `key`.
double worst_against(const std::vector<TimedQuat>& rows, const nlohmann::json& expected,
                     const Quat& q_frame_ref = Quat::Identity()) {
  REQUIRE(rows.size() == expected.size());
  double worst = 0.0;
  for (size_t k = 0; k < rows.size(); ++k)
    worst = std::max(worst, angle_between(rows[k].q, q_frame_ref * quat_wxyz(expected[k])));
  return worst;
}

/// Runs `args` on `files` (exit status 0 required) and returns worst_against of its rows.
double worst_of_run(const std::vector<std::string>& args, const Files& files,
                    const nlohmann::json& expected) {
  const Run r = run_rotkit(args, files);
  INFO(r.err);
  REQUIRE(r.status == 0);
  return worst_against(time_quat_rows(r.out), expected);
}

}  // namespace

TEST_CASE("fuse --method vqf: pyvqf's quaternions through the command line",
          "[fuse][vqf][reference]") {
  const nlohmann::json& doc = rotkit::testing::reference("vqf_reference.json");
  const Files files = {{"imu.csv", read_vqf_log()}};
  const std::vector<std::string> times = first_fields(files.at("imu.csv"));
  const Run imu =
      run_rotkit({"fuse", "--method", "vqf", "--columns", "1-7", "-i", "imu.csv"}, files);
  INFO(imu.err);
  REQUIRE(imu.status == 0);
  const std::vector<TimedQuat> rows = time_quat_rows(imu.out);
  CHECK(worst_against(rows, doc["quat6d"]) <= 1e-9);
  for (size_t k = 0; k < rows.size(); ++k)
    REQUIRE(rows[k].time == times[k]);  // byte for byte
  // 9D: VQF's earth frame is east-north-up.
  CHECK(worst_of_run(
            {"fuse", "--method", "vqf", "--columns", "1-10", "--frame", "enu", "-i", "imu.csv"},
            files, doc["quat9d"]) <= 1e-9);
  // --rate 100 with the sensor fields only: the same steps.
  CHECK(worst_of_run(
            {"fuse", "--method", "vqf", "--rate", "100", "--columns", "2-7", "-i", "imu.csv"},
            files, doc["quat6d"]) <= 1e-9);
  // --initial: row 0 is it, and every row the reference in the world frame so rotated.
  const Quat q_initial(0.9, 0.1, -0.3, 0.2);
  const Run init = run_rotkit(
      {"fuse", "--method", "vqf", "--initial",
       fmt::format("{},{},{},{}", q_initial.w(), q_initial.x(), q_initial.y(), q_initial.z()), "-q",
       "-i", "imu.csv"},
      files);
  REQUIRE(init.status == 0);
  const std::vector<TimedQuat> irows = time_quat_rows(init.out);
  CHECK(angle_between(irows[0].q, q_initial.normalized()) <= 1e-15);
  const Quat a = q_initial.normalized() * quat_wxyz(doc["quat6d"][0]).conjugate();
  CHECK(worst_against(irows, doc["quat6d"], a) <= 1e-9);
  // Irregular steps: the nominal step is the first; each row's own dt is integrated.
  const nlohmann::json& irregular = doc["irregular"];
  const Files ifiles = {{"imu.csv", read_vqf_log(irregular["log"])}};
  CHECK(worst_of_run({"fuse", "--method", "vqf", "-i", "imu.csv"}, ifiles, irregular["quat6d"]) <=
        1e-9);
  CHECK(worst_of_run(
            {"fuse", "--method", "vqf", "--columns", "1-10", "--frame", "enu", "-i", "imu.csv"},
            ifiles, irregular["quat9d"]) <= 1e-9);
}

TEST_CASE("fuse --method vqf: units, the held first row, errors", "[fuse][vqf]") {
  // The accelerometer in g: VQF's thresholds are in m/s^2, so g is converted (9.80665).
  std::string ms2 = "t,gx,gy,gz,ax,ay,az\n", g = ms2;
  for (int k = 0; k < 300; ++k) {
    const double ax = 0.2 * std::sin(0.05 * k), ay = -0.3, az = 9.6 + 0.1 * std::cos(0.3 * k);
    const std::string rates = fmt::format("{},{},{}", 0.001 * k, 0.02, -0.01);
    ms2 += fmt::format("{},{},{},{},{}\n", 0.01 * k, rates, ax, ay, az);
    g += fmt::format("{},{},{},{},{}\n", 0.01 * k, rates, ax / 9.80665, ay / 9.80665, az / 9.80665);
  }
  const Run a = run_rotkit({"fuse", "--method", "vqf", "-i", "a.csv"}, {{"a.csv", ms2}});
  const Run b =
      run_rotkit({"fuse", "--method", "vqf", "--accel-unit", "g", "-i", "b.csv"}, {{"b.csv", g}});
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
  const std::vector<TimedQuat> arows = time_quat_rows(a.out), brows = time_quat_rows(b.out);
  REQUIRE(arows.size() == 300);
  REQUIRE(brows.size() == 300);
  double worst = 0.0;
  for (size_t k = 0; k < arows.size(); ++k)
    worst = std::max(worst, angle_between(arows[k].q, brows[k].q));
  CHECK(worst <= 1e-12);
  // One sample: no time step, so no nominal step; with --rate it runs.
  const std::string one = "t,gx,gy,gz,ax,ay,az\n0,0,0,0,0,0,9.81\n";
  const Run single = run_rotkit({"fuse", "--method", "vqf", "-i", "o.csv"}, {{"o.csv", one}});
  CHECK(single.status == 1);
  CHECK(single.err.find("--method vqf needs a second sample") != std::string::npos);
  const Run single_rate =
      run_rotkit({"fuse", "--method", "vqf", "--rate", "100", "--columns", "2-7", "-i", "o.csv"},
                 {{"o.csv", one}});
  CHECK(single_rate.status == 0);
  CHECK(time_quat_rows(single_rate.out).size() == 1);
  // Its tuning is its authors': no gain options.
  for (const char* opt : {"--gain", "--kp", "--ki"}) {
    const Run u =
        run_rotkit({"fuse", "--method", "vqf", opt, "1", "-i", "o.csv"}, {{"o.csv", one}});
    CHECK(u.status == 2);
    CHECK(u.err.find("vqf has no gain option") != std::string::npos);
  }
  // --bias mean:N and the held first row together; comments keep their place.
  const Run m = run_rotkit({"fuse", "--method", "vqf", "--bias", "mean:2", "-i", "c.csv"},
                           {{"c.csv",
                             "0,0.1,0,0,0,0,9.81\n#c\n0.01,0.1,0,0,0,0,9.81\n"
                             "0.02,0.1,0,0,0,0,9.81\n"}});
  REQUIRE(m.status == 0);
  CHECK(m.out.find("0,1,0,0,0\n#c\n0.01,1,0,0,0\n0.02,1,0,0,0\n") != std::string::npos);
}
