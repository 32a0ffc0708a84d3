// rotkit inverse through its runner: scipy's inv, poses, and R R^-1 = I with compose.
#include <cmath>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/quaternion.hpp"
#include "support/output_rows.hpp"
#include "support/reference.hpp"
#include "support/run_rotkit.hpp"

using namespace rotkit;
using namespace rotkit::testing;

TEST_CASE("inverse: scipy's inv, argument and stream", "[inverse][reference]") {
  std::string rows;
  std::vector<Quat> want;
  for (const auto& c : operation_cases("inverse", 10)) {
    const auto& q = c["quat_wxyz"];
    const auto& w = c["inverse_wxyz"];
    want.emplace_back(w[0], w[1], w[2], w[3]);
    const Quat given(q[0], q[1], q[2], q[3]);
    rows += literal(given).substr(5) + "\n";
    const Run r = run_rotkit({"inverse", literal(given)});
    REQUIRE(r.status == 0);
    CHECK(angle_between(quat_at(rows_of(r.out).at(0)), want.back()) < 1e-15);
    // R^-1 R = I through compose.
    const Run id = run_rotkit({"compose", r.out.substr(0, r.out.size() - 1), literal(given)});
    CHECK(rotation_angle(quat_at(rows_of(id.out).at(0))) < 1e-15);
  }
  const Run s = run_rotkit({"inverse"}, {{"-", rows}});
  const auto out = rows_of(s.out);
  REQUIRE(out.size() == want.size());
  for (size_t i = 0; i < out.size(); ++i)
    CHECK(angle_between(quat_at(out[i]), want[i]) < 1e-15);
}

TEST_CASE("inverse: of a rigid motion", "[inverse][se3]") {
  const Run r = run_rotkit({"inverse", "--to", "pose", "-p", "12",
                            "pose=1,2,3,0.7071067811865476,0,0,0.7071067811865476"});
  // [R^T, -R^T t] with R = 90 deg about z: -R^T (1, 2, 3) = (-2, 1, -3).
  const auto row = rows_of(r.out).at(0);
  CHECK(row[0] == Approx(-2.0));
  CHECK(row[1] == Approx(1.0));
  CHECK(row[2] == Approx(-3.0));
  CHECK(row[6] == Approx(-std::sqrt(0.5)));
}

TEST_CASE("inverse: rotation rows give the bits of the same rows read as poses", "[inverse]") {
  // Rotation rows are conjugated alone; pose rows (zero translation) take the rigid inverse.
  std::string quats, poses;
  for (const auto& c : operation_cases("inverse", 10)) {
    const auto& q = c["quat_wxyz"];
    const std::string text = literal(Quat(q[0], q[1], q[2], q[3])).substr(5);
    quats += text + "\n";
    poses += "0,0,0," + text + "\n";
  }
  for (const std::string to : {"quat", "euler:zyx", "matrix", "rotvec", "pose"}) {
    const Run rotations = run_rotkit({"inverse", "--to", to}, {{"-", quats}});
    const Run as_poses = run_rotkit({"inverse", "--from", "pose", "--to", to}, {{"-", poses}});
    REQUIRE(rotations.status == 0);
    CHECK(!rows_of(rotations.out).empty());
    CHECK(rotations.out == as_poses.out);
  }
}
