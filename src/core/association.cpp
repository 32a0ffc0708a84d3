#include "association.hpp"

#include <cmath>

namespace rotkit {

namespace {

/// Nearest-time matching of every time of `short_s` in `long_s`: `shift_s` is added to the
/// times of `long_s` (or subtracted from those of `short_s`: the same difference). The pointer
/// into `long_s` only moves forward: for non-decreasing times, evo's argmin (the first of the
/// nearest) is non-decreasing too. It stays on the first of a run of equal times and moves to
/// the next distinct time only when that is strictly nearer, which is argmin's tie rule.
template <typename Emit>
void merge_nearest(std::span<const double> short_s, double short_shift_s,
                   std::span<const double> long_s, double long_shift_s, double max_dt_s,
                   Emit&& emit) {
  if (long_s.empty()) return;
  std::size_t j = 0;
  const auto distance = [&](std::size_t k, double t) {
    return std::abs((long_s[k] + long_shift_s) - t);
  };
  for (std::size_t i = 0; i < short_s.size(); ++i) {
    const double t = short_s[i] + short_shift_s;
    while (true) {
      std::size_t k = j + 1;
      while (k < long_s.size() && long_s[k] == long_s[j])
        ++k;
      if (k >= long_s.size() || !(distance(k, t) < distance(j, t))) break;
      j = k;
    }
    if (distance(j, t) <= max_dt_s) emit(i, j);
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

std::vector<InterpolatedPair> associate_interpolated(std::span<const double> ref_s,
                                                     std::span<const double> est_s,
                                                     double offset_s) {
  std::vector<InterpolatedPair> pairs;
  if (est_s.empty()) return pairs;
  const std::size_t last = est_s.size() - 1;
  const auto est_at = [&](std::size_t k) { return est_s[k] + offset_s; };
  std::size_t k = 0;
  for (std::size_t i = 0; i < ref_s.size(); ++i) {
    const double t = ref_s[i];
    if (t < est_at(0) || t > est_at(last)) continue;
    while (k < last && est_at(k + 1) <= t)
      ++k;
    if (k == last || est_at(k) == t) {
      pairs.push_back({i, k, k, 0.0});
      continue;
    }
    const double fraction = (t - est_at(k)) / (est_at(k + 1) - est_at(k));
    pairs.push_back({i, k, k + 1, fraction});
  }
  return pairs;
}

}  // namespace rotkit
