// cli/text: trim_chars and trim_blanks, the trimming every parser of the command-line layer uses.
#include <catch2/catch.hpp>

#include "cli/text.hpp"

using rotkit::cli::trim_blanks;
using rotkit::cli::trim_chars;

TEST_CASE("trim_blanks removes spaces and tabs at both ends only", "[text]") {
  CHECK(trim_blanks("") == "");
  CHECK(trim_blanks(" \t ") == "");
  CHECK(trim_blanks("\t qw \t") == "qw");
  CHECK(trim_blanks("q w") == "q w");
  CHECK(trim_blanks(" p_RS_R_x [m]\r") == "p_RS_R_x [m]\r");  // CR is not a blank here
}

TEST_CASE("trim_chars: its own sets at the start and at the end", "[text]") {
  CHECK(trim_chars("# # t [s] ", "# \t", " \t") == "t [s]");
  CHECK(trim_chars("#t#", "#", " ") == "t#");
  CHECK(trim_chars(" 1.5 \r \t", " \t", " \t\r") == "1.5");
  CHECK(trim_chars("\r1.5", " \t", " \t\r") == "\r1.5");
  CHECK(trim_chars("xxx", "x", "") == "");
}
