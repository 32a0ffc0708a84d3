#include "association.hpp"

#include <algorithm>
#include <cmath>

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

std::vector<AssociatedPair> associate_unique(std::span<const double> ref_s,
                                             std::span<const double> est_s, double max_dt_s,
                                             double offset_s) {
  struct Candidate {
    double difference_s;
    std::size_t ref, est;
  };
  std::vector<Candidate> candidates;
  // The window of EST rows within max_dt of REF row i, bounded by the same rounded difference
  // that is tested (ref - (est + offset) only grows with ref and shrinks with est).
  std::size_t first = 0;  // the first EST row not too early for REF row i
  for (std::size_t i = 0; i < ref_s.size(); ++i) {
    while (first < est_s.size() && ref_s[i] - (est_s[first] + offset_s) >= max_dt_s)
      ++first;
    for (std::size_t j = first; j < est_s.size(); ++j) {
      const double d = ref_s[i] - (est_s[j] + offset_s);
      if (-d >= max_dt_s) break;
      candidates.push_back({std::abs(d), i, j});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.difference_s != b.difference_s) return a.difference_s < b.difference_s;
    return a.ref != b.ref ? a.ref < b.ref : a.est < b.est;
  });
  std::vector<bool> ref_used(ref_s.size(), false), est_used(est_s.size(), false);
  std::vector<AssociatedPair> pairs;
  for (const Candidate& c : candidates) {
    if (ref_used[c.ref] || est_used[c.est]) continue;
    ref_used[c.ref] = est_used[c.est] = true;
    pairs.push_back({c.ref, c.est});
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
