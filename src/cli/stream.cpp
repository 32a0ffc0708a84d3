#include "cli/stream.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>

#include "cli/columns.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"
#include "io/record_reader.hpp"

namespace rotkit::cli {

namespace {

io::OutputOptions output_options(const CommonOptions& o, const io::RecordReader& reader,
                                 bool from_arguments) {
  io::OutputOptions out;
  out.precision = o.precision;
  if (!o.format.empty()) {
    if (!io::parse_output_format(o.format, out.format))
      throw UsageError(
          fmt::format("--format: unknown format '{}' (csv, tsv, ssv, json, jsonl, "
                      "text)",
                      o.format));
    return out;
  }
  if (from_arguments) return out;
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

std::string_view unquote(std::string_view s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
  return s;
}

// The per-stream state: layout decided on the first data row.
class Engine {
 public:
  Engine(const CommonOptions& o, Representation from, const Representation& to,
         io::RecordReader& reader, io::RecordWriter& writer, Context& ctx, const PoseFn& fn)
      : o_(o), from_(from), to_(to), reader_(reader), writer_(writer), ctx_(ctx), fn_(fn) {}

  void setup(const io::Record& rec, const std::vector<io::Record>& held_headers,
             const std::vector<std::string>& held_text) {
    field_count_ = rec.fields.size();
    size_t effective = field_count_;
    while (effective > 0 && rec.fields[effective - 1].empty())
      --effective;
    std::vector<int> counts;
    if (from_.kind == RepKind::transform && from_.transform_rows == TransformRows::automatic)
      counts = {16, 12};
    else
      counts = {number_count(from_)};
    const auto& names = reader_.field_names();
    try {
      cols_ = resolve_columns(o_.columns, names, o_.columns.empty() ? effective : field_count_,
                              counts, "--columns");
    } catch (const ColumnError& e) {
      throw UsageError(e.what());
    }
    if (cols_.empty())
      throw io::ParseError(reader_.input_name(), rec.line, "",
                           fmt::format("expected {} numbers for {}, got {}", counts.back(),
                                       to_string(from_), effective));
    if (from_.kind == RepKind::transform && from_.transform_rows == TransformRows::automatic)
      from_.transform_rows = cols_.size() == 12 ? TransformRows::three : TransformRows::four;
    const size_t insert_at = *std::min_element(cols_.begin(), cols_.end());
    std::vector<bool> is_rot(field_count_, false);
    for (size_t c : cols_)
      is_rot[c] = true;
    for (size_t i = 0; i < field_count_; ++i) {
      if (i == insert_at)
        layout_.push_back(-1);
      else if (!is_rot[i])
        layout_.push_back(static_cast<int>(i));
    }
    // Output names: the header's (or JSON keys), with the rotation's replaced.
    const bool names_fit =
        !names.empty() && (names.size() == field_count_ || names.size() == effective);
    if (names_fit) {
      const auto rot_names = field_names(to_);
      for (int k : layout_) {
        if (k < 0)
          out_names_.insert(out_names_.end(), rot_names.begin(), rot_names.end());
        else
          out_names_.push_back(static_cast<size_t>(k) < names.size() ? names[k] : "");
      }
      if (writer_.is_json()) writer_.set_names(out_names_);
    }
    for (size_t i = 0; i < held_headers.size(); ++i) {
      if (held_headers[i].kind == io::Record::Kind::header &&
          held_headers[i].line == reader_.names_line() && names_fit && !reader_.is_json())
        writer_.names_line(reader_.names_prefix(), out_names_);
      else
        writer_.raw_line(held_text[i]);
    }
  }

  std::string field_label(size_t col) const {
    if (reader_.json_objects()) return reader_.field_names()[col];
    return std::to_string(col + 1);
  }

  void row(const io::Record& rec) {
    const std::string& input = reader_.input_name();
    if (rec.fields.size() != field_count_)
      throw io::ParseError(input, rec.line, "",
                           fmt::format("expected {} fields as in line {}, got {}", field_count_,
                                       first_line_, rec.fields.size()));
    std::array<double, 16> in{};
    for (size_t k = 0; k < cols_.size(); ++k) {
      std::string_view text = rec.fields[cols_[k]];
      if (!reader_.is_json()) text = unquote(text);
      if (!io::parse_double(text, in[k]))
        throw io::ParseError(input, rec.line, field_label(cols_[k]),
                             text.empty()
                                 ? std::string("empty field, expected a number")
                                 : fmt::format("'{}' is not a number", io::printable(text)));
    }
    Pose pose;
    const DecodeResult d = decode(from_, std::span<const double>(in.data(), cols_.size()), pose);
    if (d.check != Check::ok) {
      const std::string what = describe(d, from_);
      if (is_error(d.check) || o_.strict)
        throw io::ParseError(input, rec.line, field_label(cols_[0]), what);
      ctx_.diag.warn(fmt::format("{}:{}: {}", input, rec.line, what),
                     fmt::format("{}: {}", input, describe(DecodeResult{d.check, 0}, from_)));
    }
    if (fn_) {
      std::string error;
      if (!fn_(pose, error)) throw io::ParseError(input, rec.line, "", error);
    }
    std::array<double, 16> out;
    const EncodeResult e = encode(to_, pose, out.data());
    if (e.gimbal_lock) {
      if (o_.strict)
        throw io::ParseError(
            input, rec.line, "",
            fmt::format("gimbal lock in {}: the third angle is not determined", to_string(to_)));
      ++gimbal_rows_;
    }
    writer_.begin_row();
    for (int k : layout_) {
      if (k < 0) {
        for (int i = 0; i < e.count; ++i)
          writer_.number_field(out[i]);
      } else {
        writer_.raw_field(rec.fields[k], reader_.is_json());
      }
    }
    writer_.end_row();
  }

  void finish() {
    if (gimbal_rows_ > 0)
      ctx_.diag.note(fmt::format("{}: {} row{} at gimbal lock for {}: third angle set to 0",
                                 reader_.input_name(), gimbal_rows_, gimbal_rows_ == 1 ? "" : "s",
                                 to_string(to_)));
  }

  size_t first_line_ = 0;

 private:
  const CommonOptions& o_;
  Representation from_;
  const Representation& to_;
  io::RecordReader& reader_;
  io::RecordWriter& writer_;
  Context& ctx_;
  const PoseFn& fn_;
  size_t field_count_ = 0;
  std::vector<size_t> cols_;
  std::vector<int> layout_;  // output fields: -1 the rotation, k >= 0 input field k
  std::vector<std::string> out_names_;
  size_t gimbal_rows_ = 0;
};

}  // namespace

StreamInput open_stream_input(const CommonOptions& o, Context& ctx) {
  StreamInput in;
  in.source = ctx.open(o.input);
  in.name = Context::display_name(o.input);
  return in;
}

int run_pose_stream(const CommonOptions& o, const Representation& from, const Representation& to,
                    StreamInput input, Context& ctx, const PoseFn& fn) {
  io::InputFormat format = io::InputFormat::automatic;
  if (input.from_arguments)
    format = io::InputFormat::csv;
  else if (!io::parse_input_format(o.input_format, format))
    throw UsageError(
        fmt::format("--input-format: unknown format '{}' (auto, csv, semicolon, "
                    "tsv, ssv, json, jsonl)",
                    o.input_format));
  io::RecordReader reader(std::move(input.source), input.name, format,
                          input.from_arguments ? 0 : o.header_lines);
  std::unique_ptr<io::RecordWriter> writer;
  std::unique_ptr<Engine> engine;
  std::vector<io::Record> held;
  std::vector<std::string> held_text;
  int status = 0;
  io::Record rec;
  const auto make_writer = [&] {
    if (!writer)
      writer = std::make_unique<io::RecordWriter>(ctx.out,
                                                  output_options(o, reader, input.from_arguments));
  };
  while (true) {
    try {
      if (!reader.next(rec)) break;
      if (!engine && rec.kind != io::Record::Kind::data) {
        held.push_back(io::Record{rec.kind, rec.line, {}, {}});
        held_text.emplace_back(rec.text);
        continue;
      }
      make_writer();
      if (rec.kind != io::Record::Kind::data) {
        writer->raw_line(rec.text);
        continue;
      }
      if (!engine) {
        auto e = std::make_unique<Engine>(o, from, to, reader, *writer, ctx, fn);
        e->first_line_ = rec.line;
        e->setup(rec, held, held_text);
        engine = std::move(e);
      }
      engine->row(rec);
    } catch (const io::ParseError& e) {
      if (!o.skip_invalid) {
        if (engine) engine->finish();
        if (writer) writer->finish();
        throw;
      }
      // The reader stops by itself after an error it cannot read past (a truncated document).
      ctx.diag.error(e.located());
      status = 1;
    }
  }
  make_writer();
  if (!engine)
    for (const auto& t : held_text)
      writer->raw_line(t);
  if (engine) engine->finish();
  writer->finish();
  return status;
}

}  // namespace rotkit::cli
