#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mean.hpp"
#include "core/quaternion.hpp"
#include "core/rotvec.hpp"
#include "core/slerp.hpp"
#include "support/quaternions.hpp"
#include "support/random.hpp"
#include "support/reference.hpp"

namespace {

using namespace rotkit;
using namespace rotkit::testing;

bool is_canonical(const Quat& q) {
  return distance(canonical(q), q) == 0.0;
}

}  // namespace

TEST_CASE("mean of nothing is undefined", "[mean]") {
  QuaternionMean mean;
  CHECK(mean.count() == 0);
  CHECK_FALSE(mean.result().has_value());
  CHECK_FALSE(mean.eigenvalue_ratio().has_value());
  CHECK(mean.add(Quat::Identity(), 0.0));
  CHECK(mean.add(Quat(0.0, 1.0, 0.0, 0.0), 0.0));
  CHECK(mean.count() == 2);
  CHECK_FALSE(mean.result().has_value());
  PoseMean poses;
  CHECK_FALSE(poses.result().has_value());
}

TEST_CASE("mean rejects invalid samples", "[mean]") {
  QuaternionMean mean;
  CHECK_FALSE(mean.add(Quat::Identity(), -1.0));
  CHECK_FALSE(mean.add(Quat::Identity(), NAN));
  CHECK_FALSE(mean.add(Quat::Identity(), INFINITY));
  CHECK_FALSE(mean.add(Quat(0.0, 0.0, 0.0, 0.0)));
  CHECK_FALSE(mean.add(Quat(NAN, 0.0, 0.0, 1.0)));
  CHECK(mean.count() == 0);
  CHECK_FALSE(mean.result().has_value());
  PoseMean poses;
  CHECK_FALSE(poses.add(Pose{Quat::Identity(), Vec3(0.0, NAN, 0.0)}));
  CHECK_FALSE(poses.add(Pose{}, -2.0));
  CHECK(poses.count() == 0);
}

TEST_CASE("mean of one rotation is that rotation", "[mean]") {
  Random rng(1);
  for (int k = 0; k < 50; ++k) {
    const Quat q = rng.quat();
    QuaternionMean mean;
    CHECK(mean.add(q, 0.3));
    const std::optional<Quat> m = mean.result();
    REQUIRE(m.has_value());
    CHECK(is_canonical(*m));
    CHECK(distance(*m, canonical(q)) <= 1e-15);
    CHECK(angle_between(*m, q) <= 1e-15);
    CHECK(*mean.eigenvalue_ratio() <= 1e-15);
    // A non-unit quaternion counts as its rotation.
    QuaternionMean scaled;
    scaled.add(Quat(3.0 * q.coeffs()));
    CHECK(distance(*scaled.result(), *m) <= 1e-15);
  }
}

TEST_CASE("mean does not depend on the signs of the samples", "[mean]") {
  Random rng(2);
  for (int k = 0; k < 20; ++k) {
    const Quat q = rng.quat();
    QuaternionMean copies;
    for (int i = 0; i < 5; ++i)
      copies.add(i % 2 ? neg(q) : q);
    CHECK(distance(*copies.result(), canonical(q)) <= 1e-15);

    std::vector<Quat> samples;
    for (int i = 0; i < 7; ++i)
      samples.push_back(q * quat_from_rotvec(0.3 * rng.unit_vector()));
    QuaternionMean plain;
    QuaternionMean flipped;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      plain.add(samples[i]);
      flipped.add(i % 3 ? samples[i] : neg(samples[i]));
    }
    CHECK(distance(*plain.result(), *flipped.result()) <= 1e-15);
  }
}

TEST_CASE("mean of symmetric perturbations is the centre", "[mean]") {
  Random rng(3);
  for (double size : {1e-12, 1e-8, 1e-3, 0.5, 1.5}) {
    for (int k = 0; k < 10; ++k) {
      const Quat q = rng.quat();
      QuaternionMean mean;
      for (int i = 0; i < 4; ++i) {
        const Vec3 d = size * rng.unit_vector();
        const double w = 0.5 + i;
        // Right and left perturbations, each with its mirror image of the same weight.
        mean.add(q * quat_from_rotvec(d), w);
        mean.add(q * quat_from_rotvec(-d), w);
        mean.add(quat_from_rotvec(d) * q, 2.0 * w);
        mean.add(neg(quat_from_rotvec(-d) * q), 2.0 * w);
      }
      const std::optional<Quat> m = mean.result();
      REQUIRE(m.has_value());
      CHECK(is_canonical(*m));
      CHECK(angle_between(*m, q) <= 1e-14);
    }
  }
}

TEST_CASE("mean weights", "[mean]") {
  Random rng(4);
  for (int k = 0; k < 20; ++k) {
    const Quat a = rng.quat();
    const double theta = 0.2 + 0.1 * k;  // rotation angle between the two, up to 2.1 rad
    const Quat b = a * quat_from_rotvec(theta * rng.unit_vector());
    const double w1 = 1.0 + k % 3;
    const double w2 = 0.5 + k % 4;
    QuaternionMean mean;
    mean.add(a, w1);
    mean.add(b, w2);
    // Two samples: the mean lies on the arc between them, at the angle alpha (along the unit
    // sphere of quaternions, where the arc is theta / 2 long) maximizing
    // w1 cos^2(alpha) + w2 cos^2(theta / 2 - alpha): tan(2 alpha) = w2 sin(theta) / (w1 + w2
    // cos(theta)).
    const double alpha = 0.5 * std::atan2(w2 * std::sin(theta), w1 + w2 * std::cos(theta));
    const Quat expected = rotkit::slerp(a, b, alpha / (0.5 * theta));
    CHECK(angle_between(*mean.result(), expected) <= 1e-14);
    // Equal weights: the midpoint.
    QuaternionMean equal;
    equal.add(a, 2.0);
    equal.add(b, 2.0);
    CHECK(angle_between(*equal.result(), rotkit::slerp(a, b, 0.5)) <= 1e-14);
    // Integer weights are repetitions; a common scale does not matter.
    QuaternionMean repeated;
    QuaternionMean scaled;
    for (int i = 0; i < 3; ++i)
      repeated.add(a);
    repeated.add(b);
    scaled.add(a, 3e-7);
    scaled.add(b, 1e-7);
    CHECK(angle_between(*repeated.result(), *scaled.result()) <= 1e-14);
    // A zero weight is no sample.
    QuaternionMean with_zero;
    with_zero.add(a);
    with_zero.add(b, 0.0);
    CHECK(angle_between(*with_zero.result(), a) <= 1e-15);
  }
}

TEST_CASE("mean of rotations a half turn apart is flagged as ambiguous", "[mean]") {
  QuaternionMean mean;
  mean.add(Quat::Identity());
  mean.add(Quat(0.0, 0.0, 0.0, 1.0));  // pi about z
  CHECK(*mean.eigenvalue_ratio() == Approx(1.0).margin(1e-15));
  REQUIRE(mean.result().has_value());  // one of the minimizers, the arc between them
  CHECK(mean.result()->x() == Approx(0.0).margin(1e-15));
  CHECK(mean.result()->y() == Approx(0.0).margin(1e-15));
}

TEST_CASE("pose mean averages rotations and translations", "[mean]") {
  Random rng(5);
  const Quat q = rng.quat();
  const Vec3 d = 0.2 * rng.unit_vector();
  PoseMean mean;
  CHECK(mean.add(Pose{q * quat_from_rotvec(d), Vec3(1.0, 2.0, 3.0)}, 1.0));
  CHECK(mean.add(Pose{q * quat_from_rotvec(-d), Vec3(-3.0, 0.0, 7.0)}, 1.0));
  CHECK(mean.add(Pose{neg(q), Vec3(5.0, 1.0, -1.0)}, 2.0));
  const std::optional<Pose> m = mean.result();
  REQUIRE(m.has_value());
  CHECK(mean.count() == 3);
  CHECK(angle_between(m->rotation, q) <= 1e-15);
  const Vec3 expected =
      (Vec3(1.0, 2.0, 3.0) + Vec3(-3.0, 0.0, 7.0) + 2.0 * Vec3(5.0, 1.0, -1.0)) / 4.0;
  CHECK((m->translation - expected).norm() <= 1e-15);
  CHECK(mean.rotation_mean().total_weight() == 4.0);
}

// scipy 1.10 reference vectors (tests/reference/operations.json, key "mean"): Rotation.mean of
// 5 to 30 random rotations with and without weights, and a cluster of 15 around a centre.
TEST_CASE("mean matches scipy's Rotation.mean", "[mean]") {
  for (const nlohmann::json& c : operation_cases("mean", 7)) {
    const nlohmann::json& quats = c.at("quats_wxyz");
    INFO(quats.size() << " rotations, weighted: " << c.contains("weights"));
    QuaternionMean mean;
    PoseMean pose_mean;
    for (std::size_t i = 0; i < quats.size(); ++i) {
      const double w = c.contains("weights") ? c.at("weights")[i].get<double>() : 1.0;
      // Signs flipped on every other sample: the mean must not care.
      const Quat q = i % 2 ? neg(quat_wxyz(quats[i])) : quat_wxyz(quats[i]);
      REQUIRE(mean.add(q, w));
      REQUIRE(pose_mean.add(Pose{q, Vec3(double(i), 0.0, 0.0)}, w));
    }
    const Quat expected = quat_wxyz(c.at("mean_wxyz"));
    REQUIRE(mean.result().has_value());
    // Against a 40-digit eigenvector (mpmath), scipy's values are within 7.4e-16 and rotkit's
    // within 2.6e-16 (with the inverse-iteration step; 4e-15 without it in the 12-rotation case).
    CHECK(distance(*mean.result(), expected) <= 1.5e-15);
    CHECK(angle_between(*mean.result(), expected) <= 3e-15);
    CHECK(distance(pose_mean.result()->rotation, *mean.result()) == 0.0);
  }
}

TEST_CASE("mean translation near the range of a double does not overflow", "[mean]") {
  const double big = 1.7e308;
  PoseMean m;
  REQUIRE(m.add(Pose{Quat::Identity(), Vec3(big, 0.0, -1e-300)}));
  REQUIRE(m.add(Pose{Quat::Identity(), Vec3(big, 0.0, 0.0)}));
  const auto r = m.result();
  REQUIRE(r);
  CHECK(r->translation.x() == big);  // (2 big) / 2, exact: the sum kept scaled by 2^-64
  CHECK(r->translation.y() == 0.0);
  CHECK(r->translation.z() == -5e-301);  // a coordinate that did not overflow is not scaled
  // Weights scale too, and opposite signs cancel.
  PoseMean w;
  REQUIRE(w.add(Pose{Quat::Identity(), Vec3(big, -big, 1.0)}, 3.0));
  REQUIRE(w.add(Pose{Quat::Identity(), Vec3(big, big, 1.0)}, 1.0));
  const auto rw = w.result();
  REQUIRE(rw);
  CHECK(rw->translation.x() == big);
  CHECK(rw->translation.y() == Approx(-big / 2.0).epsilon(1e-15));  // 3 big rounds
  CHECK(rw->translation.z() == 1.0);
  // Below the range nothing changes: the plain weighted mean, bit for bit.
  PoseMean s;
  REQUIRE(s.add(Pose{Quat::Identity(), Vec3(0.1, 0.2, 0.3)}, 2.0));
  REQUIRE(s.add(Pose{Quat::Identity(), Vec3(0.7, 0.5, 0.3)}, 1.0));
  const auto rs = s.result();
  REQUIRE(rs);
  CHECK(rs->translation.x() == (2.0 * 0.1 + 0.7) / 3.0);
  CHECK(rs->translation.y() == (2.0 * 0.2 + 0.5) / 3.0);
}
