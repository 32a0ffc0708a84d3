// src/core/pose.hpp: a pose acting on points and directions, its inverse action, and between.
// Properties over fixture rotations (identity, 1e-8 and 1e-12 rad, random, pi, near pi),
// scipy/numpy reference vectors (tests/reference/pose_operations.json, made by
// tests/reference/gen_pose_reference.py), and translations near the largest double.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/pose.hpp"
#include "core/quaternion.hpp"
#include "core/rotvec.hpp"
#include "core/types.hpp"

using namespace rotkit;

namespace {

using std::numbers::pi;

double max_abs_vec(const Vec3& a, const Vec3& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

Quat random_quat(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
}

Vec3 random_vec(std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> n(0.0, scale);
  return Vec3(n(rng), n(rng), n(rng));
}

// Identity, tiny angles, pi about an axis (w == 0 exactly) and near pi, random: each also with
// the antipodal sign, the same rotation.
std::vector<Quat> fixture_rotations() {
  const Vec3 axis = Vec3(1, -2, 0.5).normalized();
  std::vector<Quat> qs = {Quat::Identity(),
                          quat_from_rotvec(1e-8 * axis),
                          quat_from_rotvec(1e-12 * axis),
                          Quat(0, 1, 0, 0),
                          Quat(0, 0, 0, 1),
                          Quat(0, axis.x(), axis.y(), axis.z()),
                          quat_from_rotvec((pi - 1e-9) * axis)};
  std::mt19937_64 rng(20261216);
  for (int i = 0; i < 20; ++i)
    qs.push_back(random_quat(rng));
  const size_t n = qs.size();
  for (size_t i = 0; i < n; ++i)
    qs.push_back(Quat(-qs[i].coeffs()));
  return qs;
}

std::vector<Pose> fixture_poses() {
  std::mt19937_64 rng(7);
  std::vector<Pose> poses;
  for (const Quat& q : fixture_rotations()) {
    poses.push_back(Pose{q, Vec3::Zero()});
    poses.push_back(Pose{q, random_vec(rng, 10.0)});
  }
  return poses;
}

nlohmann::json load_reference() {
  std::ifstream in(std::string(ROTKIT_TEST_DIR) + "/reference/pose_operations.json");
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

Vec3 vec3_of(const nlohmann::json& j) {
  return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

Pose pose_of(const nlohmann::json& j) {
  const auto& q = j.at("quat_wxyz");
  return Pose{Quat(q.at(0).get<double>(), q.at(1).get<double>(), q.at(2).get<double>(),
                   q.at(3).get<double>()),
              vec3_of(j.at("translation"))};
}

}  // namespace

TEST_CASE("pose: the inverse action undoes the action, on points and directions", "[pose]") {
  std::mt19937_64 rng(11);
  for (const Pose& T : fixture_poses()) {
    for (int k = 0; k < 5; ++k) {
      const Vec3 p = random_vec(rng, 5.0);
      const double scale = std::max({1.0, p.norm(), T.translation.norm()});
      CHECK(max_abs_vec(inverse_transform_point(T, transform_point(T, p)), p) <= 4e-15 * scale);
      CHECK(max_abs_vec(transform_point(T, inverse_transform_point(T, p)), p) <= 4e-15 * scale);
      CHECK(max_abs_vec(inverse_transform_direction(T, transform_direction(T, p)), p) <=
            4e-15 * p.norm());
      CHECK(max_abs_vec(transform_direction(T, inverse_transform_direction(T, p)), p) <=
            4e-15 * p.norm());
      // Lengths are kept: a rigid motion.
      CHECK(std::abs(transform_direction(T, p).norm() - p.norm()) <= 4e-15 * p.norm());
    }
  }
}

TEST_CASE("pose: the action agrees with the product and the inverse of poses", "[pose]") {
  std::mt19937_64 rng(12);
  const std::vector<Pose> poses = fixture_poses();
  for (size_t i = 0; i < poses.size(); ++i) {
    const Pose& a = poses[i];
    const Pose& b = poses[(i * 7 + 3) % poses.size()];
    const Vec3 p = random_vec(rng, 5.0);
    const double scale = std::max({1.0, p.norm(), a.translation.norm(), b.translation.norm()});
    // (a b) p = a (b p): the product applies b first.
    CHECK(max_abs_vec(transform_point(a * b, p), transform_point(a, transform_point(b, p))) <=
          8e-15 * scale);
    CHECK(max_abs_vec(transform_direction(a * b, p),
                      transform_direction(a, transform_direction(b, p))) <= 8e-15 * scale);
    // The inverse action is the action of the inverse pose.
    CHECK(max_abs_vec(inverse_transform_point(a, p), transform_point(inverse(a), p)) <=
          8e-15 * scale);
    CHECK(max_abs_vec(inverse_transform_direction(a, p), transform_direction(inverse(a), p)) <=
          8e-15 * scale);
  }
}

TEST_CASE("pose: transform_direction ignores the translation", "[pose]") {
  std::mt19937_64 rng(13);
  for (const Quat& q : fixture_rotations()) {
    const Vec3 d = random_vec(rng, 3.0), t = random_vec(rng, 100.0);
    const Pose rotation_only{q, Vec3::Zero()}, moved{q, t};
    CHECK(transform_direction(moved, d) == transform_direction(rotation_only, d));
    CHECK(inverse_transform_direction(moved, d) == inverse_transform_direction(rotation_only, d));
    // and it is the rotation alone: a point's image without the translation
    CHECK(transform_direction(moved, d) == transform_point(rotation_only, d));
    // while a point does move with the translation
    CHECK(max_abs_vec(transform_point(moved, d) - transform_direction(moved, d), t) <=
          4e-15 * std::max(1.0, t.norm() + d.norm()));
  }
}

TEST_CASE("pose: identity, pi rotations and antipodal quaternions act as expected", "[pose]") {
  const Vec3 p(1.5, -2.0, 0.25);
  const Pose identity;
  CHECK(transform_point(identity, p) == p);
  CHECK(inverse_transform_point(identity, p) == p);
  CHECK(transform_direction(identity, p) == p);
  CHECK(inverse_transform_direction(identity, p) == p);

  // A half turn about z with a translation: (x, y, z) -> (-x, -y, z) + t.
  const Pose half_turn{Quat(0, 0, 0, 1), Vec3(1, 2, 3)};
  CHECK(max_abs_vec(transform_point(half_turn, p), Vec3(-0.5, 4.0, 3.25)) <= 1e-15);
  CHECK(max_abs_vec(transform_direction(half_turn, p), Vec3(-1.5, 2.0, 0.25)) <= 1e-15);
  CHECK(max_abs_vec(inverse_transform_point(half_turn, Vec3(-0.5, 4.0, 3.25)), p) <= 1e-15);
  // A half turn is its own inverse on directions.
  CHECK(max_abs_vec(inverse_transform_direction(half_turn, p), transform_direction(half_turn, p)) <=
        1e-15);

  // q and -q are the same rotation: the same images, to rounding.
  std::mt19937_64 rng(14);
  for (const Quat& q : fixture_rotations()) {
    const Pose T{q, Vec3(0.5, -1, 2)}, U{Quat(-q.coeffs()), Vec3(0.5, -1, 2)};
    CHECK(max_abs_vec(transform_point(T, p), transform_point(U, p)) <= 4e-15 * 3.0);
    CHECK(max_abs_vec(inverse_transform_point(T, p), inverse_transform_point(U, p)) <= 4e-15 * 3.0);
  }
}

TEST_CASE("pose: between(a, b) composed with a gives b", "[pose]") {
  const std::vector<Pose> poses = fixture_poses();
  for (size_t i = 0; i < poses.size(); ++i) {
    const Pose& a = poses[i];
    const Pose& b = poses[(i * 5 + 1) % poses.size()];
    const Pose d = between(a, b);
    const Pose back = a * d;
    const double scale = std::max({1.0, a.translation.norm(), b.translation.norm()});
    CHECK(angle_between(back.rotation, b.rotation) <= 4e-15);
    CHECK(max_abs_vec(back.translation, b.translation) <= 8e-15 * scale);
    // between(a, a) is the identity; between(identity, b) is b.
    const Pose self = between(a, a);
    CHECK(rotation_angle(self.rotation) <= 4e-15);
    CHECK(self.translation.norm() <= 8e-15 * scale);
    const Pose from_identity = between(Pose{}, b);
    CHECK(angle_between(from_identity.rotation, b.rotation) <= 4e-15);
    CHECK(max_abs_vec(from_identity.translation, b.translation) <= 4e-15 * scale);
    // the frame of the relative pose: between(a, b) p = a^-1 (b p)
    const Vec3 p(0.3, -0.7, 1.1);
    CHECK(max_abs_vec(transform_point(d, p), inverse_transform_point(a, transform_point(b, p))) <=
          8e-15 * (scale + 1.0));
  }
}

TEST_CASE("pose: between antipodal and pi-apart rotations", "[pose]") {
  const Quat q = Quat(0.3, -0.5, 0.7, 0.1).normalized();
  // b's quaternion is -a's: the same rotation, so the relative rotation is the identity.
  const Pose a{q, Vec3(1, 2, 3)}, b{Quat(-q.coeffs()), Vec3(1, 2, 3)};
  const Pose d = between(a, b);
  CHECK(rotation_angle(d.rotation) <= 1e-15);
  CHECK(d.translation.norm() <= 1e-15);
  // From the identity to a half turn about z, and from a half turn about x to one about y:
  // x^-1 y = (-i) j = -k, a half turn about z.
  CHECK(angle_between(between(Pose{}, Pose{Quat(0, 0, 0, 1), Vec3::Zero()}).rotation,
                      Quat(0, 0, 0, 1)) <= 1e-15);
  const Pose xy =
      between(Pose{Quat(0, 1, 0, 0), Vec3::Zero()}, Pose{Quat(0, 0, 1, 0), Vec3::Zero()});
  CHECK(angle_between(xy.rotation, Quat(0, 0, 0, 1)) <= 1e-15);
  CHECK(std::abs(rotation_angle(xy.rotation) - pi) <= 1e-15);
}

TEST_CASE("pose: the action does not overflow near the largest double where the result fits",
          "[pose]") {
  // A quarter turn about z maps (x, y, z) to (-y, x, z). Eigen's q * v forms terms up to 3 |v|,
  // which overflow for |v| = 1.5e308; the image (-1.5e308, 0, 0) plus t = 1e308 fits.
  const Quat quarter(Eigen::AngleAxisd(pi / 2, Vec3::UnitZ()));
  const Pose T{quarter, Vec3(1e308, 0, 0)};
  const Vec3 p_b(0, 1.5e308, 0);
  REQUIRE_FALSE((quarter * p_b).allFinite());
  const Vec3 p_a = transform_point(T, p_b);
  REQUIRE(p_a.allFinite());
  CHECK(std::abs(p_a.x() + 0.5e308) <= 1e294);
  CHECK(std::abs(p_a.y()) <= 1e294);
  CHECK(p_a.z() == 0.0);
  // Back: p_a - t = (-1.5e308, ...) fits, and so does its rotation.
  const Vec3 back = inverse_transform_point(T, p_a);
  REQUIRE(back.allFinite());
  CHECK(max_abs_vec(back, p_b) <= 1e294);
  // Directions near the largest double, both ways.
  const Vec3 d(1e308, -1e308, 0);
  const Vec3 d_a = transform_direction(T, d);
  REQUIRE(d_a.allFinite());
  CHECK(max_abs_vec(d_a, Vec3(1e308, 1e308, 0)) <= 1e294);
  const Vec3 d_b = inverse_transform_direction(T, d_a);
  REQUIRE(d_b.allFinite());
  CHECK(max_abs_vec(d_b, d) <= 1e294);
  // A result beyond the range of a double is inf: nothing is invented.
  const Pose far{quarter, Vec3(1.5e308, 0, 0)};
  CHECK_FALSE(transform_point(far, Vec3(0, -1.5e308, 0)).allFinite());
  // between of poses near the largest double: a^-1 b with translations that cancel.
  const Pose a{quarter, Vec3(1.5e308, -1.5e308, 0)}, b{quarter, Vec3(1.5e308, -1.4e308, 0)};
  const Pose ab = between(a, b);
  REQUIRE(ab.translation.allFinite());
  CHECK(max_abs_vec(ab.translation, Vec3(0.1e308, 0, 0)) <= 1e294);
}

TEST_CASE("pose: reference values from scipy and numpy", "[pose][reference]") {
  const nlohmann::json ref = load_reference();
  REQUIRE(ref.at("act").size() >= 10);
  for (const auto& c : ref.at("act")) {
    INFO(c.at("name").get<std::string>());
    const Pose T = pose_of(c);
    const auto& points = c.at("points");
    for (size_t k = 0; k < points.size(); ++k) {
      const Vec3 v = vec3_of(points.at(k));
      const double scale = std::max({1.0, v.norm(), T.translation.norm()});
      CHECK(max_abs_vec(transform_point(T, v), vec3_of(c.at("transformed_points").at(k))) <=
            4e-15 * scale);
      CHECK(max_abs_vec(inverse_transform_point(T, v),
                        vec3_of(c.at("inverse_transformed_points").at(k))) <= 4e-15 * scale);
      CHECK(max_abs_vec(transform_direction(T, v), vec3_of(c.at("transformed_directions").at(k))) <=
            4e-15 * scale);
      CHECK(max_abs_vec(inverse_transform_direction(T, v),
                        vec3_of(c.at("inverse_transformed_directions").at(k))) <= 4e-15 * scale);
    }
  }
  REQUIRE(ref.at("between").size() >= 10);
  for (const auto& c : ref.at("between")) {
    INFO(c.at("name").get<std::string>());
    const Pose a = pose_of(c.at("a")), b = pose_of(c.at("b"));
    const Pose d = between(a, b);
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    M.topLeftCorner<3, 3>() = d.rotation.toRotationMatrix();
    M.topRightCorner<3, 1>() = d.translation;
    const auto& m = c.at("between_matrix");
    Eigen::Matrix4d expected;
    for (int i = 0; i < 16; ++i)
      expected(i / 4, i % 4) = m.at(i).get<double>();
    const double scale = std::max({1.0, a.translation.norm(), b.translation.norm()});
    CHECK((M - expected).cwiseAbs().maxCoeff() <= 8e-15 * scale);
  }
}
