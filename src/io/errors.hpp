#pragma once
/// The error model of the io layer: one exception type for bad input data, carrying the input's
/// name, the 1-based line and the field (1-based index or JSON key), and two for output.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace rotkit::io {

/// Bad input data. Printed by main as `rotkit: error: <input>:<line>:<field>: <what>`; line 0
/// means the whole input, an empty field the whole line.
class ParseError : public std::runtime_error {
 public:
  ParseError(std::string input, size_t line, std::string field, const std::string& what)
      : std::runtime_error(what), input_(std::move(input)), line_(line), field_(std::move(field)) {}
  const std::string& input() const { return input_; }
  size_t line() const { return line_; }
  const std::string& field() const { return field_; }
  /// "<input>:<line>:<field>: <what>" with empty parts left out.
  std::string located() const;

 private:
  std::string input_;
  size_t line_;
  std::string field_;
};

/// The reader of stdout went away (EPIPE): not an error for a filter; main exits 0 quietly.
class BrokenPipe : public std::exception {
 public:
  const char* what() const noexcept override { return "broken pipe"; }
};

/// Writing the output failed for another reason (disk full, /dev/full): exit 1.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An input could not be opened or read (missing file, a directory): exit 1.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Makes text safe to quote in a one-line message: control bytes and invalid UTF-8 become
/// \xNN, and long text is cut with "...".
std::string printable(std::string_view text, size_t max_len = 40);

}  // namespace rotkit::io
