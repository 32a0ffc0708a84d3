// Gyroscope rate correction: bias subtraction then unit scaling, and the static bias estimate.
// Reference values from numpy ((raw - bias) * pi / 180, mean over the samples).
#include <catch2/catch.hpp>
#include <vector>

#include "core/gyro_bias.hpp"

namespace {

using rotkit::GyroCorrection;
using rotkit::kRadPerDegree;
using rotkit::StaticBiasEstimator;
using rotkit::Vec3;

}  // namespace

TEST_CASE("gyro correction subtracts the bias in the raw unit, then scales", "[gyro_bias]") {
  const GyroCorrection deg{Vec3(1, 1, 1), kRadPerDegree};
  const Vec3 w = deg.rad_s(Vec3(10, -20, 30));
  CHECK(w.x() == Approx(0.15707963267948966).epsilon(1e-15));
  CHECK(w.y() == Approx(-0.3665191429188092).epsilon(1e-15));
  CHECK(w.z() == Approx(0.5061454830783556).epsilon(1e-15));
  // The default is no correction: the rates as given, bit for bit.
  const Vec3 raw(0.1, -0.2, 1e-300);
  CHECK(GyroCorrection{}.rad_s(raw) == raw);
  // A bias equal to the raw rate gives exactly zero (subtracted before the scaling).
  CHECK(GyroCorrection{Vec3(0.1, 0.2, 0.3), kRadPerDegree}.rad_s(Vec3(0.1, 0.2, 0.3)) ==
        Vec3::Zero());
}

TEST_CASE("static bias estimate: the mean of the first N samples", "[gyro_bias]") {
  StaticBiasEstimator e(3);
  CHECK_FALSE(e.done());
  CHECK_FALSE(e.add(Vec3(0.01, -0.02, 0.03)));
  CHECK_FALSE(e.add(Vec3(0.03, 0.00, 0.01)));
  CHECK(e.samples() == 2);
  CHECK(e.add(Vec3(0.02, -0.01, 0.02)));
  REQUIRE(e.done());
  CHECK((e.bias() - Vec3(0.02, -0.01, 0.02)).norm() <= 1e-16);
  // Later samples do not move the estimate.
  CHECK(e.add(Vec3(5, 5, 5)));
  CHECK(e.samples() == 3);
  CHECK((e.bias() - Vec3(0.02, -0.01, 0.02)).norm() <= 1e-16);
}

TEST_CASE("static bias estimate removes a constant bias exactly at rest", "[gyro_bias]") {
  // A gyro at rest reads its bias plus zero-mean noise; with the noise symmetric over the
  // window, the corrected rates of those samples average to zero.
  const Vec3 bias(0.004, -0.0025, 0.0011);
  std::vector<Vec3> samples;
  for (int i = 0; i < 200; ++i) {
    const double noise = (i % 2 == 0 ? 1.0 : -1.0) * 1e-4;
    samples.push_back(bias + Vec3(noise, -noise, noise));
  }
  StaticBiasEstimator e(samples.size());
  for (const Vec3& s : samples)
    e.add(s);
  REQUIRE(e.done());
  CHECK((e.bias() - bias).norm() <= 1e-16);
  const GyroCorrection c{e.bias(), 1.0};
  Vec3 sum = Vec3::Zero();
  for (const Vec3& s : samples)
    sum += c.rad_s(s);
  CHECK(sum.norm() <= 1e-15);
}
