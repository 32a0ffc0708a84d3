// rotkit compose through its runner: scipy reference products, SE(3) against 4x4 products,
// and the group properties (inverse, associativity, non-commutativity), in both modes.
#include <cmath>

#include <fmt/format.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/quaternion.hpp"
#include "support/output_rows.hpp"
#include "support/random.hpp"
#include "support/reference.hpp"
#include "support/run_rotkit.hpp"

using namespace rotkit;
using namespace rotkit::testing;
using json = nlohmann::json;

namespace {

Quat compose_quats(const std::vector<std::string>& literals) {
  std::vector<std::string> args = {"compose"};
  args.insert(args.end(), literals.begin(), literals.end());
  const Run r = run_rotkit(args);
  REQUIRE(r.status == 0);
  REQUIRE(r.err.empty());
  const auto rows = rows_of(r.out);
  REQUIRE(rows.size() == 1);
  return quat_at(rows[0]);
}

}  // namespace

TEST_CASE("compose: scipy's r1 * r2 * r3 in written order", "[compose][reference]") {
  for (const auto& c : operation_cases("compose", 10)) {
    std::vector<std::string> literals;
    for (const auto& q : c["quats_wxyz"])
      literals.push_back(literal(Quat(q[0], q[1], q[2], q[3])));
    const auto& p = c["product_wxyz"];
    const Quat want(p[0], p[1], p[2], p[3]);
    const Quat got = compose_quats(literals);
    CHECK(angle_between(got, want) < 2e-15);
    CHECK(got.w() >= 0.0);  // canonical output
  }
}

TEST_CASE("compose: transforms compose as the 4x4 product", "[compose][reference][se3]") {
  for (const auto& c : operation_cases("se3", 1)) {
    auto text = [](const json& m) {
      std::string s = "transform=";
      for (size_t i = 0; i < m.size(); ++i)
        s += fmt::format("{}{}", i ? "," : "", m[i].get<double>());
      return s;
    };
    const Run r = run_rotkit({"compose", "--to", "transform", text(c["T1"]), text(c["T2"])});
    REQUIRE(r.status == 0);
    const auto rows = rows_of(r.out);
    REQUIRE(rows.size() == 1);
    REQUIRE(rows[0].size() == 16);
    for (size_t i = 0; i < 16; ++i)
      CHECK(std::abs(rows[0][i] - c["product"][i].get<double>()) < 1e-14);
  }
}

TEST_CASE("compose: SE(3) with rotation operands and poses out", "[compose][se3]") {
  Random rng(7);
  for (int k = 0; k < 20; ++k) {
    Pose a{rng.quat(), rng.in_cube(5)};
    const Quat b = rng.quat();
    Pose c{rng.quat(), rng.in_cube(5)};
    const Run r = run_rotkit({"compose", "--to", "pose", literal(a), literal(b), literal(c)});
    REQUIRE(r.status == 0);
    const auto rows = rows_of(r.out);
    const Pose want = a * Pose{b, Vec3::Zero()} * c;
    // 4x4 product as the independent check.
    auto m4 = [](const Pose& p) {
      Mat4 m = Mat4::Identity();
      m.topLeftCorner<3, 3>() = p.rotation.toRotationMatrix();
      m.topRightCorner<3, 1>() = p.translation;
      return m;
    };
    Mat4 b4 = Mat4::Identity();
    b4.topLeftCorner<3, 3>() = b.toRotationMatrix();
    const Mat4 product = m4(a) * b4 * m4(c);
    for (int i = 0; i < 3; ++i) {
      CHECK(std::abs(rows[0][i] - want.translation[i]) < 1e-13);
      CHECK(std::abs(rows[0][i] - product(i, 3)) < 1e-13);
    }
    CHECK(angle_between(quat_at(rows[0], 3), want.rotation) < 2e-15);
  }
}

TEST_CASE("compose: A A^-1 = I, associativity, order matters", "[compose][property]") {
  Random rng(42);
  for (int k = 0; k < 50; ++k) {
    const Quat a = rng.quat(), b = rng.quat(), c = rng.quat();
    // A A^-1 with the :inv modifier of the literal parser.
    const std::string inv = "quat:inv=" + literal(a).substr(5);
    CHECK(rotation_angle(compose_quats({literal(a), inv})) < 1e-15);
    CHECK(rotation_angle(compose_quats({inv, literal(a)})) < 1e-15);
    // (A B) C = A (B C).
    const Quat ab = compose_quats({literal(a), literal(b)});
    const Quat bc = compose_quats({literal(b), literal(c)});
    const Quat left = compose_quats({literal(ab), literal(c)});
    const Quat right = compose_quats({literal(a), literal(bc)});
    CHECK(angle_between(left, right) < 4e-15);
    CHECK(angle_between(left, compose_quats({literal(a), literal(b), literal(c)})) < 4e-15);
    // A B applies B first: (A B) p = A (B p).
    const Vec3 p(0.3, -1.2, 2.0);
    CHECK((ab * p - a * (b * p)).norm() < 1e-14);
    CHECK(angle_between(ab, compose_quats({literal(b), literal(a)})) > 1e-6);
  }
}

TEST_CASE("compose: 1000 compositions with the inverse do not drift", "[compose][property]") {
  Random rng(3);
  const Quat a = rng.quat();
  std::string rows;
  for (int k = 0; k < 1000; ++k)
    rows += literal(a).substr(5) + "\n";
  // Each row R becomes L R R^-1 = L with --right R^-1.
  const Run r =
      run_rotkit({"compose", "--left", literal(a), "--right", "quat:inv=" + literal(a).substr(5)},
                 {{"-", rows}});
  const auto out = rows_of(r.out);
  REQUIRE(out.size() == 1000);
  for (const auto& row : out)
    CHECK(angle_between(quat_at(row), a) < 1e-15);
}

TEST_CASE("compose: stream mode L R Rr keeps the other fields", "[compose][stream]") {
  Random rng(11);
  const Quat l = rng.quat(), rr = rng.quat();
  std::string input = "# t,qw,qx,qy,qz\n";
  std::vector<Quat> qs;
  for (int k = 0; k < 10; ++k) {
    qs.push_back(rng.quat());
    input += fmt::format("{}.5,{}\n", k, literal(qs.back()).substr(5));
  }
  SECTION("left and right") {
    const Run r =
        run_rotkit({"compose", "--left", literal(l), "--right", literal(rr)}, {{"-", input}});
    REQUIRE(r.status == 0);
    CHECK(r.out.rfind("# t,qw,qx,qy,qz\n", 0) == 0);
    const auto rows = rows_of(r.out);
    REQUIRE(rows.size() == 10);
    for (size_t k = 0; k < rows.size(); ++k) {
      CHECK(rows[k][0] == k + 0.5);
      CHECK(angle_between(quat_at(rows[k], 1), l * qs[k] * rr) < 4e-15);
    }
  }
  SECTION("invert") {
    const Run r = run_rotkit({"compose", "--invert"}, {{"-", input}});
    const auto rows = rows_of(r.out);
    for (size_t k = 0; k < rows.size(); ++k)
      CHECK(angle_between(quat_at(rows[k], 1), qs[k].conjugate()) < 2e-15);
  }
  SECTION("relative") {
    const Run r = run_rotkit({"compose", "--relative"}, {{"-", input}});
    const auto rows = rows_of(r.out);
    REQUIRE(rows.size() == 10);
    CHECK(rotation_angle(quat_at(rows[0], 1)) == 0.0);
    for (size_t k = 1; k < rows.size(); ++k) {
      CHECK(angle_between(quat_at(rows[k], 1), qs[k - 1].conjugate() * qs[k]) < 4e-15);
      // Chaining the increments gives back the trajectory.
      CHECK(angle_between(qs[k - 1] * quat_at(rows[k], 1), qs[k]) < 4e-15);
    }
  }
}

TEST_CASE("compose: rotation rows give the bits of the same rows read as poses",
          "[compose][stream]") {
  // Rotation rows multiply the quaternions alone; pose rows (zero translation) take the pose
  // product, translation included: the rotations written must be the same bits.
  Random rng(29);
  const Quat l = rng.quat(), rr = rng.quat();
  std::string quats, poses;
  for (int k = 0; k < 200; ++k) {
    const std::string q = literal(rng.quat()).substr(5);
    quats += q + "\n";
    poses += "0,0,0," + q + "\n";
  }
  for (const std::string to : {"quat", "euler:ZYX", "matrix", "rotvec"}) {
    for (const bool right : {false, true}) {
      std::vector<std::string> args = {"compose", "--invert", "--left", literal(l), "--to", to};
      if (right) args.insert(args.end(), {"--right", literal(rr)});
      const Run rotations = run_rotkit(args, {{"-", quats}});
      args.insert(args.end(), {"--from", "pose"});
      const Run as_poses = run_rotkit(args, {{"-", poses}});
      REQUIRE(rotations.status == 0);
      REQUIRE(as_poses.status == 0);
      CHECK(rows_of(rotations.out).size() == 200);
      CHECK(rotations.out == as_poses.out);
    }
  }
}

TEST_CASE("compose: relative poses of a trajectory", "[compose][stream][se3]") {
  const std::string tum =
      "0 1 2 3 0 0 0 1\n"
      "1 2 2 3 0 0 0.7071067811865476 0.7071067811865476\n"
      "2 2 3 3 0 0 1 0\n";
  const Run r = run_rotkit(
      {"compose", "--relative", "--from", "pose:xyzw", "--to", "pose", "-p", "12"}, {{"-", tum}});
  REQUIRE(r.status == 0);
  const auto rows = rows_of(r.out);
  REQUIRE(rows.size() == 3);
  // Row 1: translation (1, 0, 0) in the frame of row 0 (identity), rotation 90 deg about z.
  CHECK(rows[1][1] == Approx(1.0).margin(1e-12));
  CHECK(rows[1][2] == Approx(0.0).margin(1e-12));
  // Row 2: world step (0, 1, 0) seen from row 1 (yaw 90): (1, 0, 0); another 90 deg about z.
  CHECK(rows[2][1] == Approx(1.0).margin(1e-12));
  CHECK(rows[2][2] == Approx(0.0).margin(1e-12));
  CHECK(rows[2][4] == Approx(std::sqrt(0.5)).margin(1e-12));
  CHECK(rows[2][7] == Approx(std::sqrt(0.5)).margin(1e-12));
}

TEST_CASE("compose: usage errors", "[compose][errors]") {
  CHECK(run_rotkit({"compose", "quat=1,0,0,0"}).status == 2);
  CHECK(run_rotkit({"compose", "--relative", "quat=1,0,0,0", "quat=1,0,0,0"}).status == 2);
  CHECK(run_rotkit({"compose", "quat=0,0,0,0", "quat=1,0,0,0"}).status == 2);
  CHECK(run_rotkit({"compose"}, {{"-", "1,0,0,0\n1,0,0\n"}}).status == 1);
}
