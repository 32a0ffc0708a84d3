#include "association.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>

namespace rotkit {

bool NearestMatcher::push_long(double t_s) {
  const std::size_t row = pushed_++;
  if (row == 0) {
    candidate_ = row;
    candidate_t_s_ = t_s;
    return true;
  }
  // Of a run of equal times the first is the candidate: the rest are never nearer.
  if (t_s == candidate_t_s_) return false;
  has_next_ = true;
  next_ = row;
  next_t_s_ = t_s;
  return true;
}

/// The candidate only moves forward: for non-decreasing times, evo's argmin (the first of the
/// nearest) is non-decreasing too. It moves to the next distinct time only when that is strictly
/// nearer, which is argmin's tie rule.
bool NearestMatcher::needs_long(double t_s) {
  while (true) {
    if (pushed_ == 0 || !has_next_) return !ended_;
    if (!(distance(next_t_s_, t_s) < distance(candidate_t_s_, t_s))) return false;
    candidate_ = next_;
    candidate_t_s_ = next_t_s_;
    has_next_ = false;
  }
}

std::optional<std::size_t> NearestMatcher::match(double t_s) const {
  if (pushed_ == 0 || !(distance(candidate_t_s_, t_s) <= max_dt_s_)) return std::nullopt;
  return candidate_;
}

void InterpolationMatcher::push_est(double t_s) {
  const double at_s = t_s + offset_s_;
  if (pushed_++ == 0) {
    first_t_s_ = current_t_s_ = at_s;
    return;
  }
  has_next_ = true;
  next_t_s_ = at_s;
}

/// est0 only moves forward, to the last row whose successor is later than t: a repeated time's
/// segment of length zero is skipped.
bool InterpolationMatcher::needs_est(double t_s) {
  if (pushed_ == 0) return !ended_;
  if (t_s < first_t_s_) return false;
  while (true) {
    if (!has_next_) return !ended_;
    if (!(next_t_s_ <= t_s)) return false;
    ++current_;
    current_t_s_ = next_t_s_;
    has_next_ = false;
  }
}

std::optional<InterpolatedPair> InterpolationMatcher::match(std::size_t ref, double t_s) const {
  if (pushed_ == 0 || t_s < first_t_s_) return std::nullopt;
  if (!has_next_) {  // est0 is EST's last row
    if (t_s > current_t_s_) return std::nullopt;
    return InterpolatedPair{ref, current_, current_, 0.0};
  }
  if (current_t_s_ == t_s) return InterpolatedPair{ref, current_, current_, 0.0};
  const double fraction = (t_s - current_t_s_) / (next_t_s_ - current_t_s_);
  return InterpolatedPair{ref, current_, current_ + 1, fraction};
}

namespace {

/// Nearest-time matching of every time of `short_s` in `long_s`: `short_shift_s` is added to the
/// times of `short_s`, `long_shift_s` to those of `long_s` (NearestMatcher).
template <typename Emit>
void merge_nearest(std::span<const double> short_s, double short_shift_s,
                   std::span<const double> long_s, double long_shift_s, double max_dt_s,
                   Emit&& emit) {
  NearestMatcher matcher(max_dt_s, long_shift_s);
  std::size_t pushed = 0;
  for (std::size_t i = 0; i < short_s.size(); ++i) {
    const double t = short_s[i] + short_shift_s;
    while (matcher.needs_long(t)) {
      if (pushed < long_s.size())
        matcher.push_long(long_s[pushed++]);
      else
        matcher.end_long();
    }
    if (const std::optional<std::size_t> j = matcher.match(t)) emit(i, *j);
  }
}

}  // namespace

std::vector<AssociatedPair> associate_nearest(std::span<const double> ref_s,
                                              std::span<const double> est_s, double max_dt_s,
                                              double offset_s) {
  std::vector<AssociatedPair> pairs;
  if (est_s.size() > ref_s.size()) {
    pairs.reserve(ref_s.size());
    merge_nearest(ref_s, 0.0, est_s, offset_s, max_dt_s, [&](std::size_t i, std::size_t j) {
      pairs.push_back({i, j});
    });
  } else {
    pairs.reserve(est_s.size());
    merge_nearest(est_s, offset_s, ref_s, 0.0, max_dt_s, [&](std::size_t i, std::size_t j) {
      pairs.push_back({j, i});
    });
  }
  return pairs;
}

namespace {

/// The EST rows within max_dt of one REF time, one at a time in increasing order of
/// (|difference|, row): the rows before the REF time (est + offset < ref) walked backwards and
/// those at or after it forwards, the rounded |ref - (est + offset)| growing away from it on
/// either side; rows before it of one difference are given in increasing order (a run of them is
/// found first), and of a tie between the two sides the earlier row, which is before it.
class NearbyRows {
 public:
  NearbyRows(std::span<const double> est_s, double offset_s, double max_dt_s, double ref_s,
             std::size_t split)
      : est_s_(est_s),
        offset_s_(offset_s),
        max_dt_s_(max_dt_s),
        ref_s_(ref_s),
        left_(split),
        right_(split) {}

  /// The next row and its difference; false when no row within max_dt is left.
  bool next(std::size_t& row, double& difference_s) {
    if (run_pos_ == run_end_ && left_ > 0 && distance(left_ - 1) < max_dt_s_) {
      const double d = distance(left_ - 1);
      run_end_ = left_;
      run_pos_ = left_ - 1;
      while (run_pos_ > 0 && distance(run_pos_ - 1) == d)
        --run_pos_;
      left_ = run_pos_;
    }
    const bool has_left = run_pos_ < run_end_;
    const bool has_right = right_ < est_s_.size() && distance(right_) < max_dt_s_;
    if (!has_left && !has_right) return false;
    if (has_left && (!has_right || distance(run_pos_) <= distance(right_))) {
      row = run_pos_++;
    } else {
      row = right_++;
    }
    difference_s = distance(row);
    return true;
  }

 private:
  double distance(std::size_t j) const { return std::abs(ref_s_ - (est_s_[j] + offset_s_)); }

  std::span<const double> est_s_;
  double offset_s_, max_dt_s_, ref_s_;
  std::size_t left_;                       ///< rows before it not yet in a run: [0, left_)
  std::size_t run_pos_ = 0, run_end_ = 0;  ///< the current run before it: [run_pos_, run_end_)
  std::size_t right_;                      ///< the next row at or after it
};

}  // namespace

std::vector<AssociatedPair> associate_unique(std::span<const double> ref_s,
                                             std::span<const double> est_s, double max_dt_s,
                                             double offset_s) {
  // associate.py sorts every pair within max_dt and takes them in order while both rows are
  // free. The same order, lazily: each free REF row offers its nearest untried EST row (a heap
  // of at most one entry per REF row), so memory stays O(N + M) however many pairs are near.
  struct Offer {
    double difference_s;
    std::size_t ref, est;
    bool operator>(const Offer& o) const {
      if (difference_s != o.difference_s) return difference_s > o.difference_s;
      return ref != o.ref ? ref > o.ref : est > o.est;
    }
  };
  std::vector<NearbyRows> nearby;
  nearby.reserve(ref_s.size());
  std::size_t split = 0;  // the first EST row at or after REF time i (offset added)
  for (std::size_t i = 0; i < ref_s.size(); ++i) {
    while (split < est_s.size() && est_s[split] + offset_s < ref_s[i])
      ++split;
    nearby.emplace_back(est_s, offset_s, max_dt_s, ref_s[i], split);
  }
  std::priority_queue<Offer, std::vector<Offer>, std::greater<Offer>> offers;
  const auto offer = [&](std::size_t i) {
    Offer o{0.0, i, 0};
    if (nearby[i].next(o.est, o.difference_s)) offers.push(o);
  };
  for (std::size_t i = 0; i < ref_s.size(); ++i)
    offer(i);
  std::vector<bool> est_used(est_s.size(), false);
  std::vector<AssociatedPair> pairs;
  while (!offers.empty()) {
    const Offer o = offers.top();
    offers.pop();
    if (est_used[o.est]) {
      offer(o.ref);  // taken by a nearer pair: the REF row's next nearest
      continue;
    }
    est_used[o.est] = true;
    pairs.push_back({o.ref, o.est});
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const AssociatedPair& a, const AssociatedPair& b) { return a.ref < b.ref; });
  return pairs;
}

std::vector<InterpolatedPair> associate_interpolated(std::span<const double> ref_s,
                                                     std::span<const double> est_s,
                                                     double offset_s) {
  std::vector<InterpolatedPair> pairs;
  InterpolationMatcher matcher(offset_s);
  std::size_t pushed = 0;
  for (std::size_t i = 0; i < ref_s.size(); ++i) {
    while (matcher.needs_est(ref_s[i])) {
      if (pushed < est_s.size())
        matcher.push_est(est_s[pushed++]);
      else
        matcher.end_est();
    }
    if (const std::optional<InterpolatedPair> p = matcher.match(i, ref_s[i])) pairs.push_back(*p);
  }
  return pairs;
}

}  // namespace rotkit
