#pragma once
/// What every subcommand shares, without CLI11: the values of the input, output and
/// representation options, the usage-error type, and the run context (where output and
/// diagnostics go). The functions that register the options on CLI11 are in cli/options.hpp.
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "cli/diagnostics.hpp"
#include "core/representation.hpp"
#include "io/line_reader.hpp"
#include "io/writer.hpp"

namespace rotkit::cli {

/// A command line that cannot be carried out as written: exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CommonOptions {
  std::string from = "quat";
  std::string to = "quat";
  bool degrees = false;
  std::string input = "-";
  std::string input_format = "auto";
  int header_lines = -1;
  std::string columns;
  std::string format;      ///< empty: the input's format
  bool no_header = false;  ///< --no-header: no header lines in the output
  int precision = -1;
  bool line_buffered = false;
  bool quiet = false;
  bool strict = false;
  bool skip_invalid = false;
  int threads = 0;  ///< 0: one per core
  /// --keep: of the input's fields besides the rotation's, those written (indices, ranges, names
  /// or "none"); empty: all pass through. convert, compose, inverse, apply (add_keep_option).
  std::string keep;
};

/// Throws UsageError "<command>: give either <what> or -i/--input, not both" when -i names an
/// input although `what` (rotations or values on the command line) replaces the input.
void reject_input_with_arguments(const CommonOptions& o, const std::string& command,
                                 const std::string& what);

/// Throws UsageError unless `files` holds two inputs, at most one of them - (stdin): "<command>:
/// expected two inputs, REF and EST; got 3", "...: only one of REF and EST can be - (stdin)".
/// `names` is how the command's help names them ("REF and EST").
void check_two_inputs(const std::vector<std::string>& files, const std::string& command,
                      const std::string& names);
/// check_two_inputs' message for a wrong count: "<command>: expected two inputs, <names>; got
/// <got>" (got "none", "1", "3"); also said for CLI11's own count errors (explain_usage_error).
std::string two_inputs_message(const std::string& command, const std::string& names,
                               std::string_view got);

/// Parses a representation given to `option`, applying --degrees unless the text says :deg or
/// :rad. Throws UsageError with a "did you mean" suggestion.
Representation resolve_representation(const std::string& text, bool degrees,
                                      const std::string& option);

/// resolve_representation for a representation written (--to): also rejects one that is read
/// only, an Euler sequence of one or two axes. Throws UsageError.
Representation resolve_output_representation(const std::string& text, bool degrees,
                                             const std::string& option = "--to");

/// The output of a subcommand whose --to defaults to its input's representation (inverse,
/// compose), so that a pose in gives a pose out: `from` (--from), or a pose in `from`'s
/// quaternion order when `from` has no translation but a rotation given on the command line (a
/// pose= or transform= literal, --left, --right) has one.
Representation default_output(const Representation& from, bool literal_translation);

/// --from and --to of such a subcommand: `to` is --to when given (`to_given`), else --from's, or
/// quat when --from is read only (euler:z; default_output may still make either a pose). Applies
/// --quiet and the output options (configure_output). Throws UsageError.
struct Context;
struct InOut {
  Representation from, to;
  bool to_given = false;
};
InOut resolve_in_out(const CommonOptions& o, bool to_given, Context& ctx);

/// The help text of such a --to.
inline constexpr const char* kToDefaultsToInput =
    "Representation of the output (default: --from's; pose when a ROT has a translation "
    "--from lacks)";

/// Where a run reads and writes. Tests give string sources and a string sink.
struct Context {
  io::OutputSink& out;
  Diagnostics& diag;
  /// Opens an input by path ("-" is stdin).
  std::function<std::unique_ptr<io::ByteSource>(const std::string&)> open = io::open_input;
  /// The name used in messages for an input path.
  static std::string display_name(const std::string& path) {
    return path == "-" ? "<stdin>" : path;
  }
};

/// Sets up stdout for a run: line-buffered with --line-buffered or when it already is (a
/// terminal); otherwise, with more than one thread (--threads, default one per core), numbers are
/// formatted and written by a second thread (io::OutputSink::set_async), same bytes.
void configure_output(const CommonOptions& o, Context& ctx);

/// --format and --precision of `o`: the output options of --format, or CSV without it. Throws
/// UsageError for an unknown --format.
io::OutputOptions output_format_option(const CommonOptions& o);

/// What a decode check says about a row or value: describe(d, rep), or for a warning that
/// --strict turns into an error, the problem without the correction that was not made:
/// "quaternion norm 2 is not 1 (--strict)".
std::string describe_check(const DecodeResult& d, const Representation& rep, bool strict);

/// The help text shared by every subcommand that reads representations.
extern const char* const kRepresentationHelp;

}  // namespace rotkit::cli
