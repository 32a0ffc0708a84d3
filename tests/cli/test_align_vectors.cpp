// rotkit align --vectors through the real main path: every case of
// tests/reference/wahba_reference.json (scipy's align_vectors, gen_wahba_reference.py) read as
// rows, the layout (--columns, --weights, header names, JSON), and the messages of bad input.
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/types.hpp"
#include "io/number.hpp"
#include "support/quaternions.hpp"
#include "support/reference.hpp"
#include "support/run_rotkit.hpp"

using rotkit::testing::error_message;
using rotkit::testing::Files;
using rotkit::testing::Run;
using rotkit::testing::run_rotkit;

namespace {

/// The fields of the one data row after the header line of a CSV output.
std::vector<double> output_row(const Run& run) {
  std::istringstream in(run.out);
  std::string header, line, extra;
  REQUIRE(std::getline(in, header));
  REQUIRE(std::getline(in, line));
  CHECK_FALSE(std::getline(in, extra));
  std::vector<double> row;
  std::istringstream fields(line);
  for (std::string f; std::getline(fields, f, ',');) {
    double x = 0.0;
    REQUIRE(rotkit::io::parse_double(f, x));
    row.push_back(x);
  }
  return row;
}

std::string vector_text(const nlohmann::json& v) {
  return fmt::format("{},{},{}", v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
}

}  // namespace

TEST_CASE("align --vectors: every scipy reference case", "[align][reference]") {
  const nlohmann::json& cases = rotkit::testing::reference("wahba_reference.json")["cases"];
  REQUIRE(cases.size() >= 20);
  for (const nlohmann::json& c : cases) {
    INFO(c["name"].get<std::string>());
    const bool weighted = c.contains("weights");
    std::string rows;
    for (size_t i = 0; i < c["a"].size(); ++i) {
      rows += vector_text(c["a"][i]) + "," + vector_text(c["b"][i]);
      if (weighted) rows += fmt::format(",{}", c["weights"][i].get<double>());
      rows += "\n";
    }
    std::vector<std::string> args = {"align", "--vectors"};
    if (weighted) args.push_back("--weights");
    const Run run = run_rotkit(args, {{"-", rows}});
    const bool determined = c["determined"].get<bool>();
    INFO(run.err);
    REQUIRE(run.status == 0);
    CHECK(run.out.substr(0, run.out.find('\n')) == "qw,qx,qy,qz,rssd");
    // A warning exactly for more than one pair that does not determine the rotation.
    CHECK(run.err.empty() == (determined || c["a"].size() == 1));
    const std::vector<double> row = output_row(run);
    REQUIRE(row.size() == 5);
    if (c.contains("quat_wxyz")) {
      const rotkit::Quat q(row[0], row[1], row[2], row[3]);
      CHECK(rotkit::testing::sign_free_distance(q, rotkit::testing::quat_wxyz(c["quat_wxyz"])) <
            1e-12);
    }
    const double rssd = c["rssd"].get<double>();
    CHECK(std::abs(row[4] - rssd) <= 1e-12 * std::max(1.0, rssd));
  }
}

TEST_CASE("align --vectors: the fields of --columns, by index or header name", "[align]") {
  const std::string csv = "#id,bx,by,bz,ax,ay,az,w\nk1,1,0,0,0,1,0,2\nk2,0,0,1,0,0,1,1\n";
  const Run by_name = run_rotkit({"align", "--vectors", "--weights", "--columns",
                                  "ax,ay,az,bx,by,bz,w", "-p", "6", "-i", "pairs.csv"},
                                 {{"pairs.csv", csv}});
  REQUIRE(by_name.status == 0);
  CHECK(by_name.err.empty());
  CHECK(by_name.out == "qw,qx,qy,qz,rssd\n0.707107,0.000000,0.000000,0.707107,0.000000\n");
  const Run by_index =
      run_rotkit({"align", "--vectors", "--columns", "5-7,2-4", "-p", "6", "-i", "pairs.csv"},
                 {{"pairs.csv", csv}});
  REQUIRE(by_index.status == 0);
  CHECK(by_index.out == by_name.out);
  // The default: the first six fields; a seventh is ignored without --weights.
  const Run first = run_rotkit({"align", "--vectors", "-p", "6", "--to", "rotvec"},
                               {{"-", "0 1 0 1 0 0 label\n0 0 1 0 0 1 label\n"}});
  REQUIRE(first.status == 0);
  CHECK(first.out == "rx ry rz rssd\n0.000000 0.000000 1.570796 0.000000\n");
}

TEST_CASE("align --vectors: JSON objects by key through --columns", "[align]") {
  const std::string json = R"([{"a":"x","ax":0,"ay":1,"az":0,"bx":1,"by":0,"bz":0},)"
                           R"({"a":"z","ax":0,"ay":0,"az":1,"bx":0,"by":0,"bz":1}])";
  const Run run = run_rotkit(
      {"align", "--vectors", "--columns", "ax,ay,az,bx,by,bz", "-p", "3", "-i", "p.json"},
      {{"p.json", json}});
  REQUIRE(run.status == 0);
  CHECK(run.out == "[\n{\"qw\":0.707,\"qx\":0.000,\"qy\":0.000,\"qz\":0.707,\"rssd\":0.000}\n]\n");
}

TEST_CASE("align --vectors: bad rows name their line and field", "[align]") {
  const Run zero = run_rotkit({"align", "--vectors"}, {{"-", "1,0,0,1,0,0\n0,0,0,1,0,0\n"}});
  CHECK(zero.status == 1);
  CHECK(error_message(zero) == "<stdin>:2:1: a is the zero vector: it has no direction");
  const Run zero_b = run_rotkit({"align", "--vectors"}, {{"-", "1,0,0,0,0,0\n"}});
  CHECK(zero_b.status == 1);
  CHECK(error_message(zero_b) == "<stdin>:1:4: b is the zero vector: it has no direction");
  const Run weight =
      run_rotkit({"align", "--vectors", "--weights"}, {{"-", "1,0,0,1,0,0,1\n0,1,0,0,1,0,0\n"}});
  CHECK(weight.status == 1);
  CHECK(error_message(weight) == "<stdin>:2:7: weight 0 is not > 0");
  const Run negative = run_rotkit({"align", "--vectors", "--weights"}, {{"-", "1,0,0,1,0,0,-2\n"}});
  CHECK(negative.status == 1);
  CHECK(error_message(negative) == "<stdin>:1:7: weight -2 is not > 0");
  const Run inf = run_rotkit({"align", "--vectors", "--weights"}, {{"-", "1,0,0,1,0,0,inf\n"}});
  CHECK(inf.status == 1);
  CHECK(error_message(inf).rfind("<stdin>:1:7: ", 0) == 0);
  const Run nan = run_rotkit({"align", "--vectors"}, {{"-", "1,0,0,1,nan,0\n"}});
  CHECK(nan.status == 1);
  CHECK(error_message(nan).rfind("<stdin>:1:5: ", 0) == 0);
  const Run short_row = run_rotkit({"align", "--vectors"}, {{"-", "1,0,0,1,0\n"}});
  CHECK(short_row.status == 1);
  CHECK(error_message(short_row) == "<stdin>:1: expected 6 numbers (ax ay az bx by bz), got 5");
  const Run none = run_rotkit({"align", "--vectors"}, {{"-", ""}});
  CHECK(none.status == 1);
  CHECK(error_message(none) == "<stdin>: no vector pairs: the input has no data row");
  CHECK(none.out.empty());
}

TEST_CASE("align --vectors: pairs that do not determine the rotation warn, or fail --strict",
          "[align]") {
  const std::string parallel = "1,2,2,0,0,1\n2,4,4,0,0,2\n";
  const Run warn = run_rotkit({"align", "--vectors"}, {{"-", parallel}});
  CHECK(warn.status == 0);
  CHECK(warn.err.find("rotkit: warning: <stdin>: the 2 vector pairs do not determine the "
                      "rotation (B = sum w a b^T has rank 1") == 0);
  CHECK_FALSE(warn.out.empty());
  const Run quiet = run_rotkit({"align", "--vectors", "-q"}, {{"-", parallel}});
  CHECK(quiet.err.empty());
  CHECK(quiet.out == warn.out);
  const Run strict = run_rotkit({"align", "--vectors", "--strict"}, {{"-", parallel}});
  CHECK(strict.status == 1);
  CHECK(strict.out.empty());
  CHECK(error_message(strict).find("(--strict)") != std::string::npos);
  // One pair is not a warning: its rotation is the smallest one by definition.
  const Run one = run_rotkit({"align", "--vectors", "--strict"}, {{"-", "1,2,2,0,0,1\n"}});
  CHECK(one.status == 0);
  CHECK(one.err.empty());
}

TEST_CASE("align --vectors: options about REF and EST are usage errors", "[align]") {
  const Files files = {{"a.txt", "0 0 0 0 0 0 0 1\n"}, {"-", "1,0,0,1,0,0\n"}};
  CHECK(run_rotkit({"align", "--vectors", "a.txt", "a.txt"}, files).status == 2);
  for (const char* option : {"--scale", "--yaw-only", "--by-index"}) {
    const Run run = run_rotkit({"align", "--vectors", option}, files);
    CHECK(run.status == 2);
    CHECK(error_message(run) ==
          fmt::format("align: --vectors reads vector pairs, not REF and EST: {} does not apply",
                      option));
  }
  CHECK(run_rotkit({"align", "--vectors", "--max-dt", "1"}, files).status == 2);
  CHECK(run_rotkit({"align", "--weights", "a.txt", "a.txt"}, files).status == 2);
  CHECK(run_rotkit({"align", "-i", "a.txt", "a.txt", "a.txt"}, files).status == 2);
  CHECK(run_rotkit({"align", "a.txt"}, files).status == 2);
  CHECK(run_rotkit({"align"}, files).status == 2);
  // --to still works, and the usual output options.
  const Run pose = run_rotkit({"align", "--vectors", "--to", "pose", "--no-header"}, files);
  CHECK(pose.status == 0);
  CHECK(pose.out == "0,0,0,1,0,0,0,0\n");
}
