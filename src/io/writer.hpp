#pragma once
/// Buffered output and the row writer for every output format.
#include <memory>
#include <stdexcept>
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
  /// Writes `bytes` after everything before them. A large block (a block-parallel run's rows,
  /// formatted on a worker) is written from where it is, on the caller's thread, once what was
  /// handed over before it is written: no copy into the buffer, which would grow to its size.
  void write_bytes(std::string_view bytes);
  bool line_buffered() const { return line_buffered_; }
  void set_line_buffered(bool on) { line_buffered_ = on; }
  /// Formats and writes on a second thread from now on (ignored for a string target). Call it
  /// before the first number. set_async(false): writes what was handed over (throwing its
  /// error), stops the thread, and formats and writes on the caller's thread from now on.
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
  /// Stops the writer thread (async mode) once it has written what it holds.
  void stop_thread();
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
  /// The delimiter of the delimited text that copied fields come from (',' ';' '\t', or ' ' for
  /// whitespace-separated input); 0: none (JSON input, values computed or given as arguments).
  /// Fields of the same dialect as the output are copied byte for byte.
  char input_delimiter = 0;
};

/// A copied field that the output format cannot hold: a line break or another control
/// character (but tab) in a field of csv, tsv, ssv or text output, which rotkit could not read
/// back. The caller names the row and field.
class UnwritableField : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The value of a field of delimited text: a quoted field ("a,b" or "say ""hi"" twice") without
/// its quotes and with "" read as one quote; any other field as it is.
std::string delimited_value(std::string_view field);

/// `value` as one field of `format` (csv, tsv, ssv, text) with `delimiter`, appended to `out`:
/// in double quotes, a quote doubled, when it holds the delimiter, a quote, any of ',' ';' tab
/// (which the automatic format detection looks for), whitespace (tsv, ssv, text), starts with
/// '#' (a comment line) or is empty (ssv, text: an empty field would vanish); as it is
/// otherwise. Throws UnwritableField for a control character other than tab.
void append_text_field(fmt::memory_buffer& out, std::string_view value, OutputFormat format,
                       char delimiter);

/// JSON keys from field names: each name once. A repeated name gets the first of _2, _3, ...
/// that no other key has ("X", "X", "X" -> "X", "X_2", "X_3"); an empty name is field_N, N its
/// 1-based column (not a number: as a text header name it must not start like a number).
std::vector<std::string> unique_keys(const std::vector<std::string>& names);

/// Writes rows field by field. Text formats: fields joined by the delimiter, quoted by
/// append_text_field's rules; `text` right-aligns each field in a column 24 wide (a field that
/// is wider takes its width, then one space), the same for every column and every input. JSON
/// formats: a row is an object when names were given (set_names), else an array; `json` wraps
/// all rows in one array. Copied fields carry their value between formats: a quoted CSV field
/// is its text, a JSON string its decoded text, whatever the output's quoting or escaping.
class RecordWriter {
 public:
  RecordWriter(OutputSink& sink, OutputOptions options);

  /// Field names for JSON objects (made unique: unique_keys); empty for arrays.
  void set_names(const std::vector<std::string>& names) { names_ = unique_keys(names); }
  const std::vector<std::string>& names() const { return names_; }

  /// A header or comment line copied byte for byte (dropped in JSON formats, which have no
  /// comments).
  void raw_line(std::string_view line);
  /// A header line built from names: prefix (e.g. "#"), then the names joined as fields
  /// (quoted by append_text_field's rules). Nothing in JSON formats.
  void names_line(std::string_view prefix, const std::vector<std::string>& names);
  /// A header line of delimited text (split by `input_delimiter`, with its quoted fields)
  /// written in this output's dialect: as it is when the dialect is the same, otherwise a
  /// leading '#' and spaces kept and the fields re-quoted. Nothing in JSON formats.
  void header_line(std::string_view line);

  void begin_row();
  /// A field copied from the input. `json_text`: it is JSON text (from JSON input); otherwise a
  /// field of delimited text (quoted or not) or a plain value. Throws UnwritableField.
  void raw_field(std::string_view text, bool json_text);
  /// Throws UnwritableField when raw_field(text, json_text) would: called for every field of a
  /// row before the row is begun, so that an error leaves no half row.
  void check_field(std::string_view text, bool json_text) const;
  /// check_field(text, json_text) never throws: such fields are copied as they are (JSON output,
  /// or delimited text into the same dialect).
  bool copies_verbatim(bool json_text) const { return is_json() || (!json_text && same_dialect()); }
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
  /// The input's dialect is the output's: copied fields and header lines stay byte for byte.
  bool same_dialect() const {
    return !is_json() && options_.format != OutputFormat::text && options_.input_delimiter != 0 &&
           options_.input_delimiter == options_.delimiter;
  }

  OutputSink& sink_;
  OutputOptions options_;
  std::vector<std::string> names_;
  size_t field_index_ = 0;
  size_t rows_ = 0;
  size_t field_start_ = 0;
  bool finished_ = false;
};

}  // namespace rotkit::io
