// Fuzz target: the JSON document and JSON Lines readers, checked against nlohmann::json. A
// document nlohmann accepts as an array of arrays (or of objects with the same keys) must read
// as exactly its rows with no error; every field of every row is valid JSON text; JSON Lines
// yield one record or one error per line.
//
// Input: byte 0 picks json / jsonl / automatic, byte 1 the read chunk size; the rest is the
// stream.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fuzz_common.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"
#include "io/record_reader.hpp"

using rotkit::fuzz::Bytes;
using rotkit::fuzz::chunked;
using rotkit::fuzz::count_lines;
using rotkit::fuzz::read_records;
using namespace rotkit::io;
using nlohmann::json;

namespace {

struct Row {
  size_t line;
  std::vector<std::string> fields;
};

struct Result {
  std::vector<Row> rows;
  std::vector<std::string> errors;
  std::vector<std::string> names;
  size_t records = 0;
  bool objects = false;
};

Result read_all(const std::string& text, InputFormat format, size_t chunk) {
  RecordReader reader(chunked(text, chunk), "fuzz", format);
  Result res;
  size_t last_line = 0;
  read_records(
      reader, text.size(),
      [&](const Record& rec) {
        ++res.records;
        if (rec.kind != Record::Kind::data) {
          FUZZ_CHECK(rec.fields.empty());
          return;
        }
        FUZZ_CHECK(reader.is_json() || format == InputFormat::automatic);
        if (!reader.is_json()) return;
        FUZZ_CHECK(rec.line >= last_line, "row at line %zu after %zu", rec.line, last_line);
        last_line = rec.line;
        Row row{rec.line, {}};
        for (auto f : rec.fields) {
          // nlohmann rejects a number beyond the range of a double (5E8888), which the JSON
          // grammar allows and rotkit then reports as out of range where it needs the number.
          FUZZ_CHECK(json::accept(f) || rotkit::io::is_json_number(f), "field is not JSON: %.*s",
                     static_cast<int>(f.size()), f.data());
          row.fields.emplace_back(f);
        }
        if (reader.json_objects()) FUZZ_CHECK(rec.fields.size() == reader.field_names().size());
        res.rows.push_back(std::move(row));
      },
      [&](const ParseError& e) { res.errors.emplace_back(e.what()); });
  res.objects = reader.json_objects();
  res.names = reader.field_names();
  return res;
}

// The document as nlohmann reads it, when it is an array whose elements are all arrays or all
// objects with the keys of the first (no escapes in the text, so raw keys are the keys).
bool comparable_document(std::string_view text, json& doc) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  // nlohmann's lexer takes a NUL byte for the end of the input and accepts "[[0]]\0garbage";
  // rotkit reads on and reports the garbage. Such texts are not comparable.
  if (text.find('\0') != std::string_view::npos) return false;
  if (!json::accept(text)) return false;
  doc = json::parse(text);
  if (!doc.is_array()) return false;
  if (doc.empty()) return true;
  if (doc[0].is_array()) {
    for (const auto& e : doc)
      if (!e.is_array()) return false;
    return true;
  }
  if (!doc[0].is_object() || text.find('\\') != std::string_view::npos) return false;
  for (const auto& e : doc) {
    if (!e.is_object() || e.size() != doc[0].size()) return false;
    for (const auto& [k, v] : e.items())
      if (!doc[0].contains(k)) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in(data, size);
  static const InputFormat formats[] = {InputFormat::json, InputFormat::jsonl,
                                        InputFormat::automatic};
  const InputFormat format = formats[in.pick(3)];
  const size_t chunk = in.byte();
  const std::string text(in.rest());
  const Result res = read_all(text, format, chunk);

  if (format == InputFormat::json) {
    json doc;
    if (comparable_document(text, doc)) {
      bool duplicate_key = false;
      for (const auto& e : res.errors)
        duplicate_key |= e == "duplicate key";
      if (!duplicate_key) {
        FUZZ_CHECK(res.errors.empty(), "valid document, error: %s", res.errors[0].c_str());
        FUZZ_CHECK(res.rows.size() == doc.size(), "%zu rows for %zu elements", res.rows.size(),
                   doc.size());
        for (size_t r = 0; r < doc.size(); ++r) {
          const auto& want = doc[r];
          const auto& got = res.rows[r].fields;
          FUZZ_CHECK(got.size() == want.size());
          for (size_t i = 0; i < got.size(); ++i) {
            const json& w = want.is_array() ? want[i] : want[res.names[i]];
            FUZZ_CHECK(json::parse(got[i]) == w, "row %zu field %zu", r, i);
          }
        }
      }
    }
  }
  if (format == InputFormat::jsonl) {
    // One record (a row, or a blank line as a comment) or one error per line.
    const size_t lines = count_lines(text);
    FUZZ_CHECK(res.records + res.errors.size() == lines, "%zu records + %zu errors for %zu lines",
               res.records, res.errors.size(), lines);
  }
  return 0;
}
