#include "cli/fields.hpp"

#include <cmath>

#include <fmt/format.h>

#include "io/errors.hpp"
#include "io/number.hpp"

namespace rotkit::cli {

io::InputFormat input_format_option(const CommonOptions& o) {
  io::InputFormat format = io::InputFormat::automatic;
  if (!io::parse_input_format(o.input_format, format))
    throw UsageError(fmt::format(
        "--input-format: unknown format '{}' (auto, csv, semicolon, tsv, ssv, json, jsonl)",
        o.input_format));
  return format;
}

io::OutputOptions output_options_like(const CommonOptions& o, const io::RecordReader& reader) {
  io::OutputOptions out = output_format_option(o);
  if (!reader.is_json()) out.input_delimiter = reader.delimiter();
  if (!o.format.empty()) return out;
  switch (reader.format()) {
    case io::InputFormat::semicolon:
      out.delimiter = ';';
      break;
    case io::InputFormat::tsv:
      out.format = io::OutputFormat::tsv;
      break;
    case io::InputFormat::whitespace:
      out.format = io::OutputFormat::ssv;
      break;
    case io::InputFormat::json:
      out.format = io::OutputFormat::json;
      break;
    case io::InputFormat::jsonl:
      out.format = io::OutputFormat::jsonl;
      break;
    default:
      break;
  }
  return out;
}

std::string_view unquote(std::string_view text) {
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"')
    return text.substr(1, text.size() - 2);
  return text;
}

std::string field_label(const io::RecordReader& reader, size_t col) {
  if (reader.json_objects() && col < reader.field_names().size()) return reader.field_names()[col];
  return std::to_string(col + 1);
}

size_t effective_field_count(const io::Record& rec) {
  size_t n = rec.fields.size();
  while (n > 0 && rec.fields[n - 1].empty())
    --n;
  return n;
}

}  // namespace rotkit::cli
