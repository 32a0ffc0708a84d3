// core: regressions found by tests/fuzz/fuzz_roundtrip and fuzz_representation. Finite inputs
// whose squared norm overflows (components above ~1e154) or underflows (below ~1e-154) decoded
// to a zero or NaN quaternion, or one that was not of unit length.
#include <cmath>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "core/quaternion.hpp"
#include "core/representation.hpp"

using namespace rotkit;

namespace {

Representation rep(const char* name) {
  return *parse_representation(name).rep;
}

DecodeResult decode_values(const char* name, std::vector<double> v, Pose& pose) {
  return decode(rep(name), v, pose);
}

void check_unit(const Pose& pose) {
  CHECK(pose.rotation.coeffs().allFinite());
  CHECK(std::abs(pose.rotation.norm() - 1.0) < 1e-15);
}

}  // namespace

TEST_CASE("fuzz regression: quaternions with huge or tiny components normalize", "[fuzz]") {
  Pose p;
  auto r = decode_values("quat", {1e200, 1e200, 0, 0}, p);
  CHECK(r.status == DecodeStatus::quat_normalized);
  check_unit(p);
  CHECK(angle_between(p.rotation, Quat(1, 1, 0, 0).normalized()) < 1e-15);

  r = decode_values("quat:xyzw", {0, 0, 3e-200, 4e-200}, p);
  CHECK(r.status == DecodeStatus::quat_normalized);
  check_unit(p);
  CHECK(angle_between(p.rotation, Quat(4, 0, 0, 3).normalized()) < 1e-15);

  r = decode_values("pose", {0, 0, 0, 1e308, 1e308, 1e308, 1e308}, p);  // |q| overflows
  CHECK(r.status == DecodeStatus::quat_normalized);
  CHECK(std::isinf(r.detail));
  check_unit(p);
}

TEST_CASE("fuzz regression: axis-angle with a huge or tiny axis normalizes", "[fuzz]") {
  Pose p;
  for (double s : {1e-200, 1e-160, 1e200, 1e300}) {
    INFO("axis scale " << s);
    const auto r = decode_values("axis-angle", {0, s, 0, 1.0}, p);
    CHECK(r.status == DecodeStatus::axis_normalized);
    check_unit(p);
    CHECK(angle_between(p.rotation, Quat(Eigen::AngleAxisd(1.0, Vec3::UnitY()))) < 1e-15);
  }
}

TEST_CASE("fuzz regression: rotation vectors and MRPs beyond 1e154", "[fuzz]") {
  Pose p;
  auto r = decode_values("rotvec", {1e200, 0, 0}, p);
  CHECK(r.status == DecodeStatus::ok);
  check_unit(p);
  // The angle itself overflows: an error, not a NaN rotation.
  r = decode_values("rotvec", {1.5e308, 1.5e308, 0}, p);
  CHECK(r.status == DecodeStatus::not_finite);

  // |p| -> infinity is a rotation by 2 pi - 4 / |p|: the identity.
  for (double s : {1e154, 1e200, 1e308}) {
    INFO("mrp scale " << s);
    r = decode_values("mrp", {s, -s, s}, p);
    CHECK(r.status == DecodeStatus::ok);
    check_unit(p);
    CHECK(angle_between(p.rotation, Quat::Identity()) < 1e-150);
  }
  r = decode_values("mrp", {1e100, 0, 0}, p);  // below the overflow: the formula as before
  check_unit(p);
  CHECK(angle_between(p.rotation, Quat::Identity()) < 1e-99);
}

TEST_CASE("rotate: no overflow inside q v q* for a vector near the largest double", "[fuzz]") {
  // fuzz_roundtrip: a :passive pose with a translation near 1e308 encoded (-R^T t fits) but did
  // not decode, since Eigen's q * v forms terms up to 3 |v| on the way.
  const Quat q = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()) * Quat::Identity();
  const Vec3 big(1e308, -1e308, 0);
  CHECK_FALSE((q * big).allFinite());  // the plain product overflows
  const Vec3 r = rotate(q, big);
  REQUIRE(r.allFinite());
  CHECK(std::abs(r.x() - 1e308) < 1e293);
  CHECK(std::abs(r.y() - 1e308) < 1e293);
  CHECK(r.z() == 0.0);
  // Inverse of the inverse: the pose again, not an overflow.
  const Pose p{q, big};
  const Pose back = inverse(inverse(p));
  REQUIRE(back.translation.allFinite());
  CHECK((back.translation - big).cwiseAbs().maxCoeff() < 1e294);
  // A rotated vector beyond the range of a double is still inf: nothing is invented.
  const Quat q45(Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitZ()));
  CHECK_FALSE(rotate(q45, Vec3(1.5e308, -1.5e308, 0)).allFinite());
  // Below 2^1000 rotate is the plain product, bit for bit; above, the same bits where the plain
  // product does not overflow (scaling by a power of two is exact).
  const Quat g = Quat(0.3, -0.5, 0.7, 0.1).normalized();
  for (const Vec3& v : {Vec3(1, 2, 3), Vec3(-1e300, 2e299, 5), Vec3(1e-300, 0, -1)})
    CHECK(rotate(g, v) == g * v);
  const Vec3 v(3e302, -2e301, 7e302);
  REQUIRE((g * v).allFinite());
  CHECK(rotate(g, v) == g * v);
}
