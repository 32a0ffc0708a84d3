#pragma once
/// The poses of a trajectory kept by evo's two reductions, applied to both trajectories before
/// their association (evo/cli/common_ape_rpe.py downsample_or_filter): an evenly spaced subset
/// (PosePath3D.downsample) and a filter by motion (filters.filter_by_motion). Indices are into
/// the given sequence, increasing.
#include <cstddef>
#include <span>
#include <vector>

#include "types.hpp"

namespace rotkit {

/// evo's downsample(max_poses): every pose when there are at most max_poses, else the indices
/// numpy's linspace(0, count - 1, max_poses) truncates to: k (count - 1) / (max_poses - 1) for
/// k < max_poses - 1 (the product rounded as numpy computes it, then truncated), and count - 1.
/// Precondition: max_poses >= 1.
std::vector<std::size_t> downsample_ids(std::size_t count, std::size_t max_poses);

/// evo's filter_by_motion: pose 0, then every pose i from which the path length since the last
/// kept pose (sums of the distances between consecutive positions, from pose 0, as numpy's
/// cumsum) is at least distance_m, or whose rotation angle from the last kept pose's
/// orientation (|Log(R_kept^T R_i)|) is at least angle_rad. Precondition: both >= 0.
std::vector<std::size_t> motion_filter_ids(std::span<const Pose> poses, double distance_m,
                                           double angle_rad);

}  // namespace rotkit
