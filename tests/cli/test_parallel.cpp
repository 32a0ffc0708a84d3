// --threads: the block-parallel engine, the writer thread and the trajectory commands' second
// reader must give byte-identical stdout and stderr to one thread, on inputs of many blocks
// with warnings, comments, gimbal lock and errors, with and without --skip-invalid.
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include <fmt/format.h>

#include "cli/parallel.hpp"
#include "io/errors.hpp"
#include "io/line_reader.hpp"
#include "support/random.hpp"
#include "support/run_rotkit.hpp"
#include "support/test_size.hpp"

using namespace rotkit;
using namespace rotkit::cli;
using namespace rotkit::testing;

namespace {

// ~80k rows (16k in the sanitizer build; several 256 KiB blocks either way): quaternions, some
// not of unit norm (warnings), comments, exact gimbal lock rows, and optionally bad rows.
constexpr int kRows = large_input_rows(80000);
constexpr int kShortRow = kRows / 80 * 31;  // the first bad row
constexpr int kBadNumber = kRows / 80 * 52;
constexpr bool comment_before(int i) {
  return i % 9973 == 5;
}

// The input line of row i of an input with a header line and a comment line before each row k
// with comment_before(k).
int line_of_row(int i, bool (*comment_before)(int)) {
  int line = 2 + i;  // the header is line 1
  for (int k = 0; k <= i; ++k)
    line += comment_before(k) ? 1 : 0;
  return line;
}

int line_of_row(int i) {
  return line_of_row(i, comment_before);
}

std::string make_input(bool with_errors) {
  Random rng(7);
  std::string s = "#t,qw,qx,qy,qz\n";
  for (int i = 0; i < kRows; ++i) {
    if (comment_before(i)) s += "# a comment line\n";
    if (with_errors && (i == kShortRow || i == kBadNumber || i == kBadNumber + 1)) {
      s += i == kShortRow ? "1,2,3\n" : "7,abc,0,0,0\n";
      continue;
    }
    const Quat r = rng.quat();
    double q[4] = {r.w(), r.x(), r.y(), r.z()};
    if (i % 5000 == 17) q[0] = q[1] = 0.5, q[2] = -0.5, q[3] = 0.5;  // pitch +-90: gimbal lock
    if (i % 7000 == 3)
      for (double& c : q)
        c *= 1.5;  // not of unit norm: a warning
    s += fmt::format("{},{},{},{},{}\n", 1700000000000000000LL + i * 5000000LL, q[0], q[1], q[2],
                     q[3]);
  }
  return s;
}

// `args` with --threads 2 and with --threads 3 give `serial`'s (their run with --threads 1)
// stdout, stderr and exit status.
void check_threads_2_and_3(const std::vector<std::string>& args, const Files& files,
                           const Run& serial) {
  for (const char* t : {"2", "3"}) {
    auto many = args;
    many.insert(many.end(), {"--threads", t});
    const Run parallel = run_rotkit(many, files);
    INFO("threads " << t);
    CHECK(parallel.status == serial.status);
    CHECK(parallel.err == serial.err);
    CHECK(parallel.out.size() == serial.out.size());
    CHECK(parallel.out == serial.out);
  }
}

}  // namespace

TEST_CASE("threads: N workers give the same bytes as one (--threads)", "[parallel]") {
  for (const bool errors : {false, true}) {
    const std::string input = make_input(errors);
    for (const std::string to : {"euler:ZYX:deg", "quat:xyzw", "matrix"}) {
      for (const std::vector<std::string>& extra : {std::vector<std::string>{},
                                                    {"--skip-invalid"},
                                                    {"--format", "text"},
                                                    {"--format", "jsonl"},
                                                    {"--precision", "5"}}) {
        std::vector<std::string> args = {"convert", "--to", to, "-i", "in.csv"};
        args.insert(args.end(), extra.begin(), extra.end());
        auto one = args;
        one.insert(one.end(), {"--threads", "1"});
        const Run serial = run_rotkit(one, {{"in.csv", input}});
        for (const char* t : {"2", "3"}) {
          auto many = args;
          many.insert(many.end(), {"--threads", t});
          const Run parallel = run_rotkit(many, {{"in.csv", input}});
          INFO("errors " << errors << " to " << to << " threads " << t << " "
                         << (extra.empty() ? "" : extra[0]));
          CHECK(parallel.status == serial.status);
          CHECK(parallel.err == serial.err);
          CHECK(parallel.out.size() == serial.out.size());
          CHECK(parallel.out == serial.out);
        }
        if (errors) {
          // The run really met the bad rows and the warnings.
          INFO(serial.err.substr(0, 300));
          const std::string first_bad = fmt::format("in.csv:{}:", line_of_row(kShortRow));
          CHECK(serial.err.find(first_bad) != std::string::npos);
          if (extra.empty()) {  // the run stopped at the first bad row: one error line
            CHECK(serial.status == 1);
            CHECK(serial.err.find("rotkit: error: " + first_bad) ==
                  serial.err.rfind("rotkit: error: "));
          } else if (extra[0] == "--skip-invalid") {  // every bad row, to the last
            CHECK(serial.err.find(fmt::format("in.csv:{}:", line_of_row(kBadNumber + 1))) !=
                  std::string::npos);
          }
        } else {
          CHECK(serial.err.find("quaternion norm") != std::string::npos);
          if (to.rfind("euler", 0) == 0) CHECK(serial.err.find("gimbal lock") != std::string::npos);
        }
      }
    }
  }
}

TEST_CASE("run_blocks: one block or none runs on the calling thread", "[parallel]") {
  for (const int blocks : {0, 1}) {
    int given = 0;
    std::vector<std::thread::id> ran_on;
    std::string emitted;
    run_blocks(
        2,
        [&](std::string& chunk, size_t& first_line) {
          if (given == blocks) return false;
          chunk += "a\n";
          first_line = 1;
          ++given;
          return true;
        },
        [&](const std::string& chunk, size_t, BlockResult& r) {
          ran_on.push_back(std::this_thread::get_id());
          r.out = "[" + chunk + "]";
        },
        [&](BlockResult& r) {
          emitted += r.out;
          return true;
        });
    CHECK(ran_on.size() == static_cast<size_t>(blocks));
    for (const auto id : ran_on)
      CHECK(id == std::this_thread::get_id());
    CHECK(emitted == (blocks == 1 ? "[a\n]" : ""));
  }
}

TEST_CASE("run_blocks: recycled blocks carry nothing over from earlier ones", "[parallel]") {
  // 40 blocks through 2 workers (at most 4 in flight): every block's buffers are reused about
  // ten times. Odd blocks have a warning, an error is only on block 33 (which stops the run),
  // gimbal rows only on multiples of 5, and every chunk must arrive empty to the source.
  int next = 0;
  std::vector<std::string> seen;
  bool chunks_were_empty = true;
  run_blocks(
      2,
      [&](std::string& chunk, size_t& first_line) {
        chunks_were_empty = chunks_were_empty && chunk.empty();
        if (next == 40) return false;
        chunk = std::string(1000 + next, 'x') + "\n";
        first_line = static_cast<size_t>(next++);
        return true;
      },
      [&](const std::string& chunk, size_t first, BlockResult& r) {
        r.out += fmt::format("{}:{};", first, chunk.size());
        if (first % 2 == 1) r.events.push_back({false, fmt::format("w{}", first), "g"});
        if (first % 5 == 0) r.gimbal_rows = first + 1;
        if (first == 33) r.error = rotkit::io::ParseError("in", first, "", "bad");
      },
      [&](BlockResult& r) {
        std::string s = r.out;
        for (const auto& e : r.events)
          s += e.text;
        s += fmt::format("|g{}|{}", r.gimbal_rows, r.error ? "E" : "-");
        seen.push_back(s);
        return !r.error;
      });
  CHECK(chunks_were_empty);
  REQUIRE(seen.size() == 34);  // blocks 0..33: the error stops the run at its block
  for (size_t i = 0; i < seen.size(); ++i) {
    std::string want = fmt::format("{}:{};", i, 1001 + i);
    if (i % 2 == 1) want += fmt::format("w{}", i);
    want += fmt::format("|g{}|{}", i % 5 == 0 ? i + 1 : 0, i == 33 ? "E" : "-");
    CHECK(seen[i] == want);
  }
}

namespace {

// ~60k IMU rows at 200 Hz (12k in the sanitizer build; several 256 KiB blocks either way) with
// comments, a rate above 35 rad/s (fuse's warning), and optionally a row of too few fields, a
// non-number, a time that goes back and a binary line, in different blocks.
constexpr int kImuRows = large_input_rows(60000);
constexpr int kImuShortRow = kImuRows / 5;
constexpr int kImuBinaryRow = kImuRows / 6 * 5;
constexpr bool imu_comment_before(int i) {
  return i % 9001 == 7;
}

int imu_line_of_row(int i) {
  return line_of_row(i, imu_comment_before);
}

std::string make_imu_input(bool with_errors) {
  Random rng(11);
  std::string s = "t_ns,gx,gy,gz,ax,ay,az\n";
  long long t = 1700000000000000000LL;
  for (int i = 0; i < kImuRows; ++i) {
    if (imu_comment_before(i)) s += "# a comment line\n";
    t += 5000000;
    if (with_errors) {
      if (i == kImuShortRow) {
        s += "1,2,3\n";
        continue;
      }
      if (i == kImuRows / 20 * 9) {
        s += fmt::format("{},abc,0,0,0,0,9.8\n", t);
        continue;
      }
      if (i == kImuRows / 60 * 41) {
        s += fmt::format("{},0,0,0,0,0,9.8\n", t - 20000000);
        continue;
      }
      if (i == kImuBinaryRow) {
        s += std::string("\x01\x02,0\n");
        continue;
      }
    }
    if (i == kImuRows / 9 * 5) {  // fuse: a rate beyond 35 rad/s
      s += fmt::format("{},30,-30,30,0,0,9.8\n", t);
      continue;
    }
    s += fmt::format("{},{},{},{},{},{},{}\n", t, rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3),
                     rng.uniform(-0.3, 0.3), rng.uniform(-1, 1), rng.uniform(-1, 1),
                     9.8 + rng.uniform(-0.2, 0.2));
  }
  return s;
}

}  // namespace

TEST_CASE("threads: integrate and fuse read ahead with the same bytes as one thread",
          "[parallel]") {
  for (const bool errors : {false, true}) {
    const std::string input = make_imu_input(errors);
    const std::vector<std::vector<std::string>> commands = {
        {"integrate", "--time-unit", "ns", "--columns", "1-4"},
        {"integrate", "--time-unit", "ns", "--columns", "t_ns,gx,gy,gz", "--bias", "mean:100",
         "--every", "7", "--to", "euler:ZYX:deg"},
        {"fuse", "--time-unit", "ns"},
        {"fuse", "--time-unit", "ns", "--method", "madgwick", "--initial", "1,0,0,0", "--format",
         "jsonl"},
        {"fuse", "--time-unit", "ns", "--method", "mahony", "--bias", "mean:50", "--every", "3"},
    };
    for (const auto& command : commands) {
      for (const bool skip : {false, true}) {
        std::vector<std::string> args = command;
        args.insert(args.end(), {"-i", "imu.csv"});
        if (skip) args.emplace_back("--skip-invalid");
        auto one = args;
        one.insert(one.end(), {"--threads", "1"});
        const Run serial = run_rotkit(one, {{"imu.csv", input}});
        INFO("errors " << errors << " skip " << skip << " "
                       << fmt::format("{}", fmt::join(args, " ")));
        INFO(serial.err.substr(0, 400));
        // The run met what the input holds: the rate warning (unless the first bad row stopped
        // it before), and the bad rows.
        if (command[0] == "fuse" && (skip || !errors))
          CHECK(serial.err.find("exceeds 35 rad/s") != std::string::npos);
        if (errors) {
          CHECK(serial.status == 1);
          CHECK(serial.err.find(fmt::format("imu.csv:{}:4:", imu_line_of_row(kImuShortRow))) !=
                std::string::npos);
          if (skip) {
            CHECK(serial.err.find(fmt::format("imu.csv:{}:", imu_line_of_row(kImuBinaryRow))) !=
                  std::string::npos);
            CHECK(serial.out.size() > 40u * kImuRows / 7);
          }
        } else {
          CHECK(serial.status == 0);
        }
        check_threads_2_and_3(args, {{"imu.csv", input}}, serial);
      }
    }
  }
}

namespace {

// slerp's query times: ~80k rows (several blocks), times in ns inside the keyframes' span, a
// comment line, a blank line, CRLF line ends from the middle on, a query time in seconds, not
// ns (outside the keyframes' times: an error with a unit hint) and, with `errors`, a word and a
// number that is not finite.
constexpr int kQueries = large_input_rows(80000);
constexpr int kOutsideQuery = kQueries / 80 * 23;  // the first bad row
constexpr int kWordQuery = kQueries / 80 * 57;

int query_line(int i) {
  return 1 + i + (i > kQueries / 3 ? 1 : 0) + (i > kQueries / 2 ? 1 : 0);
}

std::string make_queries(bool errors) {
  std::string s;
  for (int i = 0; i < kQueries; ++i) {
    if (i == kQueries / 3 + 1) s += "# a comment\n";
    if (i == kQueries / 2 + 1) s += "\n";
    const char* end = i > kQueries / 2 ? "\r\n" : "\n";
    if (i == kOutsideQuery) {
      s += fmt::format("1700000000{}", end);  // seconds, not ns: far before the keyframes
    } else if (errors && i == kWordQuery) {
      s += fmt::format("abc{}", end);
    } else if (errors && i == kWordQuery + 1) {
      s += fmt::format("1e400{}", end);  // not finite
    } else {
      s += fmt::format("{}{}", 1700000000000000000LL + 1000000LL * i + 1234LL * (i % 7), end);
    }
  }
  return s;
}

// Keyframes every 50 ms in ns over the queries' span, one at exact gimbal lock for euler:ZYX.
std::string make_keyframes() {
  Random rng(11);
  std::string s = "# t,qw,qx,qy,qz\n";
  const int n = kQueries / 50 + 2;
  for (int i = 0; i < n; ++i) {
    const Quat q = i == 7 ? Quat(0.5, 0.5, 0.5, -0.5) : rng.quat();
    s += fmt::format("{},{},{},{},{}\n", 1700000000000000000LL + 50000000LL * i, q.w(), q.x(),
                     q.y(), q.z());
  }
  return s;
}

}  // namespace

TEST_CASE("threads: slerp's query times block-parallel with the same bytes as one thread",
          "[parallel]") {
  const std::string keys = make_keyframes();
  for (const bool errors : {false, true}) {
    const std::string queries = make_queries(errors);
    const std::vector<std::vector<std::string>> commands = {
        {"--time-unit", "ns"},
        {"--time-unit", "ns", "--to", "euler:ZYX:deg", "-p", "4"},
        {"--time-unit", "ns", "--time-unit-out", "s", "--to", "matrix", "--format", "tsv"},
        {"--time-unit", "ns", "--method", "squad", "--to", "rotvec"},
        {"--time-unit", "ns", "--format", "text"},
    };
    for (const auto& command : commands) {
      for (const bool skip : {false, true}) {
        std::vector<std::string> args = {"slerp", "-k", "k.csv", "--at", "q.txt"};
        args.insert(args.end(), command.begin(), command.end());
        if (skip) args.emplace_back("--skip-invalid");
        auto one = args;
        one.insert(one.end(), {"--threads", "1"});
        const Files files = {{"k.csv", keys}, {"q.txt", queries}};
        const Run serial = run_rotkit(one, files);
        INFO("errors " << errors << " " << fmt::format("{}", fmt::join(args, " ")));
        INFO(serial.err.substr(0, 400));
        // The run met the bad rows: it stops at the first, or reports each with --skip-invalid.
        CHECK(serial.status == 1);
        const std::string first_bad = fmt::format("q.txt:{}:", query_line(kOutsideQuery));
        CHECK(serial.err.find("rotkit: error: " + first_bad) != std::string::npos);
        CHECK(serial.err.find("look like different units") != std::string::npos);
        if (skip) {
          CHECK(serial.out.size() > 20u * (kQueries - 4));
          if (errors)
            CHECK(serial.err.find(fmt::format("q.txt:{}:1:", query_line(kWordQuery))) !=
                  std::string::npos);
        } else {
          CHECK(serial.err.find("rotkit: error: " + first_bad) ==
                serial.err.rfind("rotkit: error: "));
        }
        if (skip && command.size() > 3 &&
            command[3] == "euler:ZYX:deg")  // the closing note, after the last row
          CHECK(serial.err.find("gimbal lock") != std::string::npos);
        check_threads_2_and_3(args, files, serial);
      }
    }
  }
}

namespace {

// A TUM trajectory of `n` poses at 30 Hz (EST: times 2 ms later, shifted), with a comment, four
// quaternions off unit norm (warnings past the repeat limit, so the summary line shows), a
// repeated time (a note), and `bad_row` (when >= 0) replaced by a row with a non-number.
std::string tum(int n, bool est, int bad_row) {
  Random rng(est ? 3 : 5);
  std::string s = "# timestamp tx ty tz qx qy qz qw\n";
  for (int i = 0; i < n; ++i) {
    if (i == n / 2) s += "# a comment\n";
    const double t = 1700000000.0 + i / 30.0 + (est ? 0.002 : 0.0);
    const int repeat = i == n / 3 ? 1 : 0;  // row n/3 repeats the time of the row before
    const double ti = t - repeat / 30.0;
    if (i == bad_row) {
      s += fmt::format("{:.6f} 1 2 abc 0 0 0 1\n", ti);
      continue;
    }
    const Quat q = rng.quat();
    const double scale = i % 997 == 11 ? 1.01 : 1.0;  // off unit norm: a warning
    s += fmt::format("{:.6f} {} {} {} {} {} {} {}\n", ti, i * 0.01 + (est ? 0.5 : 0.0),
                     std::sin(i * 0.01), rng.uniform(-0.01, 0.01), q.x() * scale, q.y() * scale,
                     q.z() * scale, q.w() * scale);
  }
  return s;
}

}  // namespace

TEST_CASE("threads: ape, rpe and align read EST on a second thread with one thread's bytes",
          "[parallel]") {
  // Files on disk (the second thread reads only regular files), opened as rotkit opens them.
  const Opener from_disk = rotkit::testing::from_disk();
  const int n = 5000;
  struct Case {
    const char* name;
    int ref_bad, est_bad;
    bool ref_empty;
  };
  for (const Case c : {Case{"good", -1, -1, false}, Case{"REF bad", 1200, 700, false},
                       Case{"EST bad", -1, 3100, false}, Case{"REF empty", -1, 700, true}}) {
    const std::string ref = rotkit::testing::temp_file(
        "ref.txt", c.ref_empty ? "# nothing\n" : tum(n, false, c.ref_bad));
    const std::string est = rotkit::testing::temp_file("est.txt", tum(n, true, c.est_bad));
    for (const std::vector<std::string>& command :
         {std::vector<std::string>{"ape", "--align", "se3", "--summary"},
          {"ape", "-r", "angle", "-d"},
          {"ape", "--assoc", "interpolate", "-q", "--summary"},
          {"rpe", "--delta", "10", "--summary"},
          {"align", "--scale"}}) {
      std::vector<std::string> args = command;
      args.insert(args.end(), {ref, est});
      auto one = args;
      one.insert(one.end(), {"--threads", "1"});
      const Run serial = run_rotkit(one, from_disk);
      INFO(c.name << ": " << fmt::format("{}", fmt::join(command, " ")));
      INFO(serial.err.substr(0, 600));
      if (c.name == std::string("good")) {
        CHECK(serial.status == 0);
        if (std::find(command.begin(), command.end(), "-q") == command.end()) {
          // Warnings of both inputs, REF's first, and the summary of the repeats.
          const size_t ref_warning = serial.err.find("ref.txt:");
          const size_t est_warning = serial.err.find("est.txt:");
          CHECK(ref_warning != std::string::npos);
          CHECK(est_warning != std::string::npos);
          CHECK(ref_warning < est_warning);
          CHECK(serial.err.find("more rows") != std::string::npos);
        }
      } else {
        CHECK(serial.status == 1);
        const std::string failing = c.name == std::string("EST bad") ? "est.txt" : "ref.txt";
        CHECK(error_message(serial).find(failing) != std::string::npos);
      }
      const Run two = run_rotkit(args, from_disk);  // the default: one thread per core
      auto three = args;
      three.insert(three.end(), {"--threads", "3"});
      for (const Run& r : {two, run_rotkit(three, from_disk)}) {
        CHECK(r.status == serial.status);
        CHECK(r.err == serial.err);
        CHECK(r.out == serial.out);
      }
    }
  }
}
