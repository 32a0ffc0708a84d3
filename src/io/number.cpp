#include "number.hpp"

#include <charconv>
#include <iterator>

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
  // Out of range (1e400): from_chars reports it; the value is not representable, so it is an
  // error rather than a silent infinity or zero.
  return ec == std::errc();
}

void append_number(fmt::memory_buffer& out, double x, int precision) {
  x += 0.0;  // -0 -> +0
  if (precision < 0)
    fmt::format_to(std::back_inserter(out), "{}", x);
  else
    fmt::format_to(std::back_inserter(out), "{:.{}f}", x, precision);
}

}  // namespace rotkit::io
