// io/writer: OutputSink buffering and errors, RecordWriter in every format.
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "io/errors.hpp"
#include "io/writer.hpp"
#include "support/test_size.hpp"

using rotkit::io::OutputFormat;
using rotkit::io::OutputOptions;
using rotkit::io::OutputSink;
using rotkit::io::RecordWriter;
using rotkit::testing::large_input_rows;

namespace {

using V = std::vector<std::string>;

OutputOptions opts(OutputFormat f, int precision = -1, char delimiter = ',') {
  OutputOptions o;
  o.format = f;
  o.precision = precision;
  o.delimiter = delimiter;
  return o;
}

/// What `write` writes through a RecordWriter with options `o`, when the sink has gone.
std::string written(const OutputOptions& o, const std::function<void(RecordWriter&)>& write) {
  std::string out;
  {
    OutputSink sink(&out);
    RecordWriter w(sink, o);
    write(w);
  }
  return out;
}

/// Two rows: a passed-through timestamp and a quaternion.
std::string two_rows(OutputOptions o, const V& names = {}, bool header = false) {
  std::string out;
  {
    OutputSink sink(&out);
    RecordWriter w(sink, o);
    if (!names.empty()) w.set_names(names);
    if (header) w.names_line("#", names);
    w.begin_row();
    w.raw_field("1700000000000000000", false);
    w.number_field(1.0);
    w.number_field(0.0);
    w.number_field(-0.0);
    w.number_field(0.7071067811865476);
    w.end_row();
    w.begin_row();
    w.raw_field("2", false);
    w.number_field(0.5);
    w.number_field(-0.5);
    w.number_field(0.25);
    w.number_field(1e-20);
    w.end_row();
    w.finish();
    sink.flush();
  }
  return out;
}

}  // namespace

TEST_CASE("parse_output_format knows every name", "[writer]") {
  OutputFormat f;
  const std::pair<const char*, OutputFormat> names[] = {
      {"csv", OutputFormat::csv},   {"tsv", OutputFormat::tsv},     {"ssv", OutputFormat::ssv},
      {"json", OutputFormat::json}, {"jsonl", OutputFormat::jsonl}, {"ndjson", OutputFormat::jsonl},
      {"text", OutputFormat::text}};
  for (const auto& [n, want] : names) {
    INFO(n);
    REQUIRE(rotkit::io::parse_output_format(n, f));
    CHECK(f == want);
  }
  CHECK_FALSE(rotkit::io::parse_output_format("semicolon", f));
  CHECK_FALSE(rotkit::io::parse_output_format("", f));
}

TEST_CASE("CSV output", "[writer]") {
  CHECK(two_rows(opts(OutputFormat::csv)) ==
        "1700000000000000000,1,0,0,0.7071067811865476\n"
        "2,0.5,-0.5,0.25,1e-20\n");
}

TEST_CASE("CSV output with ';'", "[writer]") {
  CHECK(two_rows(opts(OutputFormat::csv, -1, ';')) ==
        "1700000000000000000;1;0;0;0.7071067811865476\n"
        "2;0.5;-0.5;0.25;1e-20\n");
}

TEST_CASE("TSV and SSV output", "[writer]") {
  CHECK(two_rows(opts(OutputFormat::tsv)) ==
        "1700000000000000000\t1\t0\t0\t0.7071067811865476\n"
        "2\t0.5\t-0.5\t0.25\t1e-20\n");
  CHECK(two_rows(opts(OutputFormat::ssv)) ==
        "1700000000000000000 1 0 0 0.7071067811865476\n"
        "2 0.5 -0.5 0.25 1e-20\n");
}

TEST_CASE("a precision gives fixed decimals", "[writer]") {
  CHECK(two_rows(opts(OutputFormat::csv, 3)) ==
        "1700000000000000000,1.000,0.000,0.000,0.707\n"
        "2,0.500,-0.500,0.250,0.000\n");
}

TEST_CASE("JSON output: one array of arrays", "[writer]") {
  const std::string out = two_rows(opts(OutputFormat::json));
  CHECK(out ==
        "[\n"
        "[1700000000000000000,1,0,0,0.7071067811865476],\n"
        "[2,0.5,-0.5,0.25,1e-20]\n"
        "]\n");
  const auto j = nlohmann::json::parse(out);
  REQUIRE(j.size() == 2);
  CHECK(j[0][0].get<uint64_t>() == 1700000000000000000u);
  CHECK(j[1][4].get<double>() == 1e-20);
}

TEST_CASE("JSON output with names: objects", "[writer]") {
  const V names{"t", "qw", "qx", "qy", "qz"};
  const std::string out = two_rows(opts(OutputFormat::json), names, true);
  CHECK(out ==
        "[\n"
        "{\"t\":1700000000000000000,\"qw\":1,\"qx\":0,\"qy\":0,\"qz\":0.7071067811865476},\n"
        "{\"t\":2,\"qw\":0.5,\"qx\":-0.5,\"qy\":0.25,\"qz\":1e-20}\n"
        "]\n");
  const auto j = nlohmann::json::parse(out);
  CHECK(j[1]["qx"].get<double>() == -0.5);
}

TEST_CASE("JSON Lines output", "[writer]") {
  CHECK(two_rows(opts(OutputFormat::jsonl)) ==
        "[1700000000000000000,1,0,0,0.7071067811865476]\n"
        "[2,0.5,-0.5,0.25,1e-20]\n");
  const std::string out = two_rows(opts(OutputFormat::jsonl), {"t", "a", "b", "c", "d"});
  CHECK(out ==
        "{\"t\":1700000000000000000,\"a\":1,\"b\":0,\"c\":0,\"d\":0.7071067811865476}\n"
        "{\"t\":2,\"a\":0.5,\"b\":-0.5,\"c\":0.25,\"d\":1e-20}\n");
}

TEST_CASE("JSON output of no rows is an empty array", "[writer]") {
  std::string out;
  OutputSink sink(&out);
  RecordWriter w(sink, opts(OutputFormat::json));
  w.raw_line("# dropped");
  w.finish();
  w.finish();  // once only
  sink.flush();
  CHECK(out == "[]\n");
  std::string l;
  OutputSink s2(&l);
  RecordWriter w2(s2, opts(OutputFormat::jsonl));
  w2.finish();
  s2.flush();
  CHECK(l.empty());
}

TEST_CASE("JSON output: passed-through fields become valid JSON", "[writer]") {
  const std::string out = written(opts(OutputFormat::jsonl), [&](RecordWriter& w) {
    w.set_names({"id", "n", "s", "q\"k", "x", "t"});
    w.begin_row();
    w.raw_field("cam0", false);            // a word: a JSON string
    w.raw_field("-1.5e3", false);          // a number stays a number
    w.raw_field("say \"hi\"\\\t", false);  // escaped
    w.raw_field("007", false);             // not a JSON number: a string
    w.raw_field("\"already\"", true);      // JSON text from JSON input, as is
    w.raw_field("1.", false);
    w.end_row();
    w.begin_row();
    for (const char* f : {"0", "-0", "1e5", "1.5E-3", "0.25", "19700101000000000000"})
      w.raw_field(f, false);  // JSON numbers
    w.end_row();
    w.begin_row();
    for (const char* f : {".5", "-.5", "+1", "1e", "0x1", "--1"})
      w.raw_field(f, false);  // not JSON numbers
    w.end_row();
    w.finish();
  });
  CHECK(
      out ==
      "{\"id\":\"cam0\",\"n\":-1.5e3,\"s\":\"say \\\"hi\\\"\\\\\\u0009\",\"q\\\"k\":\"007\","
      "\"x\":\"already\",\"t\":\"1.\"}\n"
      "{\"id\":0,\"n\":-0,\"s\":1e5,\"q\\\"k\":1.5E-3,\"x\":0.25,\"t\":19700101000000000000}\n"
      "{\"id\":\".5\",\"n\":\"-.5\",\"s\":\"+1\",\"q\\\"k\":\"1e\",\"x\":\"0x1\",\"t\":\"--1\"}\n");
  const auto j = nlohmann::json::parse(out.substr(0, out.find('\n')));
  CHECK(j["s"] == "say \"hi\"\\\t");
  CHECK(j["q\"k"] == "007");
}

TEST_CASE("JSON output: non-finite numbers are null", "[writer]") {
  const std::string out = written(opts(OutputFormat::jsonl), [&](RecordWriter& w) {
    w.begin_row();
    w.number_field(std::numeric_limits<double>::quiet_NaN());
    w.number_field(std::numeric_limits<double>::infinity());
    w.end_row();
  });
  CHECK(out == "[null,null]\n");
}

TEST_CASE("text formats: JSON string fields lose their quotes", "[writer]") {
  OutputOptions csv_from_csv = opts(OutputFormat::csv);
  csv_from_csv.input_delimiter = ',';
  const std::string out = written(csv_from_csv, [&](RecordWriter& w) {
    w.begin_row();
    w.raw_field("\"cam0\"", true);
    w.raw_field("12", true);
    w.raw_field("\"x\"", false);  // from text input: byte for byte
    w.end_row();
  });
  CHECK(out == "cam0,12,\"x\"\n");
}

TEST_CASE("raw lines and names lines", "[writer]") {
  const std::string out = written(opts(OutputFormat::csv), [&](RecordWriter& w) {
    w.raw_line("# a comment, kept");
    w.raw_line("");
    w.names_line("#", {"timestamp [ns]", "qw", "qx"});
    w.names_line("", {"a"});
    w.names_line("# ", {});
  });
  CHECK(out == "# a comment, kept\n\n#timestamp [ns],qw,qx\na\n# \n");
  const std::string t = written(opts(OutputFormat::tsv), [&](RecordWriter& w) {
    w.names_line("# ", {"t", "qw"});
  });
  CHECK(t == "# t\tqw\n");
  const std::string j = written(opts(OutputFormat::json), [&](RecordWriter& w) {
    w.raw_line("# dropped");
    w.names_line("#", {"a"});
  });
  CHECK(j.empty());
}

TEST_CASE("text output: columns 24 wide, shortest numbers by default", "[writer]") {
  const V names{"t", "qw", "qx", "qy", "a_long_field_name"};
  const std::string out = written(opts(OutputFormat::text), [&](RecordWriter& w) {
    w.set_names(names);
    w.names_line("#", names);
    w.begin_row();
    w.raw_field("1700000000000000000", false);
    w.number_field(1.0);
    w.number_field(-0.0);
    w.number_field(-0.5);
    w.number_field(0.7071067811865476);
    w.end_row();
    w.finish();
  });
  const auto col = [](const std::string& s) { return std::string(24 - s.size(), ' ') + s; };
  const std::string want = "#" + col("t").substr(1) + " " + col("qw") + " " + col("qx") + " " +
                           col("qy") + " " + col("a_long_field_name") + "\n" +
                           col("1700000000000000000") + " " + col("1") + " " + col("0") + " " +
                           col("-0.5") + " " + col("0.7071067811865476") + "\n";
  CHECK(out == want);
  // The widths do not depend on the data: a row alone, a row after others, the same text.
  const auto row = [](double x) {
    return written(opts(OutputFormat::text), [&](RecordWriter& w) {
      w.begin_row();
      w.raw_field("1700000000000000000", false);
      w.number_field(x);
      w.end_row();
    });
  };
  CHECK(row(1.0) == col("1700000000000000000") + " " + col("1") + "\n");
  CHECK(row(-1.2345678901234567e-308) ==
        col("1700000000000000000") + " " + col("-1.2345678901234567e-308") + "\n");
  // Every field right-aligned at the end of its column, except where a field is wider.
  const std::string aligned = written(opts(OutputFormat::text), [&](RecordWriter& w) {
    w.set_names({"a", "b"});
    w.names_line("", {"a", "b"});
    w.begin_row();
    w.raw_field("1", false);
    w.number_field(2.0);
    w.end_row();
  });
  CHECK(aligned == col("a") + " " + col("b") + "\n" + col("1") + " " + col("2") + "\n");
}

TEST_CASE("text output keeps a given precision", "[writer]") {
  const std::string out = written(opts(OutputFormat::text, 2), [&](RecordWriter& w) {
    w.begin_row();
    w.number_field(1.0);
    w.number_field(-0.25);
    w.end_row();
  });
  CHECK(out == std::string(20, ' ') + "1.00" + std::string(20, ' ') + "-0.25\n");
}

TEST_CASE("OutputSink buffers and flushes", "[writer]") {
  std::string out;
  OutputSink sink(&out);
  CHECK_FALSE(sink.line_buffered());
  fmt::format_to(std::back_inserter(sink.buffer()), "abc\n");
  sink.row_done();
  CHECK(out.empty());  // small: still buffered
  sink.set_line_buffered(true);
  sink.row_done();
  CHECK(out == "abc\n");
  sink.set_line_buffered(false);
  const std::string big(70000, 'x');
  sink.buffer().append(big.data(), big.data() + big.size());
  sink.row_done();
  CHECK(out.size() == 4 + 70000);
}

TEST_CASE("OutputSink flushes in its destructor", "[writer]") {
  std::string out;
  {
    OutputSink sink(&out);
    sink.buffer().push_back('z');
  }
  CHECK(out == "z");
}

TEST_CASE("OutputSink to a file descriptor", "[writer]") {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  {
    OutputSink sink(fds[1]);
    fmt::format_to(std::back_inserter(sink.buffer()), "1,2\n");
    sink.flush();
  }
  char buf[16] = {};
  CHECK(::read(fds[0], buf, sizeof buf) == 4);
  CHECK(std::string(buf) == "1,2\n");
  ::close(fds[0]);
  ::close(fds[1]);
}

namespace {

/// Runs `write` on the write end of a pipe whose read end is closed, SIGPIPE ignored (as rotkit's
/// main does) so that write(2) returns EPIPE.
void on_closed_pipe(const std::function<void(int fd)>& write) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  ::close(fds[0]);
  struct sigaction sa {
  }, old{};
  sa.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &sa, &old);
  write(fds[1]);
  ::sigaction(SIGPIPE, &old, nullptr);
  ::close(fds[1]);
}

/// Runs `write` on /dev/full, where write(2) fails with ENOSPC (when the system has one).
void on_full_disk(const std::function<void(int fd)>& write) {
  const int full = ::open("/dev/full", O_WRONLY);
  if (full < 0) return;
  write(full);
  ::close(full);
}

}  // namespace

TEST_CASE("OutputSink: a closed pipe is BrokenPipe, a full disk a WriteError", "[writer]") {
  on_closed_pipe([](int fd) {
    OutputSink sink(fd);
    sink.buffer().push_back('x');
    CHECK_THROWS_AS(sink.flush(), rotkit::io::BrokenPipe);
    sink.buffer().push_back('y');
  });  // the destructor does not throw
  on_full_disk([](int fd) {
    OutputSink sink(fd);
    sink.buffer().push_back('x');
    try {
      sink.flush();
      FAIL("no exception");
    } catch (const rotkit::io::WriteError& e) {
      CHECK(std::string(e.what()) == "write error: No space left on device");
    }
  });
}

namespace {

/// Everything written to a temporary file through `write`, read back.
template <typename Write>
std::string through_file(bool async, const Write& write) {
  char path[] = "/tmp/rotkit-writer-XXXXXX";
  const int fd = ::mkstemp(path);
  REQUIRE(fd >= 0);
  ::unlink(path);
  {
    OutputSink sink(fd);
    sink.set_async(async);
    CHECK(sink.async() == async);
    write(sink);
    sink.flush();
  }
  std::string out;
  ::lseek(fd, 0, SEEK_SET);
  char buf[1 << 16];
  ssize_t n;
  while ((n = ::read(fd, buf, sizeof buf)) > 0)
    out.append(buf, static_cast<size_t>(n));
  ::close(fd);
  return out;
}

}  // namespace

TEST_CASE("OutputSink async: the same bytes as synchronous, in every format", "[writer]") {
  for (const auto f : {OutputFormat::csv, OutputFormat::tsv, OutputFormat::ssv, OutputFormat::json,
                       OutputFormat::jsonl, OutputFormat::text}) {
    constexpr int kLarge = large_input_rows(200000);
    for (const auto& run : {std::pair{-1, kLarge}, {3, kLarge}, {-1, 3}}) {
      const int precision = run.first;  // not a structured binding: clang 14 cannot capture one
      const int n = run.second;
      // 200000 rows (40000 in the sanitizer build): many blocks handed to the writer thread,
      // numbers at block edges; 3 rows: one block, formatted and written by the caller at the
      // flush (no thread is started).
      const auto rows = [&](OutputSink& sink) {
        RecordWriter w(sink, opts(f, precision));
        w.set_names({"t", "a", "b", "c"});
        w.names_line("#", {"t", "a", "b", "c"});
        for (int i = 0; i < n; ++i) {
          w.begin_row();
          w.raw_field(std::to_string(i), false);
          w.number_field(std::sin(i) * 1e-3);
          w.number_field(-0.0001 * (i % 7));  // "-0.000" at 3 decimals prints as "0.000"
          w.number_field(i % 1000 == 0 ? std::numeric_limits<double>::quiet_NaN() : 1.0 / (i + 1));
          w.end_row();
          if (i % 50000 == 0) w.raw_line("# comment");
        }
        w.finish();
      };
      const std::string sync = through_file(false, rows);
      const std::string async = through_file(true, rows);
      CHECK(sync.size() > (n > 3 ? 5u * n : 20u));
      CHECK(async == sync);
    }
  }
}

TEST_CASE("OutputSink async: the writer thread's errors reach the caller", "[writer]") {
  on_closed_pipe([](int fd) {
    OutputSink sink(fd);
    sink.set_async(true);
    sink.buffer().push_back('x');
    sink.number(1.5, -1);
    CHECK_THROWS_AS(sink.flush(), rotkit::io::BrokenPipe);
    CHECK_THROWS_AS(sink.flush(), rotkit::io::BrokenPipe);  // and again: nothing is lost quietly
  });                                                       // the destructor does not throw
  on_full_disk([](int fd) {
    OutputSink sink(fd);
    sink.set_async(true);
    // Rows until a block is handed over: its error shows up at a later row_done or the flush.
    bool thrown = false;
    try {
      for (int i = 0; i < 100000; ++i) {
        sink.number(i, -1);
        sink.buffer().push_back('\n');
        sink.row_done();
      }
      sink.flush();
    } catch (const rotkit::io::WriteError& e) {
      thrown = true;
      CHECK(std::string(e.what()) == "write error: No space left on device");
    }
    CHECK(thrown);
  });
}

TEST_CASE("OutputSink::write_bytes: blocks in order with the rows around them", "[writer]") {
  // Numbers given before a block are formatted before it (on the writer thread in async mode);
  // a large block is written from where it is, a small one through the buffer.
  const std::string large(3 * 65536 + 17, 'L');
  const auto rows = [&](OutputSink& sink) {
    for (int i = 0; i < 5000; ++i) {
      sink.number(i * 0.125, -1);
      sink.buffer().push_back('\n');
      sink.row_done();
      if (i % 1000 == 999) sink.write_bytes(large);
      if (i % 1000 == 500) sink.write_bytes("small\n");
    }
  };
  std::string expected;
  for (int i = 0; i < 5000; ++i) {
    expected += fmt::format("{}\n", i * 0.125);
    if (i % 1000 == 999) expected += large;
    if (i % 1000 == 500) expected += "small\n";
  }
  CHECK(through_file(false, rows) == expected);
  CHECK(through_file(true, rows) == expected);
  std::string out;
  {
    OutputSink sink(&out);
    rows(sink);
  }
  CHECK(out == expected);
  on_closed_pipe([&](int fd) {
    OutputSink sink(fd);
    sink.set_async(true);
    sink.number(1.5, -1);
    CHECK_THROWS_AS(sink.write_bytes(large), rotkit::io::BrokenPipe);
  });
}

TEST_CASE("OutputSink async is ignored for a string target", "[writer]") {
  std::string out;
  OutputSink sink(&out);
  sink.set_async(true);
  CHECK_FALSE(sink.async());
  sink.number(0.25, -1);
  sink.flush();
  CHECK(out == "0.25");
}

namespace {

/// One copied field written as a row of `o`'s format.
std::string one_field(const OutputOptions& o, std::string_view text, bool json_text) {
  return written(o, [&](RecordWriter& w) {
    w.begin_row();
    w.raw_field(text, json_text);
    w.end_row();
    w.finish();
  });
}

OutputOptions from(OutputFormat f, char input_delimiter) {
  OutputOptions o = opts(f);
  o.input_delimiter = input_delimiter;
  return o;
}

}  // namespace

TEST_CASE("delimited_value: a quoted field's text", "[writer][quoting]") {
  using rotkit::io::delimited_value;
  CHECK(delimited_value("\"a,b\"") == "a,b");
  CHECK(delimited_value("\"say \"\"hi\"\"\"") == "say \"hi\"");
  CHECK(delimited_value("\"\"") == "");
  CHECK(delimited_value("\"\"\"\"") == "\"");
  CHECK(delimited_value(" id-7 ") == " id-7 ");
  CHECK(delimited_value("\"") == "\"");  // one quote is no quoted field
  CHECK(delimited_value("a\"b") == "a\"b");
}

TEST_CASE("append_text_field quotes by each format's rules", "[writer][quoting]") {
  const auto field = [](std::string_view v, OutputFormat f, char d = ',') {
    fmt::memory_buffer b;
    rotkit::io::append_text_field(b, v, f, d);
    return fmt::to_string(b);
  };
  CHECK(field("cam0", OutputFormat::csv) == "cam0");
  CHECK(field("a,b", OutputFormat::csv) == "\"a,b\"");
  CHECK(field("a;b", OutputFormat::csv) == "\"a;b\"");  // else detected as ';'-separated
  CHECK(field("1,5", OutputFormat::csv, ';') == "\"1,5\"");
  CHECK(field("say \"hi\"", OutputFormat::csv) == "\"say \"\"hi\"\"\"");
  CHECK(field("x y", OutputFormat::csv) == "x y");
  CHECK(field("", OutputFormat::csv).empty());
  CHECK(field("#3", OutputFormat::csv) == "\"#3\"");  // else the row is a comment
  for (OutputFormat f : {OutputFormat::tsv, OutputFormat::ssv, OutputFormat::text}) {
    CHECK(field("x y", f, f == OutputFormat::tsv ? '\t' : ' ') == "\"x y\"");
    CHECK(field("a\tb", f, f == OutputFormat::tsv ? '\t' : ' ') == "\"a\tb\"");
    CHECK(field("a,b", f, f == OutputFormat::tsv ? '\t' : ' ') == "\"a,b\"");
    CHECK(field("q\"", f, f == OutputFormat::tsv ? '\t' : ' ') == "\"q\"\"\"");
    CHECK(field("", f, f == OutputFormat::tsv ? '\t' : ' ') == "\"\"");
    CHECK(field("1.5", f, f == OutputFormat::tsv ? '\t' : ' ') == "1.5");
  }
  CHECK_THROWS_AS(field("a\nb", OutputFormat::csv), rotkit::io::UnwritableField);
  CHECK_THROWS_AS(field("a\rb", OutputFormat::ssv, ' '), rotkit::io::UnwritableField);
  CHECK_THROWS_WITH(field(std::string_view("a\x01"
                                           "b",
                                           3),
                          OutputFormat::tsv, '\t'),
                    Catch::Contains("control character") && Catch::Contains("--format json"));
}

TEST_CASE("unique_keys: repeated names get _2, _3", "[writer][quoting]") {
  using rotkit::io::unique_keys;
  CHECK(unique_keys({"t", "X", "Y", "Z", "X", "Y", "Z", "X"}) ==
        V{"t", "X", "Y", "Z", "X_2", "Y_2", "Z_2", "X_3"});
  CHECK(unique_keys({"X", "X", "X_2"}) == V{"X", "X_3", "X_2"});  // no clash with a given name
  CHECK(unique_keys({"", "a", ""}) == V{"field_1", "a", "field_3"});
  CHECK(unique_keys({"field_2", ""}) == V{"field_2", "field_2_2"});
  CHECK(unique_keys({}).empty());
  // JSON output with repeated names: every key once, parsed back by a JSON library.
  const std::string out = written(opts(OutputFormat::jsonl), [&](RecordWriter& w) {
    w.set_names({"X", "X", "X"});
    w.begin_row();
    for (double x : {1.0, 2.0, 3.0})
      w.number_field(x);
    w.end_row();
  });
  CHECK(out == "{\"X\":1,\"X_2\":2,\"X_3\":3}\n");
  CHECK(nlohmann::json::parse(out).size() == 3);
}

TEST_CASE("copied fields carry their value from CSV to every format", "[writer][quoting]") {
  const std::string quoted = "\"say \"\"hi\"\", a;b\"";  // say "hi", a;b
  CHECK(one_field(from(OutputFormat::csv, ','), quoted, false) == quoted + "\n");
  CHECK(one_field(from(OutputFormat::csv, ';'), quoted, false) == quoted + "\n");
  CHECK(one_field(from(OutputFormat::tsv, ','), quoted, false) == quoted + "\n");
  CHECK(one_field(from(OutputFormat::ssv, ','), quoted, false) == quoted + "\n");
  CHECK(one_field(from(OutputFormat::jsonl, ','), quoted, false) == "[\"say \\\"hi\\\", a;b\"]\n");
  CHECK(one_field(from(OutputFormat::jsonl, ','), "\"1.5\"", false) == "[1.5]\n");
  CHECK(one_field(from(OutputFormat::ssv, ','), "\"x y\"", false) == "\"x y\"\n");
  CHECK(one_field(from(OutputFormat::ssv, ','), "x y", false) == "\"x y\"\n");
  CHECK(one_field(from(OutputFormat::csv, ','), " id-7 ", false) == " id-7 \n");  // byte for byte
  CHECK(one_field(from(OutputFormat::csv, ' '), "\"x y\"", false) == "x y\n");
  CHECK(one_field(from(OutputFormat::csv, ';'), "1,5", false) == "\"1,5\"\n");
  CHECK(one_field(from(OutputFormat::tsv, ';'), "1,5", false) == "\"1,5\"\n");
}

TEST_CASE("copied fields carry their value from JSON to every format", "[writer][quoting]") {
  const OutputOptions csv = from(OutputFormat::csv, 0);
  CHECK(one_field(csv, "\"a,b\"", true) == "\"a,b\"\n");
  CHECK(one_field(csv, "\"q\\\"x\"", true) == "\"q\"\"x\"\n");
  CHECK(one_field(csv, "\"caf\\u00e9 \\ud83d\\ude00\"", true) == "caf\xc3\xa9 \xf0\x9f\x98\x80\n");
  CHECK(one_field(csv, "{\"a\":1,\"b\":2}", true) == "\"{\"\"a\"\":1,\"\"b\"\":2}\"\n");
  CHECK(one_field(csv, "[1,2]", true) == "\"[1,2]\"\n");
  CHECK(one_field(csv, "null", true) == "\n");
  CHECK(one_field(csv, "true", true) == "true\n");
  CHECK(one_field(csv, "-1.5e3", true) == "-1.5e3\n");
  CHECK(one_field(from(OutputFormat::ssv, 0), "\"x y\"", true) == "\"x y\"\n");
  CHECK(one_field(from(OutputFormat::jsonl, 0), "\"q\\\"x\\n\"", true) == "[\"q\\\"x\\n\"]\n");
  CHECK_THROWS_AS(one_field(csv, "\"a\\nb\"", true), rotkit::io::UnwritableField);
}

TEST_CASE("check_field finds an unwritable field before the row", "[writer][quoting]") {
  std::string out;
  OutputSink sink(&out);
  RecordWriter w(sink, from(OutputFormat::csv, 0));
  CHECK_THROWS_AS(w.check_field("\"a\\nb\"", true), rotkit::io::UnwritableField);
  CHECK_NOTHROW(w.check_field("\"a,b\"", true));
  CHECK_NOTHROW(w.check_field("{\"a\":1}", true));
  RecordWriter j(sink, from(OutputFormat::jsonl, 0));
  CHECK_NOTHROW(j.check_field("\"a\\nb\"", true));
  sink.flush();
  CHECK(out.empty());
}

TEST_CASE("header_line: a header in the output's dialect", "[writer][quoting]") {
  const auto header = [](const OutputOptions& o, std::string_view line) {
    return written(o, [&](RecordWriter& w) { w.header_line(line); });
  };
  CHECK(header(from(OutputFormat::tsv, ';'), "#t;q w;\"a;b\"") == "#t\t\"q w\"\t\"a;b\"\n");
  OutputOptions semicolon = from(OutputFormat::csv, ';');
  semicolon.delimiter = ';';
  CHECK(header(semicolon, "t;x") == "t;x\n");  // same dialect: as it is
  CHECK(header(from(OutputFormat::csv, ';'), "t;x") == "t,x\n");
  CHECK(header(from(OutputFormat::csv, ' '), "# t  tx\tqw") == "# t,tx,qw\n");
  CHECK(header(from(OutputFormat::ssv, ','), "#timestamp [ns],p_x [m]") ==
        "#\"timestamp [ns]\" \"p_x [m]\"\n");
  CHECK(header(from(OutputFormat::jsonl, ','), "t,x").empty());
}
