#pragma once
/// Matching the poses of two trajectories by time, evo's sync.associate_trajectories
/// (evo/core/sync.py, matching_time_indices): for each time of the trajectory with fewer poses
/// (EST when both have as many), the nearest time of the other within max_dt, a tie going to
/// the earlier pose; a pose of the longer trajectory may be matched twice. evo searches all of
/// the longer trajectory for each time (O(N M)); here one merge of the two sorted sequences
/// finds the same pairs in O(N + M).
#include <cstddef>
#include <span>
#include <vector>

namespace rotkit {

/// One matched pair: indices into REF's and EST's times.
struct AssociatedPair {
  std::size_t ref = 0;
  std::size_t est = 0;
};

/// The pairs of evo's association of `ref_s` and `est_s` (times in seconds from a common
/// origin), `offset_s` added to every EST time: each pair has |ref - (est + offset)| <= max_dt_s.
/// Returned in increasing order of both indices. Precondition: both sequences are
/// non-decreasing (repeated times are allowed; of equal times the first is taken), max_dt_s >= 0.
std::vector<AssociatedPair> associate_nearest(std::span<const double> ref_s,
                                              std::span<const double> est_s, double max_dt_s,
                                              double offset_s = 0.0);

/// One REF time inside EST's time span: EST is interpolated between its rows est0 and est1 =
/// est0 + 1 (or est0 itself at EST's last time) at `fraction` in [0, 1].
struct InterpolatedPair {
  std::size_t ref = 0;
  std::size_t est0 = 0;
  std::size_t est1 = 0;
  double fraction = 0.0;
};

/// For every REF time t inside [first, last] of EST's times + offset_s, the segment of EST
/// around it: est0 the last row with est0 + offset <= t whose successor is later than t (a
/// repeated time's segment of length zero is skipped), fraction (t - est0) / (est1 - est0).
/// A time equal to an EST row's gives fraction 0 at that row. REF times outside are left out.
/// O(N + M). Precondition: both sequences non-decreasing.
std::vector<InterpolatedPair> associate_interpolated(std::span<const double> ref_s,
                                                     std::span<const double> est_s,
                                                     double offset_s = 0.0);

}  // namespace rotkit
