#include "trajectory_filter.hpp"

#include <cmath>

#include "quaternion.hpp"

namespace rotkit {

std::vector<std::size_t> downsample_ids(std::size_t count, std::size_t max_poses) {
  std::vector<std::size_t> ids;
  if (count <= max_poses) {
    ids.resize(count);
    for (std::size_t k = 0; k < count; ++k)
      ids[k] = k;
    return ids;
  }
  ids.reserve(max_poses);
  if (max_poses == 1) return {0};
  // numpy: step = (stop - start) / (num - 1); y = arange(num) * step + start; y[-1] = stop.
  const double step = static_cast<double>(count - 1) / static_cast<double>(max_poses - 1);
  for (std::size_t k = 0; k + 1 < max_poses; ++k)
    ids.push_back(static_cast<std::size_t>(static_cast<double>(k) * step));
  ids.push_back(count - 1);
  return ids;
}

std::vector<std::size_t> motion_filter_ids(std::span<const Pose> poses, double distance_m,
                                           double angle_rad) {
  std::vector<std::size_t> ids;
  if (poses.empty()) return ids;
  ids.push_back(0);
  double path_m = 0.0, kept_path_m = 0.0;
  std::size_t kept = 0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    path_m += (poses[i - 1].translation - poses[i].translation).norm();
    bool keep = path_m - kept_path_m >= distance_m;
    if (!keep)
      keep = rotation_angle(poses[kept].rotation.conjugate() * poses[i].rotation) >= angle_rad;
    if (keep) {
      ids.push_back(i);
      kept = i;
      kept_path_m = path_m;
    }
  }
  return ids;
}

}  // namespace rotkit
