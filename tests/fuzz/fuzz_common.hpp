#pragma once
/// Shared pieces of the fuzz harnesses: a reader of the fuzz input's bytes, a byte source that
/// hands out its text in fuzz-chosen chunk sizes, and a check that aborts (so libFuzzer, and the
/// corpus replay, report it as a crash).
#include <algorithm>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "io/line_reader.hpp"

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

/// Returns the text in chunks of 1 to `chunk` bytes, the sizes cycling through a pattern, so
/// that lines and JSON values are split across reads everywhere.
class ChunkedSource : public io::ByteSource {
 public:
  ChunkedSource(std::string text, size_t chunk) : text_(std::move(text)), chunk_(chunk) {}
  size_t read(char* buf, size_t n) override {
    const size_t want = chunk_ == 0 ? n : 1 + (calls_++ * 7) % chunk_;
    const size_t k = std::min({n, want, text_.size() - pos_});
    std::memcpy(buf, text_.data() + pos_, k);
    pos_ += k;
    return k;
  }

 private:
  std::string text_;
  size_t chunk_;
  size_t pos_ = 0;
  size_t calls_ = 0;
};

}  // namespace rotkit::fuzz
