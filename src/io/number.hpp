#pragma once
/// Number parsing and printing for the stream formats: std::from_chars in, fmt's shortest
/// round-trip (or fixed precision) out. No locale, no iostream.
#include <cstddef>
#include <span>
#include <string_view>

#include <fmt/format.h>

namespace rotkit::io {

/// Parses the whole of `text` (surrounding spaces and tabs ignored; a leading '+' allowed) as a
/// double. Accepts what strtod accepts in the C locale except hex floats; "nan", "inf" parse (the
/// core rejects them). A value too large for a double (1e400) is rejected; one too small (1e-400)
/// reads as 0. Returns false when the text is not exactly one number.
bool parse_double(std::string_view text, double& out);

/// How the text of a number ends: in fixed notation ("0.7071": 4 decimal places), with an
/// exponent ("7.071e-1": its last digit at 4 places too; "1e2": at -2), as an integer ("0",
/// "-1"), or none: text that is not a plain decimal number (inf, nan, hex, quoted). Surrounding
/// blanks and a sign are allowed.
struct NumberDigits {
  enum class Notation { none, integer, fixed, exponent };
  Notation notation = Notation::none;
  long places = 0;  ///< decimal places of the last digit (fixed, exponent)
  /// integer, fixed: the power of ten of the first non-zero digit (-2 for "0.0243", 0 for "1"),
  /// and whether there is one ("0.0000" has none).
  long leading = 0;
  bool nonzero = false;
};
NumberDigits number_digits(std::string_view text);

/// The most a value written as `text` can differ from the value it was rounded from: half a unit
/// of its last digit, 0.5e-4 for "0.7071" and "7.071e-1", 5e-7 for "1.000000e+00"; 0 for an
/// integer (taken as exact) and for text that is not a plain decimal number.
double rounding_half_unit(std::string_view text);

/// The half units of numbers written together (a rotation's fields), into out (as many as
/// texts), for a writer that wrote them all to one number of decimals (%.4f: "0.6132",
/// "-0.0243") or of significant digits (%g: "0.99968", "0.013457", "0.5" for 0.50000): those in
/// fixed notation get the larger of half a unit at the most decimals any of them has and half a
/// unit of their own last significant digit at the most significant digits any of them has.
/// So "0.5" beside "0.5003" is 0.5000 (shortest round-trip output wrote it for 0.5 itself, not
/// for 0.5 rounded to a decimal), and "1" beside "0.00052502" is 1.0000 (%g). Integers among
/// no number in fixed notation stay exact ("1,1,0,0"), numbers with an exponent keep their own
/// digits (as %e writes), what is not a number gets 0.
void rounding_half_units(std::span<const std::string_view> texts, std::span<double> out);

/// Length of the longest start of text that is a number in JSON's grammar,
/// -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?, or 0 when none is ("1." and "1e" are not).
size_t json_number_length(std::string_view text);

/// True when text is a number in JSON's grammar (the whole of it).
inline bool is_json_number(std::string_view text) {
  const size_t n = json_number_length(text);
  return n > 0 && n == text.size();
}

/// Longest text write_shortest writes: "-1.2345678901234567e-308" is 24 characters.
inline constexpr size_t kShortestMax = 24;

/// Writes finite x at p as the shortest text that reads back to x, character for character as
/// fmt's "{}" writes it (fixed notation for decimal exponents in [-4, 16), else d.ddde+XX; as
/// Python's repr but for integral values: 1, not 1.0): Dragonbox's digits (fmt's) laid out
/// here, without fmt's general float formatting, which every number would otherwise go through.
/// Writes at most kShortestMax characters; returns the end. Precondition: x finite.
char* write_shortest(char* p, double x);

/// Appends x to out: shortest round-trip text when precision < 0, else fixed with `precision`
/// decimals. -0 prints as 0.
void append_number(fmt::memory_buffer& out, double x, int precision);

}  // namespace rotkit::io
