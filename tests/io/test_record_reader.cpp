// io/record_reader: format detection, headers and comments, field splitting, JSON documents and
// JSON Lines, and the errors of bad input.
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "io/errors.hpp"
#include "io/record_reader.hpp"
#include "support/chunked_source.hpp"

using rotkit::io::ByteSource;
using rotkit::io::InputFormat;
using rotkit::io::ParseError;
using rotkit::io::Record;
using rotkit::io::RecordReader;
using rotkit::io::string_source;
using rotkit::testing::ChunkedSource;

namespace {

using Kind = Record::Kind;
using V = std::vector<std::string>;

/// A record copied out of the reader.
struct Rec {
  Kind kind;
  size_t line;
  std::string text;
  V fields;
};

struct Read {
  std::vector<Rec> recs;
  InputFormat format = InputFormat::automatic;
  V names;
  size_t names_line = 0;
  std::string names_prefix;
  char delimiter = 0;
  bool objects = false;

  V data(size_t i) const;  // fields of the i-th data record
  size_t count(Kind k) const {
    size_t n = 0;
    for (const auto& r : recs)
      n += r.kind == k;
    return n;
  }
};

V Read::data(size_t i) const {
  for (const auto& r : recs)
    if (r.kind == Kind::data && i-- == 0) return r.fields;
  FAIL("no data record " << i);
  return {};
}

Read read_all(RecordReader& r) {
  Read out;
  Record rec;
  while (r.next(rec)) {
    Rec c{rec.kind, rec.line, std::string(rec.text), {}};
    for (auto f : rec.fields)
      c.fields.emplace_back(f);
    if (rec.kind != Kind::data) CHECK(rec.fields.empty());
    out.recs.push_back(std::move(c));
  }
  out.format = r.format();
  out.names = r.field_names();
  out.names_line = r.names_line();
  out.names_prefix = r.names_prefix();
  out.delimiter = r.delimiter();
  out.objects = r.json_objects();
  return out;
}

Read read_text(const std::string& text, InputFormat format = InputFormat::automatic,
               int header_lines = -1, size_t chunk = 0) {
  std::unique_ptr<ByteSource> src =
      chunk ? std::unique_ptr<ByteSource>(std::make_unique<ChunkedSource>(text, chunk))
            : string_source(text);
  RecordReader r(std::move(src), "in.txt", format, header_lines);
  return read_all(r);
}

/// The error of reading `text` (whatever came before it).
ParseError error_of(const std::string& text, InputFormat format = InputFormat::automatic) {
  RecordReader r(string_source(text), "in.txt", format);
  Record rec;
  try {
    while (r.next(rec)) {
    }
  } catch (const ParseError& e) {
    // After an error the reader may go on (one bad row) or stop; either way it terminates.
    int guard = 0;
    try {
      while (r.next(rec) && ++guard < 1000) {
      }
    } catch (const ParseError&) {
    }
    return e;
  }
  FAIL("no ParseError for: " << text);
  return ParseError("", 0, "", "");
}

}  // namespace

TEST_CASE("parse_input_format knows every name", "[record_reader]") {
  InputFormat f;
  const std::pair<const char*, InputFormat> names[] = {{"auto", InputFormat::automatic},
                                                       {"csv", InputFormat::csv},
                                                       {"semicolon", InputFormat::semicolon},
                                                       {"scsv", InputFormat::semicolon},
                                                       {"tsv", InputFormat::tsv},
                                                       {"ssv", InputFormat::whitespace},
                                                       {"whitespace", InputFormat::whitespace},
                                                       {"json", InputFormat::json},
                                                       {"jsonl", InputFormat::jsonl},
                                                       {"ndjson", InputFormat::jsonl}};
  for (const auto& [n, want] : names) {
    INFO(n);
    REQUIRE(rotkit::io::parse_input_format(n, f));
    CHECK(f == want);
  }
  CHECK_FALSE(rotkit::io::parse_input_format("xml", f));
  CHECK_FALSE(rotkit::io::parse_input_format("CSV", f));
  CHECK_FALSE(rotkit::io::parse_input_format("", f));
}

TEST_CASE("empty input has no records", "[record_reader]") {
  const Read r = read_text("");
  CHECK(r.recs.empty());
  CHECK(r.names.empty());
}

TEST_CASE("comma-separated input", "[record_reader]") {
  const Read r = read_text("1,2,3,4\n5,6,7,8\n");
  CHECK(r.format == InputFormat::csv);
  CHECK(r.delimiter == ',');
  REQUIRE(r.recs.size() == 2);
  CHECK(r.recs[0].kind == Kind::data);
  CHECK(r.recs[0].line == 1);
  CHECK(r.recs[0].text == "1,2,3,4");
  CHECK(r.recs[0].fields == V{"1", "2", "3", "4"});
  CHECK(r.recs[1].line == 2);
  CHECK(r.recs[1].fields == V{"5", "6", "7", "8"});
  CHECK(r.names.empty());
  CHECK(r.names_line == 0);
}

TEST_CASE("fields are untrimmed and empty fields are kept", "[record_reader]") {
  const Read r = read_text("1, 2 ,,4,\n");
  CHECK(r.data(0) == V{"1", " 2 ", "", "4", ""});
  const Read s = read_text("0,1\n,1\n");
  CHECK(s.data(1) == V{"", "1"});
  // As a first line, a leading empty field is a header (pandas writes ",qw,qx,..." for an index).
  const Read h = read_text(",qw\n0,1\n");
  CHECK(h.count(Kind::header) == 1);
  CHECK(h.names == V{"", "qw"});
}

/// field_title(0..n-1) of `text` after reading it all.
V titles_of(const std::string& text, size_t n) {
  RecordReader r(string_source(text), "in.txt");
  Record rec;
  while (r.next(rec)) {
  }
  V out;
  for (size_t i = 0; i < n; ++i)
    out.emplace_back(r.field_title(i));
  return out;
}

TEST_CASE("field titles of a grouped header", "[record_reader]") {
  // The ahrs package's repoIMU.csv: a group line over the names line, the time named only above.
  const std::string ahrs =
      "Time (s);Vicon Orientation;;;;IMU Gyroscope;;;\n"
      ";W;X;Y;Z;X;Y;Z;\n"
      "0.08;1;0;0;0;0.1;0.2;0.3;\n";
  CHECK(titles_of(ahrs, 9) == V{"Time (s)", "W", "X", "Y", "Z", "X", "Y", "Z", ""});
  // The names stay the names line's: --columns and the header checks read those.
  CHECK(read_text(ahrs).names == V{"", "W", "X", "Y", "Z", "X", "Y", "Z"});
  // A quoted name unquoted; the nearest line above that names the field.
  CHECK(titles_of("\"t [s]\",a,b\n,qw,\n0,1,2\n", 3) == V{"t [s]", "qw", "b"});
  CHECK(titles_of("t,a,b\nx,,\n,qw,\n0,1,2\n", 3) == V{"x", "qw", "b"});
  // A names line that names every field: the lines above change nothing.
  CHECK(titles_of("title,,\nt,qw,qx\n0,1,0\n", 3) == V{"t", "qw", "qx"});
  // Comments above are not header lines (TUM's "# ground truth trajectory").
  CHECK(titles_of("# a comment\n,qw\n0,1\n", 2) == V{"", "qw"});
  // No header: no titles. JSON objects: their keys.
  CHECK(titles_of("0,1\n", 2) == V{"", ""});
  CHECK(titles_of("{\"t\": 0, \"qw\": 1}\n", 2) == V{"t", "qw"});
}

TEST_CASE("semicolon-, tab- and whitespace-separated input", "[record_reader]") {
  struct Case {
    std::string text;
    InputFormat format;
    char delimiter;
    V first, second;
  };
  const Case c = GENERATE(values<Case>({
      {"1;2,5;3\n4;5;6\n", InputFormat::semicolon, ';', {"1", "2,5", "3"}, {"4", "5", "6"}},
      {"1\t2\t3\n4\t\t6\n", InputFormat::tsv, '\t', {"1", "2", "3"}, {"4", "", "6"}},
      {"1 2  3\n  4 5 \t 6  \n", InputFormat::whitespace, ' ', {"1", "2", "3"}, {"4", "5", "6"}},
  }));
  INFO(c.text);
  const Read r = read_text(c.text);
  CHECK(r.format == c.format);
  CHECK(r.delimiter == c.delimiter);
  CHECK(r.data(0) == c.first);
  CHECK(r.data(1) == c.second);
}

TEST_CASE("whitespace-separated input of one field", "[record_reader]") {
  const Read one = read_text("42\n");
  CHECK(one.format == InputFormat::whitespace);
  CHECK(one.data(0) == V{"42"});
}

TEST_CASE("one column: its header line is one name, spaces and all", "[record_reader]") {
  // Detected as whitespace only because the data has no delimiter: "yaw (deg)" is one name.
  const Read one = read_text("yaw (deg)\n90\n45\n");
  CHECK(one.format == InputFormat::whitespace);
  CHECK(one.names == std::vector<std::string>{"yaw (deg)"});
  CHECK(one.data(1) == V{"45"});
  const Read prefixed = read_text("#  t [s] \n0.5\n");
  CHECK(prefixed.names == std::vector<std::string>{"t [s]"});
  CHECK(prefixed.names_prefix == "#  ");
  // Two columns, or a format given: the names line splits as before.
  CHECK(read_text("t yaw\n0 90\n").names == std::vector<std::string>{"t", "yaw"});
  CHECK(read_text("yaw (deg)\n90\n", InputFormat::whitespace).names ==
        std::vector<std::string>{"yaw", "(deg)"});
}

TEST_CASE("whitespace names: a unit split off at its space joins its name", "[record_reader]") {
  const Read r = read_text("#timestamp [ns] tx ty tz qx qy qz qw\n1 0 0 0 0 0 0 1\n");
  CHECK(r.names ==
        std::vector<std::string>{"timestamp [ns]", "tx", "ty", "tz", "qx", "qy", "qz", "qw"});
  CHECK(read_text("# t (s) x [m] y [m]\n0 1 2\n").names ==
        std::vector<std::string>{"t (s)", "x [m]", "y [m]"});
  // Only where that makes the names fit the first row: as many names as fields stay as they are.
  CHECK(read_text("a [m] b\n1 2 3\n").names == std::vector<std::string>{"a", "[m]", "b"});
  CHECK(read_text("a b c d\n1 2\n").names == std::vector<std::string>{"a", "b", "c", "d"});
  // A format given is split as given.
  CHECK(read_text("t [s] x\n0 1\n", InputFormat::whitespace).names ==
        std::vector<std::string>{"t", "[s]", "x"});
}

TEST_CASE("the given input format overrides detection", "[record_reader][json]") {
  struct Case {
    std::string text;
    InputFormat format;
    size_t row;
    V fields;
  };
  const Case c = GENERATE(values<Case>({
      {"1,5 2,5\n", InputFormat::whitespace, 0, {"1,5", "2,5"}},
      {"1;2,3\n", InputFormat::csv, 0, {"1;2", "3"}},
      {"[[1,2]]", InputFormat::json, 0, {"1", "2"}},
      {"[1,2]\n[3,4]\n", InputFormat::jsonl, 1, {"3", "4"}},
  }));
  INFO(c.text);
  CHECK(read_text(c.text, c.format).data(c.row) == c.fields);
}

TEST_CASE("CRLF line ends and a BOM are not part of the data", "[record_reader]") {
  const Read r = read_text("\xEF\xBB\xBF#t,qw,qx,qy,qz\r\n1,1,0,0,0\r\n2,1,0,0,0\r\n");
  REQUIRE(r.recs.size() == 3);
  CHECK(r.recs[0].kind == Kind::header);
  CHECK(r.recs[0].text == "#t,qw,qx,qy,qz");
  CHECK(r.names == V{"t", "qw", "qx", "qy", "qz"});
  CHECK(r.data(0) == V{"1", "1", "0", "0", "0"});
  CHECK(r.data(1).back() == "0");
}

TEST_CASE("EuRoC header: held back, names parsed", "[record_reader]") {
  const std::string text =
      "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],"
      "q_RS_z []\n"
      "1403636579758555392,4.688319,-1.786938,0.783338,0.534108,-0.153029,-0.827383,-0.082152\n";
  const Read r = read_text(text);
  REQUIRE(r.recs.size() == 2);
  CHECK(r.recs[0].kind == Kind::header);
  CHECK(r.recs[0].line == 1);
  CHECK(r.recs[1].kind == Kind::data);
  CHECK(r.recs[1].line == 2);
  CHECK(r.format == InputFormat::csv);
  CHECK(r.names == V{"timestamp [ns]", "p_RS_R_x [m]", "p_RS_R_y [m]", "p_RS_R_z [m]", "q_RS_w []",
                     "q_RS_x []", "q_RS_y []", "q_RS_z []"});
  CHECK(r.names_line == 1);
  CHECK(r.names_prefix == "#");
  CHECK(r.data(0)[0] == "1403636579758555392");
}

TEST_CASE("TUM header: whitespace names after '# '", "[record_reader]") {
  const Read r = read_text(
      "# timestamp tx ty tz qx qy qz qw\n"
      "1305031102.175304 1.3405 0.6266 1.6575 0.6574 0.6126 -0.2949 -0.3248\n");
  CHECK(r.format == InputFormat::whitespace);
  CHECK(r.names == V{"timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"});
  CHECK(r.names_prefix == "# ");
  CHECK(r.data(0).size() == 8);
}

TEST_CASE("several header lines: names from the last non-blank one", "[record_reader]") {
  const Read r = read_text(
      "# ground truth\n"
      "# created by a test\n"
      "time,w,x,y,z\n"
      "\n"
      "0,1,0,0,0\n");
  REQUIRE(r.recs.size() == 5);
  for (int i = 0; i < 4; ++i)
    CHECK(r.recs[static_cast<size_t>(i)].kind == Kind::header);
  CHECK(r.recs[3].text == "");
  CHECK(r.names == V{"time", "w", "x", "y", "z"});
  CHECK(r.names_line == 3);
  CHECK(r.names_prefix == "");
}

TEST_CASE("header names: quotes and trailing empty names removed", "[record_reader]") {
  const Read r = read_text("\"t\", \"qw\" ,qx,qy,qz,,\n1,1,0,0,0,,\n");
  CHECK(r.names == V{"t", "qw", "qx", "qy", "qz"});
}

TEST_CASE("a header line before semicolon data is split with ';'", "[record_reader]") {
  const Read r = read_text("t;qw;qx;qy;qz\n0;1;0;0;0\n");
  CHECK(r.format == InputFormat::semicolon);
  CHECK(r.names == V{"t", "qw", "qx", "qy", "qz"});
}

TEST_CASE("header_lines given: exactly that many", "[record_reader]") {
  // A numeric-looking first line taken as header when asked.
  const Read r = read_text("1,2,3\n4,5,6\n", InputFormat::automatic, 1);
  REQUIRE(r.recs.size() == 2);
  CHECK(r.recs[0].kind == Kind::header);
  CHECK(r.names == V{"1", "2", "3"});
  CHECK(r.recs[1].kind == Kind::data);
  // Zero: a '#' first line is data (and will fail as a number later).
  const Read z = read_text("a,b\n1,2\n", InputFormat::automatic, 0);
  CHECK(z.count(Kind::header) == 0);
  CHECK(z.data(0) == V{"a", "b"});
}

TEST_CASE("nan and inf start data lines, words start headers", "[record_reader]") {
  const Read r = read_text("nan,1,0,0\n");
  CHECK(r.count(Kind::header) == 0);
  const Read i = read_text("-inf,1\n");
  CHECK(i.count(Kind::header) == 0);
  const Read n = read_text("name,1\n2,3\n");
  CHECK(n.count(Kind::header) == 1);
  const Read infx = read_text("information,x\n2,3\n");
  CHECK(infx.count(Kind::header) == 1);
  CHECK(infx.names == V{"information", "x"});
}

/// Reads `text` with a data-row test: the candidate's fields 2 to 5 (1-based) are numbers.
/// `names_seen` gets the field names the test saw on each call.
Read read_with_test(const std::string& text, std::vector<V>* names_seen = nullptr) {
  RecordReader r(string_source(text), "in.txt");
  r.set_data_row_test([&r, names_seen](const Record& rec) {
    if (names_seen) names_seen->push_back(r.field_names());
    if (rec.fields.size() != 5) return false;
    for (size_t i = 1; i < 5; ++i) {
      const std::string f(rec.fields[i]);
      char* end = nullptr;
      std::strtod(f.c_str(), &end);
      if (f.empty() || *end != '\0') return false;
    }
    return true;
  });
  return read_all(r);
}

TEST_CASE("a non-numeric first field is data when the data-row test passes", "[record_reader]") {
  std::vector<V> seen;
  const Read r = read_with_test("id,qw,qx,qy,qz\nkf_0001,1,0,0,0\nkf_0002,0,1,0,0\n", &seen);
  CHECK(r.count(Kind::header) == 1);
  CHECK(r.names == V{"id", "qw", "qx", "qy", "qz"});
  CHECK(r.data(0) == V{"kf_0001", "1", "0", "0", "0"});
  CHECK(r.data(1) == V{"kf_0002", "0", "1", "0", "0"});
  // The test saw the header line without names, then the data row with the header's names.
  REQUIRE(seen.size() == 2);
  CHECK(seen[0].empty());
  CHECK(seen[1] == V{"id", "qw", "qx", "qy", "qz"});
  // NA and an empty first field: the first data row, not a header.
  const Read na = read_with_test("NA,1,0,0,0\n2,0,1,0,0\n");
  CHECK(na.count(Kind::header) == 0);
  CHECK(na.data(0) == V{"NA", "1", "0", "0", "0"});
  const Read empty = read_with_test(",1,0,0,0\n2,0,1,0,0\n");
  CHECK(empty.count(Kind::header) == 0);
  CHECK(empty.data(0) == V{"", "1", "0", "0", "0"});
  // The candidate is split in the dialect of its own line.
  const Read semi = read_with_test("id;a;b;c;d\nk;1;0;0;0\n");
  CHECK(semi.format == InputFormat::semicolon);
  CHECK(semi.data(0) == V{"k", "1", "0", "0", "0"});
}

TEST_CASE("a failed data-row test undoes the dialect it tried", "[record_reader]") {
  // "x;y" tried as semicolon data and failed: the data line's commas decide.
  const Read r = read_with_test("x;y\n1,2\n");
  CHECK(r.format == InputFormat::csv);
  CHECK(r.data(0) == V{"1", "2"});
  CHECK(r.names == V{"x;y"});
}

TEST_CASE("a line that starts like a number is data whatever the data-row test says",
          "[record_reader]") {
  std::vector<V> seen;
  const Read r = read_with_test("-1,x\n", &seen);
  CHECK(seen.empty());  // not asked
  CHECK(r.count(Kind::header) == 0);
  CHECK(r.data(0) == V{"-1", "x"});
}

TEST_CASE("no data row after more than 3 header lines is an error", "[record_reader]") {
  {
    const ParseError e = error_of("a\nb\nc\nd\n");
    CHECK(e.located() == "in.txt: no data rows: 4 lines read as headers; use --header-lines");
  }
  {  // '#' and blank lines are not counted (TUM-style comment headers), but are named.
    const Read r = read_text("# a\n\n# b\nx\ny\nz\n");
    CHECK(r.count(Kind::header) == 6);
    const ParseError e = error_of("# a\n\n# b\nw\nx\ny\nz\n");
    CHECK(std::string(e.what()) == "no data rows: 6 lines read as headers; use --header-lines");
  }
  {  // Three header lines without data are an input without rows.
    const Read r = read_text("a\nb\nc\n");
    CHECK(r.count(Kind::header) == 3);
  }
  {  // --header-lines N: exactly N, no limit.
    const Read r = read_text("a\nb\nc\nd\ne\n", InputFormat::automatic, 5);
    CHECK(r.count(Kind::header) == 5);
  }
  {  // Headers followed by data: any number of them.
    const Read r = read_text("a\nb\nc\nd\ne\n1,2\n");
    CHECK(r.count(Kind::header) == 5);
    CHECK(r.data(0) == V{"1", "2"});
  }
}

TEST_CASE("control characters other than tab are binary data", "[record_reader]") {
  CHECK(error_of("1,2\x1b[0m,3\n").located() ==
        "in.txt:1: binary data (control character 0x1B) in the input");
  CHECK(error_of("1,2\n3,4\r5\n").located() ==
        "in.txt:2: binary data (control character 0x0D) in the input");
  CHECK(error_of("# head\x0c\n1,2\n").line() == 1);
  // The first problem in the line is the one named.
  CHECK(std::string(error_of(std::string("1,\x00\x01", 4)).what()) ==
        "binary data (a NUL byte or invalid UTF-8) in the input");
  // Tab, and the CR of a CRLF line end, are text.
  const Read r = read_text("1\t2\r\n3\t4\r\n");
  CHECK(r.format == InputFormat::tsv);
  CHECK(r.data(0) == V{"1", "2"});
  CHECK(r.data(1) == V{"3", "4"});
  const Read csv = read_text("1,\t2\r\n", InputFormat::csv);
  CHECK(csv.data(0) == V{"1", "\t2"});
}

TEST_CASE("blank and '#' lines after the first data row are comments", "[record_reader]") {
  const Read r = read_text("1,2\n\n# note\n  \n3,4\n#\n");
  REQUIRE(r.recs.size() == 6);
  const Kind want[] = {Kind::data,    Kind::comment, Kind::comment,
                       Kind::comment, Kind::data,    Kind::comment};
  for (size_t i = 0; i < 6; ++i) {
    INFO(i);
    CHECK(r.recs[i].kind == want[i]);
    CHECK(r.recs[i].line == i + 1);
  }
  CHECK(r.recs[2].text == "# note");
  CHECK(r.recs[3].text == "  ");
}

TEST_CASE("a header-only input gives its header records", "[record_reader]") {
  const Read r = read_text("# t qw qx qy qz\n");
  REQUIRE(r.recs.size() == 1);
  CHECK(r.recs[0].kind == Kind::header);
  CHECK(r.count(Kind::data) == 0);
}

TEST_CASE("quoted CSV fields keep delimiters inside", "[record_reader]") {
  const Read r = read_text("0,1,2,3\n\"a,b\",1,\"say \"\"hi\"\", ok\",2\n");
  CHECK(r.data(1) == V{"\"a,b\"", "1", "\"say \"\"hi\"\", ok\"", "2"});
  const Read s = read_text("x;\"1;2\";3\n", InputFormat::semicolon, 0);
  CHECK(s.data(0) == V{"x", "\"1;2\"", "3"});
  // A quoted number starts a data line; a quoted name a header.
  const Read q = read_text("\"1\",\"2\"\n");
  CHECK(q.count(Kind::header) == 0);
  CHECK(q.data(0) == V{"\"1\"", "\"2\""});
  const Read n = read_text("\"t\",\"w\"\n\"1\",\"2\"\n");
  CHECK(n.count(Kind::header) == 1);
  CHECK(n.names == V{"t", "w"});
}

TEST_CASE("split is exposed for the header rewrite", "[record_reader]") {
  RecordReader r(string_source("1;2\n"), "x");
  rotkit::io::Record rec;
  REQUIRE(r.next(rec));
  std::vector<std::string_view> f;
  r.split("a;b;;c", f);
  REQUIRE(f.size() == 4);
  CHECK(f[2].empty());
  CHECK(f[3] == "c");
  r.split("", f);
  CHECK(f.size() == 1);
}

TEST_CASE("long lines and 1-byte reads", "[record_reader]") {
  std::string text(200000, 'h');
  text.front() = '#';
  text += '\n';
  std::string row;
  for (int i = 0; i < 30000; ++i) {
    if (i) row += ',';
    row += std::to_string(i);
  }
  text += row + "\n" + row + "\r\n";
  const Read r = read_text(text);
  REQUIRE(r.recs.size() == 3);
  CHECK(r.data(0).size() == 30000);
  CHECK(r.data(1).back() == "29999");
  const Read c = read_text("# a b\n1 2\n3 4\n", InputFormat::automatic, -1, 1);
  CHECK(c.names == V{"a", "b"});
  CHECK(c.data(1) == V{"3", "4"});
}

TEST_CASE("binary data is an error, never a header", "[record_reader]") {
  {
    const ParseError e = error_of(std::string("\x00\x01\x02\x03", 4));
    CHECK(e.line() == 1);
    CHECK(std::string(e.what()) == "binary data (a NUL byte or invalid UTF-8) in the input");
    CHECK(e.located() == "in.txt:1: binary data (a NUL byte or invalid UTF-8) in the input");
  }
  {
    const ParseError e = error_of("\x89PNG\r\n\x1a\n");
    CHECK(e.line() == 1);
  }
  {
    const ParseError e = error_of("1,2\n3,\xff\n");
    CHECK(e.line() == 2);
  }
  {
    const ParseError e = error_of(std::string("# head\n1,2\0,3\n", 15));
    CHECK(e.line() == 2);
  }
  {  // UTF-8 in a header is fine.
    const Read r = read_text("# t, \xc3\xa9, \xe2\x82\xac\n1,2,3\n");
    CHECK(r.names == V{"t", "\xc3\xa9", "\xe2\x82\xac"});
  }
  {  // An overlong encoding and a surrogate are not UTF-8.
    CHECK(error_of("# \xc0\xaf\n1\n").line() == 1);
    CHECK(error_of("# \xed\xa0\x80\n1\n").line() == 1);
  }
}

TEST_CASE("a NUL, non-UTF-8 or control byte is found wherever it is in a long line",
          "[record_reader]") {
  // The ASCII check reads eight bytes at a time: every position of a word and of the tail.
  const std::string line = "0.5,0.25,0.125,0.0625,0.03125,0.015625,0.0078125,1.5";  // 6 * 8 + 4
  REQUIRE(line.size() == 52);
  for (size_t pos = 0; pos < line.size(); ++pos) {
    for (const char bad : {'\0', '\x80', '\xff', '\x01'}) {
      const std::string first = "1,2,3,4,5,6,7\n";
      std::string text = first + line + "\n";
      text[first.size() + pos] = bad;
      INFO("byte " << int(static_cast<unsigned char>(bad)) << " at " << pos);
      const ParseError e = error_of(text);
      CHECK(e.line() == 2);
      CHECK(std::string(e.what()) ==
            (bad == '\x01' ? "binary data (control character 0x01) in the input"
                           : "binary data (a NUL byte or invalid UTF-8) in the input"));
    }
    // Well-formed UTF-8 there (in a comment line) is text.
    std::string comment = "#" + line;
    comment.replace(1 + pos, 1, "\xc3\xa9");
    const Read r = read_text("1,2\n" + comment + "\n3,4\n");
    CHECK(r.count(Kind::data) == 2);
  }
}

TEST_CASE("a header run without data is bounded", "[record_reader]") {
  std::string text;
  for (int i = 0; i < 10005; ++i)
    text += "word\n";
  const ParseError e = error_of(text);
  CHECK(std::string(e.what()).find("no numeric data") != std::string::npos);
}

// ---------------------------------------------------------------------------------------- JSON

TEST_CASE("JSON array of arrays, on one line or pretty-printed", "[record_reader][json]") {
  struct Case {
    std::string text;
    size_t first_line, second_line;  // of the two rows
  };
  const Case c = GENERATE(values<Case>({
      {"[[1,0,0,0],[0.5, 0.5, 0.5, 0.5]]\n", 1, 1},
      {"[\n"
       "  [\n"
       "    1,\n"
       "    0, 0, 0\n"
       "  ],\n"
       "  [0.5, 0.5, 0.5, 0.5]\n"
       "]\n",
       2, 6},
  }));
  for (size_t chunk : {0, 1, 2, 7}) {
    INFO(c.text << "chunk " << chunk);
    const Read r = read_text(c.text, InputFormat::automatic, -1, chunk);
    CHECK(r.format == InputFormat::json);
    CHECK_FALSE(r.objects);
    REQUIRE(r.count(Kind::data) == 2);
    CHECK(r.data(0) == V{"1", "0", "0", "0"});
    CHECK(r.data(1) == V{"0.5", "0.5", "0.5", "0.5"});
    CHECK(r.recs[0].line == c.first_line);
    CHECK(r.recs[1].line == c.second_line);
  }
}

TEST_CASE("JSON array of objects: keys become names", "[record_reader][json]") {
  const std::string text =
      "[{\"t\": 1700000000000000000, \"qw\": 1, \"qx\": 0, \"qy\": 0, \"qz\": 0},\n"
      " {\"qx\": 0.5, \"t\": 2, \"qw\": 0.5, \"qy\": 0.5, \"qz\": 0.5}]";
  const Read r = read_text(text);
  CHECK(r.format == InputFormat::json);
  CHECK(r.objects);
  CHECK(r.names == V{"t", "qw", "qx", "qy", "qz"});
  CHECK(r.data(0) == V{"1700000000000000000", "1", "0", "0", "0"});
  // Fields in the first row's key order, whatever the order of the row.
  CHECK(r.data(1) == V{"2", "0.5", "0.5", "0.5", "0.5"});
  CHECK(r.recs[1].line == 2);
}

TEST_CASE("JSON values keep their JSON text", "[record_reader][json]") {
  const Read r = read_text(
      "[{\"id\": \"a,b\\\"c\", \"v\": [1, 2], \"n\": null, \"b\": true, \"x\": -1.5e-3}]");
  CHECK(r.data(0) == V{"\"a,b\\\"c\"", "[1, 2]", "null", "true", "-1.5e-3"});
}

TEST_CASE("pretty-printed JSON array of objects", "[record_reader][json]") {
  const std::string text =
      "[\n"
      "  {\n"
      "    \"t\": 0,\n"
      "    \"q\": \"]}[{,\"\n"
      "  },\n"
      "  {\n"
      "    \"t\": 1,\n"
      "    \"q\": \"x\"\n"
      "  }\n"
      "]\n";
  const Read r = read_text(text, InputFormat::automatic, -1, 3);
  REQUIRE(r.count(Kind::data) == 2);
  CHECK(r.data(0) == V{"0", "\"]}[{,\""});
  CHECK(r.data(1) == V{"1", "\"x\""});
  CHECK(r.recs[0].line == 2);
  CHECK(r.recs[1].line == 6);
}

TEST_CASE("an empty JSON array has no rows", "[record_reader][json]") {
  CHECK(read_text("[]").recs.empty());
  CHECK(read_text("[\n]\n").recs.empty());
  CHECK(read_text("  [ ]  \n\n").recs.empty());
}

TEST_CASE("JSON Lines of objects and of arrays", "[record_reader][json]") {
  const Read r = read_text(
      "{\"t\": 1, \"qw\": 1, \"qx\": 0, \"qy\": 0, \"qz\": 0}\n"
      "\n"
      "{\"t\": 2, \"qw\": 0, \"qx\": 1, \"qy\": 0, \"qz\": 0}\r\n");
  CHECK(r.format == InputFormat::jsonl);
  CHECK(r.objects);
  REQUIRE(r.recs.size() == 3);
  CHECK(r.recs[1].kind == Kind::comment);
  CHECK(r.recs[2].line == 3);
  CHECK(r.data(1) == V{"2", "0", "1", "0", "0"});
  const Read a = read_text("[1, 0, 0, 0]\n[0, 1, 0, 0]\n");
  CHECK(a.format == InputFormat::jsonl);
  CHECK_FALSE(a.objects);
  CHECK(a.data(1) == V{"0", "1", "0", "0"});
}

TEST_CASE("JSON with a BOM, CRLF and leading blank lines", "[record_reader][json]") {
  const Read r = read_text("\xEF\xBB\xBF[[1,0,0,0],\r\n[0,1,0,0]]\r\n");
  CHECK(r.format == InputFormat::json);
  CHECK(r.data(1) == V{"0", "1", "0", "0"});
  const Read l = read_text("\xEF\xBB\xBF{\"a\":1}\r\n{\"a\":2}\r\n");
  CHECK(l.format == InputFormat::jsonl);
  CHECK(l.data(1) == V{"2"});
  const Read b = read_text("\n\n[[1,0,0,0]]\n");
  CHECK(b.format == InputFormat::json);
  CHECK(b.count(Kind::data) == 1);
  const Read b2 = read_text("\n  \n[\n[1,0,0,0]]\n");
  REQUIRE(b2.recs.size() == 3);
  CHECK(b2.recs[0].kind == Kind::comment);
  CHECK(b2.recs[1].kind == Kind::comment);
  CHECK(b2.recs[2].line == 4);
  const Read bl = read_text("\n{\"a\":1}\n");
  CHECK(bl.format == InputFormat::jsonl);
  CHECK(bl.data(0) == V{"1"});
}

TEST_CASE("JSON given as the input format", "[record_reader][json]") {
  CHECK(error_of("", InputFormat::json).what() == std::string("empty JSON input"));
  // A BOM also when the document is read as raw bytes, however they arrive.
  for (size_t chunk : {0, 1, 2}) {
    const Read b = read_text("\xEF\xBB\xBF[[1,2]]", InputFormat::json, -1, chunk);
    CHECK(b.data(0) == V{"1", "2"});
  }
  CHECK(error_of("\xEF\xBB\xBF", InputFormat::json).what() == std::string("empty JSON input"));
}

TEST_CASE("truncated JSON documents are errors", "[record_reader][json]") {
  for (const char* text : {"[[1,0,0,0],[0,1", "[[1,0,0,0]", "[[1,0,0,0],", "[\n[1,0,0,0],\n",
                           "[{\"a\": 1}, {\"a\": \"unterminated"}) {
    INFO(text);
    const ParseError e = error_of(text);
    CHECK(std::string(e.what()) == "unexpected end of JSON input (truncated document)");
  }
  // The line named is where the unfinished row starts, else the last line with text.
  CHECK(error_of("[[1,0,0,0],[0,1").line() == 1);
  CHECK(error_of("[[1,0,0,0],[0,1\n").line() == 1);
  CHECK(error_of("[\n[1,0,0,0],\n[0,\n1\n").line() == 3);
  CHECK(error_of("[\n[1,0,0,0],\n\n").line() == 2);
  CHECK(error_of("[\n").line() == 1);
  CHECK(error_of("", InputFormat::json).line() == 0);
  // Rows before the truncation are read.
  RecordReader r(string_source("[[1,0,0,0],\n[0,1,0,0],\n[0,0"), "x");
  Record rec;
  REQUIRE(r.next(rec));
  REQUIRE(r.next(rec));
  CHECK(rec.line == 2);
  CHECK_THROWS_AS(r.next(rec), ParseError);
  CHECK_FALSE(r.next(rec));  // the reader stops after it
}

TEST_CASE("malformed JSON documents are errors", "[record_reader][json]") {
  CHECK(std::string(error_of("[[1,2],,[3,4]]").what()) == "unexpected ',' in the JSON array");
  CHECK(std::string(error_of("[[1,2],]").what()) == "unexpected ']' in the JSON array");
  CHECK(std::string(error_of("[[1,2]] x").what()) == "unexpected text after the JSON array");
  CHECK(std::string(error_of("[[1,2]][[3]]").what()) == "unexpected text after the JSON array");
  CHECK(std::string(error_of("{\"a\": [1, 2}").what()).find("JSON") != std::string::npos);
  CHECK(error_of("[[1,2] [3,4]]").line() == 1);
  CHECK(std::string(error_of("[1, 2, 3]", InputFormat::json).what()) ==
        "expected a JSON array or object for each row");
  CHECK(std::string(error_of("[[1, 2, 3 4]]").what()) == "expected ',' or ']' in the JSON row");
  CHECK(std::string(error_of("[[1, abc]]").what()) == "invalid JSON value 'abc'");
  CHECK(std::string(error_of("[[1, 01]]").what()) == "invalid JSON value '01'");
  // A number's start followed by more than a delimiter is one wrong token, named whole.
  for (const char* bad : {"1.", "1e", "1e+", "-", "+1", ".5", "1.5x", "2e3.5", "0x10", "1_000",
                          "nan", "Infinity", "tru", "nulll", "True"}) {
    INFO(bad);
    CHECK(std::string(error_of(std::string("[[1, ") + bad + "]]").what()) ==
          std::string("invalid JSON value '") + bad + "'");
  }
  // Numbers and literals end at a space, comma, bracket or brace.
  Record rec;
  RecordReader ok(string_source("[[-0.5e+3 ,true,null\t, 0 ], [1E-2,false]]"), "in");
  REQUIRE(ok.next(rec));
  CHECK(rec.fields == std::vector<std::string_view>{"-0.5e+3", "true", "null", "0"});
  REQUIRE(ok.next(rec));
  CHECK(rec.fields == std::vector<std::string_view>{"1E-2", "false"});
  CHECK(error_of("[[1,2],\n[3,4]\n,{\"a\":1}]").line() == 3);
}

TEST_CASE("malformed JSON Lines are errors on their line", "[record_reader][json]") {
  const ParseError e = error_of("{\"a\": 1}\n{\"a\": 2\n{\"a\": 3}\n");
  CHECK(e.line() == 2);
  CHECK(std::string(e.what()) == "unexpected end of JSON row");
  CHECK(error_of("{\"a\": 1}\n[1]\n").line() == 2);  // mixed arrays and objects
  CHECK(std::string(error_of("[1]\n{\"a\": 1}\n").what()) == "JSON rows mix arrays and objects");
  CHECK(error_of("{\"a\": 1} x\n").line() == 1);
}

TEST_CASE("JSON object rows: missing, extra and duplicate keys", "[record_reader][json]") {
  {
    const ParseError e = error_of("{\"a\": 1, \"b\": 2}\n{\"a\": 3}\n");
    CHECK(e.line() == 2);
    CHECK(e.field() == "b");
    CHECK(e.located() == "in.txt:2:b: missing key");
  }
  {
    const ParseError e = error_of("{\"a\": 1, \"b\": 2}\n{\"a\": 3, \"b\": 4, \"c\": 5}\n");
    CHECK(e.line() == 2);
    CHECK(e.field() == "c");
    CHECK(std::string(e.what()) == "unexpected key (not in the first row)");
  }
  {
    const ParseError e = error_of("{\"a\": 1, \"b\": 2}\n{\"a\": 3, \"a\": 4}\n");
    CHECK(e.line() == 2);
    CHECK(e.field() == "a");
    CHECK(std::string(e.what()) == "duplicate key");
  }
  {  // A duplicate key in the first row.
    const ParseError e = error_of("{\"a\": 1, \"a\": 2, \"b\": 3}\n");
    CHECK(e.line() == 1);
    CHECK(e.field() == "a");
    CHECK(std::string(e.what()) == "duplicate key");
  }
  {  // In a document, the row's starting line.
    const ParseError e = error_of("[\n{\"a\": 1},\n{\"b\": 1}\n]");
    CHECK(e.line() == 3);
  }
}

TEST_CASE("JSON rows after a bad row go on (one bad row)", "[record_reader][json]") {
  RecordReader r(string_source("{\"a\": 1}\n{\"a\": x}\n{\"a\": 3}\n"), "x");
  Record rec;
  REQUIRE(r.next(rec));
  CHECK_THROWS_AS(r.next(rec), ParseError);
  REQUIRE(r.next(rec));
  CHECK(rec.line == 3);
  CHECK(rec.fields.size() == 1);
  CHECK(rec.fields[0] == "3");
}

TEST_CASE("binary data in JSON is an error", "[record_reader][json]") {
  CHECK(error_of(std::string("[[1,\0]]", 7)).line() == 1);
  CHECK(error_of("{\"a\": \"\xff\"}\n").line() == 1);
}

TEST_CASE("a large JSON document is read row by row", "[record_reader][json]") {
  std::string text = "[";
  for (int i = 0; i < 20000; ++i) {
    text += i ? ",[" : "[";
    text += std::to_string(i);
    text += ",1,0,0,0]";
  }
  text += "]";
  RecordReader r(std::make_unique<ChunkedSource>(text, 4093), "x");
  Record rec;
  int n = 0;
  while (r.next(rec)) {
    REQUIRE(rec.fields.size() == 5);
    REQUIRE(rec.fields[0] == std::to_string(n));
    ++n;
  }
  CHECK(n == 20000);
}

TEST_CASE("quoted fields of whitespace-separated input keep their spaces",
          "[record_reader][quoting]") {
  const Read r = read_text("\"t s\" qw\n1 \"a b\"  \"say \"\"hi there\"\"\" \"\" 2\n");
  CHECK(r.format == InputFormat::whitespace);
  CHECK(r.names == V{"t s", "qw"});
  CHECK(r.data(0) == V{"1", "\"a b\"", "\"say \"\"hi there\"\"\"", "\"\"", "2"});
}

TEST_CASE("delimiters inside quoted fields do not decide the format", "[record_reader][quoting]") {
  CHECK(read_text("1,\"a;b\",2\n").format == InputFormat::csv);
  CHECK(read_text("1,\"a\tb\",2\n").format == InputFormat::csv);
  CHECK(read_text("1 \"a,b\" 2\n").format == InputFormat::whitespace);
  CHECK(read_text("1\t\"a;b,c\"\t2\n").format == InputFormat::tsv);
  CHECK(read_text("1;\"a,b\";2\n").format == InputFormat::semicolon);
}

TEST_CASE("a quoted header name has its doubled quotes read as one", "[record_reader][quoting]") {
  const Read r = read_text("t,\"k\"\"q\",\"a,b\"\n1,2,3\n");
  CHECK(r.names == V{"t", "k\"q", "a,b"});
}
