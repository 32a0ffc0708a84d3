#pragma once
/// Timestamps as text: reading them exactly (core/timestamp.hpp holds them and their
/// arithmetic), printing them without losing a digit, the --time-unit names, and the note for a
/// time that looks like nanoseconds read as seconds.
#include <cstddef>
#include <string>
#include <string_view>

#include "core/timestamp.hpp"

namespace rotkit::cli {

using rotkit::Timestamp;

/// Parses `text` (surrounding spaces allowed): an integer ("1403636579758555648", read with
/// std::from_chars into int64), a decimal without exponent ("1403636579.758555648": integer part
/// exact, fraction as a double), or any other number io::parse_double reads ("1.5e3"; its
/// integer part is split off exactly). False for text that is not a finite number.
bool parse_timestamp(std::string_view text, Timestamp& out);

/// Why parse_timestamp rejects `text`, for a message: "empty field, expected a time", "time
/// 1e300 is out of range (|t| < 9e18)" for a finite number too large, else "'abc' is not a time".
std::string timestamp_error(std::string_view text);

/// Units per second of a --time-unit name (s, ms, us, ns); false for an unknown name.
bool parse_time_unit(std::string_view name, double& units_per_second);

/// The --time-unit name of `units_per_second` (1, 1e3, 1e6, 1e9): "s", "ms", "us" or "ns".
const char* time_unit_name(double units_per_second);

/// `t` as text without losing digits: the integer part exactly, then the fraction, in fixed
/// notation: its shortest round-trip digits ("1700000000.025", "1403636579758555648", "0.5"),
/// or `precision` >= 0 decimals ("0.500", rounded, carrying into the integer part).
std::string format_timestamp(const Timestamp& t, int precision = -1);

/// The note for a first time that looks_like_finer_unit (core/timestamp.hpp) when read as
/// seconds: "<input>:<line>: time <shown_time> read as seconds; it looks like ns (or us, ms):
/// give --time-unit".
std::string finer_unit_note(std::string_view input, std::size_t line, std::string_view shown_time);

}  // namespace rotkit::cli
