// Reading ahead (cli/row_prefetch): integrate and fuse with --threads 2, where a worker reads,
// classifies and decodes the lines after the first data row, give what one thread gives, stdout,
// stderr and exit status byte for byte: on logs of many blocks with comments, blank lines and
// CRLF, bad rows (numbers, times, binary data, a time that goes back) with and without
// --skip-invalid, --rate, --every, --bias mean:N. And RowPrefetch itself hands out the rows a
// RowSource reads, line, kind, text, time field, numbers and time for time.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include "cli/common.hpp"
#include "cli/row_prefetch.hpp"
#include "cli/row_source.hpp"
#include "io/errors.hpp"
#include "io/line_reader.hpp"
#include "support/random.hpp"
#include "support/run_rotkit.hpp"
#include "support/test_size.hpp"

using namespace rotkit;
using namespace rotkit::cli;
using namespace rotkit::testing;

namespace {

/// A 200 Hz IMU log, "t,gx,gy,gz,ax,ay,az" (times in s with 9 decimals), of `rows` data rows of
/// about 100 bytes (many 64 KiB blocks), with a comment or a blank line now and then; `bad`:
/// data row index -> the line written instead, in order. `bad_lines`: their line numbers.
struct Log {
  std::string text;
  std::vector<size_t> bad_lines;
};

Log imu_log(int rows, const std::vector<std::pair<int, std::string>>& bad = {},
            const char* eol = "\n") {
  Random g(12345);
  Log log;
  std::string& out = log.text;
  out = fmt::format("# an IMU log{}t,gx,gy,gz,ax,ay,az{}", eol, eol);
  size_t line = 2;
  size_t next_bad = 0;
  for (int k = 0; k < rows; ++k) {
    if (g.uniform() < 0.002) {
      out += fmt::format("# comment before row {}{}", k, eol);
      ++line;
    }
    if (g.uniform() < 0.001) {
      out += eol;
      ++line;
    }
    ++line;
    if (next_bad < bad.size() && bad[next_bad].first == k) {
      out += bad[next_bad++].second + eol;
      log.bad_lines.push_back(line);
      continue;
    }
    out +=
        fmt::format("{:.9f},{},{},{},{},{},{}{}", k * 0.005, 0.3 * (g.uniform() - 0.5),
                    0.2 * (g.uniform() - 0.5), 0.1 * (g.uniform() - 0.5), 0.5 * (g.uniform() - 0.5),
                    0.4 * (g.uniform() - 0.5), 9.7 + 0.1 * g.uniform(), eol);
  }
  return log;
}

/// Runs `args` on `log` with one thread and with two (reading ahead); requires the same runs.
Run same_with_two_threads(std::vector<std::string> args, const Log& log) {
  const Files files = {{"imu.csv", log.text}};
  args.insert(args.end(), {"-i", "imu.csv"});
  std::vector<std::string> one = args, two = args;
  one.insert(one.end(), {"--threads", "1"});
  two.insert(two.end(), {"--threads", "2"});
  const Run a = run_rotkit(one, files);
  const Run b = run_rotkit(two, files);
  INFO(fmt::format("{}\none thread's stderr:\n{}\ntwo threads' stderr:\n{}", fmt::join(args, " "),
                   a.err, b.err));
  CHECK(a.status == b.status);
  CHECK(a.err == b.err);
  CHECK(a.out.size() == b.out.size());
  CHECK(a.out == b.out);
  return a;
}

const std::vector<std::vector<std::string>> kCommands = {
    {"fuse"},
    {"fuse", "--method", "madgwick", "--every", "7"},
    {"fuse", "--method", "mahony", "--bias", "mean:100", "--to", "euler:ZYX:deg"},
    {"integrate", "--columns", "1-4"},
};

}  // namespace

// (test_parallel.cpp's "integrate and fuse read ahead" runs more options on one log.)
TEST_CASE("prefetch: a clean log of many blocks, LF and CRLF", "[prefetch]") {
  const int rows = large_input_rows(20000);
  for (const char* eol : {"\n", "\r\n"}) {
    const Log log = imu_log(rows, {}, eol);
    REQUIRE(log.text.size() > 5 * RowPrefetch::kBlockBytes);
    for (const auto& cmd : kCommands) {
      const Run r = same_with_two_threads(cmd, log);
      CHECK(r.status == 0);
      CHECK(r.out.size() > static_cast<size_t>(rows / 7) * 20);
    }
  }
}

TEST_CASE("prefetch: the first bad row ends the run at the same row", "[prefetch]") {
  const int rows = large_input_rows(20000);
  const int k = rows - 1234;
  for (const std::string& line :
       {std::string("1e9,0.1,0.2,abc,0,0,9.8"), std::string("not-a-time,0,0,0,0,0,9.8"),
        std::string("0.000000000,0,0,0,0,0,9.8"),  // goes back
        std::string("1e9,0,0,nan,0,0,9.8"), std::string("1e9,0,0"),
        std::string("1e9,0,0,\x01\x02,0,0,9.8")}) {
    const Log log = imu_log(rows, {{k, line}});
    for (const auto& cmd : {kCommands[1], kCommands[3]}) {
      const Run r = same_with_two_threads(cmd, log);
      CHECK(r.status != 0);
      CHECK(r.err.find(fmt::format("imu.csv:{}:", log.bad_lines[0])) != std::string::npos);
    }
  }
}

TEST_CASE("prefetch: --skip-invalid reports every bad row in order and goes on", "[prefetch]") {
  const int rows = large_input_rows(20000);
  std::vector<std::pair<int, std::string>> bad;
  const char* const kinds[] = {
      "1e9,0.1,0.2,abc,0,0,9.8", "x,0,0,0,0,0,9.8",     "1e9,0,0",
      ",0,0,0,0,0,9.8",          "1e9,inf,0,0,0,0,9.8", "1e9,0,0,\x01,0,0,9.8"};
  for (int k = 17, i = 0; k < rows; k += 997, ++i)
    bad.push_back({k, kinds[i % 6]});
  const Log log = imu_log(rows, bad);
  for (auto cmd : kCommands) {
    cmd.push_back("--skip-invalid");
    const Run r = same_with_two_threads(cmd, log);
    CHECK(r.status == 1);
    for (size_t line : log.bad_lines)
      CHECK(r.err.find(fmt::format("imu.csv:{}:", line)) != std::string::npos);
  }
  // --rate: a rejected row keeps its slot in the clock.
  const Run r = same_with_two_threads(
      {"fuse", "--rate", "200", "--columns", "2-7", "--skip-invalid", "--method", "madgwick"}, log);
  CHECK(r.status == 1);
}

TEST_CASE("prefetch: RowPrefetch hands out the rows a RowSource reads", "[prefetch]") {
  const int rows = large_input_rows(20000);
  const Log log = imu_log(rows, {{rows / 2, "1e9,0,0,abc,0,0,9.8"}});
  CommonOptions o;
  o.threads = 2;
  RowSpec spec;
  spec.rotation = false;
  spec.time = true;
  spec.number_count = 6;
  spec.same_field_count = false;
  std::string out, err;
  io::OutputSink sink{&out};
  Diagnostics diag{&err};
  Context ctx{sink, diag};
  RowSource a(RowInput{io::string_source(log.text), "a", false}, o, Representation{}, spec, ctx);
  RowSource b(RowInput{io::string_source(log.text), "b", false}, o, Representation{}, spec, ctx);
  REQUIRE(prefetch_ok(b));
  Row ra, rb;
  // The first data row through the source itself, as SampleRun does.
  do {
    REQUIRE(a.next(ra));
    REQUIRE(b.next(rb));
  } while (ra.kind != Row::Kind::data);
  a.resolve_layout(ra);
  b.resolve_layout(rb);
  RowPrefetch ahead(b);
  size_t data_rows = 0, errors = 0;
  while (true) {
    const bool more = a.next(ra);
    REQUIRE(more == ahead.next(rb));
    if (!more) break;
    REQUIRE(ra.line == rb.line);
    REQUIRE(ra.kind == rb.kind);
    REQUIRE(ra.text == rb.text);
    if (ra.kind != Row::Kind::data) continue;
    // As many fields, the time field's text (the others are not handed out).
    REQUIRE(ra.fields.size() == rb.fields.size());
    REQUIRE(ra.fields[0] == rb.fields[0]);
    for (size_t j = 1; j < rb.fields.size(); ++j)
      REQUIRE(rb.fields[j].empty());
    const Timestamp ta = a.time(ra), tb = b.time(rb);
    CHECK(ta.whole == tb.whole);
    CHECK(ta.frac == tb.frac);
    std::string ea, eb;
    try {
      a.decode(ra);
    } catch (const io::ParseError& e) {
      ea = e.located();
    }
    try {
      b.decode(rb);
    } catch (const io::ParseError& e) {
      eb = e.located();
    }
    REQUIRE(ea.empty() == eb.empty());
    if (!ea.empty()) CHECK(ea.substr(1) == eb.substr(1));  // "a:LINE..." and "b:LINE..."
    if (!ea.empty()) {
      ++errors;
      continue;
    }
    ++data_rows;
    REQUIRE(ra.number_count() == rb.number_count());
    for (size_t j = 0; j < ra.number_count(); ++j)
      REQUIRE(ra.number(j) == rb.number(j));
    REQUIRE(ra.time_text == rb.time_text);
  }
  CHECK(errors == 1);
  CHECK(data_rows == static_cast<size_t>(rows) - 2);
}
