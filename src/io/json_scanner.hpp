#pragma once
/// The JSON half of RecordReader: cuts a JSON document `[ row, row, ... ]` into the text of its
/// rows, in constant memory whatever its line structure, and splits one row (a JSON array or
/// object, the whole document's element or a JSON Lines line) into the JSON text of its values.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "line_reader.hpp"

namespace rotkit::io {

/// The value of a JSON string: `quoted` (with its quotes) with its escapes decoded, \uXXXX
/// (surrogate pairs included) as UTF-8. Precondition: a valid JSON string, as the scanner's
/// values and keys are.
std::string json_string_value(std::string_view quoted);

class JsonScanner {
 public:
  explicit JsonScanner(std::string input_name) : name_(std::move(input_name)) {}

  /// The document's first line, read while the format was detected: scanned before the rest of
  /// the input.
  void begin_document(std::string_view first_line, size_t line_no);

  /// The next row of the document: its text into `element` and the line where it starts into
  /// start_line, from the first line and then from `lines`; false after the closing ']'. Throws
  /// ParseError for input that is not one JSON array (empty, truncated, a stray ',' or text after
  /// the array); the document cannot go on after it.
  bool next_element(LineReader& lines, std::string& element, size_t& start_line);

  /// Splits one row into the JSON text of its values (strings with their quotes); for object
  /// rows, in the first object row's key order. Throws ParseError for malformed JSON, rows
  /// mixing arrays and objects and object rows whose keys differ from the first row's.
  void parse_row(std::string_view text, size_t line, std::vector<std::string_view>& fields);

  /// Rows are objects (fields are named by their keys).
  bool objects() const { return objects_; }
  /// The keys of the first object row, their escapes decoded (json_string_value).
  const std::vector<std::string>& names() const { return key_values_; }

 private:
  /// Scans one character of the document outside the current element; false if it belongs to
  /// the element. Sets `got` when c ends a non-empty element.
  bool between_elements(char c, std::string& element, bool& got);
  /// Tracks the nesting of one character of an element.
  void inside_element(char c);
  [[noreturn]] void fail(size_t line, const std::string& what) const;

  /// End of the JSON string at text[i] (one past its closing quote); throws for a bad string.
  size_t string_end(std::string_view text, size_t i, size_t line) const;
  /// One JSON value of a row at text[i]: its text; i moves past it.
  std::string_view value(std::string_view text, size_t& i, size_t line) const;
  /// The members of a row after its opening bracket into values_ (and keys_ for an object),
  /// through its closing bracket.
  void members(std::string_view text, size_t& i, size_t line, bool object);
  /// Object row values into fields, in the first object row's key order.
  void map_object(size_t line, std::vector<std::string_view>& fields);

  std::string name_;

  // The document: a state machine over its bytes.
  std::string pending_;   // bytes of the first line not scanned yet
  size_t line_ = 1;       // line of the byte being scanned
  size_t last_line_ = 0;  // line of the last text outside rows (for end-of-input errors)
  int depth_ = 0;
  bool started_ = false;  // the opening '[' was read
  bool done_ = false;     // the closing ']' was read
  bool in_string_ = false;
  bool escape_ = false;
  bool expect_element_ = false;

  // The rows.
  bool objects_ = false;
  bool arrays_seen_ = false;
  std::vector<std::string> names_;       // the keys as written (escapes kept), for matching
  std::vector<std::string> key_values_;  // the same keys decoded
  std::vector<std::string_view> values_;
  std::vector<std::string_view> keys_;
  std::vector<bool> seen_;
};

}  // namespace rotkit::io
