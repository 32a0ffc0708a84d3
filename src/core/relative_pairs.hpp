#pragma once
/// The pose pairs (i, j) of the relative pose error (RPE), chosen on one trajectory's poses as
/// evo chooses them (evo/core/filters.py: filter_pairs_by_index, filter_pairs_by_path,
/// filter_pairs_by_angle; metrics.id_pairs_from_delta with its relative tolerance 0.1 for
/// all-pairs), and by a time delta as the TUM RGB-D benchmark's evaluate_rpe.py does, which
/// evo lacks. Indices are into the given sequence, i < j (but for the TUM script's own pairs,
/// tum_fixed_delta_pairs).
#include <cstddef>
#include <span>
#include <vector>

#include "timestamp.hpp"
#include "types.hpp"

namespace rotkit {

struct PosePair {
  std::size_t i = 0;
  std::size_t j = 0;
};

/// evo's relative tolerance of a delta in metres or an angle with all pairs: 10 % of it.
inline constexpr double kRelativeDeltaTolerance = 0.1;

/// Pairs `delta` poses apart (evo's filter_pairs_by_index): consecutive ones (0, d), (d, 2d),
/// ...; with `all_pairs` every (i, i + d). Precondition: delta >= 1.
std::vector<PosePair> pairs_by_index(std::size_t count, std::size_t delta, bool all_pairs);

/// Pairs by the length of the path between them (filter_pairs_by_path): consecutive: the path
/// summed from pose 0, every pose where the sum reaches delta_m starts a new pair and restarts
/// the sum (so the first pair starts at the first such pose, not at pose 0, as in evo); with
/// `all_pairs` each i paired with the first j > i whose path length from i is nearest delta_m,
/// kept when within tol_m of it (the merge finds evo's argmin in O(N)).
std::vector<PosePair> pairs_by_path(std::span<const Vec3> positions_m, double delta_m, double tol_m,
                                    bool all_pairs);

/// Pairs by rotation angle (filter_pairs_by_angle), delta_rad in [0, pi]: consecutive: the
/// angles between successive orientations summed from pose 0, a pair (start, j) ends where the
/// sum reaches delta_rad and the next starts at j; with `all_pairs` every (i, j > i) whose
/// direct angle is within tol_rad of delta_rad (O(N^2), as evo).
std::vector<PosePair> pairs_by_angle(std::span<const Quat> rotations, double delta_rad,
                                     double tol_rad, bool all_pairs);

/// Whether t_j - t_i >= delta, compared exactly on times rounded to 1e-9 of their unit (exact
/// for times written with up to 9 decimals: 0.3 - 0.2 >= 0.1 holds, as on paper).
/// Precondition: the integer differences fit an int64.
bool at_least_later(const Timestamp& t_i, const Timestamp& t_j, const Timestamp& delta);

/// Pairs by time (the TUM benchmark's RPE over a duration, in the unit of `times`): the first
/// pair starts at pose 0 and ends at the first pose at least `delta` later (at_least_later);
/// the next starts where it ended. With `all_pairs` every i is paired with the first pose at
/// least `delta` later. Precondition: times non-decreasing, delta > 0.
std::vector<PosePair> pairs_by_time(std::span<const Timestamp> times, const Timestamp& delta,
                                    bool all_pairs);

/// The TUM RGB-D benchmark's find_closest_index (evaluate_rpe.py): a binary search of the sorted
/// `values` for t that keeps the nearest element it visits (the earliest visited of equal
/// distances, element 0 to begin with) and stops at an exact match. Usually the nearest element,
/// not always; reproduced as it is, for the script's pairs. Precondition: values non-empty and
/// non-decreasing.
std::size_t tum_closest_index(std::span<const double> values, double t);

/// evaluate_rpe.py --fixed_delta's pairs on `index` (EST's times in seconds, its path lengths,
/// summed rotation angles or row numbers): for every row i, j = tum_closest_index(index,
/// index[i] + delta), kept unless j is the last row, as the script does (j may be i itself when
/// delta is under half a step, and before i where repeated values keep the search at row 0's
/// distance). Precondition: index non-decreasing.
std::vector<PosePair> tum_fixed_delta_pairs(std::span<const double> index, double delta);

}  // namespace rotkit
