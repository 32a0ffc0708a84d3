#pragma once
/// The registration of the options every subcommand shares on its CLI11 subcommand (the values
/// land in CommonOptions, cli/common.hpp), for the files that define a subcommand's options.
#include <cstddef>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/common.hpp"
#include "cli/timestamp.hpp"
#include "core/gyro_bias.hpp"
#include "core/representation.hpp"
#include "core/types.hpp"

namespace rotkit::cli {

/// --from, --to, --degrees.
void add_representation_options(CLI::App& app, CommonOptions& o, const std::string& from_default,
                                const std::string& to_default);
/// -i/--input, --input-format, --header-lines, --columns.
void add_input_options(CLI::App& app, CommonOptions& o);
/// --format, --precision, --no-header, --line-buffered, --threads.
void add_output_options(CLI::App& app, CommonOptions& o);
/// -p/--precision N (0 to 17 decimals; -1, the default: the shortest text that reads back).
void add_precision_option(CLI::App& app, int& precision);
/// --quiet, --strict, --skip-invalid.
void add_check_options(CLI::App& app, CommonOptions& o);

/// --keep LIST (CommonOptions::keep): the input fields written besides the rotation, for the
/// subcommands that write each row in place (convert, compose, inverse, apply).
void add_keep_option(CLI::App& app, CommonOptions& o);

/// The options of a subcommand that reads and writes rotations (convert, compose, apply, ...):
/// add_representation_options (--from and --to default quat), then input, output and check
/// options, in that order (the order of --help).
void add_stream_options(CLI::App& app, CommonOptions& o);

/// add_stream_options for a subcommand whose --to defaults to --from (inverse, compose; see
/// default_output): returns --to, to tell whether it was given.
const CLI::Option* add_stream_options_to_from(CLI::App& app, CommonOptions& o);

/// --time-unit-out UNIT (s, ms, us, ns) into `unit`: the unit of the times written, converted
/// exactly in decimal from the input's (--time-unit); without it times are copied byte for byte.
/// `what` ends the help text (the subcommand's times, e.g. "the time of each row").
CLI::Option* add_time_unit_out_option(CLI::App& app, std::string& unit, const std::string& what);

/// The options integrate and fuse share: a log of sampled rates in, orientations out.
struct SampleOptions {
  CommonOptions common;  ///< input, --columns, --to, --degrees, output and check options
  double rate_hz = 0.0;  ///< > 0: no time field, sample k is at k / rate_hz
  std::string time_unit = "s";
  std::string time_unit_out;  ///< --time-unit-out; empty: times copied
  const CLI::Option* time_unit_option = nullptr;
  std::string gyro_unit = "rad/s";
  std::string bias;  ///< X,Y,Z or mean:N
  std::string initial;
  int every = 1;
  std::string plot_path;           ///< --plot: the orientation over time (empty: none)
  std::string plot_euler = "ZYX";  ///< --plot-euler: its Euler sequence (degrees unless :rad)
};

/// What the SampleOptions mean, checked before any input is read.
struct SampleSettings {
  Representation to;
  double units_per_second = 1.0;
  bool time_unit_given = false;
  GyroCorrection correction;        ///< --bias X,Y,Z (zero with mean:N) and --gyro-unit
  std::size_t bias_mean_count = 0;  ///< --bias mean:N: N
  std::optional<Quat> q_initial;    ///< --initial
  std::size_t every = 1;
  double rate_hz = 0.0;
  TimeOutput time_out;  ///< --time-unit-out (--rate: from the times in seconds)
};

/// Resolves `o` into `s`, in this order: --quiet (applied to ctx.diag), --to, --time-unit,
/// --gyro-unit, --bias, --initial (a normalized one warns, or fails with --strict), --every,
/// --time-unit-out, --plot's path and --plot-euler, then the output (configure_output). Throws
/// UsageError.
void resolve_sample_settings(const SampleOptions& o, Context& ctx, SampleSettings& s);

/// integrate's and fuse's first options, in --help's order: the input options (--columns
/// described by `columns_help`), -t/--to (an orientation, default quat), -d/--degrees, --rate HZ
/// (rows without a time), --time-unit (which excludes --rate), --time-unit-out, --gyro-unit and
/// --bias.
void add_sample_input_options(CLI::App& app, SampleOptions& o, const std::string& columns_help);
/// The last of integrate's and fuse's options: --plot, --plot-euler, --every, the output
/// options, --quiet, --strict (`strict_help`: what it turns into errors) and --skip-invalid.
void add_sample_output_options(CLI::App& app, SampleOptions& o, const std::string& strict_help);

/// The TimeOutput of --time-unit-out `out_unit` (empty: inactive) for times read in units of
/// `in_units_per_second`.
TimeOutput resolve_time_output(const std::string& out_unit, double in_units_per_second);

/// A CLI11 check (named POSITIVE) for a finite number > 0, with a message that says so:
/// CLI::PositiveNumber's "Value 0 not in range 0.000000 to 1797...(309 digits)" does not.
CLI::Validator positive_number();

}  // namespace rotkit::cli
