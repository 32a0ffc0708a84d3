#include <cmath>
#include <numbers>
#include <sstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/quaternion.hpp"
#include "core/random.hpp"
#include "core/representation.hpp"
#include "support/run_rotkit.hpp"

using rotkit::testing::error_message;
using rotkit::testing::run_rotkit;
using namespace rotkit;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    lines.push_back(l);
  return lines;
}

std::string literal_of(const Quat& q) {
  return fmt::format("quat={},{},{},{}", q.w(), q.x(), q.y(), q.z());
}

}  // namespace

TEST_CASE("show: text lists every representation, labelled and aligned", "[show]") {
  const auto r = run_rotkit({"show", "euler:ZYX:deg=90,0,0"});
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  const auto lines = lines_of(r.out);
  // 4 quaternions, matrix on 3 lines, rotvec and axis-angle twice, 24 Euler, mrp.
  REQUIRE(lines.size() == 4 + 3 + 4 + 24 + 1);
  CHECK(lines[0].starts_with("quat "));
  CHECK(lines[0].find("0.7071067811865476") != std::string::npos);
  CHECK(lines[0].ends_with("qw qx qy qz"));
  // Numbers are aligned on the decimal point (or the end of an integer) in the first column.
  const auto point = [](const std::string& l) {
    const size_t start = l.find_first_not_of(' ', l.find(' '));
    const size_t end = std::min(l.find(' ', start), l.size());
    const size_t dot = l.find('.', start);
    return dot < end ? dot : end;
  };
  const size_t first_point = point(lines[0]);
  for (const auto& l : lines) {
    INFO(l);
    CHECK(point(l) == first_point);
  }
  for (const auto& seq : all_euler_sequences()) {
    const std::string label = fmt::format("euler:{}:deg ", seq.name());
    CHECK(std::count_if(lines.begin(), lines.end(),
                        [&](const std::string& l) { return l.starts_with(label); }) == 1);
  }
  const auto zyx = std::find_if(lines.begin(), lines.end(), [](const std::string& l) {
    return l.starts_with("euler:ZYX:deg");
  });
  CHECK(zyx->find(" 90 ") != std::string::npos);
}

TEST_CASE("show: json values read back to the same rotation, for every representation", "[show]") {
  RotationSampler sampler(11);
  for (int i = 0; i < 50; ++i) {
    const Quat q = sampler.next();
    const auto r = run_rotkit({"show", "--format", "json", literal_of(q)});
    const auto j = nlohmann::json::parse(r.out);
    REQUIRE(j.contains("gimbal_lock"));
    int keys = 0;
    for (const auto& [key, value] : j.items()) {
      if (key == "gimbal_lock") continue;
      ++keys;
      const auto rep = parse_representation(key);
      REQUIRE(rep.rep);
      const auto numbers = value.get<std::vector<double>>();
      REQUIRE(static_cast<int>(numbers.size()) == number_count(*rep.rep));
      Pose pose;
      REQUIRE(decode(*rep.rep, numbers, pose).status == DecodeStatus::ok);
      CHECK(angle_between(pose.rotation, q) < 1e-12);
    }
    CHECK(keys == 4 + 1 + 4 + 24 + 1);
  }
}

TEST_CASE("show: quaternions in both orders and conventions", "[show]") {
  const auto r = run_rotkit({"show", "-F", "json", "quat=0.5,0.5,0.5,0.5"});
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["quat"] == nlohmann::json::parse("[0.5,0.5,0.5,0.5]"));
  CHECK(j["quat:xyzw"] == nlohmann::json::parse("[0.5,0.5,0.5,0.5]"));
  CHECK(j["quat:jpl"] == nlohmann::json::parse("[-0.5,-0.5,-0.5,0.5]"));
  CHECK(j["quat:jpl:wxyz"] == nlohmann::json::parse("[0.5,-0.5,-0.5,-0.5]"));
  CHECK(j["matrix"] == nlohmann::json::parse("[0,0,1,1,0,0,0,1,0]"));
}

TEST_CASE("show: the identity is at gimbal lock for the proper Euler sequences", "[show]") {
  const auto r = run_rotkit({"show", "-F", "json", "quat=1,0,0,0"});
  const auto j = nlohmann::json::parse(r.out);
  std::vector<std::string> locked = j["gimbal_lock"];
  CHECK(locked.size() == 12);
  for (const auto& l : locked)
    CHECK(parse_representation(l).rep->euler.proper());
  const auto text = run_rotkit({"show", "quat=1,0,0,0"});
  CHECK(text.out.find("euler:ZXZ:deg") != std::string::npos);
  CHECK(text.err.empty());  // noted in the line, not warned about
}

TEST_CASE("show: numbers with --from equal the literal, and a pose shows its translation",
          "[show]") {
  const auto a = run_rotkit({"show", "--from", "quat:xyzw", "0", "0", "0.6", "0.8"});
  const auto b = run_rotkit({"show", "quat:xyzw=0,0,0.6,0.8"});
  CHECK(a.out == b.out);
  const auto p = run_rotkit({"show", "-F", "json", "pose=1,2,3,1,0,0,0"});
  CHECK(nlohmann::json::parse(p.out)["pose"] == nlohmann::json::parse("[1,2,3,1,0,0,0]"));
}

TEST_CASE("show: --precision and degrees", "[show]") {
  const auto r = run_rotkit({"show", "-p", "3", "-d", "--from", "rotvec", "0,0,90"});
  const auto lines = lines_of(r.out);
  CHECK(lines[0].find("0.707") != std::string::npos);
  CHECK(lines[0].find("0.7071067") == std::string::npos);
}

TEST_CASE("show: bad input is a usage error naming ROT", "[show]") {
  CHECK_THAT(error_message(run_rotkit({"show", "quat=1,0,0"})),
             Catch::Contains("ROT") && Catch::Contains("expected 4 numbers"));
  CHECK_THAT(error_message(run_rotkit({"show", "quat=1,x,0,0"})),
             Catch::Contains("'x' is not a number"));
  CHECK_THAT(error_message(run_rotkit({"show", "quat:xyz=0,0,0,1"})),
             Catch::Contains("did you mean"));
  const auto csv = run_rotkit({"show", "-F", "csv", "quat=1,0,0,0"});
  CHECK(csv.status == 2);
  CHECK(csv.err.starts_with("rotkit: error: show: --format: "));  // CLI11's check of -F
  CHECK(csv.err.ends_with("\nRun 'rotkit show --help' for usage.\n"));
}

TEST_CASE("show: a quaternion that is not unit is normalized with a warning", "[show]") {
  const auto r = run_rotkit({"show", "quat=2,0,0,0"});
  CHECK(r.err.find("warning: ROT: quaternion norm 2") != std::string::npos);
  CHECK(run_rotkit({"show", "--strict", "quat=2,0,0,0"}).status == 2);
}
