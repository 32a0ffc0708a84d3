#pragma once
/// Timestamps read exactly. Sensor logs write times as large integers (EuRoC: nanoseconds since
/// 1970, 19 digits) or as decimals (TUM: seconds with 6 or 9 decimals); a double holds neither
/// exactly (above 2^53 ns its spacing is 256 ns). A Timestamp keeps the integer part of the
/// number as written in an int64 and only the fraction in a double, and times are used relative
/// to an origin (the first sample): the integer parts are subtracted in integer arithmetic before
/// anything is converted to seconds, so nanosecond steps stay exact.
#include <cstdint>
#include <string>
#include <string_view>

namespace rotkit::cli {

/// A time in the input's unit: whole + frac, with whole an exact integer and |frac| < 1 of the
/// same sign as the number (both 0 or the sign of the text).
struct Timestamp {
  std::int64_t whole = 0;
  double frac = 0.0;
};

/// Parses `text` (surrounding spaces allowed): an integer ("1403636579758555648", read with
/// std::from_chars into int64), a decimal without exponent ("1403636579.758555648": integer part
/// exact, fraction as a double), or any other number io::parse_double reads ("1.5e3"; its
/// integer part is split off exactly). False for text that is not a finite number.
bool parse_timestamp(std::string_view text, Timestamp& out);

/// Why parse_timestamp rejects `text`, for a message: "empty field, expected a time", "time
/// 1e300 is out of range (|t| < 9e18)" for a finite number too large, else "'abc' is not a time".
std::string timestamp_error(std::string_view text);

/// `t - origin` converted to seconds, with `units_per_second` 1 (s), 1e3 (ms), 1e6 (us) or 1e9
/// (ns): (double(t.whole - origin.whole) + (t.frac - origin.frac)) / units_per_second, the
/// integer difference exact. False when that difference overflows int64.
bool seconds_since(const Timestamp& t, const Timestamp& origin, double units_per_second,
                   double& out_s);

/// Units per second of a --time-unit name (s, ms, us, ns); false for an unknown name.
bool parse_time_unit(std::string_view name, double& units_per_second);

/// The --time-unit name of `units_per_second` (1, 1e3, 1e6, 1e9): "s", "ms", "us" or "ns".
const char* time_unit_name(double units_per_second);

/// `t` in a unit of `from_units_per_second` converted to a unit of `to_units_per_second` (both
/// s, ms, us or ns), the integer part exact as far as the new unit allows: ns to s divides the
/// integer part exactly (whole seconds and a fraction), s to ns multiplies it. False when the
/// result does not fit an int64. The same unit returns `t` unchanged.
bool convert_time_unit(const Timestamp& t, double from_units_per_second, double to_units_per_second,
                       Timestamp& out);

/// `t` as text without losing digits: the integer part exactly, then the fraction, in fixed
/// notation: its shortest round-trip digits ("1700000000.025", "1403636579758555648", "0.5"),
/// or `precision` >= 0 decimals ("0.500", rounded, carrying into the integer part).
std::string format_timestamp(const Timestamp& t, int precision = -1);

}  // namespace rotkit::cli
