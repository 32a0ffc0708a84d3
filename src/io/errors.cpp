#include "errors.hpp"

#include <fmt/format.h>

#include "utf8.hpp"

namespace rotkit::io {

std::string ParseError::located() const {
  std::string s = input_;
  if (line_ > 0) s += fmt::format(":{}", line_);
  if (line_ > 0 && !field_.empty()) s += ":" + field_;
  s += ": ";
  s += what();
  return s;
}

std::string printable(std::string_view text, size_t max_len) {
  std::string out;
  size_t i = 0;
  while (i < text.size() && out.size() < max_len) {
    const size_t n = utf8_sequence_length(text.substr(i));
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (n == 1 && c >= 0x20 && c != 0x7f) {
      out += text[i];
    } else if (n > 1) {
      out.append(text.substr(i, n));
    } else {
      out += fmt::format("\\x{:02x}", c);
      i += 1;
      continue;
    }
    i += n;
  }
  if (i < text.size()) out += "...";
  return out;
}

}  // namespace rotkit::io
