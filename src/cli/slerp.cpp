// rotkit slerp: interpolation between two rotations at given t, or through keyframes (a time and
// a rotation per row) at query times, with piecewise slerp or SQUAD.
#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "cli/columns.hpp"
#include "cli/commands.hpp"
#include "cli/fields.hpp"
#include "cli/literal.hpp"
#include "cli/stream.hpp"
#include "core/slerp.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"
#include "io/record_reader.hpp"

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
};

const char* const kSlerpExamples = R"(
Two rotations: q(t) = q0 (q0^-1 q1)^t along the shorter arc (--long-path: the other one), one
row per t: t, then the rotation; t outside [0, 1] extrapolates on the same great circle. Poses
interpolate their translation linearly.
Keyframes (--keyframes FILE): rows of a time (the first field, or --time-column) then a rotation
(--columns, default: the fields after the time), times strictly increasing; each query time gets
the interpolation between its two neighbouring keyframes, written as the query time then the
rotation. A query outside the keyframes' times is an error unless --extrapolate hold.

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
  rotkit slerp -k trajectory_tum.txt --from pose:xyzw --to pose:xyzw --at camera_times.txt)";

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

/// Reads the keyframe file: one keyframe per data row, time then rotation.
class KeyframeReader {
 public:
  KeyframeReader(const SlerpOptions& o, const Representation& from, Context& ctx)
      : o_(o), from_(from), ctx_(ctx) {}

  /// The keyframes; bad rows throw io::ParseError, or are reported with --skip-invalid
  /// (status becomes 1).
  std::vector<Keyframe> read(int& status) {
    io::InputFormat format;
    if (!io::parse_input_format(o_.common.input_format, format))
      throw UsageError(fmt::format("--input-format: unknown format '{}'", o_.common.input_format));
    io::RecordReader reader(ctx_.open(o_.keyframes), Context::display_name(o_.keyframes), format,
                            o_.common.header_lines);
    std::vector<Keyframe> keyframes;
    io::Record rec;
    while (true) {
      try {
        if (!reader.next(rec)) break;
        if (rec.kind != io::Record::Kind::data) continue;
        if (field_count_ == 0) setup(reader, rec);
        Keyframe k;
        row(reader, rec, k);
        if (!keyframes.empty() && !(k.time_s > keyframes.back().time_s))
          throw io::ParseError(reader.input_name(), rec.line, label(reader, time_col_),
                               fmt::format("time {} is not after the previous keyframe's time {} "
                                           "(line {}): keyframe times must be strictly increasing",
                                           k.time_s, keyframes.back().time_s, last_line_));
        keyframes.push_back(k);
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

  Representation from() const { return from_; }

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
  }

  void row(const io::RecordReader& reader, const io::Record& rec, Keyframe& k) {
    const std::string& input = reader.input_name();
    if (rec.fields.size() != field_count_)
      throw io::ParseError(input, rec.line, "",
                           fmt::format("expected {} fields as in line {}, got {}", field_count_,
                                       first_line_, rec.fields.size()));
    // Finite numbers, or an error naming the field (the core would only see a NaN).
    k.time_s = field_number(reader, rec, time_col_);
    std::array<double, 16> values{};
    for (size_t i = 0; i < cols_.size(); ++i)
      values[i] = field_number(reader, rec, cols_[i]);
    const DecodeResult d =
        decode(from_, std::span<const double>(values.data(), cols_.size()), k.pose);
    if (d.check != Check::ok) {
      const std::string what = describe(d, from_);
      if (is_error(d.check) || o_.common.strict)
        throw io::ParseError(input, rec.line, label(reader, cols_[0]), what);
      ctx_.diag.warn(fmt::format("{}:{}: {}", input, rec.line, what),
                     fmt::format("{}: {}", input, describe(DecodeResult{d.check, 0}, from_)));
    }
  }

  const SlerpOptions& o_;
  Representation from_;
  Context& ctx_;
  size_t field_count_ = 0;
  size_t first_line_ = 0;
  size_t last_line_ = 0;
  size_t time_col_ = 0;
  std::vector<size_t> cols_;
};

/// The query times of keyframe mode, one at a time, with the text to print for each.
class QuerySource {
 public:
  QuerySource(const SlerpOptions& o, const KeyframeInterpolator& interp, Context& ctx)
      : o_(o), interp_(interp) {
    if (!o.at.empty()) {
      reader_ = std::make_unique<io::RecordReader>(ctx.open(o.at), Context::display_name(o.at));
      name_ = reader_->input_name();
    } else if (!o.times.empty()) {
      list_ = parse_list(o.times, "--times");
      name_ = "--times";
    } else {
      name_ = "--rate";
    }
  }

  /// Next query: false at the end. `line` is the input line (0 for --times and --rate).
  bool next(double& t, std::string& text, size_t& line) {
    if (reader_) {
      io::Record rec;
      while (reader_->next(rec)) {
        if (rec.kind != io::Record::Kind::data) continue;
        line = rec.line;
        std::string_view field = rec.fields.empty() ? std::string_view() : rec.fields[0];
        if (!reader_->is_json()) field = unquote(field);
        if (!io::parse_double(field, t) || !std::isfinite(t))
          throw io::ParseError(
              name_, rec.line, reader_->json_objects() ? reader_->field_names()[0] : "1",
              field.empty()
                  ? std::string("empty field, expected a time")
                  : fmt::format("time '{}' is not a finite number", io::printable(field)));
        text = std::string(field);
        return true;
      }
      return false;
    }
    line = 0;
    if (!list_.empty()) {
      if (index_ >= list_.size()) return false;
      t = list_[index_++];
    } else {
      t = interp_.start_time_s() + static_cast<double>(index_++) / o_.rate_hz;
      if (t > interp_.end_time_s()) return false;
    }
    text = format_time(t, o_.common.precision);
    return true;
  }

  const std::string& name() const { return name_; }

 private:
  const SlerpOptions& o_;
  const KeyframeInterpolator& interp_;
  std::unique_ptr<io::RecordReader> reader_;
  std::vector<double> list_;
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
  int status = 0;
  KeyframeReader reader(o, from, ctx);
  std::vector<Keyframe> keyframes = reader.read(status);
  const auto interp = KeyframeInterpolator::create(
      std::move(keyframes),
      o.method == "squad" ? InterpolationMethod::squad : InterpolationMethod::slerp,
      o.extrapolate == "hold" ? Extrapolation::hold : Extrapolation::none);
  if (!interp)  // the reader checked times and rotations; kept as a guard
    throw io::ParseError(Context::display_name(o.keyframes), 0, "", "invalid keyframes");
  QuerySource queries(o, *interp, ctx);
  size_t cursor = 0;
  // A bad query becomes a placeholder row and its error is raised when the engine reaches that
  // row, so that every row before it is written first.
  size_t generated = 0;
  std::deque<std::pair<size_t, io::ParseError>> errors;
  const auto next = [&](std::string& line) {
    double t;
    std::string text;
    size_t input_line = 0;
    std::optional<Pose> pose;
    try {
      if (!queries.next(t, text, input_line)) return false;
      pose = interp->at(t, cursor);
      if (!pose)
        throw io::ParseError(queries.name(), input_line, "",
                             fmt::format("query time {} is outside the keyframes' times [{}, {}] "
                                         "(--extrapolate hold uses the end keyframes)",
                                         text, interp->start_time_s(), interp->end_time_s()));
    } catch (const io::ParseError& e) {
      errors.emplace_back(generated + 1, e);
      text = "0";
      pose = Pose{};
    }
    ++generated;
    line = text;
    line += ',';
    append_pose_fields(line, *pose);
    return true;
  };
  const RowFn check = [&](Pose&, RowData& row, std::string&) {
    if (!errors.empty() && errors.front().first == row.line) {
      const io::ParseError e = errors.front().second;
      errors.pop_front();
      throw e;
    }
    return true;
  };
  const int s = run_generated(o.common, to, Context::display_name(o.keyframes), ctx, next, check);
  return std::max(status, s);
}

int run_pair(const SlerpOptions& o, const Representation& from, const Representation& to,
             Context& ctx) {
  if (o.rotations.size() != 2)
    throw UsageError(
        fmt::format("slerp: give two rotations (got {}), or --keyframes FILE", o.rotations.size()));
  if (o.t.empty() == (o.steps == 0))
    throw UsageError("slerp: give either --t T[,T...] or --steps N");
  if (!o.at.empty() || !o.times.empty() || o.rate_hz > 0.0 || o.extrapolate != "none" ||
      o.method != "slerp" || !o.time_column.empty())
    throw UsageError(
        "slerp: --at, --times, --rate, --extrapolate, --method and --time-column are for "
        "--keyframes");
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
    const Pose p{slerp(a.rotation, b.rotation, t, o.long_path),
                 (1.0 - t) * a.translation + t * b.translation};
    line = format_time(t, o.common.precision);
    line += ',';
    append_pose_fields(line, p);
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
                 "through to the output)")
      ->type_name("FILE");
  app.add_option("--times", o->times, "Keyframes: query times, e.g. 0.5,1.5")
      ->type_name("T[,T...]")
      ->delimiter(',')
      ->allow_extra_args(false);
  app.add_option("--rate", o->rate_hz,
                 "Keyframes: query times from the first keyframe's time every 1/HZ seconds "
                 "up to the last one")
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
  app.add_option("rotations", o->rotations,
                 "Two rotations q0 q1, each [REP=]NUMBERS or bare numbers read with --from")
      ->type_name("ROT");
  app.footer(std::string(kRepresentationHelp) + "\n" + kSlerpExamples);
  return [o](Context& ctx) { return run(*o, ctx); };
}

}  // namespace rotkit::cli
