// io/utf8: is_text on ASCII runs with one sequence at every offset (the eight-byte fast path and
// the byte-wise one meet at every alignment), utf8_sequence_length's edge cases.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "io/utf8.hpp"

using rotkit::io::is_text;
using rotkit::io::utf8_sequence_length;

TEST_CASE("is_text: one sequence anywhere in an ASCII run", "[utf8]") {
  // (bytes, well-formed UTF-8 without NUL)
  const std::vector<std::pair<std::string, bool>> sequences = {
      {"a", true},
      {"\x7f", true},
      {"\t\r\n", true},
      {"\xc3\xa9", true},          // é
      {"\xe2\x82\xac", true},      // €
      {"\xf0\x9f\x98\x80", true},  // U+1F600
      {"\xf4\x8f\xbf\xbf", true},  // U+10FFFF, the last code point
      {std::string(1, '\0'), false},
      {"\x80", false},              // a continuation byte alone
      {"\xc0\xaf", false},          // overlong '/'
      {"\xc3", false},              // truncated
      {"\xe2\x82", false},          // truncated
      {"\xed\xa0\x80", false},      // a surrogate
      {"\xf4\x90\x80\x80", false},  // above U+10FFFF
      {"\xff", false},
  };
  for (const auto& [seq, ok] : sequences) {
    for (size_t len = 0; len <= 40; ++len) {
      for (size_t at = 0; at <= len; ++at) {
        std::string text(len, 'x');
        text.insert(at, seq);
        INFO("sequence of " << seq.size() << " bytes at " << at << " of " << text.size());
        CHECK(is_text(text) == ok);
      }
    }
  }
  CHECK(is_text(""));
  CHECK(is_text(std::string(1000, ' ')));
  // A NUL or high byte in the last word of a long line, and right after it.
  std::string long_line(64, 'a');
  long_line[63] = '\0';
  CHECK_FALSE(is_text(long_line));
  long_line[63] = '\x80';
  CHECK_FALSE(is_text(long_line));
  long_line += "\xbf";  // \x80\xbf: two continuation bytes
  CHECK_FALSE(is_text(long_line));
}

TEST_CASE("utf8_sequence_length: lengths and the bounds of the second byte", "[utf8]") {
  CHECK(utf8_sequence_length("a") == 1);
  CHECK(utf8_sequence_length(std::string_view("\0", 1)) == 0);
  CHECK(utf8_sequence_length("\xc2\x80") == 2);
  CHECK(utf8_sequence_length("\xc1\xbf") == 0);          // overlong
  CHECK(utf8_sequence_length("\xe0\xa0\x80") == 3);      // U+0800
  CHECK(utf8_sequence_length("\xe0\x9f\xbf") == 0);      // overlong
  CHECK(utf8_sequence_length("\xed\x9f\xbf") == 3);      // U+D7FF
  CHECK(utf8_sequence_length("\xf0\x90\x80\x80") == 4);  // U+10000
  CHECK(utf8_sequence_length("\xf0\x8f\xbf\xbf") == 0);  // overlong
  CHECK(utf8_sequence_length("\xe2\x82") == 0);          // truncated
}
