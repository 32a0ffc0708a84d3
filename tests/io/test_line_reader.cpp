// io/line_reader: block reads, line splitting, CRLF, BOM, long lines, any chunking of the source.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "io/errors.hpp"
#include "io/line_reader.hpp"
#include "support/chunked_source.hpp"

using rotkit::io::ByteSource;
using rotkit::io::LineReader;
using rotkit::io::string_source;
using rotkit::testing::ChunkedSource;

namespace {

std::vector<std::string> lines_of(std::unique_ptr<ByteSource> src, size_t block = 1 << 16) {
  LineReader r(std::move(src), block);
  std::vector<std::string> out;
  std::string_view line;
  while (r.next(line)) {
    out.emplace_back(line);
    REQUIRE(r.line_number() == out.size());
  }
  // Stays at the end.
  CHECK_FALSE(r.next(line));
  return out;
}

std::vector<std::string> lines_of(const std::string& text, size_t block = 1 << 16) {
  return lines_of(string_source(text), block);
}

using V = std::vector<std::string>;

}  // namespace

TEST_CASE("LineReader splits lines", "[line_reader]") {
  CHECK(lines_of("") == V{});
  CHECK(lines_of("a\n") == V{"a"});
  CHECK(lines_of("a\nb\n") == V{"a", "b"});
  CHECK(lines_of("\n") == V{""});
  CHECK(lines_of("\n\n") == V{"", ""});
  CHECK(lines_of("a\n\nb\n") == V{"a", "", "b"});
}

TEST_CASE("LineReader returns a last line without a final newline", "[line_reader]") {
  CHECK(lines_of("a") == V{"a"});
  CHECK(lines_of("a\nb") == V{"a", "b"});
  CHECK(lines_of("1,2,3\n4,5,6") == V{"1,2,3", "4,5,6"});
}

TEST_CASE("LineReader removes the CR of CRLF line ends", "[line_reader]") {
  CHECK(lines_of("a\r\nb\r\n") == V{"a", "b"});
  CHECK(lines_of("a\r\nb") == V{"a", "b"});
  CHECK(lines_of("a\r\nb\r") == V{"a", "b"});
  CHECK(lines_of("\r\n") == V{""});
  // Only one CR, only before the LF.
  CHECK(lines_of("a\r\r\n") == V{"a\r"});
  CHECK(lines_of("a\rb\n") == V{"a\rb"});
}

TEST_CASE("LineReader skips a UTF-8 BOM at the start only", "[line_reader]") {
  CHECK(lines_of("\xEF\xBB\xBF"
                 "a\nb\n") == V{"a", "b"});
  CHECK(lines_of("\xEF\xBB\xBF"
                 "a") == V{"a"});
  CHECK(lines_of("\xEF\xBB\xBF") == V{""});
  CHECK(lines_of("\xEF\xBB\xBF"
                 "a\r\nb\r\n") == V{"a", "b"});
  CHECK(lines_of("a\n\xEF\xBB\xBF"
                 "b\n") == V{"a",
                             "\xEF\xBB\xBF"
                             "b"});
  // A BOM split over several reads.
  CHECK(lines_of(std::make_unique<ChunkedSource>("\xEF\xBB\xBF"
                                                 "x,y\n1,2\n",
                                                 1)) == V{"x,y", "1,2"});
}

TEST_CASE("LineReader handles lines longer than the block size", "[line_reader]") {
  const std::string long1(100000, 'x');
  const std::string long2(3 * 4096 + 17, 'y');
  const std::string text = "short\n" + long1 + "\n" + long2 + "\nend";
  for (size_t block : {1, 2, 3, 7, 64, 4096, 1 << 16}) {
    INFO("block size " << block);
    CHECK(lines_of(text, block) == V{"short", long1, long2, "end"});
  }
}

TEST_CASE("LineReader works with tiny block sizes and 1-byte reads", "[line_reader]") {
  std::string text;
  V want;
  for (int i = 0; i < 200; ++i) {
    std::string line(static_cast<size_t>(i % 37), static_cast<char>('a' + i % 26));
    want.push_back(line);
    text += line + (i % 3 == 0 ? "\r\n" : "\n");
  }
  for (size_t block : {1, 2, 5, 16, 1000}) {
    for (size_t chunk : {1, 2, 3, 100, 100000}) {
      INFO("block " << block << ", chunk " << chunk);
      CHECK(lines_of(std::make_unique<ChunkedSource>(text, chunk), block) == want);
    }
  }
}

TEST_CASE("LineReader CR and LF split across reads", "[line_reader]") {
  for (size_t chunk = 1; chunk <= 6; ++chunk) {
    INFO("chunk " << chunk);
    CHECK(lines_of(std::make_unique<ChunkedSource>("ab\r\ncd\r\n\r\nef", chunk), 1) ==
          V{"ab", "cd", "", "ef"});
  }
}

TEST_CASE("LineReader reads in blocks, not the whole input at once", "[line_reader]") {
  std::string text;
  for (int i = 0; i < 1000; ++i)
    text += "1,2,3,4\n";
  auto src = std::make_unique<ChunkedSource>(text, 1 << 20);
  ChunkedSource* raw = src.get();
  LineReader r(std::move(src), 64);
  std::string_view line;
  REQUIRE(r.next(line));
  CHECK(line == "1,2,3,4");
  CHECK(raw->reads() == 1);  // the first line came from the first block
  size_t n = 1;
  while (r.next(line))
    ++n;
  CHECK(n == 1000);
  CHECK(raw->reads() > 10);
}

TEST_CASE("LineReader read_chunk: whole lines, at least the target, at most one line more",
          "[line_reader]") {
  // Lines of 1 to 40 bytes and one of 5000 (longer than the buffer and than the target).
  std::string text;
  size_t longest = 0;
  for (int i = 0; i < 20000; ++i) {
    const std::string line = i == 7777 ? std::string(5000, 'x') : std::string(1 + i % 40, 'a');
    longest = std::max(longest, line.size() + 1);
    text += line + "\n";
  }
  text += "last";  // unterminated: read_chunk adds its newline
  for (const size_t buffer : {size_t{64}, size_t{4096}, size_t{1} << 18}) {
    for (const size_t target : {size_t{1}, size_t{1000}, size_t{65536}}) {
      LineReader r(std::make_unique<ChunkedSource>(text, 777), buffer);
      std::string_view line;
      REQUIRE(r.next(line));  // read_chunk follows next(), as in a block-parallel run
      std::string all(line);
      all += '\n';
      size_t lines = 1;
      std::string chunk;
      while (const size_t n = r.read_chunk(chunk, target)) {
        INFO("buffer " << buffer << ", target " << target << ", chunk " << chunk.size());
        REQUIRE(chunk.back() == '\n');
        CHECK(static_cast<size_t>(std::count(chunk.begin(), chunk.end(), '\n')) == n);
        // Below the target only at the end of the input; past it by less than the crossing line.
        const size_t last_line = chunk.size() - 1 - chunk.rfind('\n', chunk.size() - 2);
        if (chunk.size() < target) CHECK(all.size() + chunk.size() == text.size() + 1);
        if (chunk.size() > target) CHECK(chunk.size() - last_line < target);
        lines += n;
        all += chunk;
        chunk.clear();
        CHECK(r.line_number() == lines);
      }
      CHECK(all == text + "\n");
      CHECK(lines == 20001);
    }
  }
}

TEST_CASE("LineReader peek and consume give the raw bytes", "[line_reader]") {
  LineReader r(std::make_unique<ChunkedSource>("head\n[1,2]\n[3,4]", 3), 4);
  std::string_view line;
  REQUIRE(r.next(line));
  CHECK(line == "head");
  std::string rest;
  while (true) {
    const std::string_view p = r.peek();
    if (p.empty()) break;
    rest.append(p.substr(0, 1));
    r.consume(1);
  }
  CHECK(rest == "[1,2]\n[3,4]");
  CHECK(r.peek().empty());
}

TEST_CASE("open_input reports missing files and directories", "[line_reader]") {
  using rotkit::io::InputError;
  using rotkit::io::open_input;
  try {
    open_input("/nonexistent/rotkit-test-file");
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "/nonexistent/rotkit-test-file: cannot open: No such file or directory");
  }
  try {
    open_input("/");
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "/: is a directory");
  }
}

TEST_CASE("open_input reads a file", "[line_reader]") {
  const std::string path = std::string(ROTKIT_TEST_DIR) + "/io/test_line_reader.cpp";
  const V lines = lines_of(rotkit::io::open_input(path));
  REQUIRE(lines.size() > 10);
  CHECK(lines[0].rfind("// io/line_reader", 0) == 0);
}
