// io: regressions found by tests/fuzz/fuzz_records (every line yields one record or one error,
// in line order).
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "io/errors.hpp"
#include "io/record_reader.hpp"

using namespace rotkit::io;
using namespace std::string_literals;

namespace {

// "kind:line" for each record, "error:line" for each ParseError.
std::vector<std::string> trace(const std::string& text, InputFormat format, int header_lines) {
  RecordReader reader(string_source(text), "in", format, header_lines);
  std::vector<std::string> out;
  Record rec;
  for (int guard = 0; guard < 100; ++guard) {
    try {
      if (!reader.next(rec)) break;
    } catch (const ParseError& e) {
      out.push_back("error:" + std::to_string(e.line()));
      continue;
    }
    const char* kind = rec.kind == Record::Kind::header    ? "header"
                       : rec.kind == Record::Kind::comment ? "comment"
                                                           : "data";
    out.push_back(std::string(kind) + ":" + std::to_string(rec.line));
  }
  return out;
}

using V = std::vector<std::string>;

}  // namespace

TEST_CASE("fuzz regression: blank and # lines after --header-lines N are comments", "[fuzz]") {
  // Was: the blank line 2 became a data row with one empty field.
  CHECK(trace("a,b\n\n# note\n1,2\n", InputFormat::automatic, 1) ==
        V{"header:1", "comment:2", "comment:3", "data:4"});
  CHECK(trace("\n1 2\n", InputFormat::whitespace, 0) == V{"comment:1", "data:2"});
}

TEST_CASE("fuzz regression: binary data among the headers is reported in its place", "[fuzz]") {
  // Was: the error for line 2 came first, then the header of line 1, and the format of the
  // data after it was never detected.
  CHECK(trace("t\tq\n\xff\xfe\n1\t2\n", InputFormat::automatic, -1) ==
        V{"header:1", "error:2", "data:3"});
  RecordReader reader(string_source("t\tq\n\x00x\n1\t2\n"s), "in");
  Record rec;
  REQUIRE(reader.next(rec));
  CHECK(rec.kind == Record::Kind::header);
  CHECK_THROWS_AS(reader.next(rec), ParseError);
  REQUIRE(reader.next(rec));
  CHECK(rec.kind == Record::Kind::data);
  CHECK(reader.format() == InputFormat::tsv);
  CHECK(rec.fields.size() == 2);
  CHECK(trace("a\n\xff\n#c\n\xff\n1\n", InputFormat::csv, 1) ==
        V{"header:1", "error:2", "comment:3", "error:4", "data:5"});
}

TEST_CASE("fuzz regression: a JSON string must be JSON (no raw control bytes, known escapes)",
          "[fuzz]") {
  // fuzz_json: a raw 0x1A inside a string came back as a field that is not JSON text.
  const auto first_error = [](const std::string& text, InputFormat format) -> std::string {
    RecordReader reader(string_source(text), "in", format, 0);
    Record rec;
    try {
      while (reader.next(rec)) {
      }
    } catch (const ParseError& e) {
      return e.located();
    }
    return "";
  };
  CHECK(first_error("[[\" \x1a\", 1]]", InputFormat::json) ==
        "in:1: control character in a JSON string (write it as \\u00XX)");
  CHECK(first_error("{\"t\":\"a\tb\",\"w\":1}\n", InputFormat::jsonl) ==
        "in:1: control character in a JSON string (write it as \\u00XX)");
  CHECK(first_error("{\"t\":\"a\\qb\",\"w\":1}\n", InputFormat::jsonl) ==
        "in:1: bad escape in a JSON string");
  CHECK(first_error("{\"t\":\"\\u12G4\",\"w\":1}\n", InputFormat::jsonl) ==
        "in:1: bad \\u escape in a JSON string");
  CHECK(first_error("{\"k\x01\":1}\n", InputFormat::jsonl) ==
        "in:1: control character in a JSON string (write it as \\u00XX)");
  // Valid strings still read: every escape, a \u escape, UTF-8.
  CHECK(first_error("{\"t\":\"\\\"\\\\\\/\\b\\f\\n\\r\\t\\u00e9 é\",\"w\":1}\n",
                    InputFormat::jsonl) == "");
}
