// core/trajectory_filter.hpp: evo's downsample and motion filter (their numbers against evo
// itself: tests/cli/test_ape.cpp's evo reference cases); here the rules case by case.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "core/trajectory_filter.hpp"
#include "support/constants.hpp"

using namespace rotkit;
using rotkit::testing::kDeg;

TEST_CASE("downsample_ids: numpy's linspace, truncated", "[trajectory_filter]") {
  using V = std::vector<std::size_t>;
  CHECK(downsample_ids(10, 4) == V{0, 3, 6, 9});  // linspace(0, 9, 4) = 0, 3, 6, 9
  CHECK(downsample_ids(10, 3) == V{0, 4, 9});     // 0, 4.5, 9
  CHECK(downsample_ids(7, 4) == V{0, 2, 4, 6});
  CHECK(downsample_ids(11, 4) == V{0, 3, 6, 10});  // 0, 3.33, 6.67, 10
  CHECK(downsample_ids(5, 1) == V{0});
  CHECK(downsample_ids(3, 3) == V{0, 1, 2});  // at most N: every pose
  CHECK(downsample_ids(3, 10) == V{0, 1, 2});
  CHECK(downsample_ids(0, 2).empty());
  for (std::size_t n : {2u, 17u, 222u, 1000u})
    for (std::size_t m : {2u, 5u, 97u, 150u}) {
      const V ids = downsample_ids(n, m);
      REQUIRE(ids.size() == std::min(n, m));
      CHECK(ids.front() == 0);
      CHECK(ids.back() == n - 1);
      for (std::size_t k = 1; k < ids.size(); ++k)
        CHECK(ids[k] > ids[k - 1]);
    }
}

TEST_CASE("motion_filter_ids: the path since the last kept pose, or its angle",
          "[trajectory_filter]") {
  // Along x in steps of 0.3 m: a threshold of 1 m keeps every 4th pose (path 1.2 >= 1).
  std::vector<Pose> line(10);
  for (std::size_t k = 0; k < line.size(); ++k)
    line[k].translation = Vec3(0.3 * static_cast<double>(k), 0, 0);
  CHECK(motion_filter_ids(line, 1.0, 180 * kDeg) == std::vector<std::size_t>{0, 4, 8});
  // Distance 0: every pose (a path of 0 >= 0).
  CHECK(motion_filter_ids(line, 0.0, 180 * kDeg).size() == line.size());
  // Turning in place 4 deg a step: 10 deg keeps every 3rd (12 deg).
  std::vector<Pose> turn(10);
  for (std::size_t k = 0; k < turn.size(); ++k)
    turn[k].rotation = Quat(Eigen::AngleAxisd(4 * kDeg * static_cast<double>(k), Vec3::UnitZ()));
  CHECK(motion_filter_ids(turn, 1.0, 10 * kDeg) == std::vector<std::size_t>{0, 3, 6, 9});
  // The angle is measured from the last kept pose, not summed: back and forth never reaches it.
  std::vector<Pose> wobble(8);
  for (std::size_t k = 0; k < wobble.size(); ++k)
    wobble[k].rotation = Quat(Eigen::AngleAxisd(k % 2 ? 6 * kDeg : 0.0, Vec3::UnitX()));
  CHECK(motion_filter_ids(wobble, 1.0, 10 * kDeg) == std::vector<std::size_t>{0});
  CHECK(motion_filter_ids(std::vector<Pose>{}, 1.0, 1.0).empty());
}
