// core: regressions found by tests/fuzz/fuzz_roundtrip and fuzz_representation. Finite inputs
// whose squared norm overflows (components above ~1e154) or underflows (below ~1e-154) decoded
// to a zero or NaN quaternion, or one that was not of unit length.
#include <cmath>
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
  CHECK(r.check == Check::quat_normalized);
  check_unit(p);
  CHECK(angle_between(p.rotation, Quat(1, 1, 0, 0).normalized()) < 1e-15);

  r = decode_values("quat:xyzw", {0, 0, 3e-200, 4e-200}, p);
  CHECK(r.check == Check::quat_normalized);
  check_unit(p);
  CHECK(angle_between(p.rotation, Quat(4, 0, 0, 3).normalized()) < 1e-15);

  r = decode_values("pose", {0, 0, 0, 1e308, 1e308, 1e308, 1e308}, p);  // |q| overflows
  CHECK(r.check == Check::quat_normalized);
  CHECK(std::isinf(r.detail));
  check_unit(p);
}

TEST_CASE("fuzz regression: axis-angle with a huge or tiny axis normalizes", "[fuzz]") {
  Pose p;
  for (double s : {1e-200, 1e-160, 1e200, 1e300}) {
    INFO("axis scale " << s);
    const auto r = decode_values("axis-angle", {0, s, 0, 1.0}, p);
    CHECK(r.check == Check::axis_normalized);
    check_unit(p);
    CHECK(angle_between(p.rotation, Quat(Eigen::AngleAxisd(1.0, Vec3::UnitY()))) < 1e-15);
  }
}

TEST_CASE("fuzz regression: rotation vectors and MRPs beyond 1e154", "[fuzz]") {
  Pose p;
  auto r = decode_values("rotvec", {1e200, 0, 0}, p);
  CHECK(r.check == Check::ok);
  check_unit(p);
  // The angle itself overflows: an error, not a NaN rotation.
  r = decode_values("rotvec", {1.5e308, 1.5e308, 0}, p);
  CHECK(r.check == Check::not_finite);

  // |p| -> infinity is a rotation by 2 pi - 4 / |p|: the identity.
  for (double s : {1e154, 1e200, 1e308}) {
    INFO("mrp scale " << s);
    r = decode_values("mrp", {s, -s, s}, p);
    CHECK(r.check == Check::ok);
    check_unit(p);
    CHECK(angle_between(p.rotation, Quat::Identity()) < 1e-150);
  }
  r = decode_values("mrp", {1e100, 0, 0}, p);  // below the overflow: the formula as before
  check_unit(p);
  CHECK(angle_between(p.rotation, Quat::Identity()) < 1e-99);
}
