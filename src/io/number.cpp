#include "number.hpp"

#include <fmt/compile.h>
#include <charconv>
#include <cstdlib>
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

bool is_json_number(std::string_view s) {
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
    return false;
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (!digits()) return false;
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == s.size();
}

void append_number(fmt::memory_buffer& out, double x, int precision) {
  x += 0.0;  // -0 -> +0
  if (precision < 0) {
    fmt::format_to(fmt::appender(out), FMT_COMPILE("{}"), x);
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
