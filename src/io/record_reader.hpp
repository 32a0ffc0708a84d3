#pragma once
/// Row input in every supported format, streaming: CSV (comma or semicolon), TSV, whitespace-
/// separated text, JSON (an array of arrays or of objects) and JSON Lines. The format is detected
/// from the content unless given. Leading lines of text input before the first data row are
/// headers (RecordReader's constructor says which lines are data); later blank and '#' lines are
/// comments; both pass through to the output.
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "json_scanner.hpp"
#include "line_reader.hpp"

namespace rotkit::io {

enum class InputFormat { automatic, csv, semicolon, tsv, whitespace, json, jsonl };

/// Parses an --input-format name: csv, semicolon (or scsv), tsv, ssv (or whitespace), json,
/// jsonl; false for an unknown name.
bool parse_input_format(std::string_view name, InputFormat& out);

struct Record {
  enum class Kind { header, comment, data };
  Kind kind = Kind::data;
  size_t line = 0;        ///< 1-based line where the record starts
  std::string_view text;  ///< header / comment: the whole line; data: the whole row text
  /// Data: the raw text of each field (text formats: between delimiters, untrimmed; JSON: the
  /// value's JSON text, strings with their quotes). Valid until the next call to next().
  std::vector<std::string_view> fields;
};

/// The most leading header lines ('#' and blank lines not counted) an input without a data row
/// may have; more is an error ("no data rows: N lines read as headers; use --header-lines").
inline constexpr int kMaxHeaderLinesWithoutData = 3;

class RecordReader {
 public:
  /// Whether a leading line that does not start like a number is the first data row: called
  /// with the line split in the dialect detected from it, field_names() those of the header
  /// lines before it. The caller's layout decides (RowSource: numbers in the rotation's fields).
  using DataRowTest = std::function<bool(const Record& candidate)>;

  /// header_lines < 0: detect. A leading line that starts like a number (a digit, sign, '.',
  /// "inf", "nan", after spaces and an opening quote) is the first data row, whatever else is
  /// wrong with it; so is a line that passes the data-row test (set_data_row_test); '#' lines,
  /// blank lines and the other lines before the first data row are headers. An input that ends
  /// without a data row after more than kMaxHeaderLinesWithoutData header lines (not counting
  /// '#' and blank lines) is an error. header_lines >= 0: exactly that many leading lines are
  /// headers.
  RecordReader(std::unique_ptr<ByteSource> source, std::string input_name,
               InputFormat format = InputFormat::automatic, int header_lines = -1);

  /// The data-row test of header detection (see the constructor); none: only lines that start
  /// like a number are data. Set before the first call to next().
  void set_data_row_test(DataRowTest test) { data_row_test_ = std::move(test); }

  /// Next record; false at end of input. Throws ParseError for binary input, malformed JSON and
  /// JSON object rows whose keys differ from the first row's.
  bool next(Record& record);

  const std::string& input_name() const { return name_; }
  /// The detected (or given) format; automatic until the first data row was read.
  InputFormat format() const { return format_; }
  bool is_json() const { return format_ == InputFormat::json || format_ == InputFormat::jsonl; }
  /// JSON rows are objects (fields are named by their keys).
  bool json_objects() const { return json_.objects(); }
  /// The delimiter of text input (',' ';' '\t' or ' ' for whitespace).
  char delimiter() const;
  /// Field names: the keys of the first JSON object row, or the fields of the last header line
  /// (a leading '#' and surrounding spaces removed, trailing empty names dropped). Known once the
  /// first data row was read (headers are held back until then).
  const std::vector<std::string>& field_names() const { return is_json() ? json_.names() : names_; }
  /// The title of field `col` (0-based): its name, or where the names line leaves it empty the
  /// same field of the nearest header line above that names it (a grouped header: "Time (s)" of
  /// "Time (s);Vicon Orientation;;;" over ";W;X;Y;Z"); empty when none does.
  std::string_view field_title(size_t col) const;
  /// Line number of the last header line (0: none) and its prefix ("#", "# " or "").
  size_t names_line() const { return names_line_; }
  const std::string& names_prefix() const { return names_prefix_; }

  /// Block-parallel reading of text input after the first data row: appends whole lines to out
  /// (at least target_bytes unless the input ends) and sets first_line to the number of the first
  /// of them; returns the number of lines (0 at end). The lines are then classified with
  /// classify_line(), which is thread-safe. Not for JSON input.
  size_t read_chunk(std::string& out, size_t target_bytes, size_t& first_line);

  /// What next() makes of a line after the headers (text formats only): a comment (blank or
  /// '#') or a data row split into fields. Throws ParseError for binary data. Thread-safe.
  void classify_line(std::string_view line, size_t line_no, Record& record) const;

  /// Splits a text line with this reader's delimiter (exposed for tests and the header rewrite).
  void split(std::string_view line, std::vector<std::string_view>& fields) const;
  /// The names of the fields of header line `text` (quotes, surrounding spaces and a leading '#'
  /// removed, trailing empty names dropped); `prefix` (when given) is set to what precedes them.
  std::vector<std::string> header_fields(std::string_view text, std::string* prefix) const;

 private:
  bool read_line(std::string_view& line);
  /// Reads the leading lines up to the first data row: holds the headers (and comments and
  /// binary lines among them) back, detects JSON or the text dialect.
  void read_leading_lines();
  /// Detects JSON from the first non-blank line (format automatic, headers detected).
  void detect_json(std::string_view line);
  /// JSON detected at `line`: it starts the document (or is the first JSON Lines row).
  void begin_json(std::string_view line, size_t line_no);
  /// Field names from the last non-blank header line (and titles_above_ from those above it).
  /// `first_data` is the first data row (or the candidate), for fit_whitespace_names.
  void take_field_names(std::string_view first_data);
  /// Whitespace names detected over a first data row with fewer fields: one name for one column
  /// ("yaw (deg)"), or units split off their names merged back ("timestamp [ns]").
  void fit_whitespace_names(std::string_view names_line, std::string_view first_data);
  bool pop_held(Record& record);
  bool next_json(Record& record);
  void parse_json_row(std::string_view text, size_t line, Record& record);
  void detect_from(std::string_view first_data_line);
  void check_text(std::string_view line, size_t line_no) const;
  void check_json_text(std::string_view text, size_t line_no) const;
  bool looks_numeric(std::string_view line) const;
  /// A leading line that does not start like a number passes the data-row test: the dialect
  /// (when detected) and the field names stay as the test saw them; otherwise both are undone.
  bool passes_data_row_test(std::string_view line, size_t line_no);
  /// The error of an input without a data row after too many header lines (none: returns).
  void check_data_found(int header_count) const;

  LineReader lines_;
  std::string name_;
  JsonScanner json_;
  InputFormat format_;
  bool format_detected_ = false;  ///< format_ was automatic: the first data row chose it
  int header_lines_;
  DataRowTest data_row_test_;
  bool started_ = false;
  bool fatal_ = false;              // a JSON document error: next() returns false after it
  std::vector<std::string> names_;  // text input: the fields of the last header line
  size_t names_line_ = 0;
  std::string names_prefix_;
  std::vector<std::string> titles_above_;  // field_title's names from header lines above names_

  struct Held {
    Record::Kind kind;
    size_t line;
    std::string text;
    std::string binary_error;  // a binary line: next() throws this for it in its place
  };
  std::deque<Held> held_;   // header lines held back until the first data row
  std::string held_text_;   // storage of the held record being returned
  std::string first_data_;  // the first data line, copied while headers are returned
  size_t first_data_line_ = 0;
  bool first_data_pending_ = false;
  std::string json_buf_;  // current JSON element / row text
};

}  // namespace rotkit::io
