#pragma once
/// Reading single fields of a record and choosing the output format, for the subcommands that
/// drive io::RecordReader and io::RecordWriter themselves instead of the row engine (integrate,
/// diff): the same rules as the engine (quoted CSV numbers, 1-based or JSON-key field labels,
/// output in the input's format and delimiter unless --format says otherwise).
#include <string>
#include <string_view>

#include "cli/common.hpp"
#include "io/record_reader.hpp"
#include "io/writer.hpp"

namespace rotkit::cli {

/// The --input-format of `o` (auto when o.input_format is "auto"). Throws UsageError.
io::InputFormat input_format_option(const CommonOptions& o);

/// --format and --precision of `o`; without --format the input's format and delimiter (CSV
/// stays CSV with its ';' or ','). Throws UsageError for an unknown --format.
io::OutputOptions output_options_like(const CommonOptions& o, const io::RecordReader& reader);

/// A field's text without the double quotes of a quoted CSV field or a JSON string.
std::string_view unquote(std::string_view text);

/// How messages name field `col` (0-based): its 1-based index, or its key for JSON objects.
std::string field_label(const io::RecordReader& reader, size_t col);

/// Fields of `rec` up to the last non-empty one (a trailing delimiter leaves an empty field).
size_t effective_field_count(const io::Record& rec);

}  // namespace rotkit::cli
