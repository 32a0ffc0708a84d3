// interpolate(a, b, t, long_path) for poses, and StreamingInterpolator: bracketing interpolation
// of a timed stream at increasing query times. Reference values from scipy 1.x
// (scipy.spatial.transform.Slerp, Rotation.from_rotvec), computed outside rotkit.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/quaternion.hpp"
#include "core/rotvec.hpp"
#include "core/slerp.hpp"
#include "support/constants.hpp"
#include "support/quaternions.hpp"

namespace {

using rotkit::angle_between;
using rotkit::interpolate;
using rotkit::Pose;
using rotkit::Quat;
using rotkit::quat_from_rotvec;
using rotkit::StreamingInterpolator;
using rotkit::Vec3;
using Where = rotkit::StreamingInterpolator::Where;

using rotkit::testing::kPi;

using rotkit::testing::distance;
using rotkit::testing::sign_free_distance;

}  // namespace

TEST_CASE("interpolate poses along the long arc", "[interpolate]") {
  // a = identity at the origin, b = 90 deg about z at (2, -4, 6). The long arc from a to b turns
  // -270 deg about z; at t it is Exp((pi/2 - 2 pi) t z), values from scipy's from_rotvec.
  const Pose a;
  const Pose b{quat_from_rotvec(Vec3(0, 0, kPi / 2)), Vec3(2, -4, 6)};
  struct Case {
    double t, w, z;
  };
  const Case cases[] = {{0.25, 0.8314696123025452, -0.5555702330196022},
                        {0.5, 0.38268343236508984, -0.9238795325112867},
                        {1.0, -0.7071067811865475, -0.7071067811865476},
                        {-0.5, 0.38268343236508984, 0.9238795325112867}};
  for (const Case& c : cases) {
    const Pose p = interpolate(a, b, c.t, true);
    CHECK(distance(p.rotation, Quat(c.w, 0, 0, c.z)) <= 1e-15);
    CHECK((p.translation - c.t * b.translation).norm() <= 1e-15);
  }
  // The long arc at t = 1/2 is 135 deg from a (the short arc's midpoint is 45 deg).
  CHECK(angle_between(a.rotation, interpolate(a, b, 0.5, true).rotation) ==
        Approx(0.75 * kPi).epsilon(1e-15));
  CHECK(angle_between(a.rotation, interpolate(a, b, 0.5).rotation) ==
        Approx(0.25 * kPi).epsilon(1e-15));
}

TEST_CASE("interpolate defaults to the short arc, exact at the ends", "[interpolate]") {
  const Pose a{quat_from_rotvec(Vec3(0.3, -0.1, 2.0)), Vec3(1, 2, 3)};
  const Pose b{quat_from_rotvec(Vec3(-1.0, 0.4, 0.2)), Vec3(-3, 0.5, 8)};
  for (bool long_path : {false, true}) {
    CHECK(distance(interpolate(a, b, 0.0, long_path).rotation, a.rotation) <= 2e-16);
    CHECK(sign_free_distance(interpolate(a, b, 1.0, long_path).rotation, b.rotation) <= 2e-15);
    CHECK(interpolate(a, b, 0.0, long_path).translation == a.translation);
    CHECK(interpolate(a, b, 1.0, long_path).translation == b.translation);
  }
  // Both arcs turn about the same axis, by theta and by theta - 2 pi: their midpoints are a half
  // turn apart.
  const Quat short_mid = interpolate(a, b, 0.5).rotation;
  const Quat long_mid = interpolate(a, b, 0.5, true).rotation;
  CHECK(angle_between(short_mid, long_mid) == Approx(kPi).epsilon(1e-12));
}

TEST_CASE("streaming interpolator matches scipy's Slerp between samples", "[interpolate]") {
  // Samples at t = 0, 0.5, 1.3, 2.0 with rotation vectors rv; Slerp(times, from_rotvec(rv)).
  const std::array<double, 4> times = {0.0, 0.5, 1.3, 2.0};
  const std::array<Vec3, 4> rv = {Vec3(0.1, -0.2, 0.3), Vec3(0.8, 0.1, -0.4), Vec3(-0.5, 1.2, 0.2),
                                  Vec3(2.0, -0.3, 0.9)};
  struct Query {
    double t;
    Quat q;
  };
  const Query queries[] = {
      {0.0,
       Quat(0.982550982155259, 0.04970884332485948, -0.09941768664971896, 0.14912652997457845)},
      {0.2,
       Quat(0.9805992387179666, 0.1912573391193406, -0.041312420172751135, 0.01179182760237231)},
      {0.5,
       Quat(0.9004471023526769, 0.38663603032109356, 0.048329503790136716, -0.1933180151605468)},
      {0.9,
       Quat(0.9365323556120715, 0.08539610288923864, 0.33545146117524094, -0.055560504843196995)},
      {1.3,
       Quat(0.7914325104183707, -0.23236487821126955, 0.5576757077070468, 0.09294595128450782)},
      {1.99,
       Quat(0.4626028272023922, 0.8007738646557632, -0.10928268483414352, 0.36444085493268796)},
      {2.0,
       Quat(0.44752799187514464, 0.8079799434206023, -0.1211969915130906, 0.36359097453927086)}};
  StreamingInterpolator interp;
  size_t next = 0;
  for (const Query& query : queries) {
    while (next < times.size() && interp.needs_sample(query.t)) {
      const Pose sample{quat_from_rotvec(rv[next]), Vec3(times[next], 0, 0)};
      REQUIRE(interp.push(times[next], sample));
      ++next;
    }
    const StreamingInterpolator::Result r = interp.at(query.t);
    REQUIRE(r.where == Where::inside);
    CHECK(sign_free_distance(r.pose.rotation, query.q) <= 1e-15);
    // The translations are linear: here the sample's x is its time.
    CHECK(r.pose.translation.x() == Approx(query.t).margin(1e-15));
  }
  CHECK(interp.count() == 4);
}

TEST_CASE("streaming interpolator: exact at samples, before, after", "[interpolate]") {
  StreamingInterpolator interp;
  CHECK(interp.needs_sample(0.0));
  CHECK(interp.at(0.0).where == Where::after);  // nothing pushed

  const Pose p0{quat_from_rotvec(Vec3(0.1, 0.2, 0.3)), Vec3(1, 1, 1)};
  const Pose p1{quat_from_rotvec(Vec3(-0.4, 0.0, 1.0)), Vec3(2, 2, 2)};
  REQUIRE(interp.push(10.0, p0));
  CHECK(interp.at(9.5).where == Where::before);
  CHECK(interp.at(10.5).where == Where::after);
  CHECK(interp.needs_sample(10.5));
  CHECK_FALSE(interp.needs_sample(10.0));
  // At the only sample's time: that sample, bit for bit.
  const StreamingInterpolator::Result first = interp.at(10.0);
  REQUIRE(first.where == Where::inside);
  CHECK(first.pose.rotation.coeffs() == p0.rotation.coeffs());

  // Times must increase: a repeated, earlier or NaN time is refused and changes nothing.
  CHECK_FALSE(interp.push(10.0, p1));
  CHECK_FALSE(interp.push(9.0, p1));
  CHECK_FALSE(interp.push(std::nan(""), p1));
  CHECK(interp.count() == 1);

  REQUIRE(interp.push(12.0, p1));
  CHECK(interp.at(12.0).pose.rotation.coeffs() == p1.rotation.coeffs());
  CHECK(interp.at(10.0).pose.rotation.coeffs() == p0.rotation.coeffs());
  CHECK(interp.at(9.99).where == Where::before);
  CHECK(interp.at(12.01).where == Where::after);
  CHECK(interp.at(std::nan("")).where == Where::after);
  const StreamingInterpolator::Result mid = interp.at(11.0);
  REQUIRE(mid.where == Where::inside);
  CHECK(angle_between(mid.pose.rotation, p0.rotation) ==
        Approx(angle_between(p0.rotation, p1.rotation) / 2).epsilon(1e-14));
  CHECK((mid.pose.translation - Vec3(1.5, 1.5, 1.5)).norm() <= 1e-15);
}

TEST_CASE("streaming interpolator takes the short arc across a sign flip", "[interpolate]") {
  // The second sample is the negated quaternion of a rotation 0.2 rad from the first: the
  // interpolated rotation must stay within 0.2 rad of both, not swing round the long way.
  const Quat q0 = quat_from_rotvec(Vec3(0.0, 0.0, 1.0));
  const Quat q1 = q0 * quat_from_rotvec(Vec3(0.2, 0.0, 0.0));
  StreamingInterpolator interp;
  REQUIRE(interp.push(0.0, Pose{q0, Vec3::Zero()}));
  REQUIRE(interp.push(1.0, Pose{Quat(-q1.w(), -q1.x(), -q1.y(), -q1.z()), Vec3::Zero()}));
  for (double t : {0.1, 0.5, 0.9}) {
    const Quat q = interp.at(t).pose.rotation;
    CHECK(angle_between(q0, q) == Approx(0.2 * t).epsilon(1e-13));
    CHECK(angle_between(q, q1) == Approx(0.2 * (1 - t)).epsilon(1e-13));
  }
}
