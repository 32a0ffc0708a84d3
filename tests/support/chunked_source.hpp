#pragma once
/// A byte source for tests of the readers: it hands out its text in short reads, as a pipe or a
/// terminal may, so that lines and JSON values are split across reads everywhere. Header-only:
/// the fuzz harnesses (tests/fuzz, no Catch2, no test library) use it too.
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>

#include "io/line_reader.hpp"

namespace rotkit::testing {

class ChunkedSource : public io::ByteSource {
 public:
  /// How long each read is: at most `chunk` bytes (fixed), or 1 + (7 k mod chunk) bytes on the
  /// k-th read (cycling: every length from 1 to chunk, in a pattern). A chunk of 0 is no limit.
  enum class Sizes { fixed, cycling };

  ChunkedSource(std::string text, size_t chunk, Sizes sizes = Sizes::fixed)
      : text_(std::move(text)), chunk_(chunk), sizes_(sizes) {}
  size_t read(char* buf, size_t n) override {
    size_t want = n;
    if (chunk_ > 0) want = sizes_ == Sizes::fixed ? chunk_ : 1 + (reads_ * 7) % chunk_;
    ++reads_;
    const size_t k = std::min({n, want, text_.size() - pos_});
    std::memcpy(buf, text_.data() + pos_, k);
    pos_ += k;
    return k;
  }
  /// How many times read() was called.
  size_t reads() const { return reads_; }

 private:
  std::string text_;
  size_t chunk_;
  Sizes sizes_;
  size_t pos_ = 0;
  size_t reads_ = 0;
};

}  // namespace rotkit::testing
