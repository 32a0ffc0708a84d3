// The real main path in-process (cli::run through support/run_rotkit.hpp): what goes to stdout
// and stderr, and the exit status of each kind of failure (0 ok, 1 bad data or I/O, 2 usage).
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "support/run_rotkit.hpp"

using rotkit::testing::error_message;
using rotkit::testing::Files;
using rotkit::testing::Run;
using rotkit::testing::run_rotkit;
using rotkit::testing::Terminals;

TEST_CASE("app: help and the version go to stdout with status 0", "[app]") {
  const Run top = run_rotkit({});
  CHECK(top.status == 0);
  CHECK(top.err.empty());
  CHECK(top.out.find("rotkit: 3D rotations from the command line") == 0);
  CHECK(top.out.find("Run 'rotkit help CMD' or 'rotkit CMD --help'") != std::string::npos);
  CHECK(run_rotkit({"--help"}).out == top.out);
  const Run sub = run_rotkit({"help", "convert"});
  CHECK(sub.status == 0);
  CHECK(sub.out.starts_with("Convert rotations between representations\n"));
  CHECK(sub.out.find("-f,--from REP") != std::string::npos);
  const Run option = run_rotkit({"convert", "--help"});
  CHECK(option.status == 0);
  CHECK(option.err.empty());
  CHECK(option.out.find("-f,--from REP") != std::string::npos);
  // `help CMD` is `CMD --help`, its usage line named "rotkit CMD" (it said "Usage: convert").
  CHECK(sub.out == option.out);
  CHECK(option.out.find("\nUsage: rotkit convert [OPTIONS] [values...]\n") != std::string::npos);
  // Two inputs are named in the usage line as the man page names them, not "files(2x)".
  CHECK(run_rotkit({"ape", "--help"}).out.find("\nUsage: rotkit ape [OPTIONS] REF EST\n") !=
        std::string::npos);
  CHECK(run_rotkit({"help", "diff"}).out.find("\nUsage: rotkit diff [OPTIONS] A B\n") !=
        std::string::npos);
  CHECK(run_rotkit({"align", "--help"}).out.find("\nUsage: rotkit align [OPTIONS] [REF EST]\n") !=
        std::string::npos);
  // And so in the Positionals section (CLI11: "files FILE x 2 REQUIRED").
  CHECK(run_rotkit({"rpe", "--help"}).out.find("\n  REF EST REQUIRED  ") != std::string::npos);
  CHECK(run_rotkit({"rpe", "--help"}).out.find("files FILE") == std::string::npos);
  const Run version = run_rotkit({"--version"});
  CHECK(version.status == 0);
  // The version the top-level CMakeLists.txt declares (project(rotkit VERSION x.y.z ...)).
  std::ifstream cmake(ROTKIT_SOURCE_DIR "/CMakeLists.txt");
  const std::string text((std::istreambuf_iterator<char>(cmake)), std::istreambuf_iterator<char>());
  std::smatch m;
  REQUIRE(std::regex_search(text, m, std::regex(R"(project\(rotkit VERSION ([0-9.]+))")));
  CHECK(version.out == "rotkit " + m[1].str() + "\n");
}

TEST_CASE("app: usage errors are status 2 with one error line", "[app]") {
  const Run topic = run_rotkit({"help", "conver"});
  CHECK(topic.status == 2);
  CHECK(topic.out.empty());
  CHECK(topic.err == "rotkit: error: help: unknown subcommand 'conver' (did you mean convert?)\n");
  // A command line CLI11 rejects: its message and the hint.
  const Run parse = run_rotkit({"convert", "--precision", "x"});
  CHECK(parse.status == 2);
  CHECK(parse.err.starts_with("rotkit: error: convert: --precision: "));
  CHECK(parse.err.ends_with("\nRun 'rotkit convert --help' for usage.\n"));
  // One the subcommand rejects (UsageError): no hint.
  const Run usage = run_rotkit({"convert", "--to", "quatt", "1,0,0,0"});
  CHECK(usage.status == 2);
  CHECK(usage.err == "rotkit: error: --to: unknown representation 'quatt' (did you mean quat?)\n");
}

TEST_CASE("app: bad data is status 1 after the rows before it and the warnings", "[app]") {
  const Run r = run_rotkit({"convert", "--to", "rotvec"}, {{"-", "2,0,0,0\n1,0,x,0\n1,0,0,0\n"}});
  CHECK(r.status == 1);
  CHECK(r.out == "0,0,0\n");
  CHECK(r.err ==
        "rotkit: warning: <stdin>:1: quaternion norm 2 is not 1 (normalized); far from 1, so "
        "fields 1,2,3,4 are probably not a quaternion: pick its fields with --columns\n"
        "rotkit: error: <stdin>:2:3: 'x' is not a number\n");
  const Run missing = run_rotkit({"convert", "-i", "nope.csv"});
  CHECK(missing.status == 1);
  CHECK(error_message(missing) == "nope.csv: cannot open: No such file or directory");
}

TEST_CASE("app: stdin, named inputs and a terminal stdout", "[app]") {
  CHECK(run_rotkit({"convert", "--to", "rotvec"}, {{"-", "0,1,0,0\n"}}).out ==
        "3.141592653589793,0,0\n");
  CHECK(run_rotkit({"convert", "--to", "rotvec", "-i", "a.csv"}, {{"a.csv", "1,0,0,0\n"}}).out ==
        "0,0,0\n");
  // No stdin given: empty input, no output.
  const Run empty = run_rotkit({"convert"});
  CHECK(empty.status == 0);
  CHECK(empty.out.empty());
  CHECK(run_rotkit({"convert"}, {{"-", "1,0,0,0\n"}}, Terminals{true, false}).out == "1,0,0,0\n");
}

TEST_CASE("app: messages are coloured only on a terminal stderr", "[app]") {
  const char* term = std::getenv("TERM");
  const char* no_colour = std::getenv("NO_COLOR");
  const std::string saved_term = term ? term : "", saved_no_colour = no_colour ? no_colour : "";
  ::setenv("TERM", "xterm", 1);
  ::unsetenv("NO_COLOR");
  const std::vector<std::string> args = {"convert", "quat=2,0,0,0"};
  const Run plain = run_rotkit(args);
  const Run coloured = run_rotkit(args, Files{}, Terminals{false, true});
  ::setenv("NO_COLOR", "1", 1);
  const Run no_colour_set = run_rotkit(args, Files{}, Terminals{false, true});
  if (term)
    ::setenv("TERM", saved_term.c_str(), 1);
  else
    ::unsetenv("TERM");
  if (no_colour)
    ::setenv("NO_COLOR", saved_no_colour.c_str(), 1);
  else
    ::unsetenv("NO_COLOR");
  CHECK(plain.err == "rotkit: warning: <args>:1: quaternion norm 2 is not 1 (normalized)\n");
  CHECK(coloured.err ==
        "rotkit: \033[1;35mwarning:\033[0m <args>:1: quaternion norm 2 is not 1 (normalized)\n");
  CHECK(no_colour_set.err == plain.err);
}
