#pragma once
/// The registration of the options every subcommand shares on its CLI11 subcommand (the values
/// land in CommonOptions, cli/common.hpp), for the files that define a subcommand's options.
#include <string>

#include <CLI/CLI.hpp>

#include "cli/common.hpp"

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

/// A CLI11 check (named POSITIVE) for a finite number > 0, with a message that says so:
/// CLI::PositiveNumber's "Value 0 not in range 0.000000 to 1797...(309 digits)" does not.
CLI::Validator positive_number();

}  // namespace rotkit::cli
