#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/quaternion.hpp"
#include "core/rotvec.hpp"
#include "core/slerp.hpp"
#include "support/constants.hpp"
#include "support/quaternions.hpp"
#include "support/random.hpp"
#include "support/reference.hpp"

namespace {

using namespace rotkit;
using namespace rotkit::testing;

using rotkit::testing::kPi;

/// Pairs (q0, q1) whose relative rotation angles cover (0, pi), with q1 in either hemisphere.
std::vector<std::pair<Quat, Quat>> fixture_pairs() {
  Random rng(12345);
  std::vector<std::pair<Quat, Quat>> pairs;
  const double angles[] = {1e-12, 1e-8, 1e-4, 0.1, 1.0, 2.0, 3.0, kPi - 1e-6};
  for (double angle : angles) {
    for (int k = 0; k < 4; ++k) {
      const Quat q0 = rng.quat();
      Quat q1 = q0 * quat_from_rotvec(angle * rng.unit_vector());
      if (k % 2 == 1) q1 = neg(q1);
      pairs.emplace_back(q0, q1);
    }
  }
  Random rng2(777);
  for (int k = 0; k < 20; ++k)
    pairs.emplace_back(rng2.quat(), rng2.quat());
  return pairs;
}

/// Body angular velocity (rad per unit of the parameter) of the curve f at s, one-sided from the
/// right (side = +1) or the left (side = -1), by a second-order finite difference of Log.
template <class F>
Vec3 one_sided_rate(const F& f, double s, double side, double step) {
  const Quat q = f(s);
  const Vec3 r1 = rotvec_from_quat(q.conjugate() * f(s + side * step));
  const Vec3 r2 = rotvec_from_quat(q.conjugate() * f(s + 2.0 * side * step));
  return side * (4.0 * r1 - r2) / (2.0 * step);
}

template <class F>
Vec3 one_sided_velocity(const F& f, double s, double side, double step) {
  const Vec3 p0 = f(s);
  const Vec3 p1 = f(s + side * step);
  const Vec3 p2 = f(s + 2.0 * side * step);
  return side * (-3.0 * p0 + 4.0 * p1 - p2) / (2.0 * step);
}

}  // namespace

TEST_CASE("slerp is exact at the ends", "[slerp]") {
  for (const auto& [q0, q1] : fixture_pairs()) {
    CHECK(distance(slerp(q0, q1, 0.0), q0) <= 2e-16);
    CHECK(sign_free_distance(slerp(q0, q1, 1.0), q1) <= 6e-16);
    CHECK(distance(slerp(q0, q1, 0.0, true), q0) <= 2e-16);
    // The long way round goes through an angle near 2 pi: one ulp of 2 pi at the end.
    CHECK(sign_free_distance(slerp(q0, q1, 1.0, true), q1) <= 2e-15);
  }
}

TEST_CASE("slerp has unit norm and constant angular speed", "[slerp]") {
  for (const auto& [q0, q1] : fixture_pairs()) {
    const double theta = angle_between(q0, q1);
    const int steps = 10;
    for (int i = -steps; i < 2 * steps; ++i) {
      const double t0 = double(i) / steps;
      const double t1 = double(i + 1) / steps;
      const Quat a = slerp(q0, q1, t0);
      const Quat b = slerp(q0, q1, t1);
      CHECK(std::abs(a.norm() - 1.0) <= 4e-16);
      CHECK(angle_between(a, b) == Approx(theta / steps).margin(2e-15));
    }
  }
}

TEST_CASE("slerp takes the shorter arc for antipodal inputs", "[slerp]") {
  for (const auto& [q0, q1] : fixture_pairs()) {
    const double theta = angle_between(q0, q1);
    for (double t : {-0.5, 0.25, 0.5, 0.9, 1.5}) {
      CHECK(sign_free_distance(slerp(q0, neg(q1), t), slerp(q0, q1, t)) <= 1e-15);
      CHECK(sign_free_distance(slerp(neg(q0), q1, t), slerp(q0, q1, t)) <= 1e-15);
    }
    CHECK(angle_between(q0, slerp(q0, q1, 0.5)) == Approx(theta / 2).margin(2e-15));
  }
}

TEST_CASE("slerp of identical rotations is constant", "[slerp]") {
  Random rng(3);
  for (int k = 0; k < 20; ++k) {
    const Quat q = rng.quat();
    for (double t : {-3.0, 0.0, 0.3, 1.0, 7.0}) {
      CHECK(distance(slerp(q, q, t), q) <= 4e-16);
      CHECK(sign_free_distance(slerp(q, neg(q), t), q) <= 4e-16);
    }
  }
}

TEST_CASE("slerp keeps relative precision for rotations 1e-10 rad apart", "[slerp]") {
  Random rng(4);
  for (int k = 0; k < 20; ++k) {
    const Vec3 delta = 1e-10 * rng.unit_vector();
    // From the identity, the relative rotation is exact and the angle keeps ~1e-16 relative
    // precision (acos of a dot product would return 0 here, and sin(theta) division NaN).
    const Quat q1 = quat_from_rotvec(delta);
    for (double t : {0.1, 0.5, 0.75, 2.0}) {
      const Vec3 r = rotvec_from_quat(slerp(Quat::Identity(), q1, t));
      CHECK((r - t * delta).norm() <= 1e-15 * t * delta.norm());
    }
    // From a generic rotation, the inputs themselves carry 1e-16 absolute error: the result is
    // on the arc to that absolute level, i.e. 1e-6 relative to the 1e-10 step.
    const Quat q0 = rng.quat();
    const Quat q0_q1 = q0 * q1;
    for (double t : {0.1, 0.5, 0.75, 2.0}) {
      const Quat expected = q0 * quat_from_rotvec(t * delta);
      const Quat got = slerp(q0, q0_q1, t);
      CHECK(distance(got, expected) <= 5e-16);
      CHECK(angle_between(q0, got) == Approx(t * 1e-10).margin(1e-15));
    }
  }
}

TEST_CASE("slerp extrapolates along the same great circle", "[slerp]") {
  Random rng(5);
  for (int k = 0; k < 20; ++k) {
    const Quat q0 = rng.quat();
    const Vec3 r = 1.2 * rng.unit_vector();  // 2 * 1.2 < pi: the doubled angle is unambiguous
    const Quat q1 = q0 * quat_from_rotvec(r);
    const Quat q2 = slerp(q0, q1, 2.0);
    CHECK(angle_between(q0, q2) == Approx(2.4).margin(1e-15));
    CHECK(sign_free_distance(q2, q0 * quat_from_rotvec(2.0 * r)) <= 1e-15);
    CHECK(sign_free_distance(slerp(q0, q1, -1.0), q0 * quat_from_rotvec(-r)) <= 1e-15);
    // Beyond t = 1 the path continues from q1 in the same direction.
    CHECK(sign_free_distance(slerp(q0, q1, 1.5), slerp(q1, q2, 0.5)) <= 1e-15);
  }
}

TEST_CASE("slerp long_path goes the other way round", "[slerp]") {
  Random rng(6);
  for (double theta : {0.3, 1.0, 2.5}) {
    const Quat q0 = rng.quat();
    const Vec3 axis = rng.unit_vector();
    const Quat q1 = q0 * quat_from_rotvec(theta * axis);
    const double long_angle = 2.0 * kPi - theta;
    for (double t : {0.1, 0.25, 0.4}) {
      // Rotation by t (2 pi - theta) about -axis.
      const Quat expected = q0 * quat_from_rotvec(-t * long_angle * axis);
      CHECK(sign_free_distance(slerp(q0, q1, t, true), expected) <= 2e-15);
      CHECK(sign_free_distance(slerp(q0, neg(q1), t, true), expected) <= 2e-15);
    }
    // Constant speed along the long arc.
    for (int i = 0; i < 10; ++i) {
      const Quat a = slerp(q0, q1, i / 10.0, true);
      const Quat b = slerp(q0, q1, (i + 1) / 10.0, true);
      CHECK(angle_between(a, b) == Approx(long_angle / 10).margin(2e-15));
    }
  }
  // Identical rotations: a full turn (about x).
  const Quat q = rng.quat();
  CHECK(angle_between(q, slerp(q, q, 0.5, true)) == Approx(kPi).margin(1e-15));
  CHECK(sign_free_distance(slerp(q, q, 1.0, true), q) <= 1e-15);
}

TEST_CASE("slerp through a half turn", "[slerp]") {
  Random rng(7);
  for (int k = 0; k < 10; ++k) {
    const Quat q0 = rng.quat();
    const Quat q1 = q0 * quat_from_rotvec(kPi * rng.unit_vector());
    CHECK(sign_free_distance(slerp(q0, q1, 1.0), q1) <= 6e-16);
    CHECK(angle_between(q0, slerp(q0, q1, 0.5)) == Approx(kPi / 2).margin(2e-15));
    CHECK(angle_between(q1, slerp(q0, q1, 0.5)) == Approx(kPi / 2).margin(2e-15));
  }
}

TEST_CASE("interpolate poses: slerp rotation, linear translation", "[slerp]") {
  Random rng(8);
  const Pose a{rng.quat(), Vec3(1.0, -2.0, 0.1)};
  const Pose b{rng.quat(), Vec3(0.3, 5.0, -7.7)};
  CHECK(rotkit::interpolate(a, b, 0.0).translation == a.translation);
  CHECK(rotkit::interpolate(a, b, 1.0).translation == b.translation);
  const Pose m = rotkit::interpolate(a, b, 0.25);
  CHECK((m.translation - (0.75 * a.translation + 0.25 * b.translation)).norm() <= 1e-15);
  CHECK(distance(m.rotation, slerp(a.rotation, b.rotation, 0.25)) == 0.0);
}

TEST_CASE("squad of one segment is slerp when the controls are the ends", "[slerp]") {
  Random rng(9);
  const Quat q0 = rng.quat();
  const Quat q1 = q0 * quat_from_rotvec(1.3 * rng.unit_vector());
  for (double u : {0.0, 0.2, 0.5, 1.0}) {
    CHECK(sign_free_distance(rotkit::squad(q0, q1, q0, q1, u), slerp(q0, q1, u)) <= 1e-15);
  }
}

// ---------------------------------------------------------------------------------------------
// Keyframes

namespace {

std::vector<Keyframe> random_keyframes(Random& rng, const std::vector<double>& times,
                                       double step_angle) {
  std::vector<Keyframe> keys;
  Quat q = rng.quat();
  Vec3 p = rng.in_cube(1.0);
  for (std::size_t i = 0; i < times.size(); ++i) {
    // Alternate the stored sign, so sign alignment is exercised.
    keys.push_back(Keyframe{times[i], Pose{i % 2 ? neg(q) : q, p}});
    q = q * quat_from_rotvec(step_angle * rng.unit_vector());
    p += rng.in_cube(1.0);
  }
  return keys;
}

KeyframeInterpolator make(std::vector<Keyframe> keys, InterpolationMethod method,
                          Extrapolation extrapolation = Extrapolation::none) {
  std::optional<KeyframeInterpolator> k =
      KeyframeInterpolator::create(std::move(keys), method, extrapolation);
  REQUIRE(k.has_value());
  return *k;
}

}  // namespace

TEST_CASE("keyframes are validated", "[slerp]") {
  using K = KeyframeInterpolator;
  const Pose p;
  CHECK(K::find_invalid_keyframe({}) == 0u);
  CHECK(K::find_invalid_keyframe({{0.0, p}}) == std::nullopt);
  CHECK(K::find_invalid_keyframe({{0.0, p}, {1.0, p}, {1.0, p}}) == 2u);
  CHECK(K::find_invalid_keyframe({{0.0, p}, {2.0, p}, {1.0, p}}) == 2u);
  CHECK(K::find_invalid_keyframe({{std::nan(""), p}}) == 0u);
  CHECK(K::find_invalid_keyframe({{0.0, p}, {INFINITY, p}}) == 1u);
  CHECK(K::find_invalid_keyframe({{0.0, p}, {1.0, Pose{Quat(0, 0, 0, 0), Vec3::Zero()}}}) == 1u);
  CHECK(K::find_invalid_keyframe({{0.0, Pose{Quat::Identity(), Vec3(NAN, 0, 0)}}}) == 0u);
  CHECK_FALSE(K::create({}).has_value());
  CHECK_FALSE(K::create({{0.0, p}, {0.0, p}}).has_value());
}

TEST_CASE("keyframe interpolation returns the keyframes at their times", "[slerp]") {
  Random rng(10);
  const std::vector<double> times = {-1.0, 0.0, 0.1, 0.7, 2.0, 2.5, 10.0};
  const std::vector<Keyframe> keys = random_keyframes(rng, times, 1.0);
  for (auto method : {InterpolationMethod::slerp, InterpolationMethod::squad}) {
    const KeyframeInterpolator k = make(keys, method);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const std::optional<Pose> p = k.at(times[i]);
      REQUIRE(p.has_value());
      const Quat q = keys[i].pose.rotation;
      CHECK(std::min(distance(p->rotation, q), distance(p->rotation, neg(q))) <= 4e-16);
      CHECK(distance(p->rotation, k.keyframes()[i].pose.rotation) == 0.0);
      CHECK(p->translation == keys[i].pose.translation);
    }
  }
}

TEST_CASE("piecewise slerp between keyframes", "[slerp]") {
  Random rng(11);
  const std::vector<double> times = {0.0, 0.5, 2.0, 2.1};
  const std::vector<Keyframe> keys = random_keyframes(rng, times, 2.0);
  const KeyframeInterpolator k = make(keys, InterpolationMethod::slerp);
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    for (double u : {0.1, 0.5, 0.9}) {
      const double t = times[i] + u * (times[i + 1] - times[i]);
      const Pose expected =
          rotkit::interpolate(k.keyframes()[i].pose, k.keyframes()[i + 1].pose, u);
      const std::optional<Pose> p = k.at(t);
      REQUIRE(p.has_value());
      // u = (t - t_i) / h_i carries the rounding of t: ~1e-15 of the 2 rad steps.
      CHECK(sign_free_distance(p->rotation, expected.rotation) <= 1e-14);
      CHECK((p->translation - expected.translation).norm() <= 1e-14);
    }
  }
}

TEST_CASE("keyframe queries out of range: none or hold", "[slerp]") {
  Random rng(12);
  const std::vector<Keyframe> keys = random_keyframes(rng, {1.0, 2.0, 3.0}, 0.5);
  for (auto method : {InterpolationMethod::slerp, InterpolationMethod::squad}) {
    const KeyframeInterpolator none = make(keys, method, Extrapolation::none);
    CHECK_FALSE(none.at(0.999).has_value());
    CHECK_FALSE(none.at(3.001).has_value());
    CHECK_FALSE(none.at(std::nan("")).has_value());
    CHECK(none.at(1.0).has_value());
    CHECK(none.at(3.0).has_value());
    const KeyframeInterpolator hold = make(keys, method, Extrapolation::hold);
    CHECK(sign_free_distance(hold.at(-5.0)->rotation, keys.front().pose.rotation) <= 4e-16);
    CHECK(hold.at(-5.0)->translation == keys.front().pose.translation);
    CHECK(sign_free_distance(hold.at(9.0)->rotation, keys.back().pose.rotation) <= 4e-16);
    CHECK(hold.at(9.0)->translation == keys.back().pose.translation);
    CHECK_FALSE(hold.at(std::nan("")).has_value());
  }
  // A single keyframe is defined at its time only, or everywhere with hold.
  const KeyframeInterpolator single = make({keys[0]}, InterpolationMethod::squad);
  CHECK(single.at(1.0).has_value());
  CHECK_FALSE(single.at(1.5).has_value());
  const KeyframeInterpolator single_hold =
      make({keys[0]}, InterpolationMethod::slerp, Extrapolation::hold);
  CHECK(single_hold.at(1.5)->translation == keys[0].pose.translation);
}

TEST_CASE("keyframe cursor gives the same poses as binary search", "[slerp]") {
  Random rng(13);
  std::vector<double> times;
  double t = 0.0;
  for (int i = 0; i < 200; ++i) {
    times.push_back(t);
    t += rng.uniform(0.01, 1.0);
  }
  const std::vector<Keyframe> keys = random_keyframes(rng, times, 0.7);
  for (auto method : {InterpolationMethod::slerp, InterpolationMethod::squad}) {
    const KeyframeInterpolator k = make(keys, method, Extrapolation::hold);
    std::vector<double> queries;
    for (double q = -1.0; q < t + 1.0; q += 0.013)
      queries.push_back(q);
    for (double key_time : times)
      queries.push_back(key_time);
    std::sort(queries.begin(), queries.end());
    std::vector<double> shuffled = queries;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    std::vector<double> reversed(queries.rbegin(), queries.rend());
    for (const auto* list : {&queries, &shuffled, &reversed}) {
      KeyframeInterpolator::Cursor cursor;
      for (double q : *list) {
        const std::optional<Pose> a = k.at(q, cursor);
        const std::optional<Pose> b = k.at(q);
        REQUIRE(a.has_value());
        REQUIRE(b.has_value());
        CHECK(a->rotation.coeffs() == b->rotation.coeffs());  // bit for bit (the arc reused)
        CHECK(a->translation == b->translation);
        if (method == InterpolationMethod::slerp && q > keys.front().time_s &&
            q < keys.back().time_s) {
          // The cursor's arc gives exactly interpolate() of the segment.
          const std::size_t i = cursor.segment;
          if (q == keys[i].time_s) continue;  // a keyframe's time gives the keyframe itself
          const double u = (q - keys[i].time_s) / (keys[i + 1].time_s - keys[i].time_s);
          const Pose direct = interpolate(k.keyframes()[i].pose, k.keyframes()[i + 1].pose, u);
          CHECK(a->rotation.coeffs() == direct.rotation.coeffs());
        }
      }
    }
    // A stale cursor beyond the end is harmless.
    KeyframeInterpolator::Cursor cursor;
    cursor.segment = 100000;
    CHECK(k.at(1.0, cursor)->rotation.coeffs() == k.at(1.0)->rotation.coeffs());
  }
}

TEST_CASE("keyframe interpolation output is sign-continuous", "[slerp]") {
  Random rng(14);
  const std::vector<double> times = {0.0, 1.0, 2.0, 3.0, 4.0};
  for (auto method : {InterpolationMethod::slerp, InterpolationMethod::squad}) {
    const KeyframeInterpolator k = make(random_keyframes(rng, times, 1.5), method);
    Quat previous = k.at(0.0)->rotation;
    for (double t = 0.01; t <= 4.0; t += 0.01) {
      const Quat q = k.at(t)->rotation;
      CHECK(previous.coeffs().dot(q.coeffs()) > 0.9);
      previous = q;
    }
  }
}

TEST_CASE("squad is C1 through interior keyframes", "[slerp]") {
  Random rng(15);
  const std::vector<double> uniform = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
  const std::vector<double> uneven = {0.0, 0.3, 1.5, 1.7, 3.9, 4.0};
  const std::vector<double> extreme = {0.0, 0.001, 5.0, 5.001, 20.0};
  for (const auto* times : {&uniform, &uneven, &extreme}) {
    for (int trial = 0; trial < 6; ++trial) {
      // Steps up to 3 rad: the control offsets get large, C1 must still hold.
      const std::vector<Keyframe> keys = random_keyframes(rng, *times, 0.5 * (trial + 1));
      const KeyframeInterpolator k = make(keys, InterpolationMethod::squad);
      const KeyframeInterpolator piecewise = make(keys, InterpolationMethod::slerp);
      auto rot = [&](double t) { return k.at(t)->rotation; };
      auto pos = [&](double t) { return k.at(t)->translation; };
      auto rot_piecewise = [&](double t) { return piecewise.at(t)->rotation; };
      const std::vector<Keyframe>& aligned = k.keyframes();
      for (std::size_t i = 1; i + 1 < times->size(); ++i) {
        const double ti = (*times)[i];
        const double h_prev = ti - (*times)[i - 1];
        const double h_next = (*times)[i + 1] - ti;
        // Rates of the neighbouring segments: the scale of the derivatives. The finite
        // difference step is small against both segments, so its O(step^2) error is ~1e-9 of
        // that scale.
        const Quat& q = aligned[i].pose.rotation;
        const double rate_scale = std::max(angle_between(q, aligned[i - 1].pose.rotation) / h_prev,
                                           angle_between(q, aligned[i + 1].pose.rotation) / h_next);
        const Vec3& p = aligned[i].pose.translation;
        const double speed_scale = std::max((p - aligned[i - 1].pose.translation).norm() / h_prev,
                                            (p - aligned[i + 1].pose.translation).norm() / h_next);
        const double step = 1e-5 * std::min(h_prev, h_next);
        const Vec3 w_left = one_sided_rate(rot, ti, -1.0, step);
        const Vec3 w_right = one_sided_rate(rot, ti, +1.0, step);
        CHECK((w_left - w_right).norm() <= 1e-6 * rate_scale);
        const Vec3 v_left = one_sided_velocity(pos, ti, -1.0, step);
        const Vec3 v_right = one_sided_velocity(pos, ti, +1.0, step);
        CHECK((v_left - v_right).norm() <= 1e-6 * speed_scale);
        // The test discriminates: piecewise slerp has a kink there.
        const Vec3 p_left = one_sided_rate(rot_piecewise, ti, -1.0, step);
        const Vec3 p_right = one_sided_rate(rot_piecewise, ti, +1.0, step);
        CHECK((p_left - p_right).norm() > 1e-2 * rate_scale);
      }
    }
  }
}

TEST_CASE("squad with uniform spacing uses Shoemake's control points", "[slerp]") {
  // For uniform spacing, the curve is squad(q_i, q_{i+1}, s_i, s_{i+1}, u) with
  // s_i = q_i Exp(-(Log(q_i^-1 q_{i+1}) + Log(q_i^-1 q_{i-1})) / 4), s_0 = q_0, s_n = q_n.
  Random rng(16);
  const std::vector<double> times = {0.0, 0.5, 1.0, 1.5, 2.0};
  const std::vector<Keyframe> raw = random_keyframes(rng, times, 1.0);
  const KeyframeInterpolator k = make(raw, InterpolationMethod::squad);
  const std::vector<Keyframe>& keys = k.keyframes();  // sign-aligned
  std::vector<Quat> s(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const Quat& q = keys[i].pose.rotation;
    s[i] = q;
    if (i == 0 || i + 1 == keys.size()) continue;
    const Vec3 next = rotvec_from_quat(q.conjugate() * keys[i + 1].pose.rotation);
    const Vec3 prev = rotvec_from_quat(q.conjugate() * keys[i - 1].pose.rotation);
    s[i] = q * quat_from_rotvec(-0.25 * (next + prev));
  }
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    CHECK(keys[i].pose.rotation.coeffs().dot(keys[i + 1].pose.rotation.coeffs()) >= 0.0);
    for (double u : {0.2, 0.5, 0.8}) {
      const Quat expected =
          rotkit::squad(keys[i].pose.rotation, keys[i + 1].pose.rotation, s[i], s[i + 1], u);
      CHECK(sign_free_distance(k.at(times[i] + 0.5 * u)->rotation, expected) <= 1e-14);
    }
  }
}

TEST_CASE("squad at constant angular velocity is slerp", "[slerp]") {
  // Keyframes on one great circle with angles proportional to the times: the angular velocity
  // is constant, the control points coincide with the keyframes and squad reduces to
  // piecewise slerp, also for uneven spacing (the standard uniform-spacing control points
  // would not). With angles not proportional to the times, the curve stays on the circle but
  // the speed is smoothed, so it differs from piecewise slerp.
  Random rng(17);
  const Quat q0 = rng.quat();
  const Vec3 axis = rng.unit_vector();
  const double omega_rad_s = 0.9;
  for (const std::vector<double>& times :
       {std::vector<double>{0.0, 1.0, 2.0, 3.0}, std::vector<double>{0.0, 0.2, 1.5, 1.9, 3.0}}) {
    std::vector<Keyframe> keys;
    for (double t : times) {
      keys.push_back(
          Keyframe{t, Pose{q0 * quat_from_rotvec(omega_rad_s * t * axis), Vec3::Zero()}});
      keys.back().pose.translation = Vec3(t, 2 * t, -t);
    }
    const KeyframeInterpolator k = make(keys, InterpolationMethod::squad);
    for (double t = 0.0; t <= times.back(); t += 0.05) {
      const Quat expected = q0 * quat_from_rotvec(omega_rad_s * t * axis);
      CHECK(sign_free_distance(k.at(t)->rotation, expected) <= 1e-14);
      CHECK((k.at(t)->translation - Vec3(t, 2 * t, -t)).norm() <= 1e-13);
    }
  }
  // Same circle, uneven angles at uniform times.
  const std::vector<double> angles = {0.0, 0.1, 1.0, 1.2};
  std::vector<Keyframe> keys;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    keys.push_back(
        Keyframe{double(i), Pose{q0 * quat_from_rotvec(angles[i] * axis), Vec3::Zero()}});
  }
  const KeyframeInterpolator k = make(keys, InterpolationMethod::squad);
  const KeyframeInterpolator piecewise = make(keys, InterpolationMethod::slerp);
  double max_difference = 0.0;
  for (double t = 0.0; t <= 3.0; t += 0.05) {
    const Vec3 r = rotvec_from_quat(q0.conjugate() * k.at(t)->rotation);
    CHECK(r.cross(axis).norm() <= 1e-15);  // on the great circle
    max_difference =
        std::max(max_difference, angle_between(k.at(t)->rotation, piecewise.at(t)->rotation));
  }
  CHECK(max_difference > 1e-2);
}

TEST_CASE("squad through two keyframes is slerp", "[slerp]") {
  Random rng(18);
  const std::vector<Keyframe> keys = random_keyframes(rng, {1.0, 3.0}, 2.0);
  const KeyframeInterpolator squad = make(keys, InterpolationMethod::squad);
  const KeyframeInterpolator piecewise = make(keys, InterpolationMethod::slerp);
  for (double t = 1.0; t <= 3.0; t += 0.1) {
    CHECK(sign_free_distance(squad.at(t)->rotation, piecewise.at(t)->rotation) <= 1e-15);
    CHECK((squad.at(t)->translation - piecewise.at(t)->translation).norm() <= 1e-14);
  }
}

// ---------------------------------------------------------------------------------------------
// scipy 1.10 reference vectors (tests/reference/operations.json, key "slerp"): Slerp over 2 to 6
// keyframes, including two keys 1e-10 rad apart, keys given with either sign and 179 degrees.

TEST_CASE("slerp matches scipy's Slerp", "[slerp]") {
  for (const nlohmann::json& c : operation_cases("slerp", 9)) {
    INFO(c.at("name").get<std::string>());
    std::vector<Keyframe> keys;
    const nlohmann::json& times = c.at("times");
    for (std::size_t i = 0; i < times.size(); ++i) {
      keys.push_back(Keyframe{times[i].get<double>(),
                              Pose{quat_wxyz(c.at("key_quats_wxyz")[i]), Vec3::Zero()}});
    }
    const KeyframeInterpolator k = make(keys, InterpolationMethod::slerp);
    const nlohmann::json& queries = c.at("query_times");
    for (std::size_t j = 0; j < queries.size(); ++j) {
      const double t = queries[j].get<double>();
      INFO("t = " << t);
      const Quat expected = quat_wxyz(c.at("results_wxyz")[j]);
      const std::optional<Pose> p = k.at(t);
      REQUIRE(p.has_value());
      CHECK(distance(rotkit::canonical(p->rotation), expected) <= 1e-15);
      CHECK(angle_between(p->rotation, expected) <= 2e-15);
      if (keys.size() == 2) {
        const double u = (t - keys[0].time_s) / (keys[1].time_s - keys[0].time_s);
        const Quat direct = slerp(keys[0].pose.rotation, keys[1].pose.rotation, u);
        CHECK(distance(rotkit::canonical(direct), expected) <= 1e-15);
      }
    }
  }
}

TEST_CASE("SlerpArc::at is slerp bit for bit", "[slerp]") {
  Random rng(29);
  for (int i = 0; i < 300; ++i) {
    const Quat q0 = rng.quat();
    // Random pairs, close pairs (1e-9 rad), antipodal and opposite-hemisphere pairs.
    Quat q1 = rng.quat();
    if (i % 4 == 1) q1 = q0 * quat_from_rotvec(Vec3(1e-9, -2e-9, 0.5e-9));
    if (i % 4 == 2) q1 = Quat(-q0.w(), -q0.x(), -q0.y(), -q0.z());
    if (i % 4 == 3) q1 = Quat(-q1.w(), -q1.x(), -q1.y(), -q1.z());
    for (bool long_path : {false, true}) {
      const SlerpArc arc(q0, q1, long_path);
      for (double t : {0.0, 1e-12, 0.25, 0.5, 0.9999, 1.0, 1.5, -0.5})
        CHECK(arc.at(t).coeffs() == slerp(q0, q1, t, long_path).coeffs());
    }
  }
  CHECK(SlerpArc().at(0.3).coeffs() == Quat::Identity().coeffs());
}
