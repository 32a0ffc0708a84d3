// Fuzz target: io::RecordReader over arbitrary bytes, with every InputFormat, header_lines
// setting and read chunk size, reading all records. Checks that nothing is lost or invented:
// for the text formats every input line yields exactly one record or one error, in order.
//
// Input: byte 0 picks the format, byte 1 header_lines (-1 to 3), byte 2 the read chunk size
// (0: whole blocks); the rest is the stream.
#include <string>
#include <vector>

#include "fuzz_common.hpp"
#include "io/errors.hpp"
#include "io/record_reader.hpp"

using rotkit::fuzz::Bytes;
using rotkit::fuzz::chunked;
using rotkit::fuzz::count_lines;
using rotkit::fuzz::read_records;
using namespace rotkit::io;

namespace {

bool is_text_format(InputFormat f) {
  return f == InputFormat::csv || f == InputFormat::semicolon || f == InputFormat::tsv ||
         f == InputFormat::whitespace;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in(data, size);
  static const InputFormat formats[] = {
      InputFormat::automatic,  InputFormat::csv,  InputFormat::semicolon, InputFormat::tsv,
      InputFormat::whitespace, InputFormat::json, InputFormat::jsonl};
  const InputFormat format = formats[in.pick(7)];
  const int header_lines = static_cast<int>(in.pick(5)) - 1;
  const size_t chunk = in.byte();
  const std::string text(in.rest());

  RecordReader reader(chunked(text, chunk), "fuzz", format, header_lines);
  size_t records = 0, errors = 0, last_line = 0;
  bool counted_header_limit = false;
  read_records(
      reader, text.size(),
      [&](const Record& rec) {
        ++records;
        if (is_text_format(reader.format())) {
          FUZZ_CHECK(rec.line > last_line, "record line %zu after %zu", rec.line, last_line);
        } else {
          FUZZ_CHECK(rec.line >= last_line || rec.kind != Record::Kind::data);
        }
        last_line = std::max(last_line, rec.line);
        FUZZ_CHECK(rec.text.find('\n') == std::string_view::npos || reader.is_json());
        if (rec.kind != Record::Kind::data) {
          FUZZ_CHECK(rec.fields.empty());
          return;
        }
        if (reader.is_json()) return;
        // Blank lines are comments, never data rows.
        FUZZ_CHECK(rec.text.find_first_not_of(" \t\r") != std::string_view::npos,
                   "blank data row at line %zu", rec.line);
        FUZZ_CHECK(!rec.fields.empty());
        if (reader.format() == InputFormat::whitespace) {
          // Spaces split fields but inside a quoted field ("a b" as ssv output writes it).
          for (auto f : rec.fields)
            FUZZ_CHECK(!f.empty() &&
                       (f.front() == '"' || f.find_first_of(" \t") == std::string_view::npos));
        } else {
          // Splitting loses no byte: the fields joined by the delimiter are the row.
          std::string joined;
          for (size_t i = 0; i < rec.fields.size(); ++i) {
            if (i) joined += reader.delimiter();
            joined += rec.fields[i];
          }
          FUZZ_CHECK(joined == rec.text);
        }
      },
      [&](const ParseError& e) {
        FUZZ_CHECK(!e.located().empty());
        const std::string_view what = e.what();
        if (what.starts_with("no numeric data") || what.starts_with("no data rows")) {
          // Too many header lines (10000, or more than 3 at the end of the input): reported
          // for the input, not for a line of it.
          counted_header_limit = true;
        } else {
          ++errors;
          if (is_text_format(format) && e.line() != 0) {
            FUZZ_CHECK(e.line() > last_line, "error line %zu after %zu", e.line(), last_line);
            last_line = e.line();
          }
        }
      });
  // A field's title is its name where the names line gives one (a header line above otherwise).
  const std::vector<std::string>& names = reader.field_names();
  for (size_t i = 0; i < names.size() + 2; ++i) {
    const std::string_view title = reader.field_title(i);
    if (i < names.size() && !names[i].empty()) FUZZ_CHECK(title == names[i]);
    if (reader.is_json()) FUZZ_CHECK(i < names.size() || title.empty());
  }
  if (is_text_format(format) && !counted_header_limit) {
    const size_t lines = count_lines(text);
    FUZZ_CHECK(records + errors == lines, "%zu records + %zu errors for %zu lines", records, errors,
               lines);
  }
  return 0;
}
