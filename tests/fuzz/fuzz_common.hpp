#pragma once
/// Shared pieces of the fuzz harnesses: a reader of the fuzz input's bytes, a byte source that
/// hands out its text in fuzz-chosen chunk sizes (tests/support/chunked_source.hpp), and a check
/// that aborts (so libFuzzer, and the corpus replay, report it as a crash).
#include <algorithm>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

#include "../support/chunked_source.hpp"
#include "io/errors.hpp"
#include "io/line_reader.hpp"
#include "io/record_reader.hpp"

namespace rotkit::fuzz {

/// Reports a failed FUZZ_CHECK and aborts (libFuzzer and the replay report it as a crash).
[[noreturn]] inline void check_failed(const char* file, int line, const char* cond) {
  std::fprintf(stderr, "%s:%d: check failed: %s\n", file, line, cond);
  std::abort();
}
[[noreturn]] __attribute__((format(printf, 4, 5))) inline void check_failed(const char* file,
                                                                            int line,
                                                                            const char* cond,
                                                                            const char* fmt, ...) {
  std::fprintf(stderr, "%s:%d: check failed: %s\n", file, line, cond);
  va_list args;
  va_start(args, fmt);
  std::vfprintf(stderr, fmt, args);
  va_end(args);
  std::fputc('\n', stderr);
  std::abort();
}

/// Aborts with a message (an optional printf format and arguments) when cond is false; active
/// in every build type.
#define FUZZ_CHECK(cond, ...) \
  ((cond) ? void(0)           \
          : ::rotkit::fuzz::check_failed(__FILE__, __LINE__, #cond __VA_OPT__(, ) __VA_ARGS__))

/// Takes values from the front of the fuzz input; zeros when it runs out.
class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  size_t remaining() const { return size_ - pos_; }
  uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  /// An integer in [0, n).
  size_t pick(size_t n) { return n == 0 ? 0 : byte() % n; }
  double raw_double() {
    uint64_t bits = 0;
    const size_t k = std::min<size_t>(8, remaining());
    std::memcpy(&bits, data_ + pos_, k);
    pos_ += k;
    double x;
    std::memcpy(&x, &bits, sizeof x);
    return x;
  }
  /// The rest of the input as text.
  std::string_view rest() {
    const std::string_view s(reinterpret_cast<const char*>(data_ + pos_), size_ - pos_);
    pos_ = size_;
    return s;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

/// The text in reads of 1 to `chunk` bytes, the sizes cycling through a pattern.
inline std::unique_ptr<io::ByteSource> chunked(std::string text, size_t chunk) {
  return std::make_unique<testing::ChunkedSource>(std::move(text), chunk,
                                                  testing::ChunkedSource::Sizes::cycling);
}

/// Reads every record of `reader` over `text_size` bytes of input: on_record(rec) for each record
/// (whose line is checked to be 1 or more), on_error(e) for each io::ParseError. Every call
/// consumes input or ends it, so more than 2 * text_size + 16 calls is a loop: a failed check.
template <class OnRecord, class OnError>
void read_records(io::RecordReader& reader, size_t text_size, OnRecord&& on_record,
                  OnError&& on_error) {
  io::Record rec;
  const size_t max_calls = 2 * text_size + 16;
  for (size_t calls = 0;; ++calls) {
    FUZZ_CHECK(calls <= max_calls, "no end after %zu calls", calls);
    try {
      if (!reader.next(rec)) return;
    } catch (const io::ParseError& e) {
      on_error(e);
      continue;
    }
    FUZZ_CHECK(rec.line >= 1);
    on_record(rec);
  }
}

/// The number of lines of a text, a last line without '\n' included.
inline size_t count_lines(std::string_view text) {
  size_t n = 0;
  for (char c : text)
    n += c == '\n';
  return n + (!text.empty() && text.back() != '\n');
}

}  // namespace rotkit::fuzz
