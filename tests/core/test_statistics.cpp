// Summary statistics of error magnitudes. Reference values from numpy (mean, sqrt(mean(x**2)),
// median, std with ddof 0, min, max, sum(x**2)), computed outside rotkit.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/statistics.hpp"

namespace {

using rotkit::RunningStatistics;
using rotkit::summarize;
using rotkit::SummaryStatistics;

}  // namespace

TEST_CASE("summarize matches numpy, odd and even counts", "[statistics]") {
  const std::vector<double> seven = {0.1, 0.25, 0.05, 0.4, 0.3, 0.2, 0.15};
  const SummaryStatistics s = summarize(seven);
  CHECK(s.count == 7);
  CHECK(s.mean == Approx(0.20714285714285713).epsilon(1e-15));
  CHECK(s.rms == Approx(0.2352809870285801).epsilon(1e-15));
  CHECK(s.median == 0.2);
  CHECK(s.std == Approx(0.11157499537009508).epsilon(1e-15));
  CHECK(s.min == 0.05);
  CHECK(s.max == 0.4);
  CHECK(s.sse == Approx(0.3875000000000001).epsilon(1e-15));

  const std::vector<double> six(seven.begin(), seven.begin() + 6);
  const SummaryStatistics e = summarize(six);
  CHECK(e.count == 6);
  CHECK(e.mean == Approx(0.21666666666666667).epsilon(1e-15));
  CHECK(e.rms == Approx(0.2466441431158124).epsilon(1e-15));
  CHECK(e.median == Approx(0.225).epsilon(1e-15));  // (0.2 + 0.25) / 2
  CHECK(e.std == Approx(0.11785113019775793).epsilon(1e-15));
  CHECK(e.min == 0.05);
  CHECK(e.max == 0.4);
  CHECK(e.sse == Approx(0.3650000000000001).epsilon(1e-15));
}

TEST_CASE("summarize: the standard deviation does not cancel for a large mean", "[statistics]") {
  // 1e9 + {1, 2, 3, 4}: numpy's std is sqrt(1.25) = 1.118033988749895; the one-pass
  // sqrt(sse / n - mean^2) loses every digit here (mean^2 ~ 1e18, spacing 128).
  const std::vector<double> v = {1e9 + 1, 1e9 + 2, 1e9 + 3, 1e9 + 4};
  const SummaryStatistics s = summarize(v);
  CHECK(s.std == Approx(1.118033988749895).epsilon(1e-12));
  CHECK(s.median == 1000000002.5);
}

TEST_CASE("summarize of one value, of equal values and of none", "[statistics]") {
  const SummaryStatistics one = summarize(std::vector<double>{0.7});
  CHECK(one.count == 1);
  CHECK(one.mean == 0.7);
  CHECK(one.median == 0.7);
  CHECK(one.std == 0.0);
  CHECK(one.min == 0.7);
  CHECK(one.max == 0.7);
  CHECK(one.rms == Approx(0.7).epsilon(1e-16));

  const SummaryStatistics equal = summarize(std::vector<double>(1000, 0.1));
  // The in-order sum of 1000 times 0.1 is 99.99999999999859: the mean is 1.4e-15 low (the same
  // in Python), and the deviations are that offset, not zero.
  CHECK(equal.std == Approx(0.0).margin(2e-15));
  CHECK(equal.mean == Approx(0.1).epsilon(2e-14));
  CHECK(equal.median == 0.1);

  const SummaryStatistics none = summarize(std::vector<double>{});
  CHECK(none.count == 0);
  for (double x : {none.mean, none.rms, none.median, none.std, none.min, none.max, none.sse})
    CHECK(std::isnan(x));
}

TEST_CASE("running statistics agree bit for bit with summarize", "[statistics]") {
  std::vector<double> v;
  for (int i = 0; i < 1001; ++i)
    v.push_back(std::fabs(std::sin(0.37 * i)) * 1e-3);
  RunningStatistics r;
  CHECK(std::isnan(r.mean()));
  CHECK(std::isnan(r.max()));
  for (double x : v)
    r.add(x);
  const SummaryStatistics s = summarize(v);
  CHECK(r.count() == s.count);
  CHECK(r.mean() == s.mean);
  CHECK(r.rms() == s.rms);
  CHECK(r.sse() == s.sse);
  CHECK(r.min() == s.min);
  CHECK(r.max() == s.max);
  // Properties: min <= median <= max, rms >= mean (Cauchy-Schwarz), rms^2 = mean^2 + std^2.
  CHECK(s.min <= s.median);
  CHECK(s.median <= s.max);
  CHECK(s.rms >= s.mean);
  CHECK(s.rms * s.rms == Approx(s.mean * s.mean + s.std * s.std).epsilon(1e-13));
}

TEST_CASE("running statistics: min and max start at the first value", "[statistics]") {
  RunningStatistics r;
  r.add(-2.0);  // below the 0 a zero-initialized max would keep
  r.add(-3.0);
  CHECK(r.max() == -2.0);
  CHECK(r.min() == -3.0);
  CHECK(r.mean() == -2.5);
  CHECK(r.sse() == 13.0);
}

using rotkit::box_statistics;
using rotkit::BoxStatistics;
using rotkit::percentile;

TEST_CASE("percentile and box_statistics: numpy's percentile, matplotlib's whiskers",
          "[statistics]") {
  // Expected values from numpy 1.24's np.percentile (default linear method), bit for bit.
  const std::vector<double> normal = {
      2.0409191213851825,   -2.5556650313141818, 0.41809884672577885, -0.5677696061279298,
      -0.45264929211044586, -0.2155971630897659, -2.019986129147251,  -0.23193237764418947,
      -0.8652130762749417,  3.3229995166448827,  0.22578661322792176};
  std::vector<double> sorted = normal;
  std::sort(sorted.begin(), sorted.end());
  CHECK(percentile(sorted, 25) == -0.7164913412014358);  // between two values, t = 0.5
  CHECK(percentile(sorted, 50) == -0.23193237764418947);
  CHECK(percentile(sorted, 75) == 0.3219427299768503);
  CHECK(percentile(sorted, 10) == -2.019986129147251);  // on a value
  CHECK(percentile(sorted, 90) == 2.0409191213851825);
  CHECK(percentile(sorted, 0) == sorted.front());
  CHECK(percentile(sorted, 100) == sorted.back());
  const std::vector<double> four = {1, 2, 3, 4};
  CHECK(percentile(four, 25) == 1.75);
  CHECK(percentile(four, 50) == 2.5);
  CHECK(percentile(std::vector<double>{7}, 30) == 7);
  // Whiskers at the furthest values within 1.5 IQR of the box; 0.7, 5 and -3 lie beyond.
  const std::vector<double> spread = {0.1, 0.7, 0.2, 0.3, 0.25, 5.0, -3.0, 0.33, 0.31};
  const BoxStatistics b = box_statistics(spread);
  CHECK(b.q1 == 0.2);
  CHECK(b.median == 0.3);
  CHECK(b.q3 == 0.33);
  CHECK(b.whisker_low == 0.1);
  CHECK(b.whisker_high == 0.33);  // no value above q3 within 1.5 IQR: the whisker is q3
  const BoxStatistics one = box_statistics(std::vector<double>{4.5});
  CHECK(one.whisker_low == 4.5);
  CHECK(one.whisker_high == 4.5);
  CHECK(one.median == 4.5);
}
