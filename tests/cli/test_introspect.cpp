#include <fmt/format.h>
#include <catch2/catch.hpp>

#include "cli/introspect.hpp"
#include "core/representation.hpp"
#include "io/record_reader.hpp"
#include "io/writer.hpp"
#include "support/run_rotkit.hpp"

using namespace rotkit;
using rotkit::testing::error_message;
using rotkit::testing::Run;
using rotkit::testing::run_rotkit;

TEST_CASE("introspect: the format and modifier names are the ones the parsers accept",
          "[introspect]") {
  for (const auto& f : cli::output_format_names()) {
    io::OutputFormat out;
    CHECK(io::parse_output_format(f, out));
  }
  for (const auto& f : cli::input_format_names()) {
    io::InputFormat in;
    CHECK(io::parse_input_format(f, in));
  }
  for (const auto& m : cli::universal_modifiers())
    for (const char* name : {"quat", "matrix", "rotvec", "euler:ZYX", "mrp"})
      CHECK(parse_representation(fmt::format("{}:{}", name, m)).rep);
}

TEST_CASE("introspect: value kinds come from type names, validators and names", "[introspect]") {
  CLI::App app;
  std::string s;
  bool b;
  int n;
  const auto kind = [&](CLI::Option* o) { return cli::value_kind(*o); };
  CHECK(kind(app.add_option("--to", s)->type_name("REP")) == "rep");
  CHECK(kind(app.add_option("--input", s)->type_name("FILE")) == "file");
  CHECK(kind(app.add_option("ROT", s)->type_name("ROT")) == "literal");
  CHECK(kind(app.add_option("--method", s)->check(CLI::IsMember({"slerp", "squad"}))) ==
        "choice:slerp,squad");
  CHECK(kind(app.add_option("--format", s)->type_name("FMT")) ==
        "choice:csv,tsv,ssv,json,jsonl,text");
  CHECK(kind(app.add_option("--precision", n)->check(CLI::Range(0, 17))) == "any");
  CHECK(kind(app.add_flag("--strict", b)) == "flag");
}

TEST_CASE("introspect: the listing walks every subcommand and option", "[introspect]") {
  const Run r = run_rotkit({"__commands"});
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  const std::string& listing = r.out;
  CHECK(listing.find("command\tconvert\tConvert rotations between representations\n") !=
        std::string::npos);
  CHECK(listing.find("option\tconvert\t-f\t--from\trep\t") != std::string::npos);
  CHECK(listing.find("option\tconvert\t-i\t--input\tfile\t") != std::string::npos);
  CHECK(listing.find("option\tconvert\t-\t--strict\tflag\t") != std::string::npos);
  CHECK(listing.find("positional\tconvert\tvalues\t") != std::string::npos);
  CHECK(listing.find("__commands") == std::string::npos);
  CHECK(listing.find("values\trep\tquat quat:xyzw") != std::string::npos);
}

TEST_CASE("introspect: two inputs named by their positional's description", "[introspect]") {
  const auto ref_est = cli::two_input_names("REF and EST: two files, or one file and - (stdin)");
  REQUIRE(ref_est);
  CHECK(ref_est->first == "REF");
  CHECK(ref_est->second == "EST");
  CHECK(cli::two_input_names("A and B: two files")->second == "B");
  for (const char* other : {"Inputs, each its own lines (- is stdin; none: -i, default stdin)",
                            "REF and EST", "ref and est: files", "REF and: x", "How many rotations",
                            "The rotation: REP=NUMBERS (e.g. euler:ZYX:deg=90,0,0)"}) {
    INFO(other);
    CHECK_FALSE(cli::two_input_names(other));
  }
}

TEST_CASE("introspect: suggestions for mistyped names", "[introspect]") {
  const std::vector<std::string> names = {"convert", "compose", "show", "random"};
  CHECK(cli::did_you_mean("conver", names) == " (did you mean convert?)");
  CHECK(cli::did_you_mean("shwo", names) == " (did you mean show?)");
  CHECK(cli::did_you_mean("rand", names) == " (did you mean random?)");
  CHECK(cli::did_you_mean("xyzzy", names).empty());

  // Through the real command line: exit status 2, the explained message, then CLI11's hint.
  // The hint names the subcommand being parsed, if any.
  const auto explain = [](const std::vector<std::string>& args, std::string_view help = "") {
    const Run r = run_rotkit(args);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.ends_with(fmt::format("\nRun 'rotkit {}--help' for usage.\n", help)));
    return error_message(r);
  };
  CHECK(explain({"conver", "1,0,0,0"}) == "unknown subcommand 'conver' (did you mean convert?)");
  CHECK(explain({"convert", "--form", "quat"}, "convert ") ==
        "convert: unknown option '--form' (did you mean --from?)");
  CHECK(explain({"--to", "quat", "convert"}, "convert ")
            .starts_with("option '--to' belongs to a subcommand"));
  // An unknown option given a value is named, not the positional too many its value makes.
  CHECK(explain({"rpe", "a", "b", "--metric", "x"}, "rpe ") == "rpe: unknown option '--metric'");
  // A wrong count of two inputs in the subcommand's words, not CLI11's "files: At Most 2".
  CHECK(explain({"rpe", "a", "b", "c"}, "rpe ") == "rpe: expected two inputs, REF and EST; got 3");
  CHECK(explain({"ape"}, "ape ") == "ape: expected two inputs, REF and EST; got none");
  CHECK(explain({"diff", "a"}, "diff ") == "diff: expected two inputs, A and B; got 1");
  CHECK(explain({"align", "a", "b", "c"}, "align ") ==
        "align: expected two inputs, REF and EST; got 3");
  // align's inputs are optional to CLI11 (--vectors reads one): its own check says the same.
  const Run none = run_rotkit({"align"});
  CHECK(none.status == 2);
  CHECK(error_message(none) == "align: expected two inputs, REF and EST; got none");
  CHECK(error_message(run_rotkit({"ape", "-", "-"})) ==
        "ape: only one of REF and EST can be - (stdin)");
  // CLI11's own messages after the subcommand's name.
  CHECK(explain({"random", "5", "3"}, "random ") ==
        "random: The following argument was not expected: 3");
}
