// rotkit convert through the real command line in-process (support/run_rotkit.hpp), and
// run_rows, on string inputs and a string output, with numeric checks of the results.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include "cli/row_pipeline.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"
#include "support/constants.hpp"
#include "support/run_rotkit.hpp"

using namespace rotkit;
using namespace rotkit::cli;
using namespace rotkit::testing;

namespace {

using rotkit::testing::kPi;

/// Runs `rotkit convert ARGS`. `files` maps input paths ("-" is stdin) to their text.
Run convert(std::vector<std::string> args, const Files& files = {}) {
  args.insert(args.begin(), "convert");
  return run_rotkit(args, files);
}

Run convert_stdin(std::vector<std::string> args, const std::string& in) {
  return convert(std::move(args), {{"-", in}});
}

/// The error message of a run that must fail on its data (exit status 1); `out` gets what was
/// written before the error.
std::string data_error(std::vector<std::string> args, const std::string& in,
                       std::string* out = nullptr) {
  const Run r = convert_stdin(std::move(args), in);
  if (out) *out = r.out;
  return r.status == 1 ? error_message(r) : "(exit status " + std::to_string(r.status) + ")";
}

/// The error message of a run that must fail on its command line (exit status 2).
std::string usage_error(std::vector<std::string> args, const std::string& in = "1,0,0,0\n") {
  const Run r = convert_stdin(std::move(args), in);
  return r.status == 2 ? error_message(r) : "(no usage error)";
}

std::vector<std::string> split(const std::string& s, char d) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t p = s.find(d, start);
    out.push_back(s.substr(start, p == std::string::npos ? std::string::npos : p - start));
    if (p == std::string::npos) return out;
    start = p + 1;
  }
}

std::vector<std::string> lines(const std::string& s) {
  auto v = split(s, '\n');
  REQUIRE(!v.empty());
  CHECK(v.back().empty());  // every line ends with '\n'
  v.pop_back();
  return v;
}

/// The numbers of a delimited line.
std::vector<double> numbers(const std::string& line, char d = ',') {
  std::vector<double> out;
  for (const auto& f : split(line, d)) {
    double x;
    INFO("field '" << f << "' of " << line);
    REQUIRE(io::parse_double(f, x));
    out.push_back(x);
  }
  return out;
}

void check_close(const std::vector<double>& got, const std::vector<double>& want,
                 double tol = 1e-12) {
  REQUIRE(got.size() == want.size());
  for (size_t i = 0; i < got.size(); ++i) {
    INFO("number " << i << ": " << got[i] << " vs " << want[i]);
    CHECK(std::abs(got[i] - want[i]) <= tol);
  }
}

}  // namespace

TEST_CASE("convert: values on the command line", "[convert]") {
  const double h = std::sqrt(0.5);
  {
    const Run r = convert({"--from", "euler:ZYX", "--degrees", "--to", "quat", "90", "0", "0"});
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    check_close(numbers(lines(r.out).at(0)), {h, 0, 0, h}, 1e-15);
    CHECK(r.out == "0.7071067811865476,0,0,0.7071067811865475\n");
  }
  {  // commas, and negative numbers that are not options
    const Run r = convert({"--from", "euler:ZYX", "--degrees", "--to", "quat", "-90,0,0"});
    check_close(numbers(lines(r.out).at(0)), {h, 0, 0, -h}, 1e-15);
    const Run s = convert({"--from", "euler:ZYX", "--degrees", "--to", "quat", "-90", "0", "0"});
    CHECK(s.out == r.out);
  }
  {  // REP=NUMBERS
    const Run r = convert({"--to", "matrix", "quat=0.5,0.5,0.5,0.5"});
    // A rotation of 120 degrees about (1,1,1): x -> y -> z -> x.
    check_close(numbers(lines(r.out).at(0)), {0, 0, 1, 1, 0, 0, 0, 1, 0}, 1e-15);
    const Run e = convert({"--to", "euler:ZYX:deg", "euler:XYZ:deg=0,0,90"});
    check_close(numbers(lines(e.out).at(0)), {90, 0, 0}, 1e-12);
  }
  {  // --precision
    const Run r = convert({"--to", "rotvec", "--precision", "4", "quat=0,1,0,0"});
    CHECK(r.out == "3.1416,0.0000,0.0000\n");
  }
}

TEST_CASE("convert: canonical quaternion sign and Euler ranges", "[convert]") {
  const Run r = convert({"--to", "quat", "--", "-0.5,0.5,0.5,0.5"});
  check_close(numbers(lines(r.out).at(0)), {0.5, -0.5, -0.5, -0.5}, 0);
  const Run e = convert({"--from", "euler:ZYX", "--degrees", "--to", "euler:ZYX", "190,0,0"});
  check_close(numbers(lines(e.out).at(0)), {-170, 0, 0}, 1e-12);
}

TEST_CASE("convert: a stream with a header, timestamps passed through", "[convert]") {
  const std::string in =
      "#timestamp [ns],p_x [m],p_y [m],p_z [m],q_w [],q_x [],q_y [],q_z []\n"
      "1403636579758555392,4.688319,-1.786938,0.783338,0.707106781186547524,0,0,"
      "0.707106781186547524\n"
      "1403636579763555584,4.688177,-1.786770,0.787350,1,0,0,0\n";
  for (const std::string columns : {"5-8", "q_w,q_x,q_y,q_z", "5,6,7,8"}) {
    INFO(columns);
    const Run r =
        convert({"--columns", columns, "--to", "euler:ZYX:deg", "-i", "gt.csv"}, {{"gt.csv", in}});
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    const auto l = lines(r.out);
    REQUIRE(l.size() == 3);
    CHECK(l[0] == "#timestamp [ns],p_x [m],p_y [m],p_z [m],Z1,Y2,X3");
    CHECK(l[1].rfind("1403636579758555392,4.688319,-1.786938,0.783338,", 0) == 0);
    CHECK(l[2].rfind("1403636579763555584,4.688177,-1.786770,0.787350,", 0) == 0);
    auto n = numbers(l[1]);
    check_close({n[4], n[5], n[6]}, {90, 0, 0}, 1e-12);
    n = numbers(l[2]);
    check_close({n[4], n[5], n[6]}, {0, 0, 0}, 0);
  }
}

TEST_CASE("convert: --columns in another order", "[convert]") {
  // x y z w in fields 2-5 given as w,x,y,z = 5,2,3,4.
  const Run r = convert_stdin({"--columns", "5,2,3,4", "--to", "rotvec"}, "7,1,0,0,0\n");
  const auto n = numbers(lines(r.out).at(0));
  check_close(n, {7, kPi, 0, 0}, 1e-15);
}

TEST_CASE("convert: TUM trajectory", "[convert]") {
  const std::string in =
      "# timestamp tx ty tz qx qy qz qw\n"
      "1305031102.175304 1.3405 0.6266 1.6575 0 0 0.38268343236508978 0.92387953251128674\n";
  const Run r =
      convert({"--columns", "5-8", "--from", "quat:xyzw", "--to", "euler:ZYX", "-i", "t.txt"},
              {{"t.txt", in}});
  const auto l = lines(r.out);
  REQUIRE(l.size() == 2);
  CHECK(l[0] == "# timestamp tx ty tz Z1 Y2 X3");
  CHECK(l[1].rfind("1305031102.175304 1.3405 0.6266 1.6575 ", 0) == 0);
  const auto n = numbers(l[1], ' ');
  check_close({n[4], n[5], n[6]}, {kPi / 4, 0, 0}, 1e-15);
}

TEST_CASE("convert: output formats", "[convert]") {
  const std::string in = "#t,qw,qx,qy,qz\n1,1,0,0,0\n2,0,1,0,0\n";
  const auto run = [&](const std::string& format) {
    return convert_stdin({"--to", "rotvec", "--format", format}, in).out;
  };
  const std::string pi = "3.141592653589793";
  CHECK(run("csv") == "#t,rx,ry,rz\n1,0,0,0\n2," + pi + ",0,0\n");
  CHECK(run("tsv") == "#t\trx\try\trz\n1\t0\t0\t0\n2\t" + pi + "\t0\t0\n");
  CHECK(run("ssv") == "#t rx ry rz\n1 0 0 0\n2 " + pi + " 0 0\n");
  CHECK(run("jsonl") ==
        "{\"t\":1,\"rx\":0,\"ry\":0,\"rz\":0}\n{\"t\":2,\"rx\":" + pi + ",\"ry\":0,\"rz\":0}\n");
  CHECK(run("json") == "[\n{\"t\":1,\"rx\":0,\"ry\":0,\"rz\":0},\n{\"t\":2,\"rx\":" + pi +
                           ",\"ry\":0,\"rz\":0}\n]\n");
  // text: every column 24 wide (right-aligned), the numbers shortest as in csv.
  const auto col = [](const std::string& s) { return std::string(24 - s.size(), ' ') + s; };
  CHECK(run("text") == "#" + col("t").substr(1) + " " + col("rx") + " " + col("ry") + " " +
                           col("rz") + "\n" + col("1") + " " + col("0") + " " + col("0") + " " +
                           col("0") + "\n" + col("2") + " " + col(pi) + " " + col("0") + " " +
                           col("0") + "\n");
  CHECK(usage_error({"--format", "xml"}).find("--format: unknown format 'xml'") == 0);
}

TEST_CASE("convert: the output format follows the input's", "[convert]") {
  CHECK(convert_stdin({"--to", "rotvec"}, "1;0;1;0;0\n").out == "1;3.141592653589793;0;0\n");
  CHECK(convert_stdin({"--to", "rotvec"}, "1\t0\t1\t0\t0\n").out == "1\t3.141592653589793\t0\t0\n");
  CHECK(convert_stdin({"--to", "rotvec"}, "1 0 1 0 0\n").out == "1 3.141592653589793 0 0\n");
  CHECK(convert_stdin({"--to", "rotvec"}, "[[1,0,1,0,0]]").out ==
        "[\n[1,3.141592653589793,0,0]\n]\n");
  CHECK(convert_stdin({"--to", "rotvec"}, "{\"id\":\"a\",\"w\":0,\"x\":1,\"y\":0,\"z\":0}\n").out ==
        "{\"id\":\"a\",\"rx\":3.141592653589793,\"ry\":0,\"rz\":0}\n");
  // Values from the command line: CSV.
  CHECK(convert({"--to", "rotvec", "0", "1", "0", "0"}).out == "3.141592653589793,0,0\n");
}

TEST_CASE("convert: JSON objects by key", "[convert]") {
  const std::string in =
      "[{\"t\": 1700000000000000000, \"qw\": 0.5, \"qx\": 0.5, \"qy\": 0.5, \"qz\": 0.5},\n"
      " {\"qz\": 0, \"qy\": 0, \"qx\": 0, \"qw\": 1, \"t\": 1700000000000000001}]\n";
  const Run r = convert_stdin({"--columns", "qw,qx,qy,qz", "--to", "matrix"}, in);
  CHECK(r.out.rfind("[\n{\"t\":1700000000000000000,\"r11\":", 0) == 0);
  const auto l = lines(r.out);
  REQUIRE(l.size() == 4);
  CHECK(l[2].rfind("{\"t\":1700000000000000001,", 0) == 0);
}

TEST_CASE("convert: passive Euler angles are the frame transformation", "[convert]") {
  // A frame rotated by +30 degrees about z: the coordinates of a fixed point rotate by -30.
  const Run a = convert({"--from", "euler:ZYX:deg", "--to", "matrix", "30,0,0"});
  const Run p = convert({"--from", "euler:ZYX:deg:passive", "--to", "matrix", "30,0,0"});
  const auto ma = numbers(lines(a.out).at(0));
  const auto mp = numbers(lines(p.out).at(0));
  // mp = ma^T
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      CHECK(std::abs(mp[static_cast<size_t>(3 * i + j)] - ma[static_cast<size_t>(3 * j + i)]) <
            1e-15);
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  check_close(mp, {c, s, 0, -s, c, 0, 0, 0, 1}, 1e-15);
}

TEST_CASE("convert: transforms, poses and JPL quaternions", "[convert]") {
  {  // 4x4 and 3x4 in, pose out: translation kept
    const Run r = convert_stdin({"--from", "transform", "--to", "pose"},
                                "0,-1,0,1,1,0,0,2,0,0,1,3,0,0,0,1\n");
    const Run r12 =
        convert_stdin({"--from", "transform", "--to", "pose"}, "0,-1,0,1,1,0,0,2,0,0,1,3\n");
    const auto l = std::vector<std::string>{lines(r.out).at(0), lines(r12.out).at(0)};
    // A row of 12 after a row of 16 is a ragged row.
    CHECK(data_error({"--from", "transform"},
                     "0,-1,0,1,1,0,0,2,0,0,1,3,0,0,0,1\n0,-1,0,1,1,0,0,2,0,0,1,3\n") ==
          "<stdin>:2: expected 16 fields as in line 1, got 12");
    const double h = std::sqrt(0.5);
    check_close(numbers(l[0]), {1, 2, 3, h, 0, 0, h}, 1e-15);
    check_close(numbers(l[1]), {1, 2, 3, h, 0, 0, h}, 1e-15);
  }
  {  // pose:xyzw to transform
    const Run r = convert_stdin({"--from", "pose:xyzw", "--to", "transform"}, "1 2 3 0 0 1 0\n");
    check_close(numbers(lines(r.out).at(0), ' '),
                {-1, 0, 0, 1, 0, -1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1}, 1e-15);
  }
  {  // JPL is the conjugate, x y z w
    const Run r = convert({"--to", "quat:jpl", "quat=0.5,0.5,0.5,0.5"});
    check_close(numbers(lines(r.out).at(0)), {-0.5, -0.5, -0.5, 0.5}, 0);
  }
}

TEST_CASE("convert: headers, comments and blank lines pass through", "[convert]") {
  const std::string in = "# recorded 2024\nt,qw,qx,qy,qz\n1,1,0,0,0\n\n# pause\n2,1,0,0,0\n";
  const Run r = convert_stdin({"--to", "rotvec"}, in);
  CHECK(r.out == "# recorded 2024\nt,rx,ry,rz\n1,0,0,0\n\n# pause\n2,0,0,0\n");
  // Empty input: no output. A header only: the header.
  CHECK(convert_stdin({"--to", "rotvec"}, "").out.empty());
  CHECK(convert_stdin({"--to", "rotvec"}, "#t,qw,qx,qy,qz\n").out == "#t,qw,qx,qy,qz\n");
}

TEST_CASE("convert: CRLF, BOM and trailing delimiters", "[convert]") {
  CHECK(convert_stdin({"--to", "rotvec"}, "\xEF\xBB\xBFt,qw,qx,qy,qz\r\n1,0,1,0,0\r\n").out ==
        "t,rx,ry,rz\n1,3.141592653589793,0,0\n");
  CHECK(convert_stdin({"--to", "rotvec"}, "1,0,1,0,0,\n2,1,0,0,0,\n").out ==
        "1,3.141592653589793,0,0,\n2,0,0,0,\n");
}

TEST_CASE("convert: bad rows stop the run after the rows before them", "[convert]") {
  std::string out;
  CHECK(data_error({"--to", "rotvec"}, "1,0,0,0\n1,0,abc,0\n1,0,0,0\n", &out) ==
        "<stdin>:2:3: 'abc' is not a number");
  CHECK(out == "0,0,0\n");
  CHECK(data_error({"--to", "rotvec"}, "1,0,0,0\n1,0,0\n") ==
        "<stdin>:2: expected 4 fields as in line 1, got 3");
  CHECK(data_error({"--to", "rotvec"}, "1,0,0\n") ==
        "<stdin>:1: expected 4 numbers for quat, got 3");
  CHECK(data_error({"--to", "rotvec"}, "1,0,,0\n") ==
        "<stdin>:1:3: empty field, expected a number");
  CHECK(data_error({"--to", "rotvec"}, "1,0,1e400,0\n") == "<stdin>:1:3: '1e400' is not a number");
  CHECK(data_error({"--to", "rotvec"}, "0,0,0,0\n") == "<stdin>:1:1: zero quaternion");
  CHECK(data_error({"--to", "rotvec"}, "[[1,0,0,0],[0,1") ==
        "<stdin>:1: unexpected end of JSON input (truncated document)");
  CHECK(data_error({"--to", "rotvec"},
                   "{\"w\":1,\"x\":0,\"y\":0,\"z\":0}\n{\"w\":1,\"x\":0,\"y\":0}\n") ==
        "<stdin>:2:z: missing key");
  CHECK(data_error({"--to", "rotvec"}, std::string("1,0,0,0\n\0\xff", 10)) ==
        "<stdin>:2: binary data (a NUL byte or invalid UTF-8) in the input");
  CHECK(data_error({"--from", "matrix"}, "1,0,0,0,1,0,0,0,-1\n") ==
        "<stdin>:1:1: matrix determinant -1 is not positive (a reflection or singular)");
}

TEST_CASE("convert: NaN is an error naming its field", "[convert]") {
  CHECK(data_error({"--to", "rotvec"}, "1,0,nan,0\n") ==
        "<stdin>:1:3: 'nan' is not a finite number");
  CHECK(data_error({"--to", "rotvec"}, "1,-inf,0,0\n") ==
        "<stdin>:1:2: '-inf' is not a finite number");
}

TEST_CASE("convert: warnings and --strict", "[convert]") {
  {
    const Run r = convert_stdin({"--to", "quat"}, "2,0,0,0\n0,0,3,0\n");
    CHECK(r.status == 0);
    CHECK(r.out == "1,0,0,0\n0,0,1,0\n");
    CHECK(r.err ==
          "rotkit: warning: <stdin>:1: quaternion norm 2 is not 1 (normalized); far from 1, so "
          "fields 1,2,3,4 are probably not a quaternion: pick its fields with --columns\n"
          "rotkit: warning: <stdin>:2: quaternion norm 3 is not 1 (normalized); far from 1, so "
          "fields 1,2,3,4 are probably not a quaternion: pick its fields with --columns\n");
  }
  CHECK(data_error({"--to", "quat", "--strict"}, "2,0,0,0\n")
            .find("<stdin>:1:1: quaternion norm 2") == 0);
  {
    const Run r = convert_stdin({"--from", "matrix", "--to", "quat"}, "1,0,0,0,1,0,0,0,1.01\n");
    CHECK(r.status == 0);
    check_close(numbers(lines(r.out).at(0)), {1, 0, 0, 0}, 1e-15);
    CHECK(r.err.find("rotkit: warning: <stdin>:1: matrix is not orthonormal") == 0);
  }
  {  // --quiet
    const Run r = convert_stdin({"--to", "quat", "--quiet"}, "2,0,0,0\n");
    CHECK(r.err.empty());
  }
  {  // repeated warnings: the first few, then a count
    std::string in;
    for (int i = 0; i < 10; ++i)
      in += "2,0,0,0\n";
    const Run r = convert_stdin({"--to", "quat"}, in);
    const auto l = lines(r.err);
    REQUIRE(l.size() == Diagnostics::kShown + 1);
    CHECK(l.back() ==
          "rotkit: warning: 7 more rows: <stdin>: quaternion norm is not 1 (normalized); far "
          "from 1, so fields 1,2,3,4 are probably not a quaternion: pick its fields with "
          "--columns (10 in all)");
  }
}

TEST_CASE("convert: gimbal lock warns once per stream", "[convert]") {
  const Run r = convert_stdin({"--from", "euler:ZYX", "--degrees", "--to", "euler:ZYX"},
                              "10,90,20\n30,0,0\n-40,90,10\n");
  CHECK(r.status == 0);
  const auto l = lines(r.out);
  REQUIRE(l.size() == 3);
  // At pitch +90, only yaw - roll is determined: the third angle is set to 0.
  check_close(numbers(l[0]), {-10, 90, 0}, 1e-9);
  check_close(numbers(l[1]), {30, 0, 0}, 1e-12);
  check_close(numbers(l[2]), {-50, 90, 0}, 1e-9);
  CHECK(r.err ==
        "rotkit: warning: <stdin>: 2 rows at gimbal lock for euler:ZYX:deg: third angle "
        "set to 0\n");
  CHECK(convert_stdin({"--from", "euler:ZYX", "--degrees", "--to", "euler:ZYX", "-q"}, "10,90,20\n")
            .err.empty());
}

TEST_CASE("convert: --skip-invalid writes every good row and exits 1", "[convert]") {
  const Run r = convert_stdin({"--to", "rotvec", "--skip-invalid"},
                              "1,0,0,0\nx,0,0,0\n0,1,0,0\n1,0,0\n0,0,0,0\n0,0,1,0\n");
  CHECK(r.status == 1);
  CHECK(r.out == "0,0,0\n3.141592653589793,0,0\n0,3.141592653589793,0\n");
  CHECK(r.err ==
        "rotkit: error: <stdin>:2:1: 'x' is not a number\n"
        "rotkit: error: <stdin>:4: expected 4 fields as in line 1, got 3\n"
        "rotkit: error: <stdin>:5:1: zero quaternion\n");
}

TEST_CASE("convert: usage errors", "[convert]") {
  CHECK(usage_error({"--to", "quatt"}) ==
        "--to: unknown representation 'quatt' (did you mean quat?)");
  CHECK(usage_error({"--from", "eular:ZYX"}).find("did you mean euler:ZYX?") != std::string::npos);
  CHECK(usage_error({"--columns", "9"}).find("--columns: field 9 does not exist") == 0);
  CHECK(usage_error({"--columns", "qw,qx,qy,qz"}, "1,0,0,0\n").find("no field named 'qw'") !=
        std::string::npos);
  CHECK(usage_error({"--columns", "1-3"}) == "--columns: '1-3' selects 3 fields, expected 4");
  CHECK(usage_error({"--input-format", "xml"}).find("--input-format: unknown format 'xml'") == 0);
}

TEST_CASE("convert: a missing input file", "[convert]") {
  const Run r = convert({"-i", "nope.csv"});
  CHECK(r.status == 1);
  CHECK(r.out.empty());
  CHECK(error_message(r) == "nope.csv: cannot open: No such file or directory");
}

/// run_rows on one in-memory input read as quat, its output and messages kept in strings.
struct InMemoryRows {
  CommonOptions o;
  std::string out, err;
  io::OutputSink sink{&out};
  Diagnostics diag{&err};
  Context ctx{sink, diag};

  /// The exit status; throws as run_rows (the output is then flushed by the caller).
  int run(const std::string& text, const std::string& name, const std::string& to,
          const RowStep& step) {
    RowInput in;
    in.bytes = io::string_source(text);
    in.name = name;
    const int status =
        run_rows(std::move(in), o, resolve_representation("quat", false, "--from"),
                 resolve_representation(to, false, "--to"), RowSpec{}, ctx, step, RowRun{});
    sink.flush();
    return status;
  }
};

TEST_CASE("run_rows: a per-row operation", "[convert][stream]") {
  InMemoryRows t;
  // The inverse of every row; the second row is rejected.
  const RowStep step = [](Row& row, RowError& error) {
    if (row.pose.rotation.w() == 1.0) {
      error.what = "identity not allowed";
      return false;
    }
    row.pose = inverse(row.pose);
    return true;
  };
  try {
    t.run("t,qw,qx,qy,qz\n1,0.5,0.5,0.5,0.5\n2,1,0,0,0\n", "rows.csv", "rotvec", step);
    FAIL("no error");
  } catch (const io::ParseError& e) {
    CHECK(e.located() == "rows.csv:3: identity not allowed");
  }
  t.sink.flush();
  const auto l = lines(t.out);
  REQUIRE(l.size() == 2);
  CHECK(l[0] == "t,rx,ry,rz");
  // The inverse of 120 degrees about (1,1,1)/sqrt(3).
  const double a = -2 * kPi / 3 / std::sqrt(3.0);
  check_close(numbers(l[1]), {1, a, a, a}, 1e-15);
}

TEST_CASE("run_rows: --skip-invalid with a per-row operation", "[convert][stream]") {
  InMemoryRows t;
  t.o.skip_invalid = true;
  const RowStep step = [](Row& row, RowError& error) {
    if (row.pose.rotation.w() == 0.0) {
      error.what = "no half turns";
      return false;
    }
    return true;
  };
  CHECK(t.run("1,0,0,0\n0,1,0,0\n1,0,0,0\n", "x", "quat", step) == 1);
  CHECK(t.out == "1,0,0,0\n1,0,0,0\n");
  CHECK(t.err == "rotkit: error: x:2: no half turns\n");
}

TEST_CASE("convert: values on the command line are exactly one rotation", "[convert][args]") {
  // Each representation's exact count converts; one more number is an error naming the count.
  struct Case {
    const char* rep;
    std::vector<std::string> values;
  };
  const std::vector<Case> cases = {
      {"quat", {"1", "0", "0", "0"}},
      {"quat:xyzw", {"0", "0", "0", "1"}},
      {"euler:ZYX:deg", {"90", "0", "0"}},
      {"rotvec", {"0", "0", "0"}},
      {"axis-angle", {"1", "0", "0", "0"}},
      {"matrix", {"1", "0", "0", "0", "1", "0", "0", "0", "1"}},
      {"pose", {"1", "2", "3", "1", "0", "0", "0"}},
      {"mrp", {"0", "0", "0"}},
  };
  for (const Case& c : cases) {
    INFO(c.rep);
    std::vector<std::string> args = {"--from", c.rep, "--to", "matrix"};
    args.insert(args.end(), c.values.begin(), c.values.end());
    CHECK(convert(args).status == 0);
    args.push_back("0");
    const Run more = convert(args);
    CHECK(more.status == 1);
    CHECK(error_message(more) ==
          fmt::format("<args>:1: expected {} numbers for {}, got {} (values on the command line "
                      "are exactly one rotation)",
                      c.values.size(), c.rep, c.values.size() + 1));
    CHECK(more.out.empty());
  }
  // A word before the numbers is not a pass-through field.
  CHECK(error_message(convert({"--to", "rotvec", "kf_0001", "1", "0", "0", "0"})) ==
        "<args>:1: expected 4 numbers for quat, got 5 (values on the command line are exactly "
        "one rotation)");
}
