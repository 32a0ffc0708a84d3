// rotkit diff through its runner: angles row by row and by time, representations, summary,
// errors; and the sample gyro log integrated and checked against the sample ground truth.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include "core/quaternion.hpp"
#include "core/rotvec.hpp"
#include "io/number.hpp"
#include "support/run_rotkit.hpp"

using rotkit::testing::Run;
using rotkit::testing::run_rotkit;
using namespace rotkit;

namespace {

Run diff(std::vector<std::string> args, const rotkit::testing::Files& inputs) {
  args.insert(args.begin(), "diff");
  return run_rotkit(args, inputs);
}

std::string quat_row(const std::string& time, const Quat& q) {
  return fmt::format("{},{},{},{},{}\n", time, q.w(), q.x(), q.y(), q.z());
}

/// The numbers of the last field of each data row (lines starting with a digit).
std::vector<double> last_fields(const std::string& out) {
  std::vector<double> v;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || !std::isdigit(static_cast<unsigned char>(line[0]))) continue;
    double x;
    REQUIRE(io::parse_double(line.substr(line.rfind(',') + 1), x));
    v.push_back(x);
  }
  return v;
}

/// count, mean, rms, max of a --summary output.
std::vector<double> summary_of(const std::string& out) {
  std::istringstream in(out);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::vector<double> v;
  std::istringstream fields(row);
  for (std::string f; std::getline(fields, f, ',');) {
    double x;
    REQUIRE(io::parse_double(f, x));
    v.push_back(x);
  }
  REQUIRE(v.size() == 4);
  return v;
}

std::string read_sample(const std::string& name) {
  std::ifstream in(std::string(ROTKIT_SOURCE_DIR) + "/samples/" + name);
  REQUIRE(in.good());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("diff: row by row, the time of A passes through", "[diff]") {
  std::string a = "#t,qw,qx,qy,qz\n", b = "#t,qw,qx,qy,qz\n";
  for (int k = 0; k < 4; ++k) {
    a += quat_row(fmt::format("{}.5", k), Quat::Identity());
    b += quat_row(fmt::format("{}", k), quat_from_rotvec(Vec3(0, 0, -0.1 * k)));
  }
  const auto r = diff({"a.csv", "b.csv"}, {{"a.csv", a}, {"b.csv", b}});
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  CHECK(r.out.starts_with("#t,angle_rad\n0.5,0\n1.5,"));
  const auto angles = last_fields(r.out);
  REQUIRE(angles.size() == 4);
  for (int k = 0; k < 4; ++k)
    CHECK(angles[k] == Approx(0.1 * k).margin(1e-16));
  const auto deg = diff({"--degrees", "a.csv", "-"}, {{"a.csv", a}, {"-", b}});
  CHECK(deg.out.starts_with("#t,angle_deg\n"));
  CHECK(last_fields(deg.out)[3] == Approx(0.3 * 180 / std::numbers::pi).epsilon(1e-14));
  // Rows of only a rotation: just the angle, no time.
  const auto bare = diff(
      {"a", "b"},
      {{"a", "1,0,0,0\n"}, {"b", quat_row("0", quat_from_rotvec(Vec3(0.25, 0, 0))).substr(2)}});
  CHECK(bare.out == "0.25\n");
}

TEST_CASE("diff: each side in its own representation and columns", "[diff]") {
  const Quat q = quat_from_rotvec(Vec3(0.3, -0.2, 0.1));
  const Quat p = quat_from_rotvec(Vec3(0.3, -0.2, 0.1 + 1e-9));
  const std::string a = fmt::format("7,{},{},{},{},x\n", q.x(), q.y(), q.z(), q.w());
  const auto r = diff({"--from", "quat:xyzw", "--columns", "2-5", "--from-b", "rotvec", "a", "b"},
                      {{"a", a}, {"b", fmt::format("{} {} {}\n", 0.3, -0.2, 0.1 + 1e-9)}});
  CHECK(r.status == 0);
  const auto angles = last_fields(r.out);
  REQUIRE(angles.size() == 1);
  CHECK(angles[0] == Approx(angle_between(q, p)).epsilon(1e-6));
  CHECK(r.out.starts_with("7,"));
}

TEST_CASE("diff: a different number of rows is an error naming the file and line", "[diff]") {
  const std::string two = "0,1,0,0,0\n1,1,0,0,0\n", three = two + "2,1,0,0,0\n";
  const auto longer_a = diff({"a.csv", "b.csv"}, {{"a.csv", three}, {"b.csv", two}});
  CHECK(longer_a.status == 1);
  CHECK(longer_a.err == "rotkit: error: a.csv:3: row 3 has no match: b.csv ended after 2 rows\n");
  CHECK(last_fields(longer_a.out).size() == 2);
  const auto longer_b = diff({"a.csv", "-"}, {{"a.csv", two}, {"-", "# gt\n" + three}});
  CHECK(longer_b.err == "rotkit: error: <stdin>:4: row 3 has no match: a.csv ended after 2 rows\n");
  const auto bad = diff({"a.csv", "b.csv"}, {{"a.csv", two}, {"b.csv", "0,1,0,0,0\n1,1,zz,0,0\n"}});
  CHECK(bad.err == "rotkit: error: b.csv:2:3: 'zz' is not a number\n");
}

TEST_CASE("diff: --by-time interpolates B at A's times by slerp", "[diff]") {
  // A constant rate about a fixed axis: slerp between B's rows is exact.
  const Vec3 omega = Vec3(1, 2, 2) / 3.0 * 0.7;
  const auto truth = [&](double t) { return quat_from_rotvec(omega * t); };
  const long long t0 = 1403636579758555648;
  std::string a, b;
  for (int k = 0; k <= 20; ++k)  // B at 10 Hz, 0 .. 2 s
    b += quat_row(std::to_string(t0 + k * 100'000'000LL), truth(k * 0.1));
  for (int k = -3; k <= 75; ++k)  // A at 35 Hz, from before B's start to after its end
    a += quat_row(std::to_string(t0 + k * 28'571'428LL), truth(k * 0.028571428));
  const auto r = diff({"--by-time", "a.csv", "b.csv"}, {{"a.csv", a}, {"b.csv", b}});
  CHECK(r.status == 0);
  const auto angles = last_fields(r.out);
  REQUIRE(angles.size() == 71);  // k = 0 .. 70 lie in [0, 2 s]
  for (double e : angles)
    CHECK(e < 1e-13);
  CHECK(r.out.starts_with(std::to_string(t0) + ","));
  // Rows of A outside B's times: one warning each for the first few, then a count.
  CHECK(r.err.find("a.csv:1: time 1403636579672841364 is before the times of b.csv; row left "
                   "out") != std::string::npos);
  CHECK(r.err.find("after the times of b.csv") != std::string::npos);
  // A B time that does not increase is an error naming B's line.
  const auto back = diff({"--by-time", "a.csv", "b.csv"},
                         {{"a.csv", a}, {"b.csv", b + quat_row(std::to_string(t0), truth(0))}});
  CHECK(back.status == 1);
  CHECK(back.err.find("rotkit: error: b.csv:22:1: time 1403636579758555648 is not after the "
                      "previous row's (line 21)") != std::string::npos);
}

TEST_CASE("diff: --summary gives count, mean, RMS and max", "[diff]") {
  std::string a, b;
  for (int k = 1; k <= 3; ++k) {
    a += quat_row(std::to_string(k), Quat::Identity());
    b += quat_row(std::to_string(k), quat_from_rotvec(Vec3(0.1 * k, 0, 0)));
  }
  const auto r = diff({"--summary", "a", "b"}, {{"a", a}, {"b", b}});
  CHECK(r.out.starts_with("count,mean_rad,rms_rad,max_rad\n3,"));
  const auto s = summary_of(r.out);
  CHECK(s[0] == 3);
  CHECK(s[1] == Approx(0.2).epsilon(1e-14));
  CHECK(s[2] == Approx(std::sqrt(0.14 / 3)).epsilon(1e-14));
  CHECK(s[3] == Approx(0.3).epsilon(1e-14));
  const auto deg =
      diff({"--summary", "--degrees", "--format", "json", "a", "b"}, {{"a", a}, {"b", b}});
  CHECK(deg.out.starts_with("[\n{\"count\":3,\"mean_deg\":"));
}

TEST_CASE("diff: the sample gyro log integrated against the sample ground truth",
          "[diff][integrate][samples]") {
  const std::string gyro = read_sample("gyro_log.csv");
  const std::string truth = read_sample("trajectory.csv");
  const auto check = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"integrate", "--time-unit", "ns", "-i", "gyro_log.csv"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto integrated = run_rotkit(args, {{"gyro_log.csv", gyro}});
    REQUIRE(integrated.status == 0);
    const auto r = diff({"--by-time", "--summary", "-", "trajectory.csv"},
                        {{"-", integrated.out}, {"trajectory.csv", truth}});
    REQUIRE(r.status == 0);
    return summary_of(r.out);
  };
  // The log has a constant bias of (0.002, -0.001, 0.0015) rad/s and white noise of 0.001 rad/s
  // at 200 Hz (samples/generate.py): with the bias removed, what is left is the noise's random
  // walk, sigma 0.001 rad/s * sqrt(0.005 s * 20 s) = 3e-4 rad.
  const auto fixed = check({"--bias", "0.002,-0.001,0.0015"});
  CHECK(fixed[0] == 4001);
  CHECK(fixed[1] < 1e-3);
  CHECK(fixed[3] < 2e-3);
  // The bias left in drifts by about |bias| t.
  const auto raw = check({});
  CHECK(raw[3] > 5e-3);
  CHECK(raw[3] < 0.06);
}

TEST_CASE("diff: --by-time with A in ns and B in s, --time-unit and --time-unit-b",
          "[diff][time]") {
  // The README's integrate output (ns) against a TUM ground truth (seconds, x y z w): without
  // units every B time is about -1.7e18 relative to A's first one, all equal as doubles, and the
  // error was "time ... is not after the previous row's" although B's times increase.
  std::string a, b;
  for (int k = 0; k < 4; ++k) {
    const Quat qa = quat_from_rotvec(Vec3(0.1 * k, 0, 0));
    a += quat_row(fmt::format("17000000000{:02}000000", 25 * k), qa);
    const Quat qb = quat_from_rotvec(Vec3(0.1 * k + 0.01, 0, 0));
    b +=
        fmt::format("1700000000.{:03} 0 0 0 {} {} {} {}\n", 25 * k, qb.x(), qb.y(), qb.z(), qb.w());
  }
  const std::map<std::string, std::string> files = {{"a", a}, {"b", b}};
  const auto wrong = diff({"--by-time", "--from-b", "quat:xyzw", "a", "b"}, files);
  CHECK(wrong.status == 1);
  CHECK(wrong.err ==
        "rotkit: error: b:1:1: --by-time: the first time 1700000000.000 (in s) is about 1e+09 "
        "times smaller than a's 1700000000000000000 (in s): the inputs' times look like "
        "different units; give each its unit with --time-unit (A) and --time-unit-b (B), e.g. "
        "--time-unit ns --time-unit-b s\n");
  const auto right = diff(
      {"--by-time", "--time-unit", "ns", "--time-unit-b", "s", "--from-b", "quat:xyzw", "a", "b"},
      files);
  REQUIRE(right.status == 0);
  const auto angles = last_fields(right.out);
  REQUIRE(angles.size() == 4);
  for (double x : angles)
    CHECK(x == Approx(0.01).epsilon(1e-9));
  // B in ns, A in s: the other way round.
  const auto swapped =
      diff({"--by-time", "--time-unit", "ns", "--from", "quat:xyzw", "--from-b", "quat", "b", "a"},
           files);
  CHECK(swapped.status == 1);
  CHECK(swapped.err.find("is about 1e+09 times larger than b's 1700000000 (in ns)") !=
        std::string::npos);
  CHECK(swapped.err.find("e.g. --time-unit s --time-unit-b ns") != std::string::npos);
  const auto ok = diff({"--by-time", "--time-unit", "s", "--time-unit-b", "ns", "--from",
                        "quat:xyzw", "--from-b", "quat", "b", "a"},
                       files);
  CHECK(ok.status == 0);
  CHECK(std::count(ok.out.begin(), ok.out.end(), '\n') == 4);  // space-separated, as A
  // The units are for --by-time.
  const auto misplaced = diff({"--time-unit", "ns", "a", "b"}, files);
  CHECK(misplaced.status == 2);
  CHECK(misplaced.err.ends_with("\nRun 'rotkit diff --help' for usage.\n"));  // CLI11's error
}
