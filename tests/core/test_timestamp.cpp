// Exact timestamps: offsets from an origin, unit conversion, adding an offset, and the unit
// heuristics. Reference differences computed with Python's integers.
#include <catch2/catch.hpp>
#include <cstdint>
#include <limits>
#include <optional>

#include "core/timestamp.hpp"

namespace {

using rotkit::add_units;
using rotkit::convert_time_unit;
using rotkit::detect_unit_mismatch;
using rotkit::looks_like_finer_unit;
using rotkit::seconds_since;
using rotkit::TimeAxis;
using rotkit::Timestamp;
using rotkit::UnitMismatch;

constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();

}  // namespace

TEST_CASE("seconds_since subtracts nanosecond integers exactly", "[timestamp]") {
  // EuRoC stamps 5 ms apart: 1403636579763555584 - 1403636579758555648 = 4999936 ns. As
  // doubles both round to multiples of 256 ns and the difference would be 5000192 ns.
  const Timestamp t0{1403636579758555648, 0.0};
  const Timestamp t1{1403636579763555584, 0.0};
  CHECK(seconds_since(t1, t0, 1e9) == 4999936e-9);
  CHECK(seconds_since(t1, t0, 1.0) == 4999936.0);  // in the times' own unit
  CHECK(seconds_since(t0, t1, 1e9) == -4999936e-9);
  CHECK(seconds_since(t0, t0, 1e9) == 0.0);
  // Fractions: 1700000000.25 - 1699999999.75 = 0.5 s.
  CHECK(seconds_since(Timestamp{1700000000, 0.25}, Timestamp{1699999999, 0.75}, 1.0) == 0.5);
  // An integer difference beyond int64.
  CHECK_FALSE(seconds_since(Timestamp{kMax, 0.0}, Timestamp{-1, 0.0}, 1.0));
  CHECK_FALSE(seconds_since(Timestamp{-kMax, 0.0}, Timestamp{2, 0.0}, 1.0));
}

TEST_CASE("add_units keeps the integer part exact and |frac| < 1 with the number's sign",
          "[timestamp]") {
  struct Case {
    Timestamp t;
    double units;
    Timestamp expected;
  };
  const Case cases[] = {
      {{1403636579758555648, 0.0}, 50000000.0, {1403636579808555648, 0.0}},  // 20 Hz in ns
      {{1, 0.5}, 0.75, {2, 0.25}},                                           // 2.25: carry
      {{-1, -0.5}, 0.75, {0, -0.75}},                                        // -0.75
      {{-2, -0.25}, 3.5, {1, 0.25}},                                         // 1.25
      {{0, 0.0}, 2.5, {2, 0.5}},                                             // 2.5
      {{5, 0.0}, -0.25, {4, 0.75}},                                          // 4.75
      {{-5, 0.0}, -0.25, {-5, -0.25}},                                       // -5.25
      {{0, 0.5}, -1.75, {-1, -0.25}},                                        // -1.25
      {{0, -0.5}, -0.75, {-1, -0.25}},                                       // -1.25: borrow
  };
  for (const Case& c : cases) {
    INFO(c.t.whole << " + " << c.t.frac << " + " << c.units);
    const Timestamp r = add_units(c.t, c.units);
    CHECK(r.whole == c.expected.whole);
    CHECK(r.frac == c.expected.frac);
  }
}

TEST_CASE("convert_time_unit: exact integer parts between s, ms, us and ns", "[timestamp]") {
  // ns to s: 1403636579758555648 ns = 1403636579 s + 0.758555648 s.
  const std::optional<Timestamp> s = convert_time_unit(Timestamp{1403636579758555648, 0.0}, 1e9, 1);
  REQUIRE(s);
  CHECK(s->whole == 1403636579);
  CHECK(s->frac == Approx(0.758555648).epsilon(1e-15));
  // Negative: C++ division truncates, so whole and frac keep the number's sign.
  const std::optional<Timestamp> neg = convert_time_unit(Timestamp{-1500000000, 0.0}, 1e9, 1);
  REQUIRE(neg);
  CHECK(neg->whole == -1);
  CHECK(neg->frac == -0.5);
  // s to ns: 1700000000.025 s = 1700000000025000000 ns (0.025 * 1e9 rounds to 25000000 exactly).
  const std::optional<Timestamp> ns = convert_time_unit(Timestamp{1700000000, 0.025}, 1, 1e9);
  REQUIRE(ns);
  CHECK(ns->whole == 1700000000025000000);
  CHECK(ns->frac == 0.0);
  // ms to us and back.
  const std::optional<Timestamp> us = convert_time_unit(Timestamp{12, 0.5}, 1e3, 1e6);
  REQUIRE(us);
  CHECK(us->whole == 12500);
  const std::optional<Timestamp> ms = convert_time_unit(*us, 1e6, 1e3);
  REQUIRE(ms);
  CHECK(ms->whole == 12);
  CHECK(ms->frac == 0.5);
  // The same unit is the identity; a result beyond int64 is refused.
  const std::optional<Timestamp> same = convert_time_unit(Timestamp{7, 0.125}, 1e6, 1e6);
  REQUIRE(same);
  CHECK(same->whole == 7);
  CHECK(same->frac == 0.125);
  CHECK_FALSE(convert_time_unit(Timestamp{9'000'000'000'000'000'000, 0.0}, 1e3, 1e6));
  // 9223372036854775 * 1000 fits, plus the fraction's 999 it does not.
  CHECK_FALSE(convert_time_unit(Timestamp{kMax / 1000, 0.9999}, 1, 1e3));
}

TEST_CASE("time axis: offsets from its origin in its unit", "[timestamp]") {
  TimeAxis axis(1e9);
  CHECK_FALSE(axis.has_origin());
  axis.set_origin(Timestamp{1403636579758555648, 0.0});
  CHECK(axis.has_origin());
  CHECK(axis.units_per_second() == 1e9);
  CHECK(axis.origin().whole == 1403636579758555648);
  CHECK(axis.relative(Timestamp{1403636579763555584, 0.0}) == 4999936e-9);
  CHECK(axis.relative(axis.origin()) == 0.0);
  CHECK_FALSE(axis.relative(Timestamp{-kMax, 0.0}));
}

TEST_CASE("an integer of at least 1e12 read as seconds looks like a finer unit", "[timestamp]") {
  CHECK(looks_like_finer_unit(Timestamp{1'000'000'000'000, 0.0}));
  CHECK(looks_like_finer_unit(Timestamp{1700000000000000000, 0.0}));  // ns since 1970
  CHECK(looks_like_finer_unit(Timestamp{-1'000'000'000'000, 0.0}));
  CHECK_FALSE(looks_like_finer_unit(Timestamp{999'999'999'999, 0.0}));
  CHECK_FALSE(looks_like_finer_unit(Timestamp{1700000000, 0.0}));         // s since 1970
  CHECK_FALSE(looks_like_finer_unit(Timestamp{1'000'000'000'000, 0.5}));  // has a fraction
}

TEST_CASE("first times 1e3, 1e6 or 1e9 apart are a unit mismatch", "[timestamp]") {
  // A in ns, B in s, both read as s: A is 1e9 times larger; A gets ns, B keeps s.
  std::optional<UnitMismatch> m =
      detect_unit_mismatch(Timestamp{1700000000000000000, 0.0}, Timestamp{1700000000, 0.0}, 1, 1);
  REQUIRE(m);
  CHECK(m->factor == 1e9);
  CHECK(m->a_larger);
  CHECK(m->units_per_second_a == 1e9);
  CHECK(m->units_per_second_b == 1);
  // Both given as ns, B's numbers 1e3 larger: a unit 1e3 times finer than ns is not offered, so
  // B keeps ns and A gets the unit 1e3 times coarser, us.
  m = detect_unit_mismatch(Timestamp{1700000000, 0.0}, Timestamp{1700000000000, 0.0}, 1e9, 1e9);
  REQUIRE(m);
  CHECK(m->factor == 1e3);
  CHECK_FALSE(m->a_larger);
  CHECK(m->units_per_second_a == 1e6);
  CHECK(m->units_per_second_b == 1e9);
  // Both given as ms, A's numbers 1e3 larger: A gets the unit 1e3 times finer than B's ms, us.
  m = detect_unit_mismatch(Timestamp{1700000000000, 0.0}, Timestamp{1700000000, 0.0}, 1e3, 1e3);
  REQUIRE(m);
  CHECK(m->factor == 1e3);
  CHECK(m->a_larger);
  CHECK(m->units_per_second_a == 1e6);
  CHECK(m->units_per_second_b == 1e3);
  // Within half a decade of 1e3 is a mismatch (10^2.6), beyond it not (10^2.4), nor 1e12.
  CHECK(detect_unit_mismatch(Timestamp{398, 0.0}, Timestamp{1, 0.0}, 1, 1));
  CHECK_FALSE(detect_unit_mismatch(Timestamp{251, 0.0}, Timestamp{1, 0.0}, 1, 1));
  CHECK_FALSE(detect_unit_mismatch(Timestamp{1'000'000'000'000, 0.0}, Timestamp{1, 0.0}, 1, 1));
  // Equal magnitudes, or a time below 1 (a log that starts at 0), are no evidence.
  CHECK_FALSE(detect_unit_mismatch(Timestamp{1700000000, 0.0}, Timestamp{1700000100, 0.0}, 1, 1));
  CHECK_FALSE(detect_unit_mismatch(Timestamp{0, 0.5}, Timestamp{1000, 0.0}, 1, 1));
}
