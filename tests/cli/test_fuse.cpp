// rotkit fuse through the real main path: the reference cases of fuse_reference.json (the
// published equations in numpy, gen_fuse_reference.py) through the CLI to 1e-9 rad, the time
// copied byte for byte, columns, units, frames, --bias, --every, the initial orientation and
// the bad-input rules.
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

const char* const kLevelLog =
    "t,gx,gy,gz,ax,ay,az\n"
    "0.00,0.01,0.02,0.03,0,0,9.81\n"
    "0.01,0.01,0.02,0.03,0,0,9.81\n"
    "0.02,0.01,0.02,0.03,0,0,9.81\n"
    "0.03,0.01,0.02,0.03,0,0,9.81\n";

}  // namespace

TEST_CASE("fuse: the reference cases through the command line", "[fuse][reference]") {
  const nlohmann::json& doc = rotkit::testing::reference("fuse_reference.json");
  const Files files = {{"imu.csv", reference_text("fuse/imu.csv")}};
  const std::string initial = doc["initial_text"];
  const std::vector<std::string> times = first_fields(files.at("imu.csv"));
  int checked = 0;
  for (const auto& c : doc["cases"]) {
    if (c.contains("initial_known") && !c["initial_known"].get<bool>()) continue;
    std::vector<std::string> args = {
        "fuse",      "--method", c["method"], "--columns", c["marg"].get<bool>() ? "1-10" : "1-7",
        "--initial", initial,    "-i",        "imu.csv"};
    for (const char* key : {"gain", "kp", "ki"})
      if (c.contains(key)) {
        args.push_back(std::string("--") + key);
        args.push_back(fmt::format("{}", c[key].get<double>()));
      }
    if (c.contains("variances")) {
      args.push_back("--variances");
      args.push_back(c["variances"].get<std::string>());
    }
    const Run r = run_rotkit(args, files);
    INFO(c["name"].get<std::string>() << ": " << r.err);
    REQUIRE(r.status == 0);
    const std::vector<TimedQuat> rows = time_quat_rows(r.out);
    REQUIRE(rows.size() == c["q_wxyz"].size());
    double worst = 0.0;
    for (size_t k = 0; k < rows.size(); ++k) {
      std::stringstream s(c["q_wxyz"][k].get<std::string>());
      double w, x, y, z;
      s >> w >> x >> y >> z;
      worst = std::max(worst, angle_between(rows[k].q, Quat(w, x, y, z)));
      REQUIRE(rows[k].time == times[k]);  // byte for byte
    }
    CHECK(worst <= 1e-9);
    ++checked;
  }
  CHECK(checked == 11);
}

TEST_CASE("fuse: header names, the header rewritten, deg/s and g", "[fuse]") {
  // fusion, whose row 0 is from gravity alone (vqf's is its first update: test_fuse_vqf.cpp).
  const Run r = run_rotkit(
      {"fuse", "--method", "fusion", "--columns", "t,gx,gy,gz,ax,ay,az", "-i", "log.csv"},
      {{"log.csv", kLevelLog}});
  REQUIRE(r.status == 0);
  CHECK(r.out.substr(0, r.out.find('\n')) == "t,qw,qx,qy,qz");
  const std::vector<TimedQuat> rows = time_quat_rows(r.out);
  REQUIRE(rows.size() == 4);
  CHECK(rows[0].time == "0.00");
  CHECK(angle_between(rows[0].q, Quat::Identity()) == 0.0);  // level: from gravity
  // The same rates in deg/s and the accelerometer in g give the same orientations.
  std::string deg = "t,gx,gy,gz,ax,ay,az\n";
  for (int k = 0; k < 4; ++k)
    deg += fmt::format("0.0{},{},{},{},0,0,1\n", k, 0.01 * 180 / M_PI, 0.02 * 180 / M_PI,
                       0.03 * 180 / M_PI);
  const Run d = run_rotkit(
      {"fuse", "--method", "fusion", "--gyro-unit", "deg/s", "--accel-unit", "g", "-i", "d.csv"},
      {{"d.csv", deg}});
  REQUIRE(d.status == 0);
  const std::vector<TimedQuat> drows = time_quat_rows(d.out);
  REQUIRE(drows.size() == 4);
  for (size_t k = 0; k < 4; ++k)
    CHECK(angle_between(drows[k].q, rows[k].q) <= 1e-15);
}

TEST_CASE("fuse: initial orientation, frames, --every, --bias, --rate", "[fuse]") {
  const Files files = {{"log.csv", kLevelLog}};
  // --bias equal to the rates and the sensor level: nothing moves.
  const Run b = run_rotkit({"fuse", "--bias", "0.01,0.02,0.03", "-i", "log.csv"}, files);
  REQUIRE(b.status == 0);
  for (const TimedQuat& row : time_quat_rows(b.out))
    CHECK(angle_between(row.q, Quat::Identity()) <= 1e-15);
  const Run m = run_rotkit({"fuse", "--bias", "mean:4", "-i", "log.csv"}, files);
  REQUIRE(m.status == 0);
  CHECK(m.out == b.out);
  const Run few = run_rotkit({"fuse", "--bias", "mean:5", "-i", "log.csv"}, files);
  CHECK(few.status == 1);
  CHECK(few.err.find("--bias mean:5 needs 5 samples, the input has 4") != std::string::npos);
  // --every 2: rows 0 and 2.
  const Run e = run_rotkit({"fuse", "--every", "2", "-i", "log.csv"}, files);
  REQUIRE(e.status == 0);
  const std::vector<TimedQuat> erows = time_quat_rows(e.out);
  REQUIRE(erows.size() == 2);
  CHECK(erows[1].time == "0.02");
  // NED: level and at rest is a roll of pi; ENU: a heading of +90 deg from NWU's.
  const Run ned =
      run_rotkit({"fuse", "--frame", "ned", "--bias", "mean:4", "-i", "log.csv"}, files);
  REQUIRE(ned.status == 0);
  CHECK(angle_between(time_quat_rows(ned.out)[3].q, Quat(0, 1, 0, 0)) <= 1e-15);
  const Run enu = run_rotkit({"fuse", "--frame", "enu", "--initial", "euler:ZYX:deg=90,0,0",
                              "--bias", "mean:4", "-i", "log.csv"},
                             files);
  REQUIRE(enu.status == 0);
  CHECK(angle_between(time_quat_rows(enu.out)[3].q,
                      Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()))) <= 1e-15);
  // --rate: no time field, the time written is k / rate.
  const Run r = run_rotkit({"fuse", "--rate", "50", "--columns", "2-7", "-i", "log.csv"}, files);
  REQUIRE(r.status == 0);
  CHECK(time_quat_rows(r.out)[1].time == "0.02");
}

TEST_CASE("fuse: bad input", "[fuse]") {
  const auto run1 = [](const std::string& text, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"fuse", "-i", "bad.csv"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_rotkit(args, {{"bad.csv", text}});
  };
  const Run nan = run1("0,0,0,0,0,0,1\n0.01,0,nan,0,0,0,1\n");
  CHECK(nan.status == 1);
  CHECK(nan.err.find("bad.csv:2:3") != std::string::npos);
  const Run inf = run1("0,0,0,0,0,0,1\n0.01,0,0,0,0,0,inf\n");
  CHECK(inf.status == 1);
  CHECK(inf.err.find("bad.csv:2:7") != std::string::npos);
  const Run skip =
      run1("0,0,0,0,0,0,1\n0.01,0,nan,0,0,0,1\n0.02,0,0,0,0,0,1\n", {"--skip-invalid"});
  CHECK(skip.status == 1);
  CHECK(time_quat_rows("h\n" + skip.out).size() == 2);
  const Run back = run1("0,0,0,0,0,0,1\n0.01,0,0,0,0,0,1\n0.01,0,0,0,0,0,1\n");
  CHECK(back.status == 1);
  CHECK(back.err.find("bad.csv:3:1: time 0.01 is not after the previous sample's time 0.01") !=
        std::string::npos);
  const Run few = run1("0,0,0,0,0,0,1\n", {"--columns", "1-6"});
  CHECK(few.status == 2);
  const Run short_row = run1("0,0,0,0,0,0\n");
  CHECK(short_row.status == 1);
  const Run dup = run_rotkit({"fuse", "--columns", "t,X,Y,Z,X,Y,Z", "-i", "d.csv"},
                             {{"d.csv", "t,X,Y,Z,X,Y,Z\n0,0,0,0,0,0,1\n"}});
  CHECK(dup.status == 2);
  const Run zero = run1("0,0,0,0,0,0,0\n0.01,0,0,0,0,0,1\n");
  CHECK(zero.status == 1);
  CHECK(zero.err.find("accelerometer is all zero") != std::string::npos);
  // deg/s read as rad/s: one warning for the whole log, an error with --strict.
  const std::string fast = "0,0,0,0,0,0,1\n0.01,100,0,0,0,0,1\n0.02,100,0,0,0,0,1\n";
  const Run warn = run1(fast);
  CHECK(warn.status == 0);
  CHECK(warn.err.find("--gyro-unit deg/s") != std::string::npos);
  CHECK(warn.err.find("bad.csv:2:") != std::string::npos);
  CHECK(warn.err.find("bad.csv:3:") == std::string::npos);
  CHECK(run1(fast, {"--strict"}).status == 1);
  // (fusion: vqf would also warn that an accelerometer of norm 1 looks like g.)
  CHECK(run1(fast, {"--gyro-unit", "deg/s", "--method", "fusion"}).err.empty());
  CHECK(run1("0,0,0,0,0,0,1\n", {"--method", "mahony", "--gain", "1"}).status == 2);
  CHECK(run1("0,0,0,0,0,0,1\n", {"--method", "madgwick", "--kp", "1"}).status == 2);
  // ekf's tuning is --variances, 2 or 3 numbers > 0, and only ekf's.
  const std::string rest = "0,0,0,0,0,0,1\n0.01,0,0,0,0,0,1\n";
  CHECK(run1(rest, {"--method", "ekf", "--variances", "0.1,0.2"}).status == 0);
  CHECK(run1(rest, {"--method", "ekf", "--variances", "0.1,0.2,0.3"}).status == 0);
  for (const char* bad : {"0.1", "0.1,0.2,0.3,0.4", "0,0.2", "0.1,-1", "0.1,x", "0.1,inf", ""}) {
    const Run r = run1(rest, {"--method", "ekf", "--variances", bad});
    INFO(bad << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find("--variances") != std::string::npos);
  }
  CHECK(run1(rest, {"--method", "ekf", "--gain", "1"}).status == 2);
  CHECK(run1(rest, {"--method", "mahony", "--variances", "0.1,0.2"}).status == 2);
}
