// rotkit slerp through its runner: scipy's Slerp on keyframes, the two-rotation mode's
// properties (ends, constant speed, short arc, identical inputs) and the keyframe errors.
#include <cmath>
#include <fstream>
#include <numbers>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/quaternion.hpp"
#include "ops_harness.hpp"

using namespace rotkit;
using namespace rotkit::cli::ops_testing;
using json = nlohmann::json;

namespace {

json operations() {
  std::ifstream in(ROTKIT_TEST_DIR "/reference/operations.json");
  return json::parse(in);
}

std::string join(const json& values) {
  std::string s;
  for (const auto& v : values)
    s += fmt::format("{}{}", s.empty() ? "" : ",", v.get<double>());
  return s;
}

}  // namespace

TEST_CASE("slerp: keyframes match scipy's Slerp", "[slerp][reference]") {
  const json ops = operations();
  REQUIRE(ops["slerp"].size() >= 9);
  for (const auto& c : ops["slerp"]) {
    INFO(c["name"].get<std::string>());
    std::string keyframes;
    for (size_t i = 0; i < c["times"].size(); ++i)
      keyframes +=
          fmt::format("{},{}\n", c["times"][i].get<double>(), join(c["key_quats_wxyz"][i]));
    const Run r =
        run(cli::setup_slerp, {"slerp", "--keyframes", "kf.csv", "--times", join(c["query_times"])},
            {{"kf.csv", keyframes}});
    REQUIRE(r.status == 0);
    const auto rows = rows_of(r.out);
    REQUIRE(rows.size() == c["query_times"].size());
    for (size_t i = 0; i < rows.size(); ++i) {
      CHECK(rows[i][0] == c["query_times"][i].get<double>());
      const auto& w = c["results_wxyz"][i];
      CHECK(angle_between(quat_at(rows[i], 1), Quat(w[0], w[1], w[2], w[3])) < 1e-12);
    }
  }
}

TEST_CASE("slerp: two rotations, ends exact, constant speed", "[slerp][property]") {
  const Quat q0 = Quat(0.3, -0.2, 0.9, 0.1).normalized();
  const Quat q1 = Quat(-0.5, 0.4, 0.1, 0.7).normalized();
  const Run r = run(cli::setup_slerp, {"slerp", "--steps", "11", literal(q0), literal(q1)});
  REQUIRE(r.status == 0);
  const auto rows = rows_of(r.out);
  REQUIRE(rows.size() == 11);
  CHECK(rows.front()[0] == 0.0);
  CHECK(rows.back()[0] == 1.0);
  CHECK(angle_between(quat_at(rows.front(), 1), q0) < 1e-15);
  CHECK(angle_between(quat_at(rows.back(), 1), q1) < 1e-15);
  const double total = angle_between(q0, q1);
  CHECK(total < std::numbers::pi);  // the short arc
  for (size_t i = 1; i < rows.size(); ++i) {
    CHECK(angle_between(quat_at(rows[i - 1], 1), quat_at(rows[i], 1)) ==
          Approx(total / 10).epsilon(1e-12));
    CHECK(quat_at(rows[i], 1).norm() == Approx(1.0).epsilon(1e-15));
  }
}

TEST_CASE("slerp: antipodal signs take the short arc, --long-path the other", "[slerp]") {
  const Quat q0 = Quat::Identity();
  const Quat q1(std::cos(0.5), 0, 0, std::sin(0.5));  // 1 rad about z
  const std::string minus_q1 = literal(Quat(-q1.w(), -q1.x(), -q1.y(), -q1.z()));
  const Run short_arc =
      run(cli::setup_slerp, {"slerp", "--t", "0.5", "--to", "rotvec", literal(q0), minus_q1});
  CHECK(rows_of(short_arc.out)[0][3] == Approx(0.5).epsilon(1e-15));
  const Run long_arc = run(cli::setup_slerp, {"slerp", "--t", "0.5", "--to", "rotvec",
                                              "--long-path", literal(q0), minus_q1});
  // Half of the long way round: (2 pi - 1) / 2 rad about -z, i.e. pi - 0.5 the other way.
  CHECK(std::abs(rows_of(long_arc.out)[0][3]) == Approx(std::numbers::pi - 0.5).epsilon(1e-14));
}

TEST_CASE("slerp: identical and nearly identical inputs", "[slerp][property]") {
  const Quat q = Quat(0.2, 0.4, -0.3, 0.8).normalized();
  const Run same = run(cli::setup_slerp, {"slerp", "--t", "0,0.3,1,1.5", literal(q), literal(q)});
  for (const auto& row : rows_of(same.out))
    CHECK(angle_between(quat_at(row, 1), q) < 1e-15);
  const Run close = run(cli::setup_slerp, {"slerp", "--t", "0.5", "--to", "rotvec", "rotvec=0,0,0",
                                           "rotvec=1e-10,0,0"});
  CHECK(rows_of(close.out)[0][1] == Approx(0.5e-10).epsilon(1e-12));
}

TEST_CASE("slerp: poses interpolate translation linearly", "[slerp][se3]") {
  const Run r = run(cli::setup_slerp, {"slerp", "--t", "0.25", "--to", "pose", "pose=0,0,0,1,0,0,0",
                                       "pose=4,8,-4,0,0,0,1"});
  const auto rows = rows_of(r.out);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0][1] == 1.0);
  CHECK(rows[0][2] == 2.0);
  CHECK(rows[0][3] == -1.0);
  CHECK(rows[0][4] == Approx(std::cos(std::numbers::pi / 8)).epsilon(1e-15));
}

TEST_CASE("slerp: keyframe mode --rate, --at, --extrapolate, squad", "[slerp][keyframes]") {
  const std::string kf = "# t yaw pitch roll\n0 0 0 0\n1 90 0 0\n2 90 0 90\n";
  const std::map<std::string, std::string> files = {{"kf.txt", kf}, {"at.txt", "0.5\n1.0\n1.75\n"}};
  SECTION("--rate gives the query times from the first keyframe") {
    const Run r = run(cli::setup_slerp,
                      {"slerp", "-k", "kf.txt", "--from", "euler:ZYX:deg", "--to", "euler:ZYX:deg",
                       "--rate", "2"},
                      files);
    const auto rows = rows_of(r.out);
    REQUIRE(rows.size() == 5);
    CHECK(rows[1][0] == 0.5);
    CHECK(rows[1][1] == Approx(45).epsilon(1e-14));
    CHECK(rows[3][3] == Approx(45).epsilon(1e-14));
  }
  SECTION("--at passes the times through") {
    const Run r = run(cli::setup_slerp,
                      {"slerp", "-k", "kf.txt", "--from", "euler:ZYX:deg", "--to", "euler:ZYX:deg",
                       "--at", "at.txt"},
                      files);
    CHECK(r.out.rfind("0.5,", 0) == 0);
    CHECK(r.out.find("\n1.0,90,0,0\n") != std::string::npos);
  }
  SECTION("out of range: error naming the time, or hold") {
    try {
      run(cli::setup_slerp,
          {"slerp", "-k", "kf.txt", "--from", "euler:ZYX:deg", "--times", "1,2.5"}, files);
      FAIL("no error");
    } catch (const io::ParseError& e) {
      CHECK(std::string(e.what()).find("2.5") != std::string::npos);
    }
    const Run r = run(cli::setup_slerp,
                      {"slerp", "-k", "kf.txt", "--from", "euler:ZYX:deg", "--to", "euler:ZYX:deg",
                       "--times", "-1,2.5", "--extrapolate", "hold"},
                      files);
    const auto rows = rows_of(r.out);
    CHECK(rows[0][1] == 0.0);
    CHECK(rows[1][3] == Approx(90).epsilon(1e-14));
  }
  SECTION("squad passes through the keyframes and is C1") {
    const Run r = run(cli::setup_slerp,
                      {"slerp", "-k", "kf.txt", "--from", "euler:ZYX:deg", "--method", "squad",
                       "--times", "0,1,2,0.999999,1.000001"},
                      files);
    const auto rows = rows_of(r.out);
    REQUIRE(rows.size() == 5);
    const Quat k1(std::sqrt(0.5), 0, 0, std::sqrt(0.5));
    CHECK(angle_between(quat_at(rows[1], 1), k1) < 1e-15);
    // Equal angular steps on both sides of the keyframe (C1).
    CHECK(angle_between(quat_at(rows[3], 1), k1) ==
          Approx(angle_between(k1, quat_at(rows[4], 1))).epsilon(1e-4));
  }
}

TEST_CASE("slerp: keyframe errors name the line", "[slerp][keyframes][errors]") {
  auto error_of = [](const std::string& kf) {
    try {
      run(cli::setup_slerp, {"slerp", "-k", "kf.csv", "--times", "0.5"}, {{"kf.csv", kf}});
    } catch (const io::ParseError& e) {
      return e.located();
    }
    return std::string("no error");
  };
  CHECK(error_of("0,1,0,0,0\n1,1,0,0,0\n1,1,0,0,0\n") ==
        "kf.csv:3:1: time 1 is not after the previous keyframe's time 1 (line 2): keyframe "
        "times must be strictly increasing");
  CHECK(error_of("0,1,0,0,0\n1,1,0,0\n") == "kf.csv:2: expected 5 fields as in line 1, got 4");
  CHECK(error_of("0,1,0,0\n") == "kf.csv:1: expected a time and 4 numbers for quat, got 4 fields");
  CHECK(error_of("0,1,0,0,0\nx,1,0,0,0\n") == "kf.csv:2:1: 'x' is not a number");
  CHECK(error_of("") == "kf.csv: no keyframes in the input");
  CHECK_THROWS_AS(run(cli::setup_slerp, {"slerp", "quat=1,0,0,0", "quat=1,0,0,0"}),
                  cli::UsageError);
  CHECK_THROWS_AS(run(cli::setup_slerp, {"slerp", "-k", "kf.csv"}, {{"kf.csv", "0,1,0,0,0\n"}}),
                  cli::UsageError);
}
