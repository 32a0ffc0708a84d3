#pragma once
/// What the app knows about itself, read from the CLI11 tree that the command table builds: the
/// hidden `rotkit __commands` listing (the one source of the shell completions and of the man
/// page check), and "did you mean" suggestions for mistyped subcommands and options.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace rotkit::cli {

/// Output formats (--format) and input formats (--input-format), as the io layer names them.
const std::vector<std::string>& output_format_names();
const std::vector<std::string>& input_format_names();
/// Modifiers that any representation takes (see core/representation.hpp).
const std::vector<std::string>& universal_modifiers();

/// How a shell completes an option's value or a positional argument: "flag" (no value), "rep"
/// (a representation), "literal" (a rotation REP=NUMBERS), "file", "command" (a subcommand),
/// "choice:a,b,c", or "any". Read from the option's type name (REP, ROT, FILE, CMD), its
/// IsMember validator, or its name (--format, --input-format).
std::string value_kind(const CLI::Option& opt);

/// The command tree as tab-separated lines (fields that would be empty are "-"):
///   command<TAB>NAME<TAB>SUMMARY
///   option<TAB>CMD<TAB>SHORT<TAB>LONG<TAB>KIND<TAB>DESCRIPTION   (CMD "-": before any subcommand)
///   positional<TAB>CMD<TAB>NAME<TAB>KIND<TAB>COUNT<TAB>DESCRIPTION   (COUNT "*": any number)
///   values<TAB>rep|modifier|format|input-format<TAB>WORD WORD ...
/// Hidden subcommands (empty group) are left out.
std::string command_listing(const CLI::App& app);

/// " (did you mean X?)" for the candidate closest to `text` within a few edits, else "".
std::string did_you_mean(std::string_view text, const std::vector<std::string>& candidates);

/// The message of a CLI11 parse error: an unknown subcommand or option named with a suggestion
/// ("unknown subcommand 'conver' (did you mean convert?)", "rpe: unknown option '--metric'"),
/// said before the count of positionals its value upsets; unexpected arguments in the order
/// given; CLI11's own message otherwise, after the name of the subcommand `sub` it was parsing
/// (empty: none).
std::string explain_usage_error(const CLI::App& app, const CLI::ParseError& error, int argc,
                                const char* const* argv, const std::string& sub);

/// The names of a subcommand's two inputs, as the description of their positional gives them:
/// "REF and EST: two files, ..." is {"REF", "EST"}; nullopt for any other description.
std::optional<std::pair<std::string, std::string>> two_input_names(std::string_view description);

/// CLI11's help formatter, but a positional of two inputs (two_input_names) is written in the
/// usage line by their names, as the man page writes it: "rotkit ape [OPTIONS] REF EST" (CLI11:
/// "files(2x)"), align's optional pair "[REF EST]" (CLI11: "[files(1x)]").
std::shared_ptr<CLI::Formatter> usage_formatter();

/// The visible subcommand names, in table order.
std::vector<std::string> subcommand_names(const CLI::App& app);

}  // namespace rotkit::cli
