// io/number: parsing with from_chars, shortest round-trip and fixed printing.
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "io/number.hpp"
#include "support/random.hpp"

using rotkit::io::append_number;
using rotkit::io::parse_double;
using rotkit::testing::Random;

namespace {

std::string print(double x, int precision = -1) {
  fmt::memory_buffer b;
  append_number(b, x, precision);
  return fmt::to_string(b);
}

bool parses(std::string_view text) {
  double x;
  return parse_double(text, x);
}

double parsed(std::string_view text) {
  double x = 12345.0;
  REQUIRE(parse_double(text, x));
  return x;
}

}  // namespace

TEST_CASE("parse_double reads plain numbers, and ignores spaces and tabs around them", "[number]") {
  const auto [text, want] = GENERATE(table<const char*, double>({
      {"0", 0.0},
      {"1", 1.0},
      {"-2.5", -2.5},
      {"+2.5", 2.5},
      {".5", 0.5},
      {"5.", 5.0},
      {"1e3", 1000.0},
      {"1E-3", 0.001},
      {"-1.5e+2", -150.0},
      {"0.1", 0.1},
      {"1700000000000000000", 1.7e18},
      {"0.7071067811865476", 0.7071067811865476},
      // surrounding spaces and tabs
      {"  1.5", 1.5},
      {"1.5  ", 1.5},
      {"\t-1.5\t", -1.5},
      {" +3 ", 3.0},
      {"2\r", 2.0},
  }));
  INFO(text);
  CHECK(parsed(text) == want);
}

TEST_CASE("parse_double rejects what is not exactly one number", "[number]") {
  const char* text = GENERATE(values<const char*>({
      "",
      "   ",
      "+",
      "-",
      "abc",
      "1.5x",
      "1 2",
      "1,5",
      "+-1",
      "++1",
      "--1",
      "0x10",
      "0x1p3",
      "1e",
      "e5",
      ".",
      "\"1\"",
  }));
  INFO(text);
  CHECK_FALSE(parses(text));
}

TEST_CASE("parse_double rejects values out of the double range", "[number]") {
  CHECK_FALSE(parses("1e400"));
  CHECK_FALSE(parses("-1e400"));
  CHECK_FALSE(parses("1e999999"));
  // The largest double and the smallest normal one are fine.
  CHECK(parsed("1.7976931348623157e308") == std::numeric_limits<double>::max());
  CHECK(parsed("2.2250738585072014e-308") == std::numeric_limits<double>::min());
  // Subnormals parse; a value below the smallest one reads as zero, as with strtod.
  CHECK(parsed("5e-324") == std::numeric_limits<double>::denorm_min());
  CHECK(parsed("1e-310") == 1e-310);
  CHECK(parsed("1e-400") == 0.0);
  CHECK(parsed("-1e-400") == 0.0);
  CHECK(parsed("0.0000001e-999") == 0.0);
  CHECK_FALSE(parses("1e400x"));
}

TEST_CASE("parse_double reads nan and inf (the core rejects them)", "[number]") {
  CHECK(std::isnan(parsed("nan")));
  CHECK(std::isnan(parsed("NaN")));
  CHECK(std::isnan(parsed("-nan")));
  CHECK(parsed("inf") == std::numeric_limits<double>::infinity());
  CHECK(parsed("-inf") == -std::numeric_limits<double>::infinity());
  CHECK(parsed("Infinity") == std::numeric_limits<double>::infinity());
  CHECK(parsed("+inf") == std::numeric_limits<double>::infinity());
  CHECK_FALSE(parses("nanx"));
  CHECK_FALSE(parses("infinit"));
}

TEST_CASE("json_number_length: the longest start of the text in JSON's number grammar",
          "[number]") {
  using rotkit::io::is_json_number;
  using rotkit::io::json_number_length;
  const std::pair<const char*, size_t> cases[] = {
      {"0", 1},     {"-0", 2},     {"12", 2},    {"-12.5", 5}, {"1e5", 3},
      {"1E+05", 5}, {"2.5e-3", 6}, {"0.000", 5}, {"1.", 1},    {"1.e5", 1},
      {"1e", 1},    {"1e+", 1},    {"1.5e", 3},  {"01", 1},    {"-01", 2},
      {"1,2", 1},   {"3]", 1},     {"4 ", 1},    {"1.5.5", 3}, {"", 0},
      {"-", 0},     {"+1", 0},     {".5", 0},    {"e5", 0},    {"x1", 0},
      {"nan", 0},   {"inf", 0},    {"-inf", 0},  {"1e5e5", 3}, {"123456789012345678901", 21}};
  for (const auto& [text, length] : cases) {
    INFO(text);
    CHECK(json_number_length(text) == length);
    CHECK(is_json_number(text) == (length > 0 && length == std::strlen(text)));
  }
}

TEST_CASE("append_number prints the shortest round-trip text", "[number]") {
  CHECK(print(0.0) == "0");
  CHECK(print(1.0) == "1");
  CHECK(print(-2.5) == "-2.5");
  CHECK(print(0.1) == "0.1");
  CHECK(print(0.7071067811865476) == "0.7071067811865476");
  CHECK(print(1.0 / 3.0) == "0.3333333333333333");
  CHECK(print(1e-20) == "1e-20");
  CHECK(print(std::numeric_limits<double>::max()) == "1.7976931348623157e+308");
  CHECK(print(std::numeric_limits<double>::denorm_min()) == "5e-324");
}

TEST_CASE("write_shortest writes what fmt's {} writes", "[number]") {
  // The layout is rotkit's own (Dragonbox's digits are fmt's): every branch against fmt itself.
  const auto same = [](double x) {
    char buf[rotkit::io::kShortestMax];
    const std::string ours(buf, rotkit::io::write_shortest(buf, x));
    const std::string fmts = fmt::format("{}", x);
    INFO(fmts);
    REQUIRE(ours == fmts);
  };
  const double specials[] = {0.0,
                             -0.0,
                             1.0,
                             -1.0,
                             0.5,
                             10.0,
                             100.0,
                             123456.0,
                             1e15,
                             9999999999999998.0,
                             1e16,
                             1.5e16,
                             1e17,
                             1e21,
                             1e22,
                             1e23,
                             1e99,
                             1e100,
                             1.5e100,
                             1e-4,
                             0.00012345678901234567,
                             9.999999999999999e-5,
                             1e-5,
                             1e-9,
                             1e-99,
                             1e-100,
                             2.2250738585072014e-308,
                             std::numeric_limits<double>::denorm_min(),
                             -std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::max(),
                             -std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::epsilon(),
                             0.1,
                             0.7071067811865476,
                             -0.7071067811865475,
                             3.141592653589793,
                             1.7e9,
                             1700000000000000000.0};
  for (const double x : specials)
    same(x);
  for (int k = -324; k <= 308; ++k) {  // powers of ten and their neighbours
    const double x = std::pow(10.0, k);
    same(x);
    same(std::nextafter(x, 0.0));
    same(std::nextafter(x, HUGE_VAL));
    if (std::isfinite(3.0 * x)) same(-3.0 * x);
  }
  Random rng(7);
  for (int i = 0; i < 300000; ++i) {  // any finite double
    const uint64_t u = rng.bits();
    double x;
    std::memcpy(&x, &u, sizeof x);
    if (std::isfinite(x)) same(x);
  }
  for (int i = 0; i < 300000; ++i) {  // values of rotations, and short decimals as in real logs
    same(rng.uniform(-1.0, 1.0));
    const double mantissa = rng.uniform(-1.0, 1.0);
    const int digits = rng.integer(1, 17), exp10 = rng.integer(-8, 18);
    same(std::round(mantissa * std::pow(10.0, digits)) * std::pow(10.0, exp10 - 9));
  }
}

TEST_CASE("append_number prints -0 as 0", "[number]") {
  CHECK(print(-0.0) == "0");
  CHECK(print(-0.0, 3) == "0.000");
  CHECK(print(-0.0, 0) == "0");
}

TEST_CASE("append_number with a precision prints fixed decimals", "[number]") {
  CHECK(print(1.0, 3) == "1.000");
  CHECK(print(0.7071067811865476, 6) == "0.707107");
  CHECK(print(-2.5, 1) == "-2.5");
  CHECK(print(2.5, 0) == "2");  // round half to even, as printf
  CHECK(print(1e-7, 3) == "0.000");
  CHECK(print(123456.789, 2) == "123456.79");
}

TEST_CASE("append_number with a precision never prints a negative zero", "[number]") {
  CHECK(print(-1e-7, 3) == "0.000");
  CHECK(print(-0.0004, 3) == "0.000");
  CHECK(print(-0.4, 0) == "0");
  CHECK(print(-0.0005, 3) == "-0.001");
  CHECK(print(-1e-300, 17) == "0.00000000000000000");
}

TEST_CASE("shortest text parses back to the same double", "[number]") {
  Random rng(42);
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    uint64_t u = rng.bits();
    double x;
    std::memcpy(&x, &u, sizeof x);
    if (!std::isfinite(x)) continue;
    const std::string s = print(x);
    double y = 0;
    INFO(s);
    REQUIRE(parse_double(s, y));
    if (x == 0.0) {
      CHECK(y == 0.0);
      CHECK_FALSE(std::signbit(y));
    } else {
      CHECK(y == x);
    }
    ++checked;
  }
  CHECK(checked > 19000);
  // Values typical of rotations.
  for (int i = 0; i < 20000; ++i) {
    const double x = rng.uniform(-1.0, 1.0);
    double y = 0;
    REQUIRE(parse_double(print(x), y));
    CHECK(y == x);
  }
}

TEST_CASE("rounding_half_unit: half a unit of the last digit written", "[number]") {
  using rotkit::io::rounding_half_unit;
  CHECK(rounding_half_unit("0.7071") == Approx(5e-5).epsilon(1e-12));
  CHECK(rounding_half_unit("7.071e-1") == Approx(5e-5).epsilon(1e-12));
  CHECK(rounding_half_unit(" -0.7071\r") == Approx(5e-5).epsilon(1e-12));
  CHECK(rounding_half_unit("+0.7071") == Approx(5e-5).epsilon(1e-12));
  CHECK(rounding_half_unit("1.000000e+00") == Approx(5e-7).epsilon(1e-12));
  CHECK(rounding_half_unit("9.043680e-12") == Approx(5e-19).epsilon(1e-12));
  CHECK(rounding_half_unit("1.5E+2") == Approx(5.0).epsilon(1e-12));
  CHECK(rounding_half_unit("5e-3") == Approx(5e-4).epsilon(1e-12));
  CHECK(rounding_half_unit(".5") == Approx(0.05).epsilon(1e-12));
  CHECK(rounding_half_unit("1.") == Approx(0.5).epsilon(1e-12));
  // Integers are taken as exact; what is not a plain decimal number has no rounding to tell.
  for (const char* exact : {"0", "-1", "12", "", ".", "-", "inf", "nan", "0x1p3", "\"0.5\"", "1e",
                            "1e+", "0.5x", "1,5"})
    CHECK(rounding_half_unit(exact) == 0.0);
}

TEST_CASE("rounding_half_units: fixed-notation fields share the most decimals", "[number]") {
  using rotkit::io::rounding_half_units;
  const auto units = [](std::vector<std::string_view> texts) {
    std::vector<double> out(texts.size(), -1.0);
    rounding_half_units(texts, out);
    return out;
  };
  // A fixed-decimals writer (TUM's %.4f).
  for (double h : units({"0.6132", "0.5962", "-0.3311", "-0.3986"}))
    CHECK(h == Approx(5e-5).epsilon(1e-12));
  // Shortest round-trip output: "0.5" beside "0.5003" is 0.5 itself, to the same 4 decimals.
  for (double h : units({"0.5", "0.5", "0.5", "0.5003"}))
    CHECK(h == Approx(5e-5).epsilon(1e-12));
  // Significant digits (%g, 5): each its own last digit at 5 significant digits, "1" for 1.0000.
  const auto g = units({"1", "0.00052502", "-0.0016983", "0.99968"});
  CHECK(g[0] == Approx(5e-5).epsilon(1e-12));
  CHECK(g[1] == Approx(5e-9).epsilon(1e-12));
  CHECK(g[2] == Approx(5e-8).epsilon(1e-12));
  CHECK(g[3] == Approx(5e-6).epsilon(1e-12));
  // Fixed decimals win where they are coarser: %.4f's "-0.0243" is 5e-5, not 5e-6.
  CHECK(units({"0.6132", "-0.0243"})[1] == Approx(5e-5).epsilon(1e-12));
  // A number with an exponent keeps its own last digit (%e); an integer beside numbers in fixed
  // notation is one of them, integers alone are exact, what is not a number gets 0.
  const auto mixed = units({"0.7071", "0", "1.000000e+00", "9.043680e-12", "nan"});
  CHECK(mixed[0] == Approx(5e-5).epsilon(1e-12));
  CHECK(mixed[1] == Approx(5e-5).epsilon(1e-12));
  CHECK(mixed[2] == Approx(5e-7).epsilon(1e-12));
  CHECK(mixed[3] == Approx(5e-19).epsilon(1e-12));
  CHECK(mixed[4] == 0.0);
  CHECK(units({"0", "1", "-1", "nan"}) == std::vector<double>{0.0, 0.0, 0.0, 0.0});
  // No number in fixed notation with a non-zero digit: no significant digits to go by.
  const auto zeros = units({"1", "0.0", "0.0", "0.0"});
  CHECK(zeros[0] == Approx(0.05).epsilon(1e-12));
  CHECK(zeros[1] == Approx(0.05).epsilon(1e-12));
}
