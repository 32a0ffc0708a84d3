#pragma once
/// Matching the poses of two trajectories by time, evo's sync.associate_trajectories
/// (evo/core/sync.py, matching_time_indices): for each time of the trajectory with fewer poses
/// (EST when both have as many), the nearest time of the other within max_dt, a tie going to
/// the earlier pose; a pose of the longer trajectory may be matched twice. evo searches all of
/// the longer trajectory for each time (O(N M)); here one merge of the two sorted sequences
/// finds the same pairs in O(N + M). The merges are also streaming matchers (NearestMatcher,
/// InterpolationMatcher) that take the times one at a time and hold two rows of the other
/// sequence: the batch functions are built on them.
#include <cmath>
#include <cstddef>
#include <optional>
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

/// The pairs of the TUM RGB-D benchmark's associate.py (which rpg_trajectory_evaluation uses
/// too): of all pairs with |ref - (est + offset)| < max_dt_s (strictly), the closest first, each
/// pose of REF and of EST in at most one pair; a tie of equal differences to the earlier REF row,
/// then the earlier EST row (associate.py's sort with REF as its first list, as evaluate_ate.py
/// calls it). Returned in increasing order of REF's index; EST's indices increase too but where
/// two close pairs cross (rare: rows of both closer together than max_dt). associate.py sorts all
/// the pairs within max_dt (it tests all N M); here each free REF row offers its nearest untried
/// EST row to a heap, so memory is O(N + M) however dense the rows, and time O((N + R) log N)
/// for R offers refused (an EST row already taken). Precondition: both sequences non-decreasing,
/// max_dt_s >= 0.
std::vector<AssociatedPair> associate_unique(std::span<const double> ref_s,
                                             std::span<const double> est_s, double max_dt_s,
                                             double offset_s = 0.0);

/// evo's nearest-time rule for one time of the shorter sequence at a time, against the longer
/// sequence fed one time at a time (associate_nearest's merge). It holds the candidate (the
/// first row of the nearest time so far) and the first later row of another time: memory is
/// constant. For each time t of the shorter sequence, in order (offsets already added):
///   while (m.needs_long(t)) { next longer time?  m.push_long(its time) : m.end_long(); }
///   m.match(t): the longer row matched with t, or none.
/// Precondition: both sequences non-decreasing, max_dt_s >= 0.
class NearestMatcher {
 public:
  /// `long_shift_s` is added to every time of the longer sequence before the distances.
  explicit NearestMatcher(double max_dt_s, double long_shift_s = 0.0)
      : max_dt_s_(max_dt_s), long_shift_s_(long_shift_s) {}

  /// The next time of the longer sequence (its row index is the count pushed before). Returns
  /// true when the row may be matched (its data must be kept until the next kept row's next):
  /// the candidate or the next time; false for a repeat of the candidate's time, which is never
  /// matched (of equal times the first is taken). Precondition: needs_long() returned true.
  bool push_long(double t_s);
  /// The longer sequence has no more times.
  void end_long() { ended_ = true; }
  /// Moves the candidate toward `t_s` (a time of the shorter sequence, offset added): true while
  /// one more time of the longer sequence is needed to decide it.
  bool needs_long(double t_s);
  /// After needs_long(t_s) returned false: the longer row nearest to t_s within max_dt_s (a tie
  /// to the earlier row), or none.
  std::optional<std::size_t> match(double t_s) const;

 private:
  double distance(double long_t_s, double t_s) const {
    return std::abs((long_t_s + long_shift_s_) - t_s);
  }

  double max_dt_s_, long_shift_s_;
  std::size_t pushed_ = 0;  ///< rows pushed; the candidate exists once one is
  bool has_next_ = false, ended_ = false;
  std::size_t candidate_ = 0, next_ = 0;
  double candidate_t_s_ = 0.0, next_t_s_ = 0.0;
};

/// One REF time inside EST's time span: EST is interpolated between its rows est0 and est1 =
/// est0 + 1 (or est0 itself at EST's last time) at `fraction` in [0, 1].
struct InterpolatedPair {
  std::size_t ref = 0;
  std::size_t est0 = 0;
  std::size_t est1 = 0;
  double fraction = 0.0;
};

/// associate_interpolated's rule for one REF time at a time, against EST fed one time at a time:
/// it holds EST's rows est0 and est0 + 1 (one row of lookahead, which also tells EST's last
/// time): memory is constant. For each REF time t, in order:
///   while (m.needs_est(t)) { next EST time?  m.push_est(its time) : m.end_est(); }
///   m.match(t): the segment of EST around t, or none (t outside EST's span).
/// Every EST row pushed may be used until the row two after it is pushed. Precondition: both
/// sequences non-decreasing.
class InterpolationMatcher {
 public:
  /// `offset_s` is added to every EST time.
  explicit InterpolationMatcher(double offset_s = 0.0) : offset_s_(offset_s) {}

  /// The next EST time (its row index is the count pushed before). Precondition: needs_est()
  /// returned true.
  void push_est(double t_s);
  /// EST has no more times.
  void end_est() { ended_ = true; }
  /// Moves est0 toward REF time `t_s`: true while one more EST time is needed to decide it.
  bool needs_est(double t_s);
  /// After needs_est(t_s) returned false: the pair of REF row `ref` at t_s, or none when t_s is
  /// outside EST's span.
  std::optional<InterpolatedPair> match(std::size_t ref, double t_s) const;

 private:
  double offset_s_;
  std::size_t pushed_ = 0;  ///< rows pushed; the first exists once one is
  bool has_next_ = false, ended_ = false;
  double first_t_s_ = 0.0;
  std::size_t current_ = 0;
  double current_t_s_ = 0.0, next_t_s_ = 0.0;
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
