#pragma once
/// Buffered output and the row writer for every output format.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

namespace rotkit::io {

/// Buffered output to a file descriptor or a string. Flushes when the buffer is full, after each
/// row when line-buffered, and at the end. Throws BrokenPipe on EPIPE and WriteError otherwise.
///
/// Asynchronous mode (set_async, file descriptors only): numbers given to number() are kept as
/// binary values with their place in the text, and a second thread formats them into the text
/// and writes the blocks, in order, while the caller goes on with the next rows. The bytes
/// written are the same as in the synchronous mode. flush() returns when everything handed over
/// is written; a write error of the thread is thrown by the next row_done() or flush().
class OutputSink {
 public:
  /// To a file descriptor (not owned).
  explicit OutputSink(int fd, bool line_buffered = false);
  /// To a string (tests).
  explicit OutputSink(std::string* target);
  ~OutputSink();
  OutputSink(const OutputSink&) = delete;
  OutputSink& operator=(const OutputSink&) = delete;

  fmt::memory_buffer& buffer() { return buf_; }
  /// Appends x as append_number(buffer(), x, precision) does, now or on the writer thread.
  void number(double x, int precision) {
    if (async_)
      numbers_.push_back(Deferred{buf_.size(), x, precision});
    else
      append_now(x, precision);
  }
  /// Called after each row: flushes when the buffer is large or the sink is line-buffered.
  void row_done() {
    if (line_buffered_)
      flush();
    else if (buf_.size() + numbers_.size() * kBytesPerNumber >= kFlushAt)
      hand_over(false);
  }
  void flush() { hand_over(true); }
  bool line_buffered() const { return line_buffered_; }
  void set_line_buffered(bool on) { line_buffered_ = on; }
  /// Formats and writes on a second thread from now on (ignored for a string target). Call it
  /// before the first number.
  void set_async(bool on);
  bool async() const { return async_ != nullptr; }

 private:
  struct Deferred {
    size_t offset;  ///< where in the text the number goes
    double x;
    int precision;
  };
  struct Async;
  static constexpr size_t kFlushAt = 1 << 16;
  static constexpr size_t kBytesPerNumber = 20;
  void append_now(double x, int precision);
  /// Writes (synchronous) or hands the block to the writer thread; `wait`: until it is written.
  void hand_over(bool wait);
  void write_all(const char* p, size_t n);
  void start_thread();
  /// Writes `text` with `numbers` formatted in at their offsets (in `scratch`, when any).
  void write_block(const fmt::memory_buffer& text, const std::vector<Deferred>& numbers,
                   fmt::memory_buffer& scratch);

  int fd_ = -1;
  std::string* target_ = nullptr;
  bool line_buffered_ = false;
  fmt::memory_buffer buf_;
  std::vector<Deferred> numbers_;
  std::unique_ptr<Async> async_;
};

enum class OutputFormat { csv, tsv, ssv, json, jsonl, text };

/// Parses a --format name (csv, tsv, ssv, json, jsonl, text); false if unknown.
bool parse_output_format(std::string_view name, OutputFormat& out);

struct OutputOptions {
  OutputFormat format = OutputFormat::csv;
  char delimiter = ',';  ///< for csv (',' or ';' when the input was semicolon-separated)
  int precision = -1;    ///< < 0: shortest round-trip
};

/// Writes rows field by field. Text formats: fields joined by the delimiter; `text` right-aligns
/// each field in a column of fixed width. JSON formats: a row is an object when names were given
/// (set_names), else an array; `json` wraps all rows in one array.
class RecordWriter {
 public:
  RecordWriter(OutputSink& sink, OutputOptions options);

  /// Field names for JSON objects and for the `text` header; empty for arrays.
  void set_names(std::vector<std::string> names) { names_ = std::move(names); }
  const std::vector<std::string>& names() const { return names_; }

  /// A header or comment line copied byte for byte (dropped in JSON formats, which have no
  /// comments).
  void raw_line(std::string_view line);
  /// A header line built from names: prefix (e.g. "#"), then the names joined as fields.
  void names_line(std::string_view prefix, const std::vector<std::string>& names);

  void begin_row();
  /// A field copied from the input. `json_text`: it is JSON text (from JSON input).
  void raw_field(std::string_view text, bool json_text);
  void number_field(double x);
  void end_row();
  /// Closes the JSON array; call once at the end (also when no rows were written).
  void finish();

  bool is_json() const {
    return options_.format == OutputFormat::json || options_.format == OutputFormat::jsonl;
  }
  const OutputOptions& options() const { return options_; }

 private:
  void separator();
  void pad_to_column(size_t start);

  OutputSink& sink_;
  OutputOptions options_;
  std::vector<std::string> names_;
  size_t field_index_ = 0;
  size_t rows_ = 0;
  size_t field_start_ = 0;
  bool finished_ = false;
};

}  // namespace rotkit::io
