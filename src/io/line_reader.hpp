#pragma once
/// Streaming line input: reads a file descriptor (or a string, for tests) in blocks with read(2),
/// so `tail -f` input is processed as it arrives, and hands out one line at a time without
/// copying. Memory is bounded by the block size and the longest line.
#include <cstddef>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace rotkit::io {

/// Where bytes come from.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  /// Reads up to n bytes; returns 0 at end of input. Throws InputError on a read error.
  virtual size_t read(char* buf, size_t n) = 0;
  /// A read can wait for bytes that are not there yet (a pipe, a terminal, a socket); false when
  /// every byte is there to read (a regular file, a string). Unknown sources may wait.
  virtual bool may_wait() const { return true; }
};

/// Opens `path` ("-" is stdin) for reading. Throws InputError naming the path for a missing file
/// or a directory. A closed stdin is a read error (cli::main never lets it be closed: it fails
/// first, see app.hpp).
std::unique_ptr<ByteSource> open_input(const std::string& path);

/// A source over a string, for tests and command-line values.
std::unique_ptr<ByteSource> string_source(std::string text);

class LineReader {
 public:
  explicit LineReader(std::unique_ptr<ByteSource> source, size_t block_size = 1 << 16);

  /// The next line without its "\n" (and without a "\r" before it); false at end of input.
  /// The view stays valid until the next call. A UTF-8 BOM at the start of input is skipped.
  bool next(std::string_view& line);

  /// Raw access, for the JSON document scanner: the unread bytes, reading more when none are
  /// buffered; empty at end of input. Do not mix with next() except after it.
  std::string_view peek();
  /// Marks the first n bytes of peek() as read.
  void consume(size_t n);

  /// Appends whole lines (each with its '\n'; one is added to a last unterminated line) to out
  /// until at least target_bytes were appended or the input ends, and no more than the line
  /// that crosses target_bytes; returns the number of lines appended (0 at end of input). For
  /// block-parallel processing after next() was used.
  size_t read_chunk(std::string& out, size_t target_bytes);

  /// 1-based number of the line last returned.
  size_t line_number() const { return line_number_; }

 private:
  bool fill();

  std::unique_ptr<ByteSource> source_;
  /// A byte buffer that is not zero-filled (a vector<char> of 128 KiB cost a memset and its page
  /// faults on every start, a tenth of a one-row run).
  class Bytes {
   public:
    explicit Bytes(size_t n) : p_(std::make_unique_for_overwrite<char[]>(n)), n_(n) {}
    char* data() { return p_.get(); }
    const char* data() const { return p_.get(); }
    size_t size() const { return n_; }
    /// Grows to n bytes, keeping the first `keep`.
    void grow(size_t n, size_t keep) {
      auto q = std::make_unique_for_overwrite<char[]>(n);
      std::memcpy(q.get(), p_.get(), keep);
      p_ = std::move(q);
      n_ = n;
    }

   private:
    std::unique_ptr<char[]> p_;
    size_t n_;
  };
  Bytes buf_;
  size_t begin_ = 0, end_ = 0;  // unread bytes are buf_[begin_, end_)
  size_t scanned_ = 0;          // bytes from begin_ already known to hold no '\n'
  size_t block_size_;
  size_t line_number_ = 0;
  bool eof_ = false;
  bool at_start_ = true;
};

}  // namespace rotkit::io
