#include "timestamp.hpp"

#include <algorithm>
#include <cmath>

namespace rotkit {

std::optional<double> seconds_since(const Timestamp& t, const Timestamp& origin,
                                    double units_per_second) {
  std::int64_t d;
  if (__builtin_sub_overflow(t.whole, origin.whole, &d)) return std::nullopt;
  return (static_cast<double>(d) + (t.frac - origin.frac)) / units_per_second;
}

Timestamp add_units(const Timestamp& t, double units) {
  const double whole = std::trunc(units);
  Timestamp out = t;
  out.whole += static_cast<std::int64_t>(whole);
  out.frac += units - whole;  // exact: units and trunc(units) share their leading bits
  // Back to |frac| < 1 with the sign of the number.
  if (out.frac >= 1.0) {
    out.whole += 1;
    out.frac -= 1.0;
  } else if (out.frac <= -1.0) {
    out.whole -= 1;
    out.frac += 1.0;
  }
  if (out.whole > 0 && out.frac < 0.0) {
    out.whole -= 1;
    out.frac += 1.0;
  } else if (out.whole < 0 && out.frac > 0.0) {
    out.whole += 1;
    out.frac -= 1.0;
  }
  return out;
}

std::optional<Timestamp> convert_time_unit(const Timestamp& t, double from_units_per_second,
                                           double to_units_per_second) {
  if (from_units_per_second == to_units_per_second) return t;
  Timestamp out;
  if (to_units_per_second > from_units_per_second) {
    // A coarser unit to a finer one: multiply, the fraction's part above 1 moved to `whole`.
    const auto factor = static_cast<std::int64_t>(to_units_per_second / from_units_per_second);
    std::int64_t whole;
    if (__builtin_mul_overflow(t.whole, factor, &whole)) return std::nullopt;
    const double scaled = t.frac * static_cast<double>(factor);
    const double extra = std::trunc(scaled);
    if (__builtin_add_overflow(whole, static_cast<std::int64_t>(extra), &out.whole))
      return std::nullopt;
    out.frac = scaled - extra;
  } else {
    // A finer unit to a coarser one: divide the integer part exactly, the remainder to `frac`.
    const auto factor = static_cast<std::int64_t>(from_units_per_second / to_units_per_second);
    out.whole = t.whole / factor;
    out.frac = (static_cast<double>(t.whole % factor) + t.frac) / static_cast<double>(factor);
  }
  return out;
}

bool looks_like_finer_unit(const Timestamp& t_as_seconds) {
  return t_as_seconds.frac == 0.0 && std::abs(t_as_seconds.whole) >= 1'000'000'000'000;
}

std::optional<UnitMismatch> detect_unit_mismatch(const Timestamp& first_a, const Timestamp& first_b,
                                                 double units_per_second_a,
                                                 double units_per_second_b) {
  const double a = std::abs(static_cast<double>(first_a.whole) + first_a.frac);
  const double b = std::abs(static_cast<double>(first_b.whole) + first_b.frac);
  if (a < 1.0 || b < 1.0) return std::nullopt;
  const double decades = std::log10(std::max(a, b) / std::min(a, b));
  const int k = static_cast<int>(std::lround(decades / 3.0));
  if (k < 1 || k > 3 || std::abs(decades - 3.0 * k) > 0.5) return std::nullopt;
  UnitMismatch m;
  m.factor = std::pow(1000.0, k);
  m.a_larger = a > b;
  m.units_per_second_a = units_per_second_a;
  m.units_per_second_b = units_per_second_b;
  double& finer = m.a_larger ? m.units_per_second_a : m.units_per_second_b;
  double& coarser = m.a_larger ? m.units_per_second_b : m.units_per_second_a;
  if (coarser * m.factor <= 1e9)
    finer = coarser * m.factor;
  else
    coarser = finer / m.factor;
  return m;
}

}  // namespace rotkit
