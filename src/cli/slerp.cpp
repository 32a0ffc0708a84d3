// rotkit slerp: interpolation between two rotations at given t, or through keyframes (a time and
// a rotation per row) at query times, with piecewise slerp or SQUAD.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "cli/columns.hpp"
#include "cli/commands.hpp"
#include "cli/fields.hpp"
#include "cli/literal.hpp"
#include "cli/stream.hpp"
#include "cli/timestamp.hpp"
#include "core/slerp.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"
#include "io/record_reader.hpp"
#include "io/writer.hpp"

namespace rotkit::cli {

namespace {

struct SlerpOptions {
  CommonOptions common;
  std::vector<std::string> rotations;
  std::vector<std::string> t;
  int steps = 0;
  bool long_path = false;
  std::string keyframes;
  std::string at;
  std::vector<std::string> times;
  double rate_hz = 0.0;
  std::string extrapolate = "none";
  std::string method = "slerp";
  std::string time_column;
  std::string time_unit = "s";
  const CLI::Option* time_unit_option = nullptr;
};

bool time_unit_given(const SlerpOptions& o) {
  return o.time_unit_option && o.time_unit_option->count() > 0;
}

const char* const kSlerpExamples = R"(
Two rotations: q(t) = q0 (q0^-1 q1)^t along the shorter arc (--long-path: the other one), one
row per t: t, then the rotation; t outside [0, 1] extrapolates on the same great circle. Poses
interpolate their translation linearly.
Keyframes (--keyframes FILE): rows of a time (the first field, or --time-column) then a rotation
(--columns, default: the fields after the time), times strictly increasing; each query time gets
the interpolation between its two neighbouring keyframes, written as the query time then the
rotation. A query outside the keyframes' times is an error unless --extrapolate hold. Keyframe
and query times are read exactly (nanosecond timestamps lose no digit) and used relative to the
first keyframe's; --time-unit gives their unit, for --rate in hertz. The output has the
keyframes' format and delimiter (unless --format) and their header, naming --to's fields.

Examples:
  rotkit slerp --steps 3 --to euler:ZYX:deg euler:ZYX:deg=0,0,0 euler:ZYX:deg=90,0,0
      0,0,0,0
      0.5,45,0,0
      1,90,0,0
  rotkit slerp --t 0.25 --to rotvec quat=1,0,0,0 rotvec=0,0,2
      0.25,0,0,0.5
  rotkit slerp --t 0.5 --to pose pose=0,0,0,1,0,0,0 pose=2,4,6,0,0,0,1
      0.5,1,2,3,0.7071067811865476,0,0,0.7071067811865475
  rotkit slerp -k keyframes.csv --from euler:ZYX:deg --to euler:ZYX:deg -p 3 --times 0.5,1.5
      0.500,45.000,0.000,0.000
      1.500,90.000,0.000,45.000
  rotkit slerp -k keyframes.csv --from euler:ZYX:deg --to euler:ZYX:deg --rate 2 --method squad -p 3
  rotkit slerp -k trajectory_tum.txt --from pose:xyzw --to pose:xyzw --at camera_times.txt
  rotkit slerp -k trajectory.csv --from pose --to pose --time-unit ns --rate 20)";

std::string format_time(double t, int precision) {
  fmt::memory_buffer b;
  io::append_number(b, t, precision);
  return fmt::to_string(b);
}

std::vector<double> parse_list(const std::vector<std::string>& items, const std::string& what) {
  std::vector<double> out;
  for (const auto& item : items) {
    std::vector<double> v;
    std::string bad;
    if (!parse_number_list(item, v, bad))
      throw UsageError(fmt::format("{}: '{}' is not a number", what, io::printable(bad)));
    for (double x : v)
      if (!std::isfinite(x)) throw UsageError(fmt::format("{}: {} is not finite", what, x));
    out.insert(out.end(), v.begin(), v.end());
  }
  if (out.empty()) throw UsageError(fmt::format("{}: no values", what));
  return out;
}

/// A --time-unit of keyframe mode: the unit of the keyframe and query times.
double units_per_second_of(const SlerpOptions& o) {
  double ups = 1.0;
  if (!parse_time_unit(o.time_unit, ups))
    throw UsageError(fmt::format("--time-unit: unknown unit '{}' (s, ms, us, ns)", o.time_unit));
  return ups;
}

/// Reads the keyframe file: one keyframe per data row, time then rotation. Times are read
/// exactly (parse_timestamp) and kept as seconds since the first keyframe's time.
class KeyframeReader {
 public:
  KeyframeReader(const SlerpOptions& o, const Representation& from, double units_per_second,
                 Context& ctx)
      : o_(o), from_(from), axis_(units_per_second), ctx_(ctx) {}

  /// The keyframes; bad rows throw io::ParseError, or are reported with --skip-invalid
  /// (status becomes 1).
  std::vector<Keyframe> read(int& status) {
    io::InputFormat format;
    if (!io::parse_input_format(o_.common.input_format, format))
      throw UsageError(fmt::format("--input-format: unknown format '{}'", o_.common.input_format));
    reader_ = std::make_unique<io::RecordReader>(ctx_.open(o_.keyframes),
                                                 Context::display_name(o_.keyframes), format,
                                                 o_.common.header_lines);
    io::RecordReader& reader = *reader_;
    std::vector<Keyframe> keyframes;
    io::Record rec;
    while (true) {
      try {
        if (!reader.next(rec)) break;
        if (rec.kind != io::Record::Kind::data) continue;
        if (field_count_ == 0) setup(reader, rec);
        Keyframe k;
        Timestamp stamp;
        std::string_view time_text;
        row(reader, rec, keyframes.empty(), k, stamp, time_text);
        if (!keyframes.empty() && !(k.time_s > keyframes.back().time_s))
          throw io::ParseError(
              reader.input_name(), rec.line, label(reader, time_col_),
              fmt::format("time {} is not after the previous keyframe's time {} "
                          "(line {}): keyframe times must be strictly increasing",
                          io::printable(time_text), io::printable(last_text_), last_line_));
        keyframes.push_back(k);
        last_ = stamp;
        last_text_.assign(time_text);
        last_line_ = rec.line;
      } catch (const io::ParseError& e) {
        if (!o_.common.skip_invalid || field_count_ == 0) throw;
        ctx_.diag.error(e.located());
        status = 1;
      }
    }
    if (keyframes.empty())
      throw io::ParseError(reader.input_name(), 0, "", "no keyframes in the input");
    return keyframes;
  }

  const io::RecordReader& reader() const { return *reader_; }
  /// The keyframes' time axis: seconds since the first keyframe's time, its origin.
  const TimeAxis& axis() const { return axis_; }
  const Timestamp& origin() const { return axis_.origin(); }
  const Timestamp& last() const { return last_; }
  /// The output's field names (the time field's name, then `to`'s), empty when the keyframes
  /// have no header that names their fields.
  std::vector<std::string> output_names(const Representation& to) const {
    std::vector<std::string> names;
    if (!names_fit_) return names;
    names.push_back(reader_->field_names()[time_col_]);
    for (auto& n : field_names(to))
      names.push_back(std::move(n));
    return names;
  }

 private:
  std::string label(const io::RecordReader& reader, size_t col) const {
    if (reader.json_objects()) return reader.field_names()[col];
    return std::to_string(col + 1);
  }

  void setup(const io::RecordReader& reader, const io::Record& rec) {
    const auto& names = reader.field_names();
    size_t effective = rec.fields.size();
    while (effective > 0 && rec.fields[effective - 1].empty())
      --effective;
    std::vector<int> counts;
    if (from_.kind == RepKind::transform && from_.transform_rows == TransformRows::automatic)
      counts = {16, 12};
    else
      counts = {number_count(from_)};
    try {
      time_col_ = o_.time_column.empty()
                      ? 0
                      : resolve_field(o_.time_column, names, rec.fields.size(), "--time-column");
      if (!o_.common.columns.empty()) {
        cols_ = resolve_columns(o_.common.columns, names, rec.fields.size(), counts, "--columns");
      }
    } catch (const ColumnError& e) {
      throw UsageError(e.what());
    }
    if (o_.common.columns.empty()) {
      const size_t after = effective > time_col_ + 1 ? effective - time_col_ - 1 : 0;
      if (std::find(counts.begin(), counts.end(), static_cast<int>(after)) == counts.end())
        throw io::ParseError(reader.input_name(), rec.line, "",
                             fmt::format("expected a time and {} numbers for {}, got {} fields",
                                         counts.back(), to_string(from_), effective));
      for (size_t i = time_col_ + 1; i < effective; ++i)
        cols_.push_back(i);
    }
    for (size_t c : cols_)
      if (c == time_col_)
        throw UsageError(fmt::format("--columns: field {} is the time (--time-column)", c + 1));
    if (from_.kind == RepKind::transform && from_.transform_rows == TransformRows::automatic)
      from_.transform_rows = cols_.size() == 12 ? TransformRows::three : TransformRows::four;
    field_count_ = rec.fields.size();
    first_line_ = rec.line;
    names_fit_ = !names.empty() && (names.size() == field_count_ || names.size() == effective);
  }

  /// One keyframe; `first`: the first one, whose time becomes the origin.
  void row(const io::RecordReader& reader, const io::Record& rec, bool first, Keyframe& k,
           Timestamp& stamp, std::string_view& time_text) {
    const std::string& input = reader.input_name();
    if (rec.fields.size() != field_count_)
      throw io::ParseError(input, rec.line, "",
                           fmt::format("expected {} fields as in line {}, got {}", field_count_,
                                       first_line_, rec.fields.size()));
    // Finite numbers, or an error naming the field (the core would only see a NaN).
    field_number(reader, rec, time_col_);
    time_text = unquote(rec.fields[time_col_]);
    if (!parse_timestamp(time_text, stamp))
      throw io::ParseError(input, rec.line, label(reader, time_col_), timestamp_error(time_text));
    if (first) {
      axis_.set_origin(stamp);
      first_text_.assign(time_text);
      if (o_.rate_hz > 0.0 && !time_unit_given(o_) && looks_like_finer_unit(stamp))
        ctx_.diag.note(finer_unit_note(input, rec.line, io::printable(time_text)));
    }
    const std::optional<double> time_s = axis_.relative(stamp);
    if (!time_s)
      throw io::ParseError(input, rec.line, label(reader, time_col_),
                           fmt::format("time {} is too far from the first keyframe's time {}",
                                       io::printable(time_text), io::printable(first_text_)));
    k.time_s = *time_s;
    std::array<double, 16> values{};
    for (size_t i = 0; i < cols_.size(); ++i)
      values[i] = field_number(reader, rec, cols_[i]);
    const DecodeResult d =
        decode(from_, std::span<const double>(values.data(), cols_.size()), k.pose);
    if (d.check != Check::ok) {
      const std::string what = describe_check(d, from_, o_.common.strict);
      if (is_error(d.check) || o_.common.strict)
        throw io::ParseError(input, rec.line, label(reader, cols_[0]), what);
      ctx_.diag.warn(fmt::format("{}:{}: {}", input, rec.line, what),
                     fmt::format("{}: {}", input, describe(DecodeResult{d.check, 0}, from_)));
    }
  }

  const SlerpOptions& o_;
  Representation from_;
  TimeAxis axis_;
  Context& ctx_;
  std::unique_ptr<io::RecordReader> reader_;
  size_t field_count_ = 0;
  size_t first_line_ = 0;
  size_t last_line_ = 0;
  size_t time_col_ = 0;
  bool names_fit_ = false;
  std::vector<size_t> cols_;
  Timestamp last_;
  std::string first_text_, last_text_;
};

/// The query times of --times, read exactly: "0.5,1.5" (also space-separated).
std::vector<Timestamp> parse_times(const std::vector<std::string>& items) {
  std::vector<Timestamp> out;
  for (const auto& item : items) {
    size_t i = 0;
    while (i <= item.size()) {
      size_t j = item.find_first_of(", \t", i);
      if (j == std::string::npos) j = item.size();
      const std::string_view token(item.data() + i, j - i);
      i = j + 1;
      if (token.empty()) continue;
      double x;
      if (!io::parse_double(token, x))
        throw UsageError(fmt::format("--times: '{}' is not a number", io::printable(token)));
      if (!std::isfinite(x)) throw UsageError(fmt::format("--times: {} is not finite", x));
      Timestamp t;
      if (!parse_timestamp(token, t))
        throw UsageError(fmt::format("--times: {}", timestamp_error(token)));
      out.push_back(t);
    }
  }
  if (out.empty()) throw UsageError("--times: no values");
  return out;
}

/// The query times of keyframe mode, one at a time, as seconds since the first keyframe's time,
/// with the text to print for each: --at's field as written; --times and --rate in the keyframes'
/// unit, every digit kept (whole nanoseconds with --time-unit ns).
class QuerySource {
 public:
  QuerySource(const SlerpOptions& o, const KeyframeInterpolator& interp,
              const KeyframeReader& keyframes, double units_per_second, Context& ctx)
      : o_(o), interp_(interp), keyframes_(keyframes), units_per_second_(units_per_second) {
    if (!o.at.empty()) {
      reader_ = std::make_unique<io::RecordReader>(ctx.open(o.at), Context::display_name(o.at));
      name_ = reader_->input_name();
    } else if (!o.times.empty()) {
      list_ = parse_times(o.times);
      name_ = "--times";
    } else {
      name_ = "--rate";
      // A --rate that would write more rows than anyone wants is a usage error, not a hang: the
      // likely cause is a time unit (ns read as seconds).
      const double count = std::floor(interp.end_time_s() * o.rate_hz) + 1.0;
      if (count > kMaxRateRows)
        throw UsageError(fmt::format(
            "--rate {} would give {:.0f} query times over the keyframes' {:.6g} {} ({} to {}); "
            "more than 1e9 is refused: give --time-unit if the times are not in {}, or a lower "
            "--rate",
            o.rate_hz, count, interp.end_time_s() * units_per_second,
            time_unit_name(units_per_second), format_timestamp(keyframes.origin()),
            format_timestamp(keyframes.last()), time_unit_name(units_per_second)));
    }
  }

  /// Next query: false at the end. `line` is the input line (0 for --times and --rate); `json`:
  /// `text` is JSON text (a field of a JSON --at file).
  bool next(double& t, std::string& text, bool& json, size_t& line) {
    json = false;
    Timestamp stamp;
    if (reader_) {
      io::Record rec;
      while (reader_->next(rec)) {
        if (rec.kind != io::Record::Kind::data) continue;
        line = rec.line;
        const std::string_view raw =
            rec.fields.empty() ? std::string_view() : std::string_view(rec.fields[0]);
        const std::string_view field = unquote(raw);
        const std::string label = reader_->json_objects() ? reader_->field_names()[0] : "1";
        double x;
        if (!io::parse_double(field, x) || !std::isfinite(x))
          throw io::ParseError(name_, rec.line, label,
                               field.empty() ? std::string("empty field, expected a time")
                                             : fmt::format("time '{}' is not a finite number",
                                                           io::printable(field)));
        if (!parse_timestamp(field, stamp))
          throw io::ParseError(name_, rec.line, label, timestamp_error(field));
        json = reader_->is_json();
        text = json ? std::string(raw) : std::string(field);
        relative(stamp, field, line, t);
        return true;
      }
      return false;
    }
    line = 0;
    if (!list_.empty()) {
      if (index_ >= list_.size()) return false;
      stamp = list_[index_++];
      text = format(stamp);
      relative(stamp, text, 0, t);
      return true;
    }
    // --rate: the k-th time is the first keyframe's plus k / HZ seconds, in the keyframes' unit.
    const bool ns = units_per_second_ == 1e9;
    double offset = static_cast<double>(index_++) * units_per_second_ / o_.rate_hz;
    if (ns) offset = std::round(offset);
    t = offset / units_per_second_;
    if (t > interp_.end_time_s()) return false;
    stamp = add_units(keyframes_.origin(), offset);
    text = format(stamp);
    return true;
  }

  const std::string& name() const { return name_; }

 private:
  static constexpr double kMaxRateRows = 1e9;

  /// A computed time: -p decimals, but whole nanoseconds stay integers.
  std::string format(const Timestamp& t) const {
    if (units_per_second_ == 1e9 && t.frac == 0.0) return format_timestamp(t);
    return format_timestamp(t, o_.common.precision);
  }

  void relative(const Timestamp& stamp, std::string_view text, size_t line, double& t) const {
    const std::optional<double> time_s = keyframes_.axis().relative(stamp);
    if (time_s) {
      t = *time_s;
      return;
    }
    throw io::ParseError(name_, line, "",
                         fmt::format("query time {} is too far from the first keyframe's time {}",
                                     io::printable(text), format_timestamp(keyframes_.origin())));
  }

  const SlerpOptions& o_;
  const KeyframeInterpolator& interp_;
  const KeyframeReader& keyframes_;
  double units_per_second_;
  std::unique_ptr<io::RecordReader> reader_;
  std::vector<Timestamp> list_;
  size_t index_ = 0;
  std::string name_;
};

int run_keyframes(const SlerpOptions& o, const Representation& from, const Representation& to,
                  Context& ctx) {
  const int given = !o.at.empty() + !o.times.empty() + (o.rate_hz > 0.0);
  if (given != 1)
    throw UsageError("slerp --keyframes: give the query times with one of --at, --times, --rate");
  if (!o.t.empty() || o.steps > 0 || o.long_path)
    throw UsageError("slerp: --t, --steps and --long-path are for two rotations, not --keyframes");
  if (o.at == "-" && o.keyframes == "-")
    throw UsageError("slerp: --keyframes and --at cannot both read stdin");
  const double units_per_second = units_per_second_of(o);
  int status = 0;
  KeyframeReader reader(o, from, units_per_second, ctx);
  std::vector<Keyframe> keyframes = reader.read(status);
  const auto interp = KeyframeInterpolator::create(
      std::move(keyframes),
      o.method == "squad" ? InterpolationMethod::squad : InterpolationMethod::slerp,
      o.extrapolate == "hold" ? Extrapolation::hold : Extrapolation::none);
  if (!interp)  // the reader checked times and rotations; kept as a guard
    throw io::ParseError(Context::display_name(o.keyframes), 0, "", "invalid keyframes");
  QuerySource queries(o, *interp, reader, units_per_second, ctx);
  // The output: the keyframes' format and delimiter (unless --format), and their header line with
  // the time field's name then --to's names.
  io::RecordWriter writer(ctx.out, output_options_like(o.common, reader.reader()));
  const std::vector<std::string> names = reader.output_names(to);
  if (!names.empty()) {
    if (writer.is_json())
      writer.set_names(names);
    else if (reader.reader().names_line() > 0)
      writer.names_line(reader.reader().names_prefix(), names);
  }
  size_t cursor = 0;
  size_t gimbal_rows = 0;
  std::string text;
  while (true) {
    try {
      double t;
      bool json = false;
      size_t line = 0;
      if (!queries.next(t, text, json, line)) break;
      const std::optional<Pose> pose = interp->at(t, cursor);
      if (!pose)
        throw io::ParseError(queries.name(), line, "",
                             fmt::format("query time {} is outside the keyframes' times [{}, {}] "
                                         "(--extrapolate hold uses the end keyframes)",
                                         io::printable(text), format_timestamp(reader.origin()),
                                         format_timestamp(reader.last())));
      std::array<double, 16> out;
      const EncodeResult e = encode(to, *pose, out.data());
      if (!e.finite) throw io::ParseError(queries.name(), line, "", kOverflow);
      if (e.gimbal_lock) {  // checked before the row is begun: no half row before the error
        if (o.common.strict)
          throw io::ParseError(
              queries.name(), line, "",
              fmt::format("gimbal lock in {}: the third angle is not determined", to_string(to)));
        ++gimbal_rows;
      }
      writer.begin_row();
      writer.raw_field(text, json);
      for (int i = 0; i < e.count; ++i)
        writer.number_field(out[i]);
      writer.end_row();
    } catch (const io::ParseError& e) {
      if (!o.common.skip_invalid) {
        writer.finish();
        throw;
      }
      ctx.diag.error(e.located());
      status = 1;
    }
  }
  writer.finish();
  if (gimbal_rows > 0)
    ctx.diag.note(fmt::format("{}: {} row{} at gimbal lock for {}: third angle set to 0",
                              Context::display_name(o.keyframes), gimbal_rows,
                              gimbal_rows == 1 ? "" : "s", to_string(to)));
  return status;
}

int run_pair(const SlerpOptions& o, const Representation& from, const Representation& to,
             Context& ctx) {
  if (o.rotations.size() != 2)
    throw UsageError(
        fmt::format("slerp: give two rotations (got {}), or --keyframes FILE", o.rotations.size()));
  if (o.t.empty() == (o.steps == 0))
    throw UsageError("slerp: give either --t T[,T...] or --steps N");
  if (!o.at.empty() || !o.times.empty() || o.rate_hz > 0.0 || o.extrapolate != "none" ||
      o.method != "slerp" || !o.time_column.empty() || time_unit_given(o))
    throw UsageError(
        "slerp: --at, --times, --rate, --extrapolate, --method, --time-column and --time-unit are "
        "for --keyframes");
  const Pose a = parse_rotation_literal(o.rotations[0], from, o.common.degrees, "rotation 1",
                                        ctx.diag, o.common.strict)
                     .pose;
  const Pose b = parse_rotation_literal(o.rotations[1], from, o.common.degrees, "rotation 2",
                                        ctx.diag, o.common.strict)
                     .pose;
  std::vector<double> ts;
  if (!o.t.empty()) {
    ts = parse_list(o.t, "--t");
  } else {
    for (int i = 0; i < o.steps; ++i)
      ts.push_back(i == o.steps - 1 ? 1.0 : static_cast<double>(i) / (o.steps - 1));
  }
  size_t i = 0;
  return run_generated(o.common, to, "<args>", ctx, [&](std::string& line) {
    if (i >= ts.size()) return false;
    const double t = ts[i++];
    line = format_time(t, o.common.precision);
    line += ',';
    append_pose_fields(line, interpolate(a, b, t, o.long_path));
    return true;
  });
}

int run(const SlerpOptions& o, Context& ctx) {
  const Representation to = resolve_representation(o.common.to, o.common.degrees, "--to");
  const Representation from = resolve_representation(o.common.from, o.common.degrees, "--from");
  ctx.diag.set_quiet(o.common.quiet);
  configure_output(o.common, ctx);
  if (o.common.input != "-")
    throw UsageError("slerp: -i/--input is not used; give --keyframes FILE");
  if (!o.keyframes.empty()) {
    if (!o.rotations.empty())
      throw UsageError("slerp: give either two rotations or --keyframes FILE, not both");
    return run_keyframes(o, from, to, ctx);
  }
  return run_pair(o, from, to, ctx);
}

}  // namespace

Runner setup_slerp(CLI::App& app) {
  auto o = std::make_shared<SlerpOptions>();
  add_representation_options(app, o->common, "quat", "quat");
  add_input_options(app, o->common);
  add_output_options(app, o->common);
  add_check_options(app, o->common);
  app.add_option("--t", o->t, "Two rotations: the interpolation parameters, e.g. 0,0.25,1")
      ->type_name("T[,T...]")
      ->delimiter(',')
      ->allow_extra_args(false);
  app.add_option("--steps", o->steps,
                 "Two rotations: N evenly spaced t in [0, 1], both ends included")
      ->type_name("N")
      ->check(CLI::Range(2, 1000000000));
  app.add_flag("--long-path", o->long_path,
               "Two rotations: take the longer arc (keep the signs as given) instead of the "
               "shorter one");
  app.add_option("-k,--keyframes", o->keyframes,
                 "Keyframe mode: rows of a time then a rotation (--from), times strictly "
                 "increasing (- is stdin)")
      ->type_name("FILE");
  app.add_option("--at", o->at,
                 "Keyframes: query times from FILE, the first field of each row (it passes "
                 "through to the output as written)")
      ->type_name("FILE");
  app.add_option("--times", o->times, "Keyframes: query times in the keyframes' unit, e.g. 0.5,1.5")
      ->type_name("T[,T...]")
      ->delimiter(',')
      ->allow_extra_args(false);
  app.add_option("--rate", o->rate_hz,
                 "Keyframes: query times from the first keyframe's time every 1/HZ seconds "
                 "(see --time-unit) up to the last one; more than 1e9 is an error")
      ->type_name("HZ")
      ->check(positive_number());
  app.add_option("--extrapolate", o->extrapolate,
                 "Keyframes: a query time outside the keyframes' times is an error (none) or "
                 "gets the nearest end keyframe (hold)")
      ->check(CLI::IsMember({"none", "hold"}))
      ->capture_default_str();
  app.add_option("--method", o->method,
                 "Keyframes: slerp (piecewise, the default) or squad (C1-smooth through the "
                 "keyframes: SQUAD rotations, cubic Hermite translations)")
      ->check(CLI::IsMember({"slerp", "squad"}))
      ->capture_default_str();
  app.add_option("--time-column", o->time_column,
                 "Keyframes: the field holding the time (1-based index or header name; default "
                 "1)")
      ->type_name("FIELD");
  o->time_unit_option =
      app.add_option("--time-unit", o->time_unit,
                     "Keyframes: unit of the keyframe and query times: s, ms, us, ns (EuRoC: ns); "
                     "--rate is in hertz whatever the unit")
          ->capture_default_str()
          ->type_name("UNIT")
          ->check(CLI::IsMember({"s", "ms", "us", "ns"}));
  app.add_option("rotations", o->rotations,
                 "Two rotations q0 q1, each [REP=]NUMBERS or bare numbers read with --from")
      ->type_name("ROT");
  app.footer(std::string(kRepresentationHelp) + "\n" + kSlerpExamples);
  return [o](Context& ctx) { return run(*o, ctx); };
}

}  // namespace rotkit::cli
