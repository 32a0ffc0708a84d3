#include "cli/stream.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <optional>

#include <fmt/format.h>

#include "cli/columns.hpp"
#include "cli/fields.hpp"
#include "cli/parallel.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"
#include "io/record_reader.hpp"

namespace rotkit::cli {

namespace {

io::OutputOptions output_options(const CommonOptions& o, const io::RecordReader& reader,
                                 bool from_arguments) {
  if (from_arguments && o.format.empty()) {
    io::OutputOptions out;  // values from the command line: CSV
    out.precision = o.precision;
    return out;
  }
  return output_options_like(o, reader);
}

// A warning of the core without its row's detail: the text of the summary of repeats.
const char* repeated_warning(Check c) {
  switch (c) {
    case Check::quat_normalized:
      return "quaternion norm is not 1 (normalized)";
    case Check::matrix_projected:
      return "matrix is not orthonormal (projected to the nearest rotation)";
    case Check::axis_normalized:
      return "axis length is not 1 (normalized)";
    default:
      return "invalid rotation";
  }
}

bool finite(const Pose& pose) {
  return pose.translation.allFinite() && pose.rotation.coeffs().allFinite();
}

// The per-stream state: layout decided on the first data row.
class Engine {
 public:
  Engine(const CommonOptions& o, Representation from, const Representation& to,
         io::RecordReader& reader, io::RecordWriter& writer, Context& ctx, const StreamSpec& spec,
         const RowFn& fn)
      : o_(o),
        from_(from),
        to_(to),
        reader_(reader),
        writer_(writer),
        ctx_(ctx),
        spec_(spec),
        fn_(fn) {}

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
    std::vector<bool> is_extra(field_count_, false);
    if (spec_.extra_count > 0) {
      try {
        if (spec_.extra_columns.empty() && !spec_.read_rotation) {
          extra_cols_ =
              resolve_columns("", names, effective, {spec_.extra_count}, spec_.extra_option);
        } else {
          extra_cols_ = resolve_columns(spec_.extra_columns, names, field_count_,
                                        {spec_.extra_count}, spec_.extra_option);
        }
      } catch (const ColumnError& e) {
        throw UsageError(e.what());
      }
      if (extra_cols_.empty())
        throw io::ParseError(
            reader_.input_name(), rec.line, "",
            fmt::format("expected {} numbers, got {}", spec_.extra_count, effective));
      for (size_t c : extra_cols_)
        is_extra[c] = true;
    }
    if (spec_.read_rotation) {
      try {
        if (o_.columns.empty() && !extra_cols_.empty()) {
          // The last fields that are not extra fields.
          std::vector<size_t> free;
          for (size_t i = 0; i < effective; ++i)
            if (!is_extra[i]) free.push_back(i);
          for (int c : counts) {
            if (static_cast<size_t>(c) <= free.size()) {
              cols_.assign(free.end() - c, free.end());
              break;
            }
          }
        } else {
          cols_ = resolve_columns(o_.columns, names, o_.columns.empty() ? effective : field_count_,
                                  counts, "--columns");
        }
      } catch (const ColumnError& e) {
        throw UsageError(e.what());
      }
      if (cols_.empty())
        throw io::ParseError(reader_.input_name(), rec.line, "",
                             fmt::format("expected {} numbers for {}, got {}", counts.back(),
                                         to_string(from_), effective - extra_cols_.size()));
      for (size_t c : cols_)
        if (is_extra[c])
          throw UsageError(fmt::format("{}: field {} is also a rotation field (--columns)",
                                       spec_.extra_option, field_label(c)));
    }
    if (from_.kind == RepKind::transform && from_.transform_rows == TransformRows::automatic)
      from_.transform_rows = cols_.size() == 12 ? TransformRows::three : TransformRows::four;
    const bool write_rotation = spec_.read_rotation && spec_.write_rotation;
    const size_t insert_at =
        write_rotation ? *std::min_element(cols_.begin(), cols_.end()) : field_count_;
    std::vector<bool> is_rot(field_count_, false);
    if (write_rotation)
      for (size_t c : cols_)
        is_rot[c] = true;
    for (size_t i = 0; i < field_count_; ++i) {
      if (i == insert_at) {
        layout_.push_back(-1);
      } else if (spec_.write_extra && is_extra[i]) {
        const auto j = std::find(extra_cols_.begin(), extra_cols_.end(), i) - extra_cols_.begin();
        layout_.push_back(-2 - static_cast<int>(j));
      } else if (!is_rot[i]) {
        layout_.push_back(static_cast<int>(i));
      }
    }
    // Output names: the header's (or JSON keys), with the rotation's replaced.
    const bool names_fit =
        !names.empty() && (names.size() == field_count_ || names.size() == effective);
    if (names_fit) {
      const auto rot_names = field_names(to_);
      for (int k : layout_) {
        if (k == -1)
          out_names_.insert(out_names_.end(), rot_names.begin(), rot_names.end());
        else if (k < -1)
          out_names_.push_back(extra_cols_[-2 - k] < names.size() ? names[extra_cols_[-2 - k]]
                                                                  : "");
        else
          out_names_.push_back(static_cast<size_t>(k) < names.size() ? names[k] : "");
      }
      if (writer_.is_json() && spec_.write_rows) writer_.set_names(out_names_);
    }
    names_fit_ = names_fit;
    if (!spec_.write_rows) return;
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

  /// One data row, written with `w`; in a worker thread (block set), warnings and gimbal-lock
  /// counts go to the block's result instead of the run's diagnostics.
  void row(const io::Record& rec, io::RecordWriter& w, BlockResult* block = nullptr) {
    const std::string& input = reader_.input_name();
    if (rec.fields.size() != field_count_)
      throw io::ParseError(input, rec.line, "",
                           fmt::format("expected {} fields as in line {}, got {}", field_count_,
                                       first_line_, rec.fields.size()));
    // Not zero-filled (a rep stos per row): only the first cols_.size() / extra_cols_.size()
    // numbers are read, and they are set here.
    std::array<double, 16> in;
    for (size_t k = 0; k < cols_.size(); ++k)
      in[k] = number(rec, cols_[k]);
    std::array<double, 16> extra;
    for (size_t k = 0; k < extra_cols_.size(); ++k)
      extra[k] = number(rec, extra_cols_[k]);
    Pose pose;
    const DecodeResult d =
        spec_.read_rotation ? decode(from_, std::span<const double>(in.data(), cols_.size()), pose)
                            : DecodeResult{};
    if (d.check != Check::ok) {
      const std::string what = describe_check(d, from_, o_.strict);
      if (is_error(d.check) || o_.strict)
        throw io::ParseError(input, rec.line, field_label(cols_[0]), what);
      std::string text = fmt::format("{}:{}: {}", input, rec.line, what);
      std::string group = fmt::format("{}: {}", input, repeated_warning(d.check));
      if (block)
        block->events.push_back({false, std::move(text), std::move(group)});
      else
        ctx_.diag.warn(text, group);
    }
    RowData data;
    data.line = rec.line;
    data.extra = std::span<double>(extra.data(), extra_cols_.size());
    if (fn_) {
      std::string error;
      if (!fn_(pose, data, error))
        throw io::ParseError(
            input, rec.line,
            data.error_extra >= 0 ? field_label(extra_cols_[data.error_extra]) : std::string(),
            error);
    }
    // A product or a rotated vector can overflow (translations near 1e308): an error, not inf.
    bool extra_finite = true;
    for (double x : data.extra)
      extra_finite = extra_finite && std::isfinite(x);
    if (!extra_finite || !finite(pose))
      throw io::ParseError(input, rec.line,
                           !extra_finite && spec_.write_extra ? field_label(extra_cols_[0])
                           : spec_.read_rotation              ? field_label(cols_[0])
                                                              : std::string(),
                           kOverflow);
    if (!data.emit || !spec_.write_rows) return;
    std::array<double, 16> out;
    const EncodeResult e = spec_.read_rotation && spec_.write_rotation
                               ? encode(to_, pose, out.data())
                               : EncodeResult{};
    if (!e.finite)
      throw io::ParseError(input, rec.line, spec_.read_rotation ? field_label(cols_[0]) : "",
                           kOverflow);
    if (e.gimbal_lock) {
      if (o_.strict)
        throw io::ParseError(
            input, rec.line, "",
            fmt::format("gimbal lock in {}: the third angle is not determined", to_string(to_)));
      ++(block ? block->gimbal_rows : gimbal_rows_);
    }
    w.begin_row();
    for (int k : layout_) {
      if (k == -1) {
        for (int i = 0; i < e.count; ++i)
          w.number_field(out[i]);
      } else if (k < -1) {
        w.number_field(extra[-2 - k]);
      } else {
        w.raw_field(rec.fields[k], reader_.is_json());
      }
    }
    w.end_row();
  }

  /// Transforms a block of whole lines after the first data row (block-parallel mode): the same
  /// work as next() + row() on each line, into the block's own output.
  /// Called from several worker threads at once: with a block, row() changes no member.
  void process_block(const std::string& chunk, size_t first_line, BlockResult& r) {
    io::OutputSink sink(&r.out);
    io::RecordWriter w(sink, writer_.options());
    w.set_names(writer_.names());
    io::Record rec;
    size_t line_no = first_line;
    size_t start = 0;
    while (start < chunk.size()) {
      const size_t nl = chunk.find('\n', start);
      std::string_view line(chunk.data() + start, nl - start);
      start = nl + 1;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      try {
        reader_.classify_line(line, line_no, rec);
        if (rec.kind == io::Record::Kind::data)
          row(rec, w, &r);
        else if (spec_.write_rows)
          w.raw_line(rec.text);
      } catch (const io::ParseError& e) {
        if (!o_.skip_invalid) {
          r.error = e;
          break;
        }
        r.events.push_back({true, e.located(), {}});
      }
      ++line_no;
    }
    sink.flush();
  }

  void add_gimbal_rows(size_t n) { gimbal_rows_ += n; }

  /// Writes `pose` as the only row: the rotation fields with their names (StreamSpec::summary).
  void summary_row(const Pose& pose) {
    if (names_fit_) {
      const auto rot_names = field_names(to_);
      if (writer_.is_json())
        writer_.set_names(rot_names);
      else if (reader_.names_line() > 0)
        writer_.names_line(reader_.names_prefix(), rot_names);
    }
    if (!finite(pose)) throw io::ParseError(reader_.input_name(), 0, "", kOverflow);
    std::array<double, 16> out;
    const EncodeResult e = encode(to_, pose, out.data());
    if (!e.finite) throw io::ParseError(reader_.input_name(), 0, "", kOverflow);
    if (e.gimbal_lock) {
      if (o_.strict)
        throw io::ParseError(
            reader_.input_name(), 0, "",
            fmt::format("gimbal lock in {}: the third angle is not determined", to_string(to_)));
      ++gimbal_rows_;
    }
    writer_.begin_row();
    for (int i = 0; i < e.count; ++i)
      writer_.number_field(out[i]);
    writer_.end_row();
  }

  double number(const io::Record& rec, size_t col) const {
    std::string_view text = rec.fields[col];
    if (!reader_.is_json()) text = unquote(text);
    double x;
    if (!io::parse_double(text, x))
      throw io::ParseError(reader_.input_name(), rec.line, field_label(col),
                           text.empty() ? std::string("empty field, expected a number")
                                        : fmt::format("'{}' is not a number", io::printable(text)));
    if (!std::isfinite(x))  // named here, with its field (the core would only see a NaN)
      throw io::ParseError(reader_.input_name(), rec.line, field_label(col),
                           fmt::format("'{}' is not a finite number", io::printable(text)));
    return x;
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
  const StreamSpec& spec_;
  const RowFn& fn_;
  size_t field_count_ = 0;
  std::vector<size_t> cols_;
  std::vector<size_t> extra_cols_;
  // Output fields: -1 the rotation, k >= 0 input field k, -2 - j extra number j.
  std::vector<int> layout_;
  bool names_fit_ = false;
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
                    StreamInput input, Context& ctx, const PoseFn& fn, bool parallel) {
  RowFn row_fn;
  if (fn) row_fn = [&fn](Pose& pose, RowData&, std::string& error) { return fn(pose, error); };
  StreamSpec spec;
  spec.parallel = parallel;
  return run_row_stream(o, from, to, std::move(input), ctx, spec, row_fn);
}

namespace {

// Block-parallel mode after the first data row: text input, rows independent of each other, an
// output format without state across rows, and not line-buffered (which wants each row now).
bool parallel_ok(const CommonOptions& o, const StreamSpec& spec, const RowFn& fn,
                 const io::RecordReader& reader, const io::RecordWriter& writer,
                 const Context& ctx) {
  return resolve_threads(o.threads) > 1 && (spec.parallel || !fn) && spec.write_rows &&
         !spec.summary && !reader.is_json() && writer.options().format != io::OutputFormat::json &&
         !ctx.out.line_buffered();
}

int run_parallel(const CommonOptions& o, io::RecordReader& reader, Engine& engine, Context& ctx) {
  int status = 0;
  std::optional<io::ParseError> stop;
  run_blocks(
      resolve_threads(o.threads),
      [&](std::string& chunk, size_t& first_line) {
        return reader.read_chunk(chunk, 1 << 18, first_line) > 0;
      },
      [&](const std::string& chunk, size_t first_line, BlockResult& r) {
        engine.process_block(chunk, first_line, r);
      },
      [&](BlockResult& r) {
        auto& b = ctx.out.buffer();
        b.append(r.out.data(), r.out.data() + r.out.size());
        ctx.out.row_done();
        for (const auto& ev : r.events) {
          if (ev.is_error) {
            ctx.diag.error(ev.text);
            status = 1;
          } else {
            ctx.diag.warn(ev.text, ev.group);
          }
        }
        engine.add_gimbal_rows(r.gimbal_rows);
        if (r.error) {
          stop = r.error;
          return false;
        }
        return true;
      });
  if (stop) throw *stop;
  return status;
}

}  // namespace

int run_row_stream(const CommonOptions& o, const Representation& from, const Representation& to,
                   StreamInput input, Context& ctx, const StreamSpec& spec, const RowFn& fn) {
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
  bool parallel_decided = false;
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
        if (spec.write_rows) writer->raw_line(rec.text);
        continue;
      }
      if (!engine) {
        auto e = std::make_unique<Engine>(o, from, to, reader, *writer, ctx, spec, fn);
        e->first_line_ = rec.line;
        e->setup(rec, held, held_text);
        engine = std::move(e);
      }
      engine->row(rec, *writer);
      // Decided once, after the first good data row: nothing it depends on changes later.
      if (!parallel_decided) {
        parallel_decided = true;
        if (parallel_ok(o, spec, fn, reader, *writer, ctx)) {
          status = std::max(status, run_parallel(o, reader, *engine, ctx));
          break;
        }
      }
    } catch (const io::ParseError& e) {
      if (!o.skip_invalid) {
        if (engine) engine->finish();
        // A summary (mean) writes nothing before its row: no empty JSON document either.
        if (writer && !spec.summary) writer->finish();
        throw;
      }
      // The reader stops by itself after an error it cannot read past (a truncated document).
      ctx.diag.error(e.located());
      status = 1;
    }
  }
  make_writer();
  if (!engine && spec.write_rows)
    for (const auto& t : held_text)
      writer->raw_line(t);
  if (spec.summary) {
    Pose pose;
    std::string error;
    if (!spec.summary(pose, error)) throw io::ParseError(reader.input_name(), 0, "", error);
    if (!engine) {
      // No data row: the layout of a row of just the rotation.
      engine = std::make_unique<Engine>(o, from, to, reader, *writer, ctx, spec, fn);
    }
    engine->summary_row(pose);
  }
  if (engine) engine->finish();
  writer->finish();
  return status;
}

namespace {

class GeneratedSource : public io::ByteSource {
 public:
  explicit GeneratedSource(std::function<bool(std::string&)> next) : next_(std::move(next)) {}
  size_t read(char* buf, size_t n) override {
    while (pos_ == pending_.size()) {
      if (done_) return 0;
      pending_.clear();
      pos_ = 0;
      std::string line;
      if (!next_(line)) {
        done_ = true;
        return 0;
      }
      pending_ = std::move(line);
      pending_ += '\n';
    }
    const size_t k = std::min(n, pending_.size() - pos_);
    std::copy_n(pending_.data() + pos_, k, buf);
    pos_ += k;
    return k;
  }

 private:
  std::function<bool(std::string&)> next_;
  std::string pending_;
  size_t pos_ = 0;
  bool done_ = false;
};

}  // namespace

std::unique_ptr<io::ByteSource> generated_source(std::function<bool(std::string& line)> next) {
  return std::make_unique<GeneratedSource>(std::move(next));
}

int run_generated(const CommonOptions& o, const Representation& to, std::string name, Context& ctx,
                  std::function<bool(std::string& line)> next, const RowFn& fn) {
  CommonOptions common = o;
  common.columns.clear();
  StreamInput in;
  Representation from;
  if (to.has_translation()) {
    from.kind = RepKind::pose;
    in.source = generated_source(std::move(next));
  } else {
    // Rotations only: drop tx, ty, tz (the 7th to 5th fields from the end), so that nothing
    // passes through in their place.
    from.kind = RepKind::quat;
    in.source = generated_source([next = std::move(next)](std::string& line) {
      if (!next(line)) return false;
      size_t end = line.size();
      for (int k = 0; k < 4; ++k)
        end = line.rfind(',', end - 1);
      size_t begin = end;
      for (int k = 0; k < 3; ++k)
        begin = begin == 0 ? std::string::npos : line.rfind(',', begin - 1);
      begin = begin == std::string::npos ? 0 : begin + 1;
      line.erase(begin, end + 1 - begin);
      return true;
    });
  }
  in.name = std::move(name);
  in.from_arguments = true;
  return run_row_stream(common, from, to, std::move(in), ctx, StreamSpec{}, fn);
}

void append_pose_fields(std::string& line, const Pose& pose) {
  const Vec3& t = pose.translation;
  const Quat& q = pose.rotation;
  fmt::format_to(std::back_inserter(line), "{},{},{},{},{},{},{}", t.x(), t.y(), t.z(), q.w(),
                 q.x(), q.y(), q.z());
}

}  // namespace rotkit::cli
