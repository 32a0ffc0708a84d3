// QuaternionMean::ambiguous (src/core/mean.hpp): the mean is reported as not unique when the two
// largest eigenvalues of sum w q q^T agree to a relative 1e-9. Two rotations at an angle pi - d
// with equal weights give eigenvalues (1 +- sin(d / 2)) / 2, so a relative gap of about d; at
// exactly pi, unequal weights w and w (1 + e) give a gap of about e.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/mean.hpp"
#include "core/quaternion.hpp"
#include "core/rotvec.hpp"

using namespace rotkit;

namespace {

using std::numbers::pi;

const Quat kBase = Quat(0.3, -0.5, 0.7, 0.1).normalized();
const Vec3 kAxis = Vec3(1.0, 2.0, -2.0).normalized();

// kBase, and kBase turned by `angle` about kAxis, with the given weights.
QuaternionMean two(double angle, double weight_b = 1.0, bool negate_b = false) {
  Quat b = kBase * quat_from_rotvec(angle * kAxis);
  if (negate_b) b = Quat(-b.coeffs());
  QuaternionMean mean;
  REQUIRE(mean.add(kBase));
  REQUIRE(mean.add(b, weight_b));
  return mean;
}

}  // namespace

TEST_CASE("mean ambiguity: nothing to average is not ambiguous", "[mean]") {
  QuaternionMean mean;
  CHECK_FALSE(mean.ambiguous());
  REQUIRE(mean.add(kBase, 0.0));
  CHECK_FALSE(mean.result());
  CHECK_FALSE(mean.ambiguous());
}

TEST_CASE("mean ambiguity: one rotation, or q with -q, is unique", "[mean]") {
  QuaternionMean one;
  REQUIRE(one.add(kBase));
  CHECK_FALSE(one.ambiguous());
  // Antipodal quaternions are the same rotation: the mean is that rotation, not ambiguous.
  QuaternionMean antipodal;
  REQUIRE(antipodal.add(kBase));
  REQUIRE(antipodal.add(Quat(-kBase.coeffs())));
  CHECK_FALSE(antipodal.ambiguous());
  CHECK(angle_between(*antipodal.result(), kBase) <= 1e-15);
}

TEST_CASE("mean ambiguity: two rotations pi apart with equal weights", "[mean]") {
  const QuaternionMean mean = two(pi);
  CHECK(mean.ambiguous());
  CHECK(1.0 - *mean.eigenvalue_ratio() <= 1e-15);
  // The signs of the inputs do not matter.
  CHECK(two(pi, 1.0, true).ambiguous());
  // Still a rotation is returned: one of the minimizers.
  REQUIRE(mean.result());
  CHECK(std::abs(mean.result()->norm() - 1.0) <= 1e-15);
}

TEST_CASE("mean ambiguity: nearly pi apart, on either side of the threshold", "[mean]") {
  // The gap is about the distance d from pi: 1e-6 and 2e-9 are unique, 5e-10 and 1e-12 are not.
  for (const bool negate : {false, true}) {
    const QuaternionMean far = two(pi - 1e-6, 1.0, negate);
    CHECK_FALSE(far.ambiguous());
    CHECK(1.0 - *far.eigenvalue_ratio() == Approx(1e-6).epsilon(1e-3));
    CHECK_FALSE(two(pi - 2e-9, 1.0, negate).ambiguous());
    CHECK(two(pi - 5e-10, 1.0, negate).ambiguous());
    CHECK(two(pi - 1e-12, 1.0, negate).ambiguous());
  }
  // The unique mean of two rotations nearly pi apart is halfway between them.
  const Quat half = kBase * quat_from_rotvec(0.5 * (pi - 1e-6) * kAxis);
  CHECK(angle_between(*two(pi - 1e-6).result(), half) <= 1e-9);
}

TEST_CASE("mean ambiguity: exactly pi apart with unequal weights", "[mean]") {
  // Eigenvalues 1 and 1 + e (over the total weight): the heavier rotation is the unique mean
  // once e is well above the threshold.
  const QuaternionMean heavier = two(pi, 1.0 + 1e-6);
  CHECK_FALSE(heavier.ambiguous());
  const Quat b = kBase * quat_from_rotvec(pi * kAxis);
  CHECK(angle_between(*heavier.result(), b) <= 1e-9);
  CHECK_FALSE(two(pi, 1.0 + 2e-9).ambiguous());
  CHECK(two(pi, 1.0 + 5e-10).ambiguous());
  CHECK(two(pi, 1.0 + 1e-13).ambiguous());
}

TEST_CASE("mean ambiguity: the threshold is the named constant", "[mean]") {
  CHECK(QuaternionMean::kAmbiguousGap == 1e-9);
  // Rotations spread over a small cone are far from ambiguous.
  QuaternionMean cone;
  for (int k = 0; k < 8; ++k)
    REQUIRE(cone.add(
        kBase * quat_from_rotvec(0.1 * Vec3(std::cos(k * pi / 4), std::sin(k * pi / 4), 0.0))));
  CHECK_FALSE(cone.ambiguous());
  CHECK(*cone.eigenvalue_ratio() < 0.01);
}
