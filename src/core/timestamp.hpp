#pragma once
/// Timestamps held exactly, and their arithmetic. Sensor logs write times as large integers
/// (EuRoC: nanoseconds since 1970, 19 digits) or as decimals (TUM: seconds with 6 or 9 decimals);
/// a double holds neither exactly (above 2^53 ns its spacing is 256 ns). A Timestamp keeps the
/// integer part of the number in an int64 and only the fraction in a double, and times are used
/// relative to an origin (the first sample): the integer parts are subtracted in integer
/// arithmetic before anything is converted to a double, so nanosecond steps stay exact.
/// A unit is given by its count per second: 1 (s), 1e3 (ms), 1e6 (us) or 1e9 (ns).
#include <cstdint>
#include <optional>

namespace rotkit {

/// A time in some unit: whole + frac, with whole an exact integer and |frac| < 1 of the same sign
/// as the number (whole and frac never of opposite signs).
struct Timestamp {
  std::int64_t whole = 0;
  double frac = 0.0;
};

/// `t - origin` in the unit of `units_per_second` converted to that many per second:
/// (double(t.whole - origin.whole) + (t.frac - origin.frac)) / units_per_second, the integer
/// difference exact (units_per_second 1 keeps the input's unit). nullopt when that difference
/// overflows int64.
std::optional<double> seconds_since(const Timestamp& t, const Timestamp& origin,
                                    double units_per_second);

/// `t` plus `units` (a count of t's unit), the integer part of `units` added exactly, the result
/// back to |frac| < 1 with the sign of the number. Precondition: |units| < 9e18 and the sum fits
/// an int64.
Timestamp add_units(const Timestamp& t, double units);

/// `t` in a unit of `from_units_per_second` converted to a unit of `to_units_per_second`, the
/// integer part exact as far as the new unit allows: ns to s divides the integer part exactly
/// (whole seconds and a fraction), s to ns multiplies it. nullopt when the result does not fit an
/// int64. The same unit returns `t` unchanged. Precondition: both units are one of the four.
std::optional<Timestamp> convert_time_unit(const Timestamp& t, double from_units_per_second,
                                           double to_units_per_second);

/// Times of one stream relative to an origin (its first sample's time), in a given unit: the
/// offset handling of every reader of timed rows.
class TimeAxis {
 public:
  /// `units_per_second`: the unit of the times given; relative() divides by it (1: offsets in
  /// the times' own unit).
  explicit TimeAxis(double units_per_second = 1.0) : units_per_second_(units_per_second) {}

  void set_origin(const Timestamp& origin) {
    origin_ = origin;
    has_origin_ = true;
  }
  /// seconds_since(t, origin(), units_per_second()). Precondition: has_origin().
  std::optional<double> relative(const Timestamp& t) const {
    return seconds_since(t, origin_, units_per_second_);
  }
  const Timestamp& origin() const { return origin_; }
  bool has_origin() const { return has_origin_; }
  double units_per_second() const { return units_per_second_; }

 private:
  double units_per_second_;
  Timestamp origin_;
  bool has_origin_ = false;
};

/// Whether a time read as seconds looks like a count of a finer unit (ns, us or ms since 1970): an
/// integer of magnitude at least 1e12 (31700 years in seconds; 2023 in ms is 1.7e12, in ns 1.7e18).
/// The heuristic behind "give --time-unit": a false positive only costs a note.
bool looks_like_finer_unit(const Timestamp& t_as_seconds);

/// Two inputs whose first times look like different units, and units that would make them agree.
struct UnitMismatch {
  double factor = 1.0;  ///< 1e3, 1e6 or 1e9: about |larger| / |smaller|
  bool a_larger = false;
  /// The suggested units per second of A and B. One input keeps its unit: the input with the
  /// larger numbers gets the unit `factor` times finer than the other's when that is at most ns,
  /// else the other gets the unit `factor` times coarser than the larger's.
  double units_per_second_a = 1.0;
  double units_per_second_b = 1.0;
};

/// First times `first_a` and `first_b` (both in A's unit, read as `units_per_second_a` and
/// `units_per_second_b`) whose magnitudes, both at least 1, differ by a factor within half a
/// decade of 1e3, 1e6 or 1e9: the inputs' times are in different units (A in ns and B in s makes
/// every B time about -1.7e18 relative to A's first). nullopt when they do not.
std::optional<UnitMismatch> detect_unit_mismatch(const Timestamp& first_a, const Timestamp& first_b,
                                                 double units_per_second_a,
                                                 double units_per_second_b);

}  // namespace rotkit
