#include "statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace rotkit {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

void RunningStatistics::add(double x) {
  if (count_ == 0) {
    min_ = x;
    max_ = x;
  } else {
    min_ = std::min(min_, x);
    max_ = std::max(max_, x);
  }
  ++count_;
  sum_ += x;
  sum_sq_ += x * x;
}

double RunningStatistics::mean() const {
  return count_ ? sum_ / static_cast<double>(count_) : kNaN;
}

double RunningStatistics::rms() const {
  return count_ ? std::sqrt(sum_sq_ / static_cast<double>(count_)) : kNaN;
}

double RunningStatistics::sse() const {
  return count_ ? sum_sq_ : kNaN;
}

double RunningStatistics::min() const {
  return count_ ? min_ : kNaN;
}

double RunningStatistics::max() const {
  return count_ ? max_ : kNaN;
}

SummaryStatistics summarize(std::span<const double> values) {
  RunningStatistics running;
  for (double x : values)
    running.add(x);
  SummaryStatistics s;
  s.count = running.count();
  s.mean = running.mean();
  s.rms = running.rms();
  s.sse = running.sse();
  s.min = running.min();
  s.max = running.max();
  if (values.empty()) {
    s.median = kNaN;
    s.std = kNaN;
    return s;
  }
  double sum_dev_sq = 0.0;
  for (double x : values)
    sum_dev_sq += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(sum_dev_sq / static_cast<double>(values.size()));
  std::vector<double> sorted(values.begin(), values.end());
  const std::size_t mid = sorted.size() / 2;
  std::nth_element(sorted.begin(), sorted.begin() + mid, sorted.end());
  s.median = sorted[mid];
  if (sorted.size() % 2 == 0) {
    // The lower middle value is the largest of the elements before `mid`.
    const double lower = *std::max_element(sorted.begin(), sorted.begin() + mid);
    s.median = 0.5 * (lower + s.median);
  }
  return s;
}

double percentile(std::span<const double> sorted, double p) {
  const double h = static_cast<double>(sorted.size() - 1) * (p / 100.0);
  const double below = std::floor(h);
  const std::size_t lo = static_cast<std::size_t>(below);
  if (lo + 1 >= sorted.size()) return sorted.back();
  const double t = h - below, a = sorted[lo], b = sorted[lo + 1];
  const double diff = b - a;
  return t >= 0.5 ? b - diff * (1.0 - t) : a + diff * t;
}

BoxStatistics box_statistics(std::span<const double> values) {
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  BoxStatistics b;
  b.q1 = percentile(sorted, 25.0);
  b.median = percentile(sorted, 50.0);
  b.q3 = percentile(sorted, 75.0);
  const double iqr = b.q3 - b.q1;
  const double low = b.q1 - 1.5 * iqr, high = b.q3 + 1.5 * iqr;
  b.whisker_low = *std::lower_bound(sorted.begin(), sorted.end(), low);  // q1 >= low: one exists
  b.whisker_high = *(std::upper_bound(sorted.begin(), sorted.end(), high) - 1);
  b.whisker_low = std::min(b.whisker_low, b.q1);
  b.whisker_high = std::max(b.whisker_high, b.q3);
  return b;
}

}  // namespace rotkit
