#include "cli/timestamp.hpp"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "cli/text.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"

namespace rotkit::cli {

namespace {

__int128 pow10(int n) {
  __int128 p = 1;
  for (int i = 0; i < n; ++i)
    p *= 10;
  return p;
}

// A plain decimal: sign, integer digits, fraction digits. False for anything else.
bool split_decimal(std::string_view t, bool& negative, std::string_view& whole,
                   std::string_view& frac) {
  while (!t.empty() && (t.front() == ' ' || t.front() == '\t'))
    t.remove_prefix(1);
  while (!t.empty() && (t.back() == ' ' || t.back() == '\t'))
    t.remove_suffix(1);
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
  negative = !t.empty() && t.front() == '-';
  if (!t.empty() && (t.front() == '-' || t.front() == '+')) t.remove_prefix(1);
  const size_t dot = t.find('.');
  whole = t.substr(0, dot);
  frac = dot == std::string_view::npos ? std::string_view() : t.substr(dot + 1);
  const auto digits = [](std::string_view s) {
    for (char c : s)
      if (c < '0' || c > '9') return false;
    return true;
  };
  return (!whole.empty() || !frac.empty()) && digits(whole) && digits(frac) && whole.size() <= 19 &&
         frac.size() <= 18;
}

__int128 digits_value(std::string_view s) {
  __int128 v = 0;
  for (char c : s)
    v = v * 10 + (c - '0');
  return v;
}

std::string_view trim_time_text(std::string_view s) {
  return trim_chars(s, " \t", " \t\r");
}

bool all_digits(std::string_view s) {
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

/// Reads a run of decimal digits in one pass: false if `s` holds a non-digit; `out` is -1 when
/// the digits do not fit an int64 (the caller then reads the text as a double).
bool read_digits(std::string_view s, std::int64_t& out) {
  std::int64_t v = 0;
  bool fits = true;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    if (fits && (__builtin_mul_overflow(v, 10, &v) || __builtin_add_overflow(v, c - '0', &v)))
      fits = false;
  }
  out = fits ? v : -1;
  return true;
}

}  // namespace

bool parse_timestamp(std::string_view text, Timestamp& out) {
  text = trim_time_text(text);
  std::string_view body = text;
  bool negative = false;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) {
    negative = body.front() == '-';
    body.remove_prefix(1);
  }
  const size_t dot = body.find('.');
  const std::string_view int_part = body.substr(0, dot);
  const std::string_view frac_part =
      dot == std::string_view::npos ? std::string_view() : body.substr(dot);
  std::int64_t whole = 0;
  if (!body.empty() && read_digits(int_part, whole) &&
      (frac_part.empty() || all_digits(frac_part.substr(1))) &&
      (!int_part.empty() || frac_part.size() > 1)) {
    double frac = 0.0;
    if (whole >= 0 && (frac_part.size() <= 1 || io::parse_double(frac_part, frac))) {
      out.whole = negative ? -whole : whole;
      out.frac = negative ? -frac : frac;
      return true;
    }
    // An integer part beyond int64: read the whole text as a double below.
  }
  double x;
  if (!io::parse_double(text, x) || !std::isfinite(x)) return false;
  if (std::abs(x) < 9.0e18) {
    const double whole = std::trunc(x);
    out.whole = static_cast<std::int64_t>(whole);
    out.frac = x - whole;  // exact: x and trunc(x) share their leading bits
  } else {
    return false;
  }
  return true;
}

std::string timestamp_error(std::string_view text) {
  double x;
  const std::string_view t = trim_time_text(text);
  if (t.empty()) return "empty field, expected a time";
  if (io::parse_double(t, x) && std::isfinite(x))
    return fmt::format("time {} is out of range (|t| < 9e18)", io::printable(t));
  return fmt::format("'{}' is not a time", io::printable(t));
}

bool parse_time_unit(std::string_view name, double& units_per_second) {
  if (name == "s")
    units_per_second = 1.0;
  else if (name == "ms")
    units_per_second = 1e3;
  else if (name == "us")
    units_per_second = 1e6;
  else if (name == "ns")
    units_per_second = 1e9;
  else
    return false;
  return true;
}

const char* time_unit_name(double units_per_second) {
  if (units_per_second == 1e3) return "ms";
  if (units_per_second == 1e6) return "us";
  if (units_per_second == 1e9) return "ns";
  return "s";
}

namespace {

/// The digits after the point of `frac` in [0, 1), shortest round trip, in fixed notation.
std::string fraction_digits(double frac) {
  const std::string s = fmt::format("{}", frac);
  const size_t e = s.find('e');
  if (e == std::string::npos) return s.size() > 2 ? s.substr(2) : std::string();
  // d.ddde-XX: XX-1 zeros, then the mantissa's digits.
  std::string mantissa;
  for (size_t i = 0; i < e; ++i)
    if (s[i] != '.') mantissa += s[i];
  const int exponent = std::stoi(s.substr(e + 1));
  return std::string(static_cast<size_t>(-exponent - 1), '0') + mantissa;
}

}  // namespace

std::string format_timestamp(const Timestamp& t, int precision) {
  const bool negative = t.whole < 0 || t.frac < 0;
  std::uint64_t whole =
      negative ? 0 - static_cast<std::uint64_t>(t.whole) : static_cast<std::uint64_t>(t.whole);
  const double frac = std::abs(t.frac);
  std::string digits;
  if (precision >= 0) {
    const std::string s = fmt::format("{:.{}f}", frac, precision);  // "0.ddd", or "1.000"
    if (s[0] == '1') ++whole;
    if (s.size() > 2) digits = s.substr(2);
  } else if (frac > 0.0) {
    digits = fraction_digits(frac);
  }
  std::string out = negative ? "-" : "";
  out += std::to_string(whole);
  if (!digits.empty()) {
    out += '.';
    out += digits;
  }
  return out;
}

namespace {

/// The power of ten between two units: 3 for s to ms, -9 for ns to s.
int decimal_shift(double from_units_per_second, double to_units_per_second) {
  return static_cast<int>(std::lround(std::log10(to_units_per_second / from_units_per_second)));
}

/// [begin, end) of the unit token time_unit_of_name finds, with its units per second; npos when
/// there is none.
struct UnitToken {
  size_t begin = std::string_view::npos;
  size_t end = 0;
  double units_per_second = 0.0;
};

UnitToken find_unit_token(std::string_view name) {
  static constexpr std::string_view kUnits[] = {"ns", "us", "ms", "s"};
  const auto is_word = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
  };
  for (size_t i = name.size(); i-- > 0;) {
    for (std::string_view unit : kUnits) {
      if (name.compare(i, unit.size(), unit) != 0) continue;
      const size_t end = i + unit.size();
      const char before = i > 0 ? name[i - 1] : '\0';
      const char after = end < name.size() ? name[end] : '\0';
      if (i == 0 || is_word(before) || (end < name.size() && is_word(after))) continue;
      const bool bracketed = (before == '(' && after == ')') || (before == '[' && after == ']');
      const bool suffix = end == name.size() && (before == '_' || before == ' ');
      if (!bracketed && !suffix) continue;
      double ups = 0.0;
      parse_time_unit(unit, ups);
      return {i, end, ups};
    }
  }
  return {};
}

}  // namespace

std::optional<std::string> convert_time_text(std::string_view text, double from_units_per_second,
                                             double to_units_per_second) {
  std::string_view t = trim_time_text(text);
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"')
    t = trim_time_text(t.substr(1, t.size() - 2));
  const bool negative = !t.empty() && t.front() == '-';
  if (!t.empty() && (t.front() == '-' || t.front() == '+')) t.remove_prefix(1);
  const size_t e = t.find_first_of("eE");
  long exponent = 0;
  if (e != std::string_view::npos) {
    const std::string_view ex = t.substr(e + 1);
    const size_t sign = !ex.empty() && (ex[0] == '-' || ex[0] == '+') ? 1 : 0;
    if (ex.size() == sign || ex.size() > sign + 4 || !all_digits(ex.substr(sign)))
      return std::nullopt;
    exponent = std::strtol(std::string(ex).c_str(), nullptr, 10);
    t = t.substr(0, e);
  }
  const size_t dot = t.find('.');
  const std::string_view whole = t.substr(0, dot);
  const std::string_view frac =
      dot == std::string_view::npos ? std::string_view() : t.substr(dot + 1);
  if ((whole.empty() && frac.empty()) || !all_digits(whole) || !all_digits(frac))
    return std::nullopt;
  std::string digits(whole);
  digits += frac;
  // The point after `point` digits of `digits` (negative: before them, with zeros between).
  const long point = static_cast<long>(whole.size()) + exponent +
                     decimal_shift(from_units_per_second, to_units_per_second);
  if (point > 40 || point < -40) return std::nullopt;
  if (point < 0) digits.insert(0, static_cast<size_t>(-point), '0');
  const size_t at = point < 0 ? 0 : static_cast<size_t>(point);
  if (digits.size() < at) digits.append(at - digits.size(), '0');
  std::string int_part = digits.substr(0, at);
  const std::string frac_part = digits.substr(at);
  const size_t nonzero = int_part.find_first_not_of('0');
  int_part = nonzero == std::string::npos ? "0" : int_part.substr(nonzero);
  std::string out = negative ? "-" : "";
  out += int_part;
  if (!frac_part.empty()) {
    out += '.';
    out += frac_part;
  }
  return out;
}

double time_unit_of_name(std::string_view name) {
  return find_unit_token(name).units_per_second;
}

std::string rename_time_unit(std::string_view name, double to_units_per_second) {
  const UnitToken token = find_unit_token(name);
  std::string out(name);
  if (token.begin != std::string_view::npos)
    out.replace(token.begin, token.end - token.begin, time_unit_name(to_units_per_second));
  return out;
}

std::string finer_unit_note(std::string_view input, std::size_t line, std::string_view shown_time) {
  return fmt::format(
      "{}:{}: time {} read as seconds; it looks like ns (or us, ms): give --time-unit", input, line,
      shown_time);
}

}  // namespace rotkit::cli

namespace rotkit::cli {

std::optional<RateClock> RateClock::make(std::string_view origin_text, double units_per_second,
                                         double rate_hz) {
  bool negative = false;
  std::string_view whole, frac;
  if (!split_decimal(origin_text, negative, whole, frac)) return std::nullopt;
  // The rate as n / 10^m.
  int m = 0;
  while (m <= 6 && rate_hz * std::pow(10.0, m) != std::round(rate_hz * std::pow(10.0, m)))
    ++m;
  if (m > 6 || !(rate_hz > 0.0) || rate_hz * std::pow(10.0, m) > 1e15) return std::nullopt;
  const __int128 n = static_cast<__int128>(std::llround(rate_hz * std::pow(10.0, m)));
  const __int128 unit = static_cast<__int128>(std::llround(units_per_second));
  // Whole nanoseconds at most, unless the origin has more decimals.
  const int finest = units_per_second >= 1e9   ? 0
                     : units_per_second >= 1e6 ? 3
                     : units_per_second >= 1e3 ? 6
                                               : 9;
  const int d0 = static_cast<int>(frac.size());
  int d = d0;
  while (d < finest && (unit * pow10(m + d)) % n != 0)
    ++d;
  RateClock c;
  c.decimals_ = d;
  c.origin_ticks_ = digits_value(whole) * pow10(d) + digits_value(frac) * pow10(d - d0);
  if (negative) c.origin_ticks_ = -c.origin_ticks_;
  c.numerator_ = unit * pow10(m + d);
  c.denominator_ = n;
  c.ticks_per_second_ = static_cast<double>(unit * pow10(d));
  return c;
}

__int128 RateClock::ticks(std::uint64_t k) const {
  // Rounded to the nearest tick, halves away from zero (exact when the period terminates).
  return (static_cast<__int128>(k) * numerator_ * 2 + denominator_) / (2 * denominator_);
}

std::string RateClock::text(std::uint64_t k) const {
  const __int128 t = origin_ticks_ + ticks(k);
  const __int128 a = t < 0 ? -t : t;
  const __int128 scale = pow10(decimals_);
  std::string whole;
  for (__int128 w = a / scale; whole.empty() || w > 0; w /= 10)
    whole.insert(whole.begin(), static_cast<char>('0' + static_cast<int>(w % 10)));
  std::string frac(static_cast<size_t>(decimals_), '0');
  __int128 f = a % scale;
  for (int i = decimals_ - 1; i >= 0; --i, f /= 10)
    frac[static_cast<size_t>(i)] = static_cast<char>('0' + static_cast<int>(f % 10));
  while (!frac.empty() && frac.back() == '0')
    frac.pop_back();
  return (t < 0 ? "-" : "") + whole + (frac.empty() ? "" : "." + frac);
}

double RateClock::offset_s(std::uint64_t k) const {
  return static_cast<double>(ticks(k)) / ticks_per_second_;
}

}  // namespace rotkit::cli
