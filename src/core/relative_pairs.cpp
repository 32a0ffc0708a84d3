#include "relative_pairs.hpp"

#include <cmath>
#include <cstdint>

#include "quaternion.hpp"

namespace rotkit {

std::vector<PosePair> pairs_by_index(std::size_t count, std::size_t delta, bool all_pairs) {
  std::vector<PosePair> pairs;
  if (delta == 0) return pairs;
  if (all_pairs) {
    for (std::size_t i = 0; i + delta < count; ++i)
      pairs.push_back({i, i + delta});
  } else {
    for (std::size_t i = 0; i + delta < count; i += delta)
      pairs.push_back({i, i + delta});
  }
  return pairs;
}

namespace {

/// evo's geometry.accumulated_distances: 0, then the running sum of the steps' lengths.
std::vector<double> accumulated_distances(std::span<const Vec3> positions_m) {
  std::vector<double> d(positions_m.size(), 0.0);
  for (std::size_t k = 1; k < positions_m.size(); ++k)
    d[k] = d[k - 1] + (positions_m[k] - positions_m[k - 1]).norm();
  return d;
}

std::vector<PosePair> path_all_pairs(std::span<const Vec3> positions_m, double delta_m,
                                     double tol_m) {
  const std::vector<double> d = accumulated_distances(positions_m);
  std::vector<PosePair> pairs;
  std::size_t k = 0;
  for (std::size_t i = 0; i + 1 < d.size(); ++i) {
    // evo's argmin of |(d[k] - d[i]) - delta| over k > i, the first of equal values.
    const auto miss = [&](std::size_t m) { return std::abs((d[m] - d[i]) - delta_m); };
    if (k < i + 1) k = i + 1;
    while (true) {
      std::size_t next = k + 1;
      while (next < d.size() && d[next] == d[k])
        ++next;
      if (next >= d.size() || !(miss(next) < miss(k))) break;
      k = next;
    }
    if (miss(k) <= tol_m) pairs.push_back({i, k});
  }
  return pairs;
}

}  // namespace

std::vector<PosePair> pairs_by_path(std::span<const Vec3> positions_m, double delta_m, double tol_m,
                                    bool all_pairs) {
  if (all_pairs) return path_all_pairs(positions_m, delta_m, tol_m);
  std::vector<std::size_t> ids;
  double path_m = 0.0;
  for (std::size_t k = 0; k < positions_m.size(); ++k) {
    if (k > 0) path_m += (positions_m[k] - positions_m[k - 1]).norm();
    if (path_m >= delta_m) {
      ids.push_back(k);
      path_m = 0.0;
    }
  }
  std::vector<PosePair> pairs;
  for (std::size_t k = 1; k < ids.size(); ++k)
    pairs.push_back({ids[k - 1], ids[k]});
  return pairs;
}

std::vector<PosePair> pairs_by_angle(std::span<const Quat> rotations, double delta_rad,
                                     double tol_rad, bool all_pairs) {
  std::vector<PosePair> pairs;
  if (all_pairs) {
    const double lower = delta_rad - tol_rad, upper = delta_rad + tol_rad;
    for (std::size_t i = 0; i + 1 < rotations.size(); ++i)
      for (std::size_t j = i + 1; j < rotations.size(); ++j) {
        const double angle = angle_between(rotations[i], rotations[j]);
        if (lower <= angle && angle <= upper) pairs.push_back({i, j});
      }
    return pairs;
  }
  double sum_rad = 0.0;
  std::size_t start = 0;
  for (std::size_t j = 1; j < rotations.size(); ++j) {
    sum_rad += angle_between(rotations[j - 1], rotations[j]);
    if (sum_rad >= delta_rad) {
      pairs.push_back({start, j});
      sum_rad = 0.0;
      start = j;
    }
  }
  return pairs;
}

bool at_least_later(const Timestamp& t_i, const Timestamp& t_j, const Timestamp& delta) {
  const auto ticks = [](double frac) {
    return static_cast<std::int64_t>(std::llround(frac * 1e9));
  };
  const std::int64_t whole = t_j.whole - t_i.whole - delta.whole;
  const std::int64_t nanos = ticks(t_j.frac) - ticks(t_i.frac) - ticks(delta.frac);
  // |nanos| < 3e9: beyond 3 whole units the sign of the whole part decides.
  if (whole > 3) return true;
  if (whole < -3) return false;
  return whole * 1'000'000'000 + nanos >= 0;
}

std::vector<PosePair> pairs_by_time(std::span<const Timestamp> times, const Timestamp& delta,
                                    bool all_pairs) {
  std::vector<PosePair> pairs;
  if (all_pairs) {
    std::size_t j = 0;
    for (std::size_t i = 0; i < times.size(); ++i) {
      if (j <= i) j = i + 1;
      while (j < times.size() && !at_least_later(times[i], times[j], delta))
        ++j;
      if (j >= times.size()) break;
      pairs.push_back({i, j});
    }
    return pairs;
  }
  std::size_t i = 0;
  for (std::size_t j = 1; j < times.size(); ++j)
    if (at_least_later(times[i], times[j], delta)) {
      pairs.push_back({i, j});
      i = j;
    }
  return pairs;
}

std::size_t tum_closest_index(std::span<const double> values, double t) {
  std::size_t begin = 0, end = values.size(), best = 0;
  double difference = std::abs(values[0] - t);
  while (begin < end) {
    const std::size_t middle = (begin + end) / 2;
    if (std::abs(values[middle] - t) < difference) {
      difference = std::abs(values[middle] - t);
      best = middle;
    }
    if (t == values[middle]) return middle;
    if (values[middle] > t)
      end = middle;
    else
      begin = middle + 1;
  }
  return best;
}

std::vector<PosePair> tum_fixed_delta_pairs(std::span<const double> index, double delta) {
  std::vector<PosePair> pairs;
  if (index.empty()) return pairs;
  for (std::size_t i = 0; i < index.size(); ++i) {
    const std::size_t j = tum_closest_index(index, index[i] + delta);
    if (j != index.size() - 1) pairs.push_back({i, j});
  }
  return pairs;
}

}  // namespace rotkit
