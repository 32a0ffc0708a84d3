#include <catch2/catch.hpp>

#include "cli/commands.hpp"
#include "cli/introspect.hpp"
#include "core/representation.hpp"
#include "io/record_reader.hpp"
#include "io/writer.hpp"

using namespace rotkit;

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
  CLI::App app;
  CLI::App* convert = app.add_subcommand("convert", "Convert");
  auto keep = cli::setup_convert(*convert);
  CLI::App* hidden = app.add_subcommand("__commands", "");
  auto keep2 = cli::setup_commands_dump(*hidden);
  const std::string listing = cli::command_listing(app);
  CHECK(listing.find("command\tconvert\tConvert\n") != std::string::npos);
  CHECK(listing.find("option\tconvert\t-f\t--from\trep\t") != std::string::npos);
  CHECK(listing.find("option\tconvert\t-i\t--input\tfile\t") != std::string::npos);
  CHECK(listing.find("option\tconvert\t-\t--strict\tflag\t") != std::string::npos);
  CHECK(listing.find("positional\tconvert\tvalues\t") != std::string::npos);
  CHECK(listing.find("__commands") == std::string::npos);
  CHECK(listing.find("values\trep\tquat quat:xyzw") != std::string::npos);
}

TEST_CASE("introspect: suggestions for mistyped names", "[introspect]") {
  const std::vector<std::string> names = {"convert", "compose", "show", "random"};
  CHECK(cli::did_you_mean("conver", names) == " (did you mean convert?)");
  CHECK(cli::did_you_mean("shwo", names) == " (did you mean show?)");
  CHECK(cli::did_you_mean("rand", names) == " (did you mean random?)");
  CHECK(cli::did_you_mean("xyzzy", names).empty());

  CLI::App app{"", "rotkit"};
  app.require_subcommand(0, 1);
  auto keep = cli::setup_convert(*app.add_subcommand("convert", "Convert"));
  const auto explain = [&](std::vector<const char*> argv) {
    try {
      app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
      return cli::explain_usage_error(app, e, static_cast<int>(argv.size()), argv.data());
    }
    return std::string("parsed");
  };
  CHECK(explain({"rotkit", "conver", "1,0,0,0"}) ==
        "unknown subcommand 'conver' (did you mean convert?)");
  app.clear();
  CHECK(explain({"rotkit", "convert", "--form", "quat"}) ==
        "convert: unknown option '--form' (did you mean --from?)");
  app.clear();
  CHECK(explain({"rotkit", "--to", "quat", "convert"})
            .starts_with("option '--to' belongs to a subcommand"));
}
