#pragma once
/// Summary statistics of error magnitudes (angles in rad or deg, distances): the set that
/// trajectory evaluation reports (evo's APE/RPE statistics): count, mean, RMS, median, standard
/// deviation, min, max and SSE. The standard deviation is the population one, sqrt(sum (x -
/// mean)^2 / n), as numpy's std (ddof 0) and evo. Sums run in input order, so RunningStatistics
/// and summarize give the same mean, RMS and SSE bits for the same values.
#include <cstddef>
#include <span>

namespace rotkit {

/// The statistics of n values; all but count are NaN for n = 0.
struct SummaryStatistics {
  std::size_t count = 0;
  double mean = 0.0;
  double rms = 0.0;     ///< sqrt(sse / n)
  double median = 0.0;  ///< the middle value, or the mean of the two middle values (n even)
  double std = 0.0;     ///< population standard deviation (ddof 0)
  double min = 0.0;
  double max = 0.0;
  double sse = 0.0;  ///< sum of squares, sum x^2
};

/// The statistics that need no stored values, in constant memory: count, mean = sum / n,
/// rms = sqrt(sum x^2 / n), sse, min and max, each NaN (count 0) before the first value.
class RunningStatistics {
 public:
  void add(double x);

  std::size_t count() const { return count_; }
  double mean() const;
  double rms() const;
  double sse() const;
  double min() const;
  double max() const;

 private:
  std::size_t count_ = 0;
  double sum_ = 0.0;
  double sum_sq_ = 0.0;
  double min_ = 0.0;
  double max_ = 0.0;
};

/// All the statistics of `values`: RunningStatistics' in input order, the median (numpy's: the
/// mean of the two middle values for an even count) and the two-pass population standard
/// deviation sqrt(sum (x - mean)^2 / n), which stays accurate when the spread is small against
/// the mean (the one-pass sqrt(sse / n - mean^2) cancels). O(n) time and a copy of the values.
SummaryStatistics summarize(std::span<const double> values);

/// numpy's percentile of sorted values (its default, "linear"): at h = (n - 1) p / 100 between
/// the values at floor(h) and floor(h) + 1, interpolated as numpy's _lerp does (a + (b - a) t,
/// or b - (b - a) (1 - t) for t >= 0.5), so that the bits are numpy's.
/// Precondition: `sorted` non-empty and non-decreasing, p in [0, 100].
double percentile(std::span<const double> sorted, double p);

/// The five numbers of a box plot as matplotlib's boxplot draws them (cbook.boxplot_stats with
/// its whis = 1.5; rpg_trajectory_evaluation's figures): the quartiles and the median by
/// percentile, and the whiskers at the lowest value >= q1 - 1.5 IQR and the highest <= q3 + 1.5
/// IQR (q1 or q3 themselves when no value is on that side). Precondition: values non-empty.
struct BoxStatistics {
  double whisker_low = 0.0;
  double q1 = 0.0;
  double median = 0.0;
  double q3 = 0.0;
  double whisker_high = 0.0;
};
BoxStatistics box_statistics(std::span<const double> values);

}  // namespace rotkit
