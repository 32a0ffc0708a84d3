#include "number.hpp"

#include <fmt/compile.h>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <string>

namespace rotkit::io {

bool parse_double(std::string_view text, double& out) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t'))
    text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r'))
    text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && (text.front() == '-' || text.front() == '+')) return false;
  }
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  if (ptr != end) return false;
  if (ec == std::errc()) return true;
  // Out of range. Too large (1e400) is not representable: an error rather than a silent
  // infinity. Too small (1e-400) reads as zero, as strtod reads it (the rare path uses strtod
  // to tell the two apart; rotkit never changes the C locale).
  const std::string copy(text);
  const double v = std::strtod(copy.c_str(), nullptr);
  if (v != 0.0) return false;
  out = v;
  return true;
}

NumberDigits number_digits(std::string_view text) {
  size_t i = 0;
  const auto skip_blanks = [&] {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r'))
      ++i;
  };
  // Digits; `first_nonzero`: the index in text of the first non-zero digit of the mantissa.
  size_t first_nonzero = std::string_view::npos;
  const auto digits = [&] {
    const size_t start = i;
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i)
      if (text[i] != '0' && first_nonzero == std::string_view::npos) first_nonzero = i;
    return i - start;
  };
  NumberDigits out;
  skip_blanks();
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  const size_t integer_start = i;
  const size_t integer_digits = digits();
  size_t mantissa_digits = integer_digits;
  bool point = false;
  long places = 0;
  if (i < text.size() && text[i] == '.') {
    ++i;
    point = true;
    places = static_cast<long>(digits());
    mantissa_digits += static_cast<size_t>(places);
  }
  if (first_nonzero != std::string_view::npos) {
    out.nonzero = true;
    // Integer digit j (0-based) is at power integer_digits - 1 - j; fraction digit j at -(j + 1).
    const long offset = static_cast<long>(first_nonzero - integer_start);
    out.leading = offset < static_cast<long>(integer_digits)
                      ? static_cast<long>(integer_digits) - 1 - offset
                      : -(offset - static_cast<long>(integer_digits));
  }
  if (mantissa_digits == 0) return NumberDigits{};
  bool exponent = false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    const bool negative = i < text.size() && text[i] == '-';
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    long e = 0;
    const size_t start = i;
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i)
      e = std::min(e * 10 + (text[i] - '0'), 100000L);
    if (i == start) return NumberDigits{};
    places += negative ? e : -e;
    exponent = true;
  }
  skip_blanks();
  if (i != text.size()) return NumberDigits{};
  out.notation = exponent ? NumberDigits::Notation::exponent
                 : point  ? NumberDigits::Notation::fixed
                          : NumberDigits::Notation::integer;
  out.places = places;
  return out;
}

namespace {

double half_unit_at(long places) {
  return 0.5 * std::pow(10.0, static_cast<double>(-places));
}

}  // namespace

double rounding_half_unit(std::string_view text) {
  const NumberDigits d = number_digits(text);
  const bool rounded =
      d.notation == NumberDigits::Notation::fixed || d.notation == NumberDigits::Notation::exponent;
  return rounded ? half_unit_at(d.places) : 0.0;
}

void rounding_half_units(std::span<const std::string_view> texts, std::span<double> out) {
  const size_t n = std::min(texts.size(), out.size());
  long most_places = 0, most_significant = 0;
  bool any_fixed = false;
  for (size_t k = 0; k < n; ++k) {
    const NumberDigits d = number_digits(texts[k]);
    out[k] = d.notation == NumberDigits::Notation::exponent ? half_unit_at(d.places) : 0.0;
    if (d.notation != NumberDigits::Notation::fixed) continue;
    most_places = any_fixed ? std::max(most_places, d.places) : d.places;
    if (d.nonzero) most_significant = std::max(most_significant, d.leading + d.places + 1);
    any_fixed = true;
  }
  // Integers join the numbers in fixed notation ("1" for 1.0000), when there are any.
  for (size_t k = 0; k < n && any_fixed; ++k) {
    const NumberDigits d = number_digits(texts[k]);
    if (d.notation != NumberDigits::Notation::fixed &&
        d.notation != NumberDigits::Notation::integer)
      continue;
    out[k] = half_unit_at(most_places);
    // Its last digit were it written to most_significant significant digits (when a number in
    // fixed notation shows how many: "0.0" beside "1" does not).
    if (d.nonzero && most_significant > 0)
      out[k] = std::max(out[k], half_unit_at(most_significant - 1 - d.leading));
  }
}

size_t json_number_length(std::string_view s) {
  size_t i = 0;
  const auto digits = [&] {
    const size_t start = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9')
      ++i;
    return i > start;
  };
  if (i < s.size() && s[i] == '-') ++i;
  if (i < s.size() && s[i] == '0')
    ++i;
  else if (!digits())
    return 0;
  // A fraction or exponent that does not complete ends the number before it: "1." is not one.
  const size_t integer_end = i;
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (!digits()) return integer_end;
  }
  const size_t fraction_end = i;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digits()) return fraction_end;
  }
  return i;
}

namespace {

constexpr char kDigitPairs[] =
    "0001020304050607080910111213141516171819202122232425262728293031323334353637383940414243444546"
    "4748495051525354555657585960616263646566676869707172737475767778798081828384858687888990919293"
    "949596979899";

/// Writes v < 10^8 as exactly 8 digits (leading zeros kept) at p: four independent pairs.
void write8(char* p, uint32_t v) {
  const uint32_t hi = v / 10000, lo = v % 10000;
  std::memcpy(p, kDigitPairs + 2 * (hi / 100), 2);
  std::memcpy(p + 2, kDigitPairs + 2 * (hi % 100), 2);
  std::memcpy(p + 4, kDigitPairs + 2 * (lo / 100), 2);
  std::memcpy(p + 6, kDigitPairs + 2 * (lo % 100), 2);
}

/// Writes the decimal digits of v < 10^8 ending at `end`; returns where they start.
char* digits_before(char* end, uint32_t v) {
  while (v >= 100) {
    end -= 2;
    std::memcpy(end, kDigitPairs + 2 * (v % 100), 2);
    v /= 100;
  }
  if (v >= 10) {
    end -= 2;
    std::memcpy(end, kDigitPairs + 2 * v, 2);
  } else {
    *--end = static_cast<char>('0' + v);
  }
  return end;
}

/// Writes the decimal digits of n < 10^17 (a Dragonbox significand of a double) ending at
/// `end`, 16 bytes after a buffer start at least; returns where they start. Cut in 8-digit
/// chunks: a short dependency chain, not one division per digit pair.
char* significand_before(char* end, uint64_t n) {
  constexpr uint64_t e8 = 100000000;
  if (n < e8) return digits_before(end, static_cast<uint32_t>(n));
  write8(end - 8, static_cast<uint32_t>(n % e8));
  n /= e8;
  if (n < e8) return digits_before(end - 8, static_cast<uint32_t>(n));
  write8(end - 16, static_cast<uint32_t>(n % e8));
  return digits_before(end - 16, static_cast<uint32_t>(n / e8));
}

}  // namespace

char* write_shortest(char* p, double x) {
  if (x == 0.0) {  // +0 and -0 (fmt prints "-0")
    if (std::signbit(x)) *p++ = '-';
    *p++ = '0';
    return p;
  }
  if (std::signbit(x)) {
    *p++ = '-';
    x = -x;
  }
  // The shortest decimal significand and exponent that read back to x (Dragonbox, as fmt).
  const auto dec = fmt::detail::dragonbox::to_decimal(x);
  char buf[24];
  char* const end = buf + sizeof buf;
  const char* digits = significand_before(end, dec.significand);
  const int n = static_cast<int>(end - digits);
  const int e = dec.exponent;  // x = digits * 10^e
  const int sci_exp = e + n - 1;
  if (sci_exp < -4 || sci_exp >= 16) {  // d.ddde+XX, as fmt for exponents outside [-4, 16)
    *p++ = digits[0];
    if (n > 1) {
      *p++ = '.';
      std::memcpy(p, digits + 1, n - 1);
      p += n - 1;
    }
    *p++ = 'e';
    int ae = sci_exp;
    if (ae < 0) {
      *p++ = '-';
      ae = -ae;
    } else {
      *p++ = '+';
    }
    if (ae >= 100) {
      *p++ = static_cast<char>('0' + ae / 100);
      ae %= 100;
    }
    std::memcpy(p, kDigitPairs + 2 * ae, 2);
    return p + 2;
  }
  if (e >= 0) {  // 1234e2 -> 123400
    std::memcpy(p, digits, n);
    p += n;
    std::memset(p, '0', e);
    return p + e;
  }
  const int int_digits = n + e;
  if (int_digits > 0) {  // 1234e-2 -> 12.34
    std::memcpy(p, digits, int_digits);
    p += int_digits;
    *p++ = '.';
    std::memcpy(p, digits + int_digits, -e);
    return p - e;
  }
  *p++ = '0';  // 1234e-6 -> 0.001234
  *p++ = '.';
  std::memset(p, '0', -int_digits);
  p -= int_digits;
  std::memcpy(p, digits, n);
  return p + n;
}

void append_number(fmt::memory_buffer& out, double x, int precision) {
  x += 0.0;  // -0 -> +0
  if (precision < 0) {
    if (!std::isfinite(x)) {
      fmt::format_to(fmt::appender(out), FMT_COMPILE("{}"), x);
      return;
    }
    const size_t start = out.size();
    out.resize(start + kShortestMax);
    out.resize(write_shortest(out.data() + start, x) - out.data());
    return;
  }
  const size_t start = out.size();
  fmt::format_to(fmt::appender(out), FMT_COMPILE("{:.{}f}"), x, precision);
  // A small negative value rounds to "-0.000": print it as "0.000", as -0 prints as 0.
  if (out[start] != '-') return;
  for (size_t i = start + 1; i < out.size(); ++i)
    if (out[i] != '0' && out[i] != '.') return;
  std::copy(out.begin() + start + 1, out.end(), out.begin() + start);
  out.resize(out.size() - 1);
}

}  // namespace rotkit::io
