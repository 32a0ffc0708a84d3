// rotkit apply through its runner: scipy's Rotation.apply (and inverse=True for --frame),
// translations of transforms and poses, and per-row rotations.
#include <cmath>

#include <fmt/format.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/output_rows.hpp"
#include "support/reference.hpp"
#include "support/run_rotkit.hpp"

using namespace rotkit;
using namespace rotkit::testing;

TEST_CASE("apply: scipy's apply and apply(inverse=True)", "[apply][reference]") {
  for (const auto& c : operation_cases("apply", 8)) {
    const auto& q = c["quat_wxyz"];
    const std::string rot = literal(Quat(q[0], q[1], q[2], q[3]));
    std::string rows;
    for (const auto& v : c["vectors"])
      rows += fmt::format("{},{},{}\n", v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
    for (const bool frame : {false, true}) {
      std::vector<std::string> args = {"apply", rot};
      if (frame) args.push_back("--frame");
      const Run r = run_rotkit(args, {{"-", rows}});
      REQUIRE(r.status == 0);
      const auto out = rows_of(r.out);
      const auto& want = c[frame ? "applied_inverse" : "applied"];
      REQUIRE(out.size() == want.size());
      for (size_t i = 0; i < out.size(); ++i)
        for (size_t k = 0; k < 3; ++k)
          CHECK(std::abs(out[i][k] - want[i][k].get<double>()) < 1e-14 * (1 + std::abs(out[i][k])));
    }
  }
}

TEST_CASE("apply: transforms and poses translate points, not directions", "[apply][se3]") {
  const std::string pose = "pose=1,2,3,0.7071067811865476,0,0,0.7071067811865476";
  auto first = [](const Run& r) { return rows_of(r.out).at(0); };
  const auto p = first(run_rotkit({"apply", pose, "1,0,0"}));
  CHECK(p[0] == Approx(1.0).margin(1e-15));
  CHECK(p[1] == Approx(3.0).margin(1e-15));
  CHECK(p[2] == Approx(3.0).margin(1e-15));
  const auto d = first(run_rotkit({"apply", "--direction", pose, "1,0,0"}));
  CHECK(d[0] == Approx(0.0).margin(1e-15));
  CHECK(d[1] == Approx(1.0).margin(1e-15));
  // --frame inverts the rigid motion: back to the point.
  const auto back =
      first(run_rotkit({"apply", "--frame", pose, fmt::format("{},{},{}", p[0], p[1], p[2])}));
  CHECK(back[0] == Approx(1.0).margin(1e-15));
  CHECK(back[1] == Approx(0.0).margin(1e-15));
  CHECK(back[2] == Approx(0.0).margin(1e-15));
}

TEST_CASE("apply: per-row rotations with --columns and --vector-columns", "[apply][stream]") {
  const std::string imu =
      "t,qw,qx,qy,qz,ax,ay,az\n"
      "0,1,0,0,0,0,0,9.81\n"
      "1,0.7071067811865476,0.7071067811865476,0,0,0,0,9.81\n";
  const Run r =
      run_rotkit({"apply", "--columns", "qw,qx,qy,qz", "--vector-columns", "ax,ay,az", "-p", "6"},
                 {{"-", imu}});
  REQUIRE(r.status == 0);
  CHECK(r.out ==
        "t,qw,qx,qy,qz,ax,ay,az\n"
        "0,1,0,0,0,0.000000,0.000000,9.810000\n"
        "1,0.7071067811865476,0.7071067811865476,0,0,0.000000,-9.810000,0.000000\n");
  // --to re-encodes the rotation fields.
  const Run conv =
      run_rotkit({"apply", "--vector-columns", "6-8", "--to", "rotvec", "-p", "3"}, {{"-", imu}});
  CHECK(conv.out.find("t,rx,ry,rz,ax,ay,az\n") == 0);
  CHECK(run_rotkit({"apply"}, {{"-", imu}}).status == 2);
  CHECK(run_rotkit({"apply", "--columns", "2-5", "--vector-columns", "5-7"}, {{"-", imu}}).status ==
        2);
}
