#include "utf8.hpp"

#include <cstdint>
#include <cstring>

namespace rotkit::io {

size_t utf8_sequence_length(std::string_view t) {
  const auto b = [&](size_t i) { return static_cast<unsigned char>(t[i]); };
  const unsigned char c = b(0);
  if (c == 0) return 0;
  if (c < 0x80) return 1;
  size_t n;
  unsigned lo = 0x80, hi = 0xbf;  // allowed range of the second byte
  if (c >= 0xc2 && c <= 0xdf) {
    n = 2;
  } else if (c >= 0xe0 && c <= 0xef) {
    n = 3;
    if (c == 0xe0) lo = 0xa0;
    if (c == 0xed) hi = 0x9f;  // no surrogates
  } else if (c >= 0xf0 && c <= 0xf4) {
    n = 4;
    if (c == 0xf0) lo = 0x90;
    if (c == 0xf4) hi = 0x8f;
  } else {
    return 0;
  }
  if (t.size() < n) return 0;
  if (b(1) < lo || b(1) > hi) return 0;
  for (size_t i = 2; i < n; ++i)
    if (b(i) < 0x80 || b(i) > 0xbf) return 0;
  return n;
}

bool is_text(std::string_view t) {
  constexpr uint64_t kOnes = 0x0101010101010101, kHighs = 0x8080808080808080;
  size_t i = 0;
  while (i < t.size()) {
    if (i + 8 <= t.size()) {
      // Eight ASCII bytes with no NUL at once: no byte >= 0x80 (a high bit) and none 0 (the
      // high bit of (x - 1..1) & ~x is set for some byte exactly when one is 0).
      uint64_t x;
      std::memcpy(&x, t.data() + i, 8);
      if (((x | ((x - kOnes) & ~x)) & kHighs) == 0) {
        i += 8;
        continue;
      }
    }
    const unsigned char c = static_cast<unsigned char>(t[i]);
    if (c >= 0x01 && c < 0x80) {
      ++i;
      continue;
    }
    const size_t n = utf8_sequence_length(t.substr(i));
    if (n == 0) return false;
    i += n;
  }
  return true;
}

}  // namespace rotkit::io
