// core/subtrajectory_error.hpp: rpg_trajectory_evaluation's relative error (its figures on a
// generated pair against rpg's own code: tests/cli/test_ape.cpp's rpg reference cases); here the
// choice of ends and the split of the error, case by case.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "core/quaternion.hpp"
#include "core/subtrajectory_error.hpp"

using namespace rotkit;

namespace {

Quat about(const Vec3& axis, double angle_rad) {
  return Quat(Eigen::AngleAxisd(angle_rad, axis.normalized()));
}

/// Poses along x at the given path lengths, identity rotations.
std::vector<Pose> along_x(const std::vector<double>& x_m) {
  std::vector<Pose> poses(x_m.size());
  for (std::size_t k = 0; k < x_m.size(); ++k)
    poses[k].translation = Vec3(x_m[k], 0, 0);
  return poses;
}

}  // namespace

TEST_CASE("path_lengths and rpg's lengths truncated to centimetres", "[subtrajectory]") {
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(3, 4, 0), Vec3(3, 4, 0), Vec3(3, 4, 2)};
  CHECK(path_lengths(p) == std::vector<double>{0, 5, 5, 7});
  CHECK(path_lengths({}).empty());
  CHECK(truncated_length_m(0.1, 65.9399) == 6.59);  // truncated, not rounded (6.594)
  CHECK(truncated_length_m(0.5, 3.0) == 1.5);
  CHECK(truncated_length_m(0.1, 0.05) == 0.0);  // shorter than a centimetre
}

TEST_CASE("subtrajectory_end: the nearest path length strictly within the tolerance",
          "[subtrajectory]") {
  const std::vector<double> path = {0, 1, 2, 2, 2, 3.5, 4, 6};
  // From 0 with 2 m: the plateau at 2 holds the nearest; the first of it.
  CHECK(subtrajectory_end(path, 0, 2.0, 0.4) == std::optional<std::size_t>(2));
  // From 1 with 2 m (target 3): 2 is 1 off, 3.5 is 0.5 off: 3.5 (index 5), within 0.6.
  CHECK(subtrajectory_end(path, 1, 2.0, 0.6) == std::optional<std::size_t>(5));
  // Strictly within: 0.5 off is not within 0.5.
  CHECK_FALSE(subtrajectory_end(path, 1, 2.0, 0.5));
  // A tie between a length below and one above goes to the earlier pose.
  const std::vector<double> tie = {0, 1, 3};  // target 2 from 0: 1 and 3 both 1 off
  CHECK(subtrajectory_end(tie, 0, 2.0, 1.5) == std::optional<std::size_t>(1));
  // Nothing beyond the end of the path; a pose is not its own end.
  CHECK_FALSE(subtrajectory_end(path, 7, 1.0, 0.2));
  CHECK_FALSE(subtrajectory_end(path, 2, 0.1, 0.05));
  // The brute-force scan rpg makes, on an irregular path, for every start.
  std::vector<double> irregular = {0};
  for (int k = 1; k < 300; ++k)
    irregular.push_back(irregular.back() + (k % 17 == 0 ? 1.7 : 0.01 * (k % 7)));
  for (const double length : {0.05, 0.3, 1.0, 2.5})
    for (std::size_t first = 0; first < irregular.size(); ++first) {
      std::optional<std::size_t> scan;
      double err = 0.2 * length;
      for (std::size_t j = first; j < irregular.size(); ++j) {
        const double e = std::abs(irregular[j] - (irregular[first] + length));
        if (e < err) {
          scan = j;
          err = e;
        }
      }
      INFO(length << " from " << first);
      CHECK(subtrajectory_end(irregular, first, length, 0.2 * length) == scan);
    }
}

TEST_CASE("subtrajectory_errors: translation, and yaw and tilt in EST's world", "[subtrajectory]") {
  const std::vector<Pose> ref = along_x({0, 1, 2, 3, 4, 5, 6});
  SECTION("the same motion in another world frame has no error") {
    std::vector<Pose> est = ref;
    const Pose world_T_world{about(Vec3(1, 2, 3), 0.7), Vec3(5, -2, 1)};
    for (Pose& p : est)
      p = world_T_world * p;
    for (const SubtrajectoryError& e : subtrajectory_errors(ref, est, 2.0, 0.4)) {
      CHECK(e.last == e.first + 2);
      CHECK(e.translation_m < 1e-14);
      CHECK(e.rotation_rad < 2e-8);  // acos of a trace of 3 - 1e-16
      CHECK(e.yaw_rad < 1e-15);
      CHECK(e.gravity_rad < 1e-15);
    }
  }
  SECTION("a scale error, and the scale that undoes it") {
    std::vector<Pose> est = along_x({0, 1.1, 2.2, 3.3, 4.4, 5.5, 6.6});
    const std::vector<SubtrajectoryError> errors = subtrajectory_errors(ref, est, 3.0, 0.6);
    REQUIRE(errors.size() == 4);  // poses 0..3 start one; 4..6 have no pose 3 m on
    for (const SubtrajectoryError& e : errors)
      CHECK(e.translation_m == Approx(0.3).epsilon(1e-13));
    for (const SubtrajectoryError& e : subtrajectory_errors(ref, est, 3.0, 0.6, 1.0 / 1.1))
      CHECK(e.translation_m < 1e-14);
  }
  SECTION("a yaw drift is yaw, a roll drift is tilt against gravity") {
    const double step = 0.01;
    std::vector<Pose> yawing = ref, rolling = ref;
    for (std::size_t k = 0; k < ref.size(); ++k) {
      yawing[k].rotation = about(Vec3::UnitZ(), step * static_cast<double>(k));
      rolling[k].rotation = about(Vec3::UnitX(), step * static_cast<double>(k));
    }
    for (const SubtrajectoryError& e : subtrajectory_errors(ref, yawing, 2.0, 0.4)) {
      CHECK(e.yaw_rad == Approx(2 * step).epsilon(1e-12));
      CHECK(e.gravity_rad < 1e-15);
      CHECK(e.rotation_rad == Approx(2 * step).epsilon(1e-10));
    }
    for (const SubtrajectoryError& e : subtrajectory_errors(ref, rolling, 2.0, 0.4)) {
      CHECK(e.yaw_rad < 1e-15);
      CHECK(e.gravity_rad == Approx(2 * step).epsilon(1e-12));
    }
    // The error's frame is EST's world orientation at the end: with EST's world pitched by 90
    // degrees, the same drift about its body z is a tilt in that world.
    std::vector<Pose> pitched = yawing;
    for (Pose& p : pitched)
      p.rotation = about(Vec3::UnitY(), M_PI / 2) * p.rotation;
    for (const SubtrajectoryError& e : subtrajectory_errors(ref, pitched, 2.0, 0.4)) {
      CHECK(e.yaw_rad < 1e-12);
      CHECK(e.gravity_rad == Approx(2 * step).epsilon(1e-10));
    }
  }
}

TEST_CASE("subtrajectory_errors: rpg's pairing of the k-th end with pose k", "[subtrajectory]") {
  // A jump of 5 m after pose 2: poses 1 and 2 have no end 1 m on (within 0.2 m), 3.. do.
  const std::vector<Pose> ref = along_x({0, 1, 2, 7, 8, 9, 10});
  std::vector<Pose> est = ref;
  for (std::size_t k = 0; k < est.size(); ++k)
    est[k].translation.y() = 0.01 * static_cast<double>(k * k);
  const std::vector<SubtrajectoryError> own = subtrajectory_errors(ref, est, 1.0, 0.2);
  const std::vector<SubtrajectoryError> listed =
      subtrajectory_errors(ref, est, 1.0, 0.2, 1.0, SubtrajectoryStart::rpg_list);
  REQUIRE(own.size() == 5);  // starts 0, 1, 3, 4, 5; pose 2 has none, pose 6 is the last
  REQUIRE(listed.size() == own.size());
  const std::size_t own_starts[] = {0, 1, 3, 4, 5};
  for (std::size_t k = 0; k < own.size(); ++k) {
    CHECK(own[k].first == own_starts[k]);
    CHECK(own[k].last == own_starts[k] + 1);
    CHECK(listed[k].first == k);  // rpg's start: the k-th pose
    CHECK(listed[k].last == own[k].last);
  }
  // Where the two agree (before the pose without an end) the errors are the same.
  CHECK(listed[1].translation_m == own[1].translation_m);
  // After it rpg measures pose 2 to pose 4 (REF moves 6 m there, not 1): EST's error in y is
  // 0.01 (16 - 4), not the step's 0.01 (16 - 9).
  CHECK(own[2].translation_m == Approx(0.07).epsilon(1e-12));
  CHECK(listed[2].translation_m == Approx(0.12).epsilon(1e-12));
}
