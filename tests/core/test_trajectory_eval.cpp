// Trajectory evaluation's math: the nearest-time association against evo's brute-force search,
// Umeyama, origin and posyaw alignment recovering known motions and refusing degenerate point
// sets, the pose relations against their matrix definitions, and the RPE pair choices.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <span>
#include <tuple>
#include <utility>
#include <vector>

#include "core/alignment.hpp"
#include "core/association.hpp"
#include "core/kitti_drift.hpp"
#include "core/pose.hpp"
#include "core/pose_error.hpp"
#include "core/quaternion.hpp"
#include "core/relative_pairs.hpp"
#include "support/random.hpp"

using namespace rotkit;

namespace {

/// evo's rule for one time t: argmin over all of `longer` + shift (the first of equal
/// distances).
std::size_t argmin(const std::vector<double>& longer, double shift, double t) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < longer.size(); ++k)
    if (std::abs(longer[k] + shift - t) < std::abs(longer[best] + shift - t)) best = k;
  return best;
}

/// evo's matching_time_indices as written: for each time of the shorter sequence, argmin over
/// all of the longer one (the first of equal distances).
std::vector<AssociatedPair> brute_force(const std::vector<double>& ref,
                                        const std::vector<double>& est, double max_dt,
                                        double offset) {
  std::vector<AssociatedPair> pairs;
  const bool est_longer = est.size() > ref.size();
  const auto& shorter = est_longer ? ref : est;
  const auto& longer = est_longer ? est : ref;
  const double long_shift = est_longer ? offset : 0.0;
  for (std::size_t i = 0; i < shorter.size(); ++i) {
    const double t = shorter[i] + (est_longer ? 0.0 : offset);
    const std::size_t best = longer.empty() ? 0 : argmin(longer, long_shift, t);
    if (!longer.empty() && std::abs(longer[best] + long_shift - t) <= max_dt)
      pairs.push_back(est_longer ? AssociatedPair{i, best} : AssociatedPair{best, i});
  }
  return pairs;
}

/// Sorted times on a 1 ms grid (so that ties and repeats happen), with gaps.
std::vector<double> grid_times(testing::Random& rng, int n) {
  std::vector<double> t;
  int k = 0;
  for (int i = 0; i < n; ++i) {
    k += rng.integer(0, 3) == 0 ? rng.integer(10, 40) : rng.integer(0, 6);
    t.push_back(k * 0.001);
  }
  return t;
}

void check_same_pairs(const std::vector<AssociatedPair>& got,
                      const std::vector<AssociatedPair>& expected) {
  REQUIRE(got.size() == expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    CHECK(got[k].ref == expected[k].ref);
    CHECK(got[k].est == expected[k].est);
  }
}

/// The first row after `k` with another time (or the size).
std::size_t next_distinct(const std::vector<double>& t, std::size_t k) {
  std::size_t j = k + 1;
  while (j < t.size() && t[j] == t[k])
    ++j;
  return j;
}

/// Two random time sequences (grid_times: repeats and ties), an offset and a max_dt (0 in a
/// fifth of the trials).
struct RandomTimes {
  std::vector<double> ref, est;
  double max_dt = 0.0, offset = 0.0;
};
RandomTimes random_times(testing::Random& rng, int trial) {
  RandomTimes r;
  r.ref = grid_times(rng, rng.integer(0, 30));
  r.est = grid_times(rng, rng.integer(0, 30));
  r.max_dt = trial % 5 == 0 ? 0.0 : 0.001 * rng.integer(0, 8);
  r.offset = 0.001 * rng.integer(-6, 6);
  return r;
}

std::vector<Vec3> random_points(testing::Random& rng, int n) {
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i)
    p.push_back(rng.in_cube(5.0));
  return p;
}

Mat4 matrix_of(const Pose& p) {
  Mat4 m = Mat4::Identity();
  m.topLeftCorner<3, 3>() = p.rotation.toRotationMatrix();
  m.topRightCorner<3, 1>() = p.translation;
  return m;
}

}  // namespace

TEST_CASE("association: the merge finds evo's argmin pairs, ties to the earlier row",
          "[association]") {
  testing::Random rng(15);
  for (int trial = 0; trial < 300; ++trial) {
    const std::vector<double> ref = grid_times(rng, rng.integer(0, 40));
    const std::vector<double> est = grid_times(rng, rng.integer(0, 40));
    const double max_dt = 0.001 * rng.integer(0, 8);
    const double offset = 0.001 * rng.integer(-5, 5);
    check_same_pairs(associate_nearest(ref, est, max_dt, offset),
                     brute_force(ref, est, max_dt, offset));
  }
}

TEST_CASE("association: associate_unique is associate.py's greedy choice over all pairs",
          "[association]") {
  testing::Random rng(21);
  for (int trial = 0; trial < 80; ++trial) {
    // Times on a 1 ms grid, and on a grid of 0.25 (exact: equal differences on both sides of a
    // REF time, and of repeated times); crossing pairs.
    const double grid = trial < 40 ? 0.001 : 0.25;
    std::vector<double> ref_s, est_s;
    double t = 0.0;
    for (int k = 0; k < 60; ++k)
      ref_s.push_back(t += grid * static_cast<double>(rng.integer(0, 11)));
    t = 0.0;
    for (int k = 0; k < 50; ++k)
      est_s.push_back(t += grid * static_cast<double>(rng.integer(0, 14)));
    const double max_dt = grid * static_cast<double>(rng.integer(1, 8));
    const double offset = trial % 3 == 0 ? 0.002 : 0.0;
    // associate.py: every pair within max_dt sorted by (difference, REF row, EST row), taken
    // when both rows are free; then in REF's order.
    std::vector<std::tuple<double, std::size_t, std::size_t>> all;
    for (std::size_t i = 0; i < ref_s.size(); ++i)
      for (std::size_t j = 0; j < est_s.size(); ++j) {
        const double d = std::abs(ref_s[i] - (est_s[j] + offset));
        if (d < max_dt) all.emplace_back(d, i, j);
      }
    std::sort(all.begin(), all.end());
    std::vector<bool> ref_used(ref_s.size()), est_used(est_s.size());
    std::vector<std::pair<std::size_t, std::size_t>> expected;
    for (const auto& [d, i, j] : all)
      if (!ref_used[i] && !est_used[j]) {
        ref_used[i] = est_used[j] = true;
        expected.emplace_back(i, j);
      }
    std::sort(expected.begin(), expected.end());
    const std::vector<AssociatedPair> got = associate_unique(ref_s, est_s, max_dt, offset);
    REQUIRE(got.size() == expected.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      CHECK(got[k].ref == expected[k].first);
      CHECK(got[k].est == expected[k].second);
    }
  }
  CHECK(associate_unique({}, std::vector<double>{1.0}, 0.1).empty());
  // Strictly within: a difference of exactly max_dt is no pair (evo's nearest takes it).
  CHECK(associate_unique(std::vector<double>{0.0}, std::vector<double>{0.5}, 0.5).empty());
}

TEST_CASE("association: a tie goes to the earlier row, a repeated time to its first row",
          "[association]") {
  // EST (shorter) at 0.5 is 0.5 from REF's 0 and 1: the earlier, REF row 0.
  const std::vector<double> ref = {0.0, 1.0, 1.0, 2.0};
  const std::vector<AssociatedPair> p = associate_nearest(ref, std::vector<double>{0.5, 2.0}, 1.0);
  REQUIRE(p.size() == 2);
  CHECK((p[0].ref == 0 && p[0].est == 0));
  CHECK((p[1].ref == 3 && p[1].est == 1));  // past the repeated 1.0, onto the exact 2.0
  // Equal lengths: EST's times are matched (EST is the shorter or equal one), within max_dt.
  const std::vector<AssociatedPair> q =
      associate_nearest(std::vector<double>{0.0, 1.0}, std::vector<double>{0.004, 3.0}, 0.01);
  REQUIRE(q.size() == 1);
  CHECK((q[0].ref == 0 && q[0].est == 0));
  CHECK(associate_nearest(std::vector<double>{0.0}, std::vector<double>{0.02}, 0.01).empty());
  CHECK(
      associate_nearest(std::vector<double>{0.0}, std::vector<double>{0.02}, 0.01, -0.015).size() ==
      1);
}

TEST_CASE("alignment: Umeyama recovers a known rigid motion and a similarity", "[alignment]") {
  testing::Random rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<Vec3> est = random_points(rng, 3 + trial);
    const Quat q = rng.quat();
    const Vec3 t = rng.in_cube(10.0);
    const double s = rng.uniform(0.2, 5.0);
    std::vector<Vec3> rigid, similar;
    for (const Vec3& p : est) {
      rigid.push_back(q * p + t);
      similar.push_back(s * (q * p) + t);
    }
    const auto se3 = umeyama_alignment(rigid, est, false);
    REQUIRE(se3);
    CHECK(angle_between(se3->rotation, q) < 1e-12);
    CHECK((se3->translation - t).norm() < 1e-12);
    CHECK(se3->scale == 1.0);
    const auto sim3 = umeyama_alignment(similar, est, true);
    REQUIRE(sim3);
    CHECK(angle_between(sim3->rotation, q) < 1e-12);
    CHECK((sim3->translation - t).norm() < 1e-11);
    CHECK(sim3->scale == Approx(s).epsilon(1e-13));
    for (std::size_t k = 0; k < est.size(); ++k)
      CHECK(
          (transform_point(apply_similarity(*sim3, Pose{Quat::Identity(), est[k]}), Vec3::Zero()) -
           similar[k])
              .norm() < 1e-11);
  }
}

TEST_CASE("alignment: a reflection in the SVD becomes the nearest rotation", "[alignment]") {
  // REF is EST mirrored in z: the best rotation is not the reflection; det must be +1.
  const std::vector<Vec3> est = {{1, 0, 0.1}, {0, 1, -0.2}, {-1, 0, 0.3}, {0, -1, 0.05}};
  std::vector<Vec3> ref;
  for (const Vec3& p : est)
    ref.push_back(Vec3(p.x(), p.y(), -p.z()));
  const auto s = umeyama_alignment(ref, est, false);
  REQUIRE(s);
  CHECK(s->rotation.toRotationMatrix().determinant() == Approx(1.0).epsilon(1e-14));
}

TEST_CASE("alignment: degenerate point sets are refused", "[alignment]") {
  const std::vector<Vec3> two = {{0, 0, 0}, {1, 0, 0}};
  CHECK(!umeyama_alignment(two, two, false));
  const std::vector<Vec3> line = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {-3, -3, -3}};
  CHECK(!umeyama_alignment(line, line, false));
  CHECK(!umeyama_alignment(line, line, true));
  const std::vector<Vec3> same = {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}};
  CHECK(!umeyama_alignment(same, same, false));
  CHECK(!posyaw_alignment(same, same));
  const std::vector<Vec3> vertical = {{1, 2, 0}, {1, 2, 1}, {1, 2, 5}};
  CHECK(!posyaw_alignment(vertical, vertical));
  const std::vector<Vec3> plane = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  CHECK(umeyama_alignment(plane, plane, false));
}

TEST_CASE("alignment: posyaw recovers a yaw and a translation, not roll or pitch", "[alignment]") {
  testing::Random rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const std::vector<Vec3> est = random_points(rng, 10);
    const double yaw = rng.uniform(-3.1, 3.1);
    const Quat rz(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
    const Vec3 t = rng.in_cube(3.0);
    std::vector<Vec3> ref;
    for (const Vec3& p : est)
      ref.push_back(rz * p + t);
    const auto s = posyaw_alignment(ref, est);
    REQUIRE(s);
    CHECK(angle_between(s->rotation, rz) < 1e-12);
    CHECK((s->translation - t).norm() < 1e-12);
    // The rotation is about z only even when the data holds a tilt.
    const Quat tilt = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX())) * rz;
    std::vector<Vec3> tilted;
    for (const Vec3& p : est)
      tilted.push_back(tilt * p);
    const auto z_only = posyaw_alignment(tilted, est);
    REQUIRE(z_only);
    CHECK(std::abs(z_only->rotation.x()) < 1e-15);
    CHECK(std::abs(z_only->rotation.y()) < 1e-15);
  }
}

TEST_CASE("alignment: undo_similarity returns the pose apply_similarity moved", "[alignment]") {
  testing::Random rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    const Similarity s{rng.quat(), rng.in_cube(5), rng.uniform(0.2, 3.0)};
    const Pose p{rng.quat(), rng.in_cube(4)};
    const Pose back = undo_similarity(s, apply_similarity(s, p));
    CHECK(angle_between(back.rotation, p.rotation) < 1e-15);
    CHECK((back.translation - p.translation).norm() < 1e-14);
  }
}

TEST_CASE("alignment: origin maps EST's first pose onto REF's", "[alignment]") {
  testing::Random rng(3);
  const Pose ref0{rng.quat(), rng.in_cube(4)};
  const Pose est0{rng.quat(), rng.in_cube(4)};
  const Pose moved = apply_similarity(origin_alignment(ref0, est0), est0);
  CHECK(angle_between(moved.rotation, ref0.rotation) < 1e-15);
  CHECK((moved.translation - ref0.translation).norm() < 1e-14);
}

TEST_CASE("alignment: posyaw on the first pose turns EST's orientation about z onto REF's",
          "[alignment]") {
  testing::Random rng(5);
  for (int trial = 0; trial < 30; ++trial) {
    const Pose est0{rng.quat(), rng.in_cube(4)};
    const double yaw = rng.uniform(-3.1, 3.1);
    const Quat rz(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
    // REF's first pose: EST's turned by the yaw and moved.
    const Pose ref0{(rz * est0.rotation).normalized(), rz * est0.translation + Vec3(1, -2, 3)};
    const std::optional<Similarity> s = posyaw_origin_alignment(ref0, est0);
    REQUIRE(s);
    CHECK(angle_between(s->rotation, rz) < 1e-12);
    CHECK((apply_similarity(*s, est0).translation - ref0.translation).norm() < 1e-13);
    CHECK(s->scale == 1.0);
    // With a tilt between them as well, the yaw is still about z alone, and the best one: no
    // other yaw brings EST's orientation nearer REF's.
    const Pose tilted{(Quat(Eigen::AngleAxisd(0.4, Vec3::UnitX())) * ref0.rotation).normalized(),
                      ref0.translation};
    const std::optional<Similarity> t = posyaw_origin_alignment(tilted, est0);
    REQUIRE(t);
    CHECK(std::abs(t->rotation.x()) < 1e-15);
    CHECK(std::abs(t->rotation.y()) < 1e-15);
    const double best = angle_between(t->rotation * est0.rotation, tilted.rotation);
    for (const double d : {-0.01, 0.01}) {
      const Quat other = Quat(Eigen::AngleAxisd(d, Vec3::UnitZ())) * t->rotation;
      CHECK(angle_between(other * est0.rotation, tilted.rotation) > best);
    }
  }
  // Upside down against each other (a half turn about a horizontal axis), every yaw is as good;
  // a quarter turn still has a best one.
  const Pose up{Quat::Identity(), Vec3::Zero()};
  for (const Vec3& axis : {Vec3(1, 0, 0), Vec3(0.6, 0.8, 0)})
    CHECK(!posyaw_origin_alignment(up, {Quat(Eigen::AngleAxisd(M_PI, axis)), Vec3::Zero()}));
  CHECK(posyaw_origin_alignment(up,
                                {Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX())), Vec3::Zero()}));
}

TEST_CASE("pose error: the relations are evo's matrix norms", "[pose_error]") {
  testing::Random rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const double scale = trial < 10 ? 1e-8 : 1.0;  // near-identity errors too
    const Quat q(Eigen::AngleAxisd(rng.uniform(0.0, 3.14) * scale, rng.unit_vector()));
    const Pose e{q, rng.in_cube(2.0)};
    const Mat4 m = matrix_of(e);
    const Mat3 r = m.topLeftCorner<3, 3>();
    CHECK(pose_error(e, PoseRelation::translation) == Approx(e.translation.norm()).epsilon(1e-15));
    CHECK(pose_error(e, PoseRelation::rotation) ==
          Approx((r - Mat3::Identity()).norm()).epsilon(trial < 10 ? 1e-7 : 1e-13));
    CHECK(pose_error(e, PoseRelation::full) ==
          Approx((m - Mat4::Identity()).norm()).epsilon(1e-13));
    CHECK(pose_error(e, PoseRelation::angle) ==
          Approx(Eigen::AngleAxisd(q).angle()).epsilon(1e-12));
    // The same for E and E^-1 (evo's APE uses EST^-1 REF, rotkit REF^-1 EST).
    for (PoseRelation rel : {PoseRelation::translation, PoseRelation::rotation, PoseRelation::full,
                             PoseRelation::angle})
      CHECK(pose_error(inverse(e), rel) == Approx(pose_error(e, rel)).epsilon(1e-14));
  }
  CHECK(pose_error(Pose{}, PoseRelation::full) == 0.0);
}

TEST_CASE("distance error: evo's point_distance and its ratio", "[pose_error]") {
  // REF moves 2 m, EST 2.5 m in another direction: 0.5 m, 25 % of REF's distance.
  const Vec3 ref_delta(2, 0, 0), est_delta(0, 1.5, -2);
  CHECK(distance_error(ref_delta, est_delta) == 0.5);
  CHECK(distance_error(est_delta, ref_delta) == 0.5);
  REQUIRE(distance_error_ratio(ref_delta, est_delta));
  CHECK(*distance_error_ratio(ref_delta, est_delta) == 25.0);
  // A turn with the same distance is no error; REF at rest has no ratio.
  CHECK(distance_error(Vec3(0, 3, 4), Vec3(5, 0, 0)) == 0.0);
  CHECK_FALSE(distance_error_ratio(Vec3::Zero(), est_delta));
  CHECK(distance_error(Vec3::Zero(), est_delta) == 2.5);
  // ape's dist: the distance of the positions (one delta, the other zero).
  CHECK(distance_error(Vec3(3, 4, 0), Vec3::Zero()) == 5.0);
}

TEST_CASE("rpe pairs by index: consecutive and all pairs, as evo", "[relative_pairs]") {
  const std::vector<PosePair> p = pairs_by_index(10, 3, false);
  REQUIRE(p.size() == 3);  // (0,3) (3,6) (6,9)
  CHECK((p[2].i == 6 && p[2].j == 9));
  CHECK(pairs_by_index(10, 3, true).size() == 7);  // (0,3) ... (6,9)
  CHECK(pairs_by_index(3, 3, false).empty());
}

TEST_CASE("rpe pairs by path: the first pair starts where the path first reaches delta",
          "[relative_pairs]") {
  std::vector<Vec3> line;
  for (int k = 0; k < 10; ++k)
    line.push_back(Vec3(0.5 * k, 0, 0));  // steps of 0.5 m
  // evo: the sum reaches 1 m at poses 2, 4, 6, 8: pairs (2,4) (4,6) (6,8), not from pose 0.
  const std::vector<PosePair> p = pairs_by_path(line, 1.0, 0.1, false);
  REQUIRE(p.size() == 3);
  CHECK((p[0].i == 2 && p[0].j == 4));
  CHECK((p[2].i == 6 && p[2].j == 8));
  // All pairs: every i with the j 1 m further, the last one has none within 10 %.
  const std::vector<PosePair> all = pairs_by_path(line, 1.0, 0.1, true);
  REQUIRE(all.size() == 8);
  CHECK((all[7].i == 7 && all[7].j == 9));
  CHECK(pairs_by_path(line, 1.2, 0.12, true).empty());  // 1.0 and 1.5 both miss by > 0.12
}

TEST_CASE("rpe pairs by angle: summed steps, and direct angles within the tolerance",
          "[relative_pairs]") {
  std::vector<Quat> r;
  for (int k = 0; k < 7; ++k)
    r.push_back(Quat(Eigen::AngleAxisd(0.1 * k, Vec3::UnitZ())));
  const std::vector<PosePair> p = pairs_by_angle(r, 0.2 - 1e-9, 0.0, false);
  REQUIRE(p.size() == 3);
  CHECK((p[0].i == 0 && p[0].j == 2));
  CHECK((p[2].i == 4 && p[2].j == 6));
  const std::vector<PosePair> all = pairs_by_angle(r, 0.3, 0.03, true);
  CHECK(all.size() == 4);  // (0,3) (1,4) (2,5) (3,6)
}

TEST_CASE("rpe pairs by time: compared exactly as decimals", "[relative_pairs]") {
  // 0.3 - 0.2 is 0.09999999999999998 in doubles; as decimals it is 0.1, at least 0.1.
  CHECK(at_least_later(Timestamp{0, 0.2}, Timestamp{0, 0.3}, Timestamp{0, 0.1}));
  CHECK(!at_least_later(Timestamp{0, 0.2}, Timestamp{0, 0.299999999}, Timestamp{0, 0.1}));
  CHECK(at_least_later(Timestamp{1305031102, 0.160407}, Timestamp{1305031103, 0.160407},
                       Timestamp{1, 0.0}));
  CHECK(!at_least_later(Timestamp{1305031102, 0.160407}, Timestamp{1305031103, 0.160406},
                        Timestamp{1, 0.0}));
  std::vector<Timestamp> t;
  for (int k = 0; k < 10; ++k)
    t.push_back(Timestamp{0, 0.1 * k});  // 0, 0.1, ..., 0.9 (0.1 * 3 is 0.30000000000000004)
  const std::vector<PosePair> p = pairs_by_time(t, Timestamp{0, 0.3}, false);
  REQUIRE(p.size() == 3);
  CHECK((p[0].i == 0 && p[0].j == 3));
  CHECK((p[2].i == 6 && p[2].j == 9));
  const std::vector<PosePair> all = pairs_by_time(t, Timestamp{0, 0.3}, true);
  REQUIRE(all.size() == 7);
  CHECK((all[6].i == 6 && all[6].j == 9));
}

TEST_CASE("association: interpolation segments, repeated times and the span's ends",
          "[association]") {
  const std::vector<double> est = {1.0, 2.0, 2.0, 4.0};
  const std::vector<double> ref = {0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 4.5};
  const std::vector<InterpolatedPair> p = associate_interpolated(ref, est);
  REQUIRE(p.size() == 5);  // 0.5 and 4.5 are outside [1, 4]
  CHECK((p[0].ref == 1 && p[0].est0 == 0 && p[0].fraction == 0.0));
  CHECK((p[1].ref == 2 && p[1].est0 == 0 && p[1].est1 == 1 && p[1].fraction == 0.5));
  CHECK((p[2].ref == 3 && p[2].est0 == 2 && p[2].fraction == 0.0));  // the last of the repeat
  CHECK((p[3].ref == 4 && p[3].est0 == 2 && p[3].est1 == 3 && p[3].fraction == 0.5));
  CHECK((p[4].ref == 5 && p[4].est0 == 3 && p[4].est1 == 3 && p[4].fraction == 0.0));
  const std::vector<InterpolatedPair> shifted = associate_interpolated(ref, est, -0.5);
  REQUIRE(shifted.size() == 5);  // EST spans [0.5, 3.5]
  CHECK((shifted[0].ref == 0 && shifted[0].fraction == 0.0));
  CHECK(associate_interpolated(ref, std::vector<double>{}).empty());
}

TEST_CASE("kitti drift: a straight drive seen 1 % too long, and with a yaw drift", "[kitti]") {
  // REF: 250 poses 1 m apart along x. A segment of length L from frame i ends at frame
  // i + L + 1, the first whose path from i exceeds L (the devkit's rule), and its error is
  // divided by the nominal L.
  std::vector<rotkit::Pose> ref(250), longer(250), yawing(250);
  const double yaw_per_frame = 1e-3;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    ref[k].translation = rotkit::Vec3(static_cast<double>(k), 0, 0);
    longer[k].translation = 1.01 * ref[k].translation;
    yawing[k].translation = ref[k].translation;
    yawing[k].rotation = rotkit::Quat(
        Eigen::AngleAxisd(yaw_per_frame * static_cast<double>(k), rotkit::Vec3::UnitZ()));
  }
  const std::vector<double> lengths = {100, 200};
  const std::vector<rotkit::DriftSegment> scaled = rotkit::kitti_segments(ref, longer, lengths);
  // First frames 0, 10, ..., 140 reach 100 m (i + 101 <= 249), 0, ..., 40 reach 200 m.
  REQUIRE(scaled.size() == 15 + 5);
  for (const rotkit::DriftSegment& s : scaled) {
    CHECK(s.last == s.first + static_cast<std::size_t>(s.length_m) + 1);
    CHECK(s.translation_per_m == Approx(0.01 * (s.length_m + 1) / s.length_m).epsilon(1e-12));
    CHECK(s.rotation_rad_per_m == 0.0);
  }
  CHECK(scaled[0].first == 0);
  CHECK(scaled[1].first == 0);
  CHECK(scaled[1].length_m == 200);
  const rotkit::DriftAverage avg = rotkit::average_drift(scaled);
  CHECK(avg.count == 20);
  const std::vector<rotkit::DriftSegment> turned = rotkit::kitti_segments(ref, yawing, lengths);
  REQUIRE(turned.size() == 20);
  for (const rotkit::DriftSegment& s : turned)
    CHECK(s.rotation_rad_per_m ==
          Approx(yaw_per_frame * (s.length_m + 1) / s.length_m).epsilon(1e-9));
  // A path shorter than every length: no segment.
  CHECK(rotkit::kitti_segments(std::span(ref).first(50), std::span(longer).first(50), lengths)
            .empty());
  CHECK(rotkit::average_drift({}).count == 0);
}

// The streaming matchers fed one time at a time, as `rotkit ape` feeds them while it reads: the
// same pairs as the batch functions and as evo's brute-force argmin / a direct interpolation
// search, and no more of the other sequence read than one row past the one they need.

TEST_CASE("NearestMatcher: evo's pairs one time at a time, reading one row past the nearest",
          "[association]") {
  testing::Random rng(1515);
  for (int trial = 0; trial < 500; ++trial) {
    const auto [ref, est, max_dt, offset] = random_times(rng, trial);
    const bool ref_short = est.size() > ref.size();
    const std::vector<double>& shorter = ref_short ? ref : est;
    const std::vector<double>& longer = ref_short ? est : ref;
    const double short_shift = ref_short ? 0.0 : offset, long_shift = ref_short ? offset : 0.0;
    NearestMatcher matcher(max_dt, long_shift);
    std::vector<AssociatedPair> streamed;
    std::size_t pushed = 0;
    for (std::size_t i = 0; i < shorter.size(); ++i) {
      const double t = shorter[i] + short_shift;
      while (matcher.needs_long(t)) {
        if (pushed < longer.size()) {
          // Kept unless a repeat of the time before (the candidate's).
          const bool kept = matcher.push_long(longer[pushed]);
          CHECK(kept == (pushed == 0 || longer[pushed] != longer[pushed - 1]));
          ++pushed;
        } else {
          matcher.end_long();
        }
      }
      if (!longer.empty()) {
        // Bounded: the rows up to the nearest time's run and the first row after it.
        const std::size_t best = argmin(longer, long_shift, t);
        CHECK(pushed <= next_distinct(longer, best) + 1);
      }
      const std::optional<std::size_t> j = matcher.match(t);
      if (j) streamed.push_back(ref_short ? AssociatedPair{i, *j} : AssociatedPair{*j, i});
      // The brute force: the argmin within max_dt.
      const bool within = !longer.empty() && std::abs(longer[argmin(longer, long_shift, t)] +
                                                      long_shift - t) <= max_dt;
      REQUIRE(j.has_value() == within);
      if (j) CHECK(*j == argmin(longer, long_shift, t));
    }
    check_same_pairs(streamed, associate_nearest(ref, est, max_dt, offset));
  }
}

TEST_CASE("NearestMatcher: a repeated time's first row, a tie to the earlier, max_dt 0",
          "[association]") {
  NearestMatcher m(0.0);
  CHECK(m.needs_long(1.0));
  CHECK(m.push_long(1.0));
  CHECK(m.needs_long(1.0));
  CHECK_FALSE(m.push_long(1.0));  // a repeat of the candidate: never matched
  CHECK(m.needs_long(1.0));
  CHECK(m.push_long(2.0));
  CHECK_FALSE(m.needs_long(1.0));
  CHECK(m.match(1.0) == std::optional<std::size_t>(0));
  CHECK_FALSE(m.needs_long(1.5));  // 0.5 from both: the tie stays on the earlier row
  CHECK_FALSE(m.match(1.5).has_value());
  NearestMatcher tie(0.5);
  tie.push_long(1.0);
  tie.push_long(2.0);
  CHECK_FALSE(tie.needs_long(1.5));
  CHECK(tie.match(1.5) == std::optional<std::size_t>(0));
  NearestMatcher none(1.0);
  none.end_long();
  CHECK_FALSE(none.needs_long(0.0));
  CHECK_FALSE(none.match(0.0).has_value());
}

TEST_CASE("InterpolationMatcher: associate_interpolated's segments with one row of lookahead",
          "[association]") {
  testing::Random rng(1516);
  for (int trial = 0; trial < 500; ++trial) {
    const auto [ref, est, max_dt, offset] = random_times(rng, trial);
    InterpolationMatcher matcher(offset);
    std::vector<InterpolatedPair> streamed;
    std::size_t pushed = 0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      const double t = ref[i];
      while (matcher.needs_est(t)) {
        if (pushed < est.size())
          matcher.push_est(est[pushed++]);
        else
          matcher.end_est();
      }
      // The direct search: the last EST row at or before t, t inside EST's span.
      std::size_t at_or_before = 0;
      while (at_or_before < est.size() && est[at_or_before] + offset <= t)
        ++at_or_before;
      CHECK(pushed <= at_or_before + 1);  // one row of lookahead
      const bool inside = !est.empty() && t >= est.front() + offset && t <= est.back() + offset;
      const std::optional<InterpolatedPair> p = matcher.match(i, t);
      REQUIRE(p.has_value() == inside);
      if (!p) continue;
      const std::size_t k = at_or_before - 1;
      CHECK(p->ref == i);
      CHECK(p->est0 == k);
      if (k + 1 == est.size() || est[k] + offset == t) {
        CHECK(p->est1 == k);
        CHECK(p->fraction == 0.0);
      } else {
        CHECK(p->est1 == k + 1);
        CHECK(p->fraction == (t - (est[k] + offset)) / ((est[k + 1] + offset) - (est[k] + offset)));
      }
      streamed.push_back(*p);
    }
    const std::vector<InterpolatedPair> batch = associate_interpolated(ref, est, offset);
    REQUIRE(streamed.size() == batch.size());
    for (std::size_t k = 0; k < batch.size(); ++k) {
      CHECK(streamed[k].ref == batch[k].ref);
      CHECK(streamed[k].est0 == batch[k].est0);
      CHECK(streamed[k].est1 == batch[k].est1);
      CHECK(streamed[k].fraction == batch[k].fraction);
    }
  }
}
