// Wahba's problem (core/wahba.hpp): properties on generated pairs, and every case of
// tests/reference/wahba_reference.json (scipy's Rotation.align_vectors, gen_wahba_reference.py).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/quaternion.hpp"
#include "core/rotvec.hpp"
#include "core/wahba.hpp"
#include "support/constants.hpp"
#include "support/quaternions.hpp"
#include "support/random.hpp"
#include "support/reference.hpp"

namespace {

using namespace rotkit;
using namespace rotkit::testing;

using rotkit::testing::kPi;

/// Pairs a_i = R b_i of `n` random b_i (lengths 0.5 to 2) under `r`.
void noiseless_pairs(const Quat& r, int n, Random& rng, std::vector<Vec3>& a,
                     std::vector<Vec3>& b) {
  a.clear();
  b.clear();
  for (int i = 0; i < n; ++i) {
    const Vec3 bi = rng.unit_vector() * rng.uniform(0.5, 2.0);
    b.push_back(bi);
    a.push_back(r * bi);
  }
}

Quat about(const Vec3& axis, double angle) {
  return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

Vec3 vec(const nlohmann::json& j) {
  return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

}  // namespace

TEST_CASE("wahba: noiseless pairs give their rotation to 1e-12, rssd near zero", "[wahba]") {
  Random rng(15);
  std::vector<Vec3> a, b;
  for (int trial = 0; trial < 200; ++trial) {
    const Quat r = rng.quat();
    noiseless_pairs(r, 2 + trial % 6, rng, a, b);
    const std::optional<WahbaSolution> s = solve_wahba(a, b);
    REQUIRE(s);
    CHECK(s->determined);
    CHECK(s->rank >= 2);
    CHECK(sign_free_distance(s->rotation, r) < 1e-12);
    CHECK(s->rotation.w() >= 0.0);
    CHECK(s->rssd < 1e-14);
  }
}

TEST_CASE("wahba: 180 degree rotations and near-identity ones", "[wahba]") {
  Random rng(1988);
  std::vector<Vec3> a, b;
  const Quat rotations[] = {Quat(0, 1, 0, 0),
                            Quat(0, 0, 1, 0),
                            Quat(0, 0, 0, 1),
                            about(Vec3(1, 2, 3), kPi),
                            about(Vec3(-1, 0.5, 0.2), kPi),
                            about(Vec3(0, 0, 1), 1e-12),
                            about(Vec3(1, 1, 0), 1e-9),
                            Quat::Identity()};
  for (const Quat& r : rotations) {
    noiseless_pairs(r, 4, rng, a, b);
    const std::optional<WahbaSolution> s = solve_wahba(a, b);
    REQUIRE(s);
    CHECK(s->determined);
    CHECK(sign_free_distance(s->rotation, r) < 1e-12);
    CHECK(distance(s->rotation, canonical(s->rotation)) == 0.0);
  }
  // The identity's angle keeps its relative precision: 1e-12 rad is not lost in rounding.
  noiseless_pairs(about(Vec3(0, 0, 1), 1e-12), 3, rng, a, b);
  const std::optional<WahbaSolution> s = solve_wahba(a, b);
  REQUIRE(s);
  CHECK(std::abs(rotation_angle(s->rotation) - 1e-12) < 1e-15);
}

TEST_CASE("wahba: weights pull the rotation towards the heavier pairs", "[wahba]") {
  // Two inconsistent observations of x: rotated by +10 and by -30 degrees about z, with y fixed.
  const Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  const Quat plus = about(z, 10 * kPi / 180), minus = about(z, -30 * kPi / 180);
  const std::vector<Vec3> b = {x, x, z};
  const std::vector<Vec3> a = {plus * x, minus * x, z};
  const std::optional<WahbaSolution> equal = solve_wahba(a, b);
  REQUIRE(equal);
  // Equal weights: the bisector, -10 degrees (sum of the two unit vectors).
  CHECK(sign_free_distance(equal->rotation, about(z, -10 * kPi / 180)) < 1e-14);
  const std::vector<double> w = {3.0, 1.0, 1.0};
  const std::optional<WahbaSolution> heavy = solve_wahba(a, b, w);
  REQUIRE(heavy);
  // The angle of 3 (cos 10, sin 10) + (cos -30, sin -30).
  const double angle = std::atan2(3 * std::sin(10 * kPi / 180) + std::sin(-30 * kPi / 180),
                                  3 * std::cos(10 * kPi / 180) + std::cos(-30 * kPi / 180));
  CHECK(sign_free_distance(heavy->rotation, about(z, angle)) < 1e-14);
  // rssd from its definition: sum w |a - R b|^2.
  double sum = 0.0;
  const Mat3 r = heavy->rotation.toRotationMatrix();
  for (size_t i = 0; i < a.size(); ++i)
    sum += w[i] * (a[i] - r * b[i]).squaredNorm();
  CHECK(std::abs(heavy->rssd - std::sqrt(sum)) < 1e-15);
  // Scaling every weight (or every vector) by a power of ten changes the rssd, not R.
  const std::vector<double> w_big = {3e300, 1e300, 1e300};
  const std::optional<WahbaSolution> big = solve_wahba(a, b, w_big);
  REQUIRE(big);
  CHECK(sign_free_distance(big->rotation, heavy->rotation) < 1e-15);
  CHECK(std::abs(big->rssd / heavy->rssd / 1e150 - 1.0) < 1e-14);
  std::vector<Vec3> a_tiny, b_tiny;
  for (size_t i = 0; i < a.size(); ++i) {
    a_tiny.push_back(a[i] * 1e-200);
    b_tiny.push_back(b[i] * 1e-200);
  }
  const std::optional<WahbaSolution> tiny = solve_wahba(a_tiny, b_tiny, w);
  REQUIRE(tiny);
  CHECK(tiny->determined);
  CHECK(sign_free_distance(tiny->rotation, heavy->rotation) < 1e-15);
  CHECK(std::abs(tiny->rssd / heavy->rssd / 1e-200 - 1.0) < 1e-14);
}

TEST_CASE("wahba: one pair gives the smallest rotation taking b onto a", "[wahba]") {
  Random rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec3 a = rng.unit_vector() * rng.uniform(0.5, 3.0);
    const Vec3 b = rng.unit_vector() * rng.uniform(0.5, 3.0);
    const std::vector<Vec3> av = {a}, bv = {b};
    const std::optional<WahbaSolution> s = solve_wahba(av, bv);
    REQUIRE(s);
    CHECK_FALSE(s->determined);
    CHECK(s->rank == 1);
    const Vec3 rb = s->rotation * b;
    CHECK((rb.normalized() - a.normalized()).norm() < 1e-14);
    // The axis is perpendicular to both, the angle theirs.
    const Vec3 axis = s->rotation.vec().normalized();
    CHECK(std::abs(axis.dot(a.normalized())) < 1e-14);
    CHECK(std::abs(axis.dot(b.normalized())) < 1e-14);
    CHECK(std::abs(rotation_angle(s->rotation) - std::atan2(b.cross(a).norm(), b.dot(a))) < 1e-14);
    CHECK(std::abs(s->rssd - std::abs(a.norm() - b.norm())) < 1e-14);
  }
  // Parallel: the identity.
  const std::vector<Vec3> a1 = {Vec3(2, 4, 6)}, b1 = {Vec3(1, 2, 3)};
  const std::optional<WahbaSolution> same = solve_wahba(a1, b1);
  REQUIRE(same);
  CHECK(distance(same->rotation, Quat::Identity()) == 0.0);
  CHECK(std::abs(same->rssd - Vec3(1, 2, 3).norm()) < 1e-15);
}

TEST_CASE("wahba: one antiparallel pair turns by pi about the documented axis", "[wahba]") {
  struct Case {
    Vec3 b;
    Quat expected;
  };
  const Case cases[] = {
      {Vec3(1, 0, 0), Quat(0, 0, 0, 1)},  // smallest |component|: y, x cross y = z
      {Vec3(0, 1, 0), Quat(0, 0, 0, 1)},  // x, y cross x = -z: the same rotation
      {Vec3(0, 0, 2), Quat(0, 0, 1, 0)},  // x, z cross x = y
  };
  for (const Case& c : cases) {
    const std::vector<Vec3> a = {-c.b * 0.5}, b = {c.b};
    const std::optional<WahbaSolution> s = solve_wahba(a, b);
    REQUIRE(s);
    CHECK(s->rotation.w() == 0.0);
    // pi about an axis perpendicular to b: R b = -b exactly up to rounding.
    CHECK((s->rotation * c.b + c.b).norm() < 1e-14 * c.b.norm());
    CHECK(std::abs(s->rotation.vec().dot(c.b)) < 1e-15);
    CHECK(std::abs(s->rssd - 0.5 * c.b.norm()) < 1e-14);
    CHECK(distance(s->rotation, c.expected) == 0.0);
  }
  // The general one: b = (3, -1, 2), smallest |component| y, axis b x e_y = (-2, 0, 3) / sqrt 13
  // (canonical: the first non-zero positive: (2, 0, -3)).
  const std::vector<Vec3> a = {Vec3(-3, 1, -2)}, b = {Vec3(3, -1, 2)};
  const std::optional<WahbaSolution> s = solve_wahba(a, b);
  REQUIRE(s);
  CHECK(distance(s->rotation, Quat(0, 2 / std::sqrt(13.0), 0, -3 / std::sqrt(13.0))) < 1e-15);
}

TEST_CASE("wahba: sets that do not determine the rotation say so", "[wahba]") {
  // Several pairs along one line (parallel and antiparallel): rank 1, the smallest rotation.
  const Vec3 u = Vec3(1, 2, 2) / 3.0, v(0, 0, 1);
  const std::vector<Vec3> a = {u, 2 * u, -u}, b = {v, 2 * v, -v};
  const std::optional<WahbaSolution> s = solve_wahba(a, b);
  REQUIRE(s);
  CHECK(s->rank == 1);
  CHECK_FALSE(s->determined);
  CHECK(sign_free_distance(s->rotation, shortest_arc(v, u)) < 1e-14);
  CHECK(s->rssd < 1e-14);
  // Only the b's on one line: still rank 1 (the rotation about b's line is free).
  const std::vector<Vec3> a2 = {Vec3(1, 0, 0), Vec3(0, 1, 0)}, b2 = {v, v};
  const std::optional<WahbaSolution> s2 = solve_wahba(a2, b2);
  REQUIRE(s2);
  CHECK(s2->rank == 1);
  CHECK_FALSE(s2->determined);
  // Pairs that cancel: B = 0, rank 0, the identity; every rotation gives the same rssd.
  const std::vector<Vec3> a3 = {Vec3(1, 0, 0), Vec3(-1, 0, 0)}, b3 = {v, v};
  const std::optional<WahbaSolution> s3 = solve_wahba(a3, b3);
  REQUIRE(s3);
  CHECK(s3->rank == 0);
  CHECK_FALSE(s3->determined);
  CHECK(distance(s3->rotation, Quat::Identity()) == 0.0);
  CHECK(std::abs(s3->rssd - 2.0) < 1e-15);
  // A reflection: x and y kept, z flipped. B = diag(1, 1, -1): s2 + d s3 = 1 - 1 = 0, rank 3.
  const std::vector<Vec3> a4 = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -1)},
                          b4 = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  const std::optional<WahbaSolution> s4 = solve_wahba(a4, b4);
  REQUIRE(s4);
  CHECK(s4->rank == 3);
  CHECK_FALSE(s4->determined);
  // Two independent pairs determine it.
  const std::vector<Vec3> a5 = {Vec3(0, 1, 0), Vec3(0, 0, 1)}, b5 = {Vec3(1, 0, 0), v};
  const std::optional<WahbaSolution> s5 = solve_wahba(a5, b5);
  REQUIRE(s5);
  CHECK(s5->rank == 2);
  CHECK(s5->determined);
  CHECK(sign_free_distance(s5->rotation, about(Vec3(0, 0, 1), kPi / 2)) < 1e-15);
}

TEST_CASE("wahba: invalid data is rejected by return value", "[wahba]") {
  const std::vector<Vec3> one = {Vec3(1, 0, 0)}, zero = {Vec3::Zero()};
  const std::vector<Vec3> none, inf = {Vec3(1, std::numeric_limits<double>::infinity(), 0)};
  CHECK_FALSE(solve_wahba(none, none));
  CHECK_FALSE(solve_wahba(one, zero));
  CHECK_FALSE(solve_wahba(zero, one));
  CHECK_FALSE(solve_wahba(inf, one));
  const std::vector<Vec3> two = {Vec3(1, 0, 0), Vec3(0, 1, 0)};
  CHECK_FALSE(solve_wahba(one, two));
  for (double w : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    const std::vector<double> weights = {w};
    CHECK_FALSE(solve_wahba(one, one, weights));
  }
  const std::vector<double> two_weights = {1.0, 1.0};
  CHECK_FALSE(solve_wahba(one, one, two_weights));
}

TEST_CASE("wahba: every scipy align_vectors reference case", "[wahba][reference]") {
  const nlohmann::json& cases = reference("wahba_reference.json")["cases"];
  REQUIRE(cases.size() >= 20);
  for (const nlohmann::json& c : cases) {
    INFO(c["name"].get<std::string>());
    std::vector<Vec3> a, b;
    std::vector<double> w;
    for (const nlohmann::json& v : c["a"])
      a.push_back(vec(v));
    for (const nlohmann::json& v : c["b"])
      b.push_back(vec(v));
    if (c.contains("weights"))
      for (const nlohmann::json& x : c["weights"])
        w.push_back(x.get<double>());
    const std::optional<WahbaSolution> s = solve_wahba(a, b, w);
    REQUIRE(s);
    const bool determined = c["determined"].get<bool>();
    CHECK(s->determined == determined);
    if (determined || a.size() == 1)
      CHECK(sign_free_distance(s->rotation, quat_wxyz(c["quat_wxyz"])) < 1e-12);
    const double rssd = c["rssd"].get<double>();
    CHECK(std::abs(s->rssd - rssd) <= 1e-12 * std::max(1.0, rssd));
  }
}
