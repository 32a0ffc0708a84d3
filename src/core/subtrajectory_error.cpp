#include "subtrajectory_error.hpp"

#include <algorithm>
#include <cmath>

#include "euler.hpp"
#include "pose.hpp"
#include "pose_error.hpp"

namespace rotkit {

std::vector<double> path_lengths(std::span<const Vec3> positions_m) {
  std::vector<double> path_m(positions_m.size(), 0.0);
  for (std::size_t k = 1; k < positions_m.size(); ++k)
    path_m[k] = path_m[k - 1] + (positions_m[k] - positions_m[k - 1]).norm();
  return path_m;
}

double truncated_length_m(double fraction, double path_m) {
  return std::trunc(fraction * path_m * 100.0) / 100.0;
}

std::optional<std::size_t> subtrajectory_end(std::span<const double> path_m, std::size_t first,
                                             double length_m, double max_diff_m) {
  const double target_m = path_m[first] + length_m;
  const auto error = [&](std::size_t k) { return std::abs(path_m[k] - target_m); };
  // The rounded |path - target| only shrinks up to the target and only grows beyond it, so the
  // nearest pose is the last at or below the target or the first beyond; of the poses below
  // whose error rounds to the same value, rpg's scan keeps the first.
  const std::size_t beyond =
      static_cast<std::size_t>(std::upper_bound(path_m.begin() + static_cast<std::ptrdiff_t>(first),
                                                path_m.end(), target_m) -
                               path_m.begin());
  std::optional<std::size_t> best;
  double best_error = max_diff_m;
  if (beyond > first) {
    const double e = error(beyond - 1);
    std::size_t lo = first, hi = beyond - 1;  // the first pose in [first, beyond) with error e
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (error(mid) > e)
        lo = mid + 1;
      else
        hi = mid;
    }
    if (e < best_error) {
      best = lo;
      best_error = e;
    }
  }
  if (beyond < path_m.size() && error(beyond) < best_error) best = beyond;
  return best;
}

std::vector<SubtrajectoryError> subtrajectory_errors(std::span<const Pose> world_T_ref,
                                                     std::span<const Pose> world_T_est,
                                                     double length_m, double max_diff_m,
                                                     double est_scale, SubtrajectoryStart start) {
  const std::size_t n = std::min(world_T_ref.size(), world_T_est.size());
  std::vector<Vec3> positions_m(n);
  for (std::size_t k = 0; k < n; ++k)
    positions_m[k] = world_T_ref[k].translation;
  const std::vector<double> path_m = path_lengths(positions_m);
  static const EulerSequence kZYX = *parse_euler_sequence("ZYX");
  std::vector<SubtrajectoryError> errors;
  for (std::size_t from = 0; from < n; ++from) {
    const std::optional<std::size_t> last = subtrajectory_end(path_m, from, length_m, max_diff_m);
    if (!last) continue;
    const std::size_t first = start == SubtrajectoryStart::own ? from : errors.size();
    Pose delta_est = between(world_T_est[first], world_T_est[*last]);
    delta_est.translation *= est_scale;
    const Pose delta_ref = between(world_T_ref[first], world_T_ref[*last]);
    const Pose error = between(delta_ref, delta_est);  // in the frame of EST's pose at last
    const Quat& world_R_last = world_T_est[*last].rotation;
    const Quat error_in_world =
        (world_R_last * error.rotation * world_R_last.conjugate()).normalized();
    const Vec3 ypr_rad = euler_from_quat(kZYX, error_in_world).angles_rad;
    SubtrajectoryError e;
    e.first = first;
    e.last = *last;
    e.translation_m = error.translation.norm();
    e.rotation_rad = trace_angle_rad(error.rotation);
    e.yaw_rad = std::abs(ypr_rad[0]);
    e.gravity_rad = std::sqrt(ypr_rad[1] * ypr_rad[1] + ypr_rad[2] * ypr_rad[2]);
    errors.push_back(e);
  }
  return errors;
}

}  // namespace rotkit
