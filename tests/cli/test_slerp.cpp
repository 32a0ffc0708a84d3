// rotkit slerp through its runner: scipy's Slerp on keyframes, the two-rotation mode's
// properties (ends, constant speed, short arc, identical inputs) and the keyframe errors.
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/quaternion.hpp"
#include "support/output_rows.hpp"
#include "support/reference.hpp"
#include "support/run_rotkit.hpp"

using namespace rotkit;
using namespace rotkit::testing;
using json = nlohmann::json;

namespace {

std::string join(const json& values) {
  std::string s;
  for (const auto& v : values)
    s += fmt::format("{}{}", s.empty() ? "" : ",", v.get<double>());
  return s;
}

}  // namespace

TEST_CASE("slerp: keyframes match scipy's Slerp", "[slerp][reference]") {
  for (const auto& c : operation_cases("slerp", 9)) {
    INFO(c["name"].get<std::string>());
    std::string keyframes;
    for (size_t i = 0; i < c["times"].size(); ++i)
      keyframes +=
          fmt::format("{},{}\n", c["times"][i].get<double>(), join(c["key_quats_wxyz"][i]));
    const Run r = run_rotkit({"slerp", "--keyframes", "kf.csv", "--times", join(c["query_times"])},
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
  const Run r = run_rotkit({"slerp", "--steps", "11", literal(q0), literal(q1)});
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
      run_rotkit({"slerp", "--t", "0.5", "--to", "rotvec", literal(q0), minus_q1});
  CHECK(rows_of(short_arc.out)[0][3] == Approx(0.5).epsilon(1e-15));
  const Run long_arc =
      run_rotkit({"slerp", "--t", "0.5", "--to", "rotvec", "--long-path", literal(q0), minus_q1});
  // Half of the long way round: (2 pi - 1) / 2 rad about -z, i.e. pi - 0.5 the other way.
  CHECK(std::abs(rows_of(long_arc.out)[0][3]) == Approx(std::numbers::pi - 0.5).epsilon(1e-14));
}

TEST_CASE("slerp: identical and nearly identical inputs", "[slerp][property]") {
  const Quat q = Quat(0.2, 0.4, -0.3, 0.8).normalized();
  const Run same = run_rotkit({"slerp", "--t", "0,0.3,1,1.5", literal(q), literal(q)});
  for (const auto& row : rows_of(same.out))
    CHECK(angle_between(quat_at(row, 1), q) < 1e-15);
  const Run close =
      run_rotkit({"slerp", "--t", "0.5", "--to", "rotvec", "rotvec=0,0,0", "rotvec=1e-10,0,0"});
  CHECK(rows_of(close.out)[0][1] == Approx(0.5e-10).epsilon(1e-12));
}

TEST_CASE("slerp: poses interpolate translation linearly", "[slerp][se3]") {
  const Run r = run_rotkit(
      {"slerp", "--t", "0.25", "--to", "pose", "pose=0,0,0,1,0,0,0", "pose=4,8,-4,0,0,0,1"});
  const auto rows = rows_of(r.out);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0][1] == 1.0);
  CHECK(rows[0][2] == 2.0);
  CHECK(rows[0][3] == -1.0);
  CHECK(rows[0][4] == Approx(std::cos(std::numbers::pi / 8)).epsilon(1e-15));
}

TEST_CASE("slerp: keyframe mode --rate, --at, --extrapolate, squad", "[slerp][keyframes]") {
  const std::string kf = "# t yaw pitch roll\n0 0 0 0\n1 90 0 0\n2 90 0 90\n";
  const Files files = {{"kf.txt", kf}, {"at.txt", "0.5\n1.0\n1.75\n"}};
  // slerp -k kf.txt --from euler:ZYX:deg OPTIONS
  const auto keyframes = [&](const std::vector<std::string>& options) {
    std::vector<std::string> args = {"slerp", "-k", "kf.txt", "--from", "euler:ZYX:deg"};
    args.insert(args.end(), options.begin(), options.end());
    return run_rotkit(args, files);
  };
  SECTION("--rate gives the query times from the first keyframe") {
    const Run r = keyframes({"--to", "euler:ZYX:deg", "--rate", "2"});
    const auto rows = rows_of(r.out);
    REQUIRE(rows.size() == 5);
    CHECK(rows[1][0] == 0.5);
    CHECK(rows[1][1] == Approx(45).epsilon(1e-14));
    CHECK(rows[3][3] == Approx(45).epsilon(1e-14));
  }
  SECTION("--at passes the times through") {
    const Run r = keyframes({"--to", "euler:ZYX:deg", "--at", "at.txt"});
    // Space-separated keyframes with a header: the output too, the header naming --to's fields.
    CHECK(r.out.rfind("# t Z1 Y2 X3\n0.5 ", 0) == 0);
    CHECK(r.out.find("\n1.0 90 0 0\n") != std::string::npos);
  }
  SECTION("out of range: error naming the time, or hold") {
    const Run out = keyframes({"--times", "1,2.5"});
    CHECK(out.status == 1);
    CHECK(error_message(out).find("2.5") != std::string::npos);
    const Run r =
        keyframes({"--to", "euler:ZYX:deg", "--times", "-1,2.5", "--extrapolate", "hold"});
    const auto rows = rows_of(r.out);
    CHECK(rows[0][1] == 0.0);
    CHECK(rows[1][3] == Approx(90).epsilon(1e-14));
  }
  SECTION("squad passes through the keyframes and is C1") {
    const Run r = keyframes({"--method", "squad", "--times", "0,1,2,0.999999,1.000001"});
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
    const Run r = run_rotkit({"slerp", "-k", "kf.csv", "--times", "0.5"}, {{"kf.csv", kf}});
    return r.status == 1 ? error_message(r) : "exit status " + std::to_string(r.status);
  };
  CHECK(error_of("0,1,0,0,0\n1,1,0,0,0\n1,1,0,0,0\n") ==
        "kf.csv:3:1: time 1 is not after the previous keyframe's time 1 (line 2): keyframe "
        "times must be strictly increasing");
  CHECK(error_of("0,1,0,0,0\n1,1,0,0\n") == "kf.csv:2: expected 5 fields as in line 1, got 4");
  CHECK(error_of("0,1,0,0\n") == "kf.csv:1: expected a time and 4 numbers for quat, got 4 fields");
  CHECK(error_of("0,1,0,0,0\nx,1,0,0,0\n") == "kf.csv:2:1: 'x' is not a number");
  CHECK(error_of("") == "kf.csv: no keyframes in the input");
  CHECK(run_rotkit({"slerp", "quat=1,0,0,0", "quat=1,0,0,0"}).status == 2);
  CHECK(run_rotkit({"slerp", "-k", "kf.csv"}, {{"kf.csv", "0,1,0,0,0\n"}}).status == 2);
}

TEST_CASE("slerp: nanosecond keyframe times are read exactly", "[slerp][keyframes][time]") {
  // tz moves 1 per nanosecond: a double holding the absolute time (spacing 256 ns at 1.7e18)
  // cannot tell these query times apart.
  const std::string kf =
      "1700000000000000000,0,0,0,1,0,0,0\n1700000000000001000,0,0,1000,1,0,0,0\n";
  const Run r = run_rotkit({"slerp", "-k", "kf.csv", "--from", "pose", "--to", "pose", "--times",
                            "1700000000000000001,1700000000000000002,1700000000000000999"},
                           {{"kf.csv", kf}});
  CHECK(r.out ==
        "1700000000000000001,0,0,1,1,0,0,0\n"
        "1700000000000000002,0,0,2,1,0,0,0\n"
        "1700000000000000999,0,0,999,1,0,0,0\n");
  SECTION("--at passes its field through as written") {
    const Run a = run_rotkit(
        {"slerp", "-k", "kf.csv", "--from", "pose", "--to", "pose", "--at", "at.csv", "-p", "1"},
        {{"kf.csv", kf}, {"at.csv", "1700000000000000500\n\"1700000000000000250\"\n"}});
    CHECK(a.out ==
          "1700000000000000500,0.0,0.0,500.0,1.0,0.0,0.0,0.0\n"
          "1700000000000000250,0.0,0.0,250.0,1.0,0.0,0.0,0.0\n");
  }
}

TEST_CASE("slerp: decimal seconds keep their precision", "[slerp][keyframes][time]") {
  // TUM: 1700000000.033 s between keyframes 0.05 s apart; the fraction 0.66 exactly.
  const std::string kf = "1700000000.000000 0 0 0 0 0 0 1\n1700000000.050000 0 0 0.005 0 0 0 1\n";
  const Run r = run_rotkit({"slerp", "-k", "kf.txt", "--from", "pose:xyzw", "--to", "pose:xyzw",
                            "--times", "1700000000.033", "-p", "9"},
                           {{"kf.txt", kf}});
  CHECK(r.out ==
        "1700000000.033000000 0.000000000 0.000000000 0.003300000 0.000000000 "
        "0.000000000 0.000000000 1.000000000\n");
  const auto rows = rows_of(run_rotkit({"slerp", "-k", "kf.txt", "--from", "pose:xyzw", "--to",
                                        "pose:xyzw", "--times", "1700000000.033"},
                                       {{"kf.txt", kf}})
                                .out);
  REQUIRE(rows.size() == 1);
  CHECK(std::abs(rows[0][3] - 0.0033) < 1e-17);
}

TEST_CASE("slerp: --time-unit makes --rate hertz", "[slerp][keyframes][time]") {
  const std::string kf = "1700000000000000000,1,0,0,0\n1700000001000000000,0,0,0,1\n";
  const std::map<std::string, std::string> files = {{"kf.csv", kf}};
  const Run r =
      run_rotkit({"slerp", "-k", "kf.csv", "--time-unit", "ns", "--rate", "4", "-p", "3"}, files);
  CHECK(r.out ==
        "1700000000000000000,1.000,0.000,0.000,0.000\n"
        "1700000000250000000,0.924,0.000,0.000,0.383\n"
        "1700000000500000000,0.707,0.000,0.000,0.707\n"
        "1700000000750000000,0.383,0.000,0.000,0.924\n"
        "1700000001000000000,0.000,0.000,0.000,1.000\n");
  CHECK(r.err.empty());
  SECTION("3 Hz: whole nanoseconds") {
    const Run r3 = run_rotkit({"slerp", "-k", "kf.csv", "--time-unit", "ns", "--rate", "3"}, files);
    const auto lines = rows_of(r3.out);
    REQUIRE(lines.size() == 4);
    CHECK(r3.out.rfind("1700000000000000000,", 0) == 0);
    CHECK(r3.out.find("\n1700000000333333333,") != std::string::npos);
    CHECK(r3.out.find("\n1700000000666666667,") != std::string::npos);
  }
  SECTION("ms keyframes") {
    const Run ms = run_rotkit({"slerp", "-k", "kf.csv", "--time-unit", "ms", "--rate", "2"},
                              {{"kf.csv", "1000,1,0,0,0\n2000,0,0,0,1\n"}});
    CHECK(rows_of(ms.out).size() == 3);
    CHECK(ms.out.find("\n1500,") != std::string::npos);
  }
  SECTION("ns read as seconds: a note, and a usage error instead of 1e9 rows") {
    const Run r5 = run_rotkit({"slerp", "-k", "kf.csv", "--rate", "5"}, files);
    CHECK(r5.status == 2);
    CHECK(error_message(r5) ==
          "--rate 5 would give 5000000001 query times over the keyframes' 1e+09 s "
          "(1700000000000000000 to 1700000001000000000); more than 1e9 is refused: give "
          "--time-unit if the times are not in s, or a lower --rate");
  }
  SECTION("the note on ns read as seconds") {
    const Run s = run_rotkit({"slerp", "-k", "kf.csv", "--rate", "1e-9"}, files);
    CHECK(rows_of(s.out).size() == 2);
    CHECK(s.err.find("kf.csv:1: time 1700000000000000000 read as seconds; it looks like ns (or "
                     "us, ms): give --time-unit") != std::string::npos);
  }
  SECTION("--time-unit is for --keyframes") {
    CHECK(run_rotkit({"slerp", "--t", "0.5", "--time-unit", "ns", "quat=1,0,0,0", "quat=0,0,0,1"})
              .status == 2);
  }
}

TEST_CASE("slerp: the output has the keyframes' format and header", "[slerp][keyframes][format]") {
  const auto out = [](const std::string& kf, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"slerp", "-k", "kf", "--times", "0.5", "-p", "3"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_rotkit(args, {{"kf", kf}}).out;
  };
  CHECK(out("# t w x y z\n0 1 0 0 0\n1 0 0 0 1\n") ==
        "# t qw qx qy qz\n0.500 0.707 0.000 0.000 0.707\n");
  CHECK(out("0\t1\t0\t0\t0\n1\t0\t0\t0\t1\n") == "0.500\t0.707\t0.000\t0.000\t0.707\n");
  CHECK(out("0;1;0;0;0\n1;0;0;0;1\n") == "0.500;0.707;0.000;0.000;0.707\n");
  CHECK(out("t,w,x,y,z\n0,1,0,0,0\n1,0,0,0,1\n") ==
        "t,qw,qx,qy,qz\n0.500,0.707,0.000,0.000,0.707\n");
  CHECK(out("[0,1,0,0,0]\n[1,0,0,0,1]\n") == "[0.500,0.707,0.000,0.000,0.707]\n");
  CHECK(out("{\"t\":0,\"w\":1,\"x\":0,\"y\":0,\"z\":0}\n{\"t\":1,\"w\":0,\"x\":0,\"y\":0,\"z\":1}"
            "\n") == "{\"t\":0.500,\"qw\":0.707,\"qx\":0.000,\"qy\":0.000,\"qz\":0.707}\n");
  // --format still wins.
  CHECK(out("# t w x y z\n0 1 0 0 0\n1 0 0 0 1\n", {"-F", "csv"}) ==
        "# t,qw,qx,qy,qz\n0.500,0.707,0.000,0.000,0.707\n");
}
