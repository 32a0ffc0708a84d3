// rotkit mean through its runner: scipy's Rotation.mean with and without weights, poses, and
// the errors.
#include <cmath>
#include <fstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/quaternion.hpp"
#include "ops_harness.hpp"

using namespace rotkit;
using namespace rotkit::cli::ops_testing;
using json = nlohmann::json;

TEST_CASE("mean: scipy's mean, weighted and not", "[mean][reference]") {
  std::ifstream in(ROTKIT_TEST_DIR "/reference/operations.json");
  const json ops = json::parse(in);
  REQUIRE(ops["mean"].size() >= 7);
  for (const auto& c : ops["mean"]) {
    const bool weighted = c.contains("weights");
    std::string rows = weighted ? "qw,qx,qy,qz,weight\n" : "";
    for (size_t i = 0; i < c["quats_wxyz"].size(); ++i) {
      const auto& q = c["quats_wxyz"][i];
      rows += literal(Quat(q[0], q[1], q[2], q[3])).substr(5);
      if (weighted) rows += fmt::format(",{}", c["weights"][i].get<double>());
      rows += "\n";
    }
    std::vector<std::string> args = {"mean"};
    if (weighted) args.insert(args.end(), {"--weights-column", "weight"});
    const Run r = run(cli::setup_mean, args, {{"-", rows}});
    REQUIRE(r.status == 0);
    if (weighted) CHECK(r.out.rfind("qw,qx,qy,qz\n", 0) == 0);
    const auto out = rows_of(weighted ? r.out.substr(r.out.find('\n') + 1) : r.out);
    REQUIRE(out.size() == 1);
    const auto& m = c["mean_wxyz"];
    CHECK(angle_between(quat_at(out[0]), Quat(m[0], m[1], m[2], m[3])) < 1e-13);
  }
}

TEST_CASE("mean: poses average their translations; passed-through fields are dropped",
          "[mean][se3]") {
  const std::string tum =
      "0 1 0 0 0 0 0 1\n"
      "1 3 2 0 0 0 0.3826834323650898 0.9238795325112867\n";
  const Run r = run(cli::setup_mean, {"mean", "--from", "pose:xyzw", "--to", "pose", "-p", "9"},
                    {{"-", tum}});
  REQUIRE(r.status == 0);
  const auto out = rows_of(r.out);
  REQUIRE(out.size() == 1);
  REQUIRE(out[0].size() == 7);
  CHECK(out[0][0] == Approx(2.0));
  CHECK(out[0][1] == Approx(1.0));
  CHECK(out[0][3] == Approx(std::cos(std::atan(1.0) / 4)).epsilon(1e-9));  // 22.5 deg about z
}

TEST_CASE("mean: errors", "[mean][errors]") {
  CHECK_THROWS_AS(run(cli::setup_mean, {"mean"}, {{"-", ""}}), io::ParseError);
  CHECK_THROWS_AS(run(cli::setup_mean, {"mean", "-w", "5"}, {{"-", "1,0,0,0,-1\n"}}),
                  io::ParseError);
  CHECK_THROWS_AS(run(cli::setup_mean, {"mean", "-w", "5"}, {{"-", "1,0,0,0,0\n"}}),
                  io::ParseError);
  const Run skip =
      run(cli::setup_mean, {"mean", "--skip-invalid"}, {{"-", "1,0,0,0\n1,0,x,0\n0,0,0,1\n"}});
  CHECK(skip.status == 1);
  CHECK(skip.err.find("<stdin>:2:3") != std::string::npos);
  CHECK(rows_of(skip.out).size() == 1);
}
