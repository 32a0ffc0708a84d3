#pragma once
/// The relative error over sub-trajectories of a given length, as rpg_trajectory_evaluation
/// computes it (Zhang & Scaramuzza 2018, "A Tutorial on Quantitative Trajectory Evaluation for
/// Visual(-Inertial) Odometry", IROS; its compute_trajectory_errors.compute_relative_error and
/// trajectory_utils.compute_comparison_indices_length): every matched pose starts a
/// sub-trajectory that ends at the pose whose path length along REF from it is nearest the
/// length, and the error of EST's relative motion over it is split into translation, rotation,
/// yaw and the tilt against gravity (the components a visual-inertial estimator can and cannot
/// observe).
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "types.hpp"

namespace rotkit {

/// rpg's tolerance of a sub-trajectory's end: its path length is within 20 % of the length.
inline constexpr double kSubtrajectoryTolerance = 0.2;

/// rpg's default sub-trajectory lengths: these fractions of REF's whole path length.
inline constexpr double kSubtrajectoryFractions[5] = {0.1, 0.2, 0.3, 0.4, 0.5};

/// path_m[k]: the length of the path through positions_m[0..k] (rpg's get_distance_from_start:
/// the sums of the steps' lengths, path_m[0] = 0). Empty for no position.
std::vector<double> path_lengths(std::span<const Vec3> positions_m);

/// rpg's length of a sub-trajectory from a fraction of the path (compute_boxplot_distances):
/// fraction * path_m truncated toward zero to centimetres, trunc(fraction * path_m * 100) / 100.
double truncated_length_m(double fraction, double path_m);

/// The end of the sub-trajectory that starts at pose `first` (rpg's
/// compute_comparison_indices_length): of the poses k >= first, the one whose path length
/// path_m[k] is nearest path_m[first] + length_m, strictly within max_diff_m of it, the first
/// such pose on a tie; none when no pose is that near. Binary search on the non-decreasing
/// path lengths (rpg scans every later pose: O(N^2) for a trajectory).
/// Precondition: path_m non-decreasing, first < path_m.size().
std::optional<std::size_t> subtrajectory_end(std::span<const double> path_m, std::size_t first,
                                             double length_m, double max_diff_m);

/// The error of one sub-trajectory, first < last, in rpg's frames: with REF's relative motion
/// D_ref = REF_first^-1 REF_last and EST's D_est = EST_first^-1 EST_last (its translation
/// multiplied by the estimate's scale), the error E = D_ref^-1 D_est in the frame of EST's pose
/// at `last`, and expressed in EST's world orientation: E_w = R_last E R_last^T (R_last the
/// rotation of EST's pose at `last`).
struct SubtrajectoryError {
  std::size_t first = 0;
  std::size_t last = 0;
  double translation_m = 0.0;  ///< |t(E_w)| = |t(E)|
  /// acos((tr R(E) - 1) / 2), the argument clamped to [-1, 1] (rpg's compute_angle, from the
  /// matrix: as rpg's, it loses precision below about 1e-7 rad).
  double rotation_rad = 0.0;
  double yaw_rad = 0.0;      ///< |yaw| of R(E_w): the intrinsic ZYX angles' first (rpg's rzyx)
  double gravity_rad = 0.0;  ///< sqrt(pitch^2 + roll^2) of the same ZYX angles
};

/// Which pose a sub-trajectory starts at. rpg's compute_relative_error lists the ends found, in
/// order, then pairs the k-th end with pose k: where a pose without an end (a step of the path
/// longer than the tolerance) comes before poses with one, the later sub-trajectories start at
/// another pose than the one their end was found for.
enum class SubtrajectoryStart : unsigned char {
  own,       ///< each sub-trajectory starts at the pose its end was found for
  rpg_list,  ///< the k-th end found starts at pose k, as rpg's script pairs them
};

/// The errors of the sub-trajectories of `length_m` (rpg's compute_relative_error with its
/// hand-eye transform the identity) on matched poses world_T_ref[k], world_T_est[k]: every pose
/// k starts one, ending at subtrajectory_end(path of REF's positions, k, length_m,
/// max_diff_m); the poses without an end are left out (`start`: rpg_list pairs the k-th end with
/// pose k instead). EST's poses in its own world frame (not
/// aligned: its orientation at `last` gives the frame of yaw and tilt), its relative
/// translations multiplied by `est_scale` (rpg passes the scale of a sim3 alignment, else 1).
/// In order of first pose. Precondition: world_T_ref.size() == world_T_est.size(), unit
/// quaternions, length_m > 0, max_diff_m >= 0.
std::vector<SubtrajectoryError> subtrajectory_errors(
    std::span<const Pose> world_T_ref, std::span<const Pose> world_T_est, double length_m,
    double max_diff_m, double est_scale = 1.0, SubtrajectoryStart start = SubtrajectoryStart::own);

}  // namespace rotkit
