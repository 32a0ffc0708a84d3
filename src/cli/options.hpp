#pragma once
/// The registration of the options every subcommand shares on its CLI11 subcommand (the values
/// land in CommonOptions, cli/common.hpp), for the files that define a subcommand's options.
#include <string>

#include <CLI/CLI.hpp>

#include "cli/common.hpp"
#include "cli/timestamp.hpp"

namespace rotkit::cli {

/// --from, --to, --degrees.
void add_representation_options(CLI::App& app, CommonOptions& o, const std::string& from_default,
                                const std::string& to_default);
/// -i/--input, --input-format, --header-lines, --columns.
void add_input_options(CLI::App& app, CommonOptions& o);
/// --format, --precision, --no-header, --line-buffered, --threads.
void add_output_options(CLI::App& app, CommonOptions& o);
/// --quiet, --strict, --skip-invalid.
void add_check_options(CLI::App& app, CommonOptions& o);

/// The options of a subcommand that reads and writes rotations (convert, compose, apply, ...):
/// add_representation_options (--from and --to default quat), then input, output and check
/// options, in that order (the order of --help).
void add_stream_options(CLI::App& app, CommonOptions& o);

/// --time-unit-out UNIT (s, ms, us, ns) into `unit`: the unit of the times written, converted
/// exactly in decimal from the input's (--time-unit); without it times are copied byte for byte.
/// `what` ends the help text (the subcommand's times, e.g. "the time of each row").
CLI::Option* add_time_unit_out_option(CLI::App& app, std::string& unit, const std::string& what);

/// integrate's and fuse's options after --columns, in --help's order: -t/--to (an orientation),
/// -d/--degrees, --rate HZ (rows without a time), --time-unit (which excludes --rate) and
/// --time-unit-out. Returns the --time-unit option (to tell whether it was given).
CLI::Option* add_sample_time_options(CLI::App& app, CommonOptions& o, double& rate_hz,
                                     std::string& time_unit, std::string& time_unit_out);

/// The TimeOutput of --time-unit-out `out_unit` (empty: inactive) for times read in units of
/// `in_units_per_second`.
TimeOutput resolve_time_output(const std::string& out_unit, double in_units_per_second);

/// A CLI11 check (named POSITIVE) for a finite number > 0, with a message that says so:
/// CLI::PositiveNumber's "Value 0 not in range 0.000000 to 1797...(309 digits)" does not.
CLI::Validator positive_number();

}  // namespace rotkit::cli
