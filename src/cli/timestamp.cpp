#include "cli/timestamp.hpp"

#include <cmath>

#include <fmt/format.h>

#include "io/errors.hpp"
#include "io/number.hpp"

namespace rotkit::cli {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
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
  text = trim(text);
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
  const std::string_view t = trim(text);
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

std::string finer_unit_note(std::string_view input, std::size_t line, std::string_view shown_time) {
  return fmt::format(
      "{}:{}: time {} read as seconds; it looks like ns (or us, ms): give --time-unit", input, line,
      shown_time);
}

}  // namespace rotkit::cli
