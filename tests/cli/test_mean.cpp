// rotkit mean through its runner: scipy's Rotation.mean with and without weights, poses, and
// the errors.
#include <cmath>

#include <fmt/format.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/quaternion.hpp"
#include "support/output_rows.hpp"
#include "support/reference.hpp"
#include "support/run_rotkit.hpp"

using namespace rotkit;
using namespace rotkit::testing;

TEST_CASE("mean: scipy's mean, weighted and not", "[mean][reference]") {
  for (const auto& c : operation_cases("mean", 7)) {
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
    const Run r = run_rotkit(args, {{"-", rows}});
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
  const Run r =
      run_rotkit({"mean", "--from", "pose:xyzw", "--to", "pose", "-p", "9"}, {{"-", tum}});
  REQUIRE(r.status == 0);
  const auto out = rows_of(r.out);
  REQUIRE(out.size() == 1);
  REQUIRE(out[0].size() == 7);
  CHECK(out[0][0] == Approx(2.0));
  CHECK(out[0][1] == Approx(1.0));
  CHECK(out[0][3] == Approx(std::cos(std::atan(1.0) / 4)).epsilon(1e-9));  // 22.5 deg about z
}

TEST_CASE("mean: errors", "[mean][errors]") {
  CHECK(run_rotkit({"mean"}, {{"-", ""}}).status == 1);
  CHECK(run_rotkit({"mean", "-w", "5"}, {{"-", "1,0,0,0,-1\n"}}).status == 1);
  CHECK(run_rotkit({"mean", "-w", "5"}, {{"-", "1,0,0,0,0\n"}}).status == 1);
  const Run skip = run_rotkit({"mean", "--skip-invalid"}, {{"-", "1,0,0,0\n1,0,x,0\n0,0,0,1\n"}});
  CHECK(skip.status == 1);
  CHECK(skip.err.find("<stdin>:2:3") != std::string::npos);
  CHECK(rows_of(skip.out).size() == 1);
}
