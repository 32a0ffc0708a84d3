// rotkit slerp: interpolation between two rotations at given t, or through keyframes (a time and
// a rotation per row) at query times, with piecewise slerp or SQUAD.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/commands.hpp"
#include "cli/literal.hpp"
#include "cli/row_pipeline.hpp"
#include "cli/row_sink.hpp"
#include "cli/row_source.hpp"
#include "cli/text.hpp"
#include "cli/timestamp.hpp"
#include "core/slerp.hpp"
#include "core/timestamp.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"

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
  std::string time_unit_out;  ///< --time-unit-out; empty: times copied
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

/// Reads the keyframe file through a RowSource: one keyframe per data row, the time (the first
/// field, or --time-column) then the rotation (--columns, default the fields after the time).
/// Times are read exactly and kept as seconds since the first keyframe's time.
class KeyframeReader {
 public:
  KeyframeReader(const SlerpOptions& o, const Representation& from, double units_per_second,
                 Context& ctx)
      : o_(o),
        axis_(units_per_second),
        ctx_(ctx),
        source_(open_row_input(o.keyframes, ctx), o.common, from, spec(o), ctx) {}

  /// The keyframes; bad rows throw io::ParseError, or are reported with --skip-invalid
  /// (status becomes 1).
  std::vector<Keyframe> read(int& status) {
    std::vector<Keyframe> keyframes;
    Row row;
    while (true) {
      try {
        if (!source_.next(row)) break;
        if (row.kind != Row::Kind::data) continue;
        if (!source_.has_layout()) source_.resolve_layout(row);
        const Keyframe k = keyframe(row, keyframes.empty());
        if (!keyframes.empty() && !(k.time_s > keyframes.back().time_s))
          source_.fail(
              row, source_.layout().time_col,
              fmt::format("time {} is not after the previous keyframe's time {} "
                          "(line {}): keyframe times must be strictly increasing",
                          io::printable(row.time_text), io::printable(last_text_), last_line_));
        keyframes.push_back(k);
        last_ = stamp_;
        last_text_.assign(row.time_text);
        last_line_ = row.line;
      } catch (const io::ParseError& e) {
        if (!o_.common.skip_invalid || !source_.has_layout()) throw;
        ctx_.diag.error(e.located());
        status = 1;
      }
    }
    if (keyframes.empty())
      throw io::ParseError(source_.input_name(), 0, "", "no keyframes in the input");
    return keyframes;
  }

  const RowSource& source() const { return source_; }
  /// The keyframes' time axis: seconds since the first keyframe's time, its origin.
  const TimeAxis& axis() const { return axis_; }
  const Timestamp& origin() const { return axis_.origin(); }
  /// The first keyframe's time as written (without a quoted field's quotes).
  const std::string& first_text() const { return first_text_; }
  const Timestamp& last() const { return last_; }
  /// The output's field names (the time field's name, then `to`'s), empty when the keyframes
  /// have no header that names their fields.
  std::vector<std::string> output_names(const Representation& to) const {
    std::vector<std::string> names;
    if (!source_.layout().names_fit) return names;
    names.push_back(source_.field_title(source_.layout().time_col));
    for (auto& n : field_names(to))
      names.push_back(std::move(n));
    return names;
  }

 private:
  static RowSpec spec(const SlerpOptions& o) {
    RowSpec spec;
    spec.rotation_columns = o.common.columns;
    spec.time = true;
    spec.time_column = o.time_column;
    spec.time_units_per_second = units_per_second_of(o);
    spec.json_strings_are_numbers = true;
    return spec;
  }

  /// One keyframe (its time in stamp_); `first`: the first one, whose time becomes the origin.
  /// The time is checked before the rotation, so a row with both wrong reports its time.
  Keyframe keyframe(Row& row, bool first) {
    const size_t time_col = source_.layout().time_col;
    source_.check_field_count(row);
    source_.number(row, time_col);  // a finite number, or an error naming the field
    stamp_ = source_.time(row);
    const std::string_view time_text = source_.field_text(row, time_col);
    if (first) {
      axis_.set_origin(stamp_);
      first_text_.assign(time_text);
      if (o_.rate_hz > 0.0 && !time_unit_given(o_) && !source_.time_unit_warned() &&
          looks_like_finer_unit(stamp_))
        ctx_.diag.note(finer_unit_note(source_.input_name(), row.line, io::printable(time_text)));
    }
    const std::optional<double> time_s = axis_.relative(stamp_);
    if (!time_s)
      source_.fail(row, time_col,
                   fmt::format("time {} is too far from the first keyframe's time {}",
                               io::printable(time_text), io::printable(first_text_)));
    source_.decode(row);
    return Keyframe{*time_s, row.pose};
  }

  const SlerpOptions& o_;
  TimeAxis axis_;
  Context& ctx_;
  RowSource source_;
  size_t last_line_ = 0;
  Timestamp stamp_, last_;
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

/// One query time of keyframe mode.
struct QueryTime {
  double time_s = 0.0;    ///< seconds since the first keyframe's time
  std::string_view text;  ///< as written to the output; valid until the next query
  bool json = false;      ///< `text` is JSON text (a field of a JSON --at file)
  size_t line = 0;        ///< the --at file's line; 0 for --times and --rate
  /// The time as read (--at, --times), for the unit diagnosis of a time outside the keyframes';
  /// nullopt for --rate's, which are inside by construction.
  std::optional<Timestamp> stamp;
};

/// The query times of keyframe mode, one at a time: --at's field as written; --times and --rate
/// in the keyframes' unit, every digit kept (whole nanoseconds with --time-unit ns).
class QuerySource {
 public:
  QuerySource(const SlerpOptions& o, const KeyframeInterpolator& interp,
              const KeyframeReader& keyframes, double units_per_second, Context& ctx)
      : o_(o), interp_(interp), keyframes_(keyframes), units_per_second_(units_per_second) {
    if (!o.at.empty()) {
      RowSpec spec;
      spec.rotation = false;
      spec.time = true;
      spec.same_field_count = false;
      // The query file is read with the default options (--columns, --header-lines and the
      // others describe the keyframes), but for how its rows are read block-parallel.
      CommonOptions at_options;
      at_options.threads = o.common.threads;
      at_options.skip_invalid = o.common.skip_invalid;
      at_ = std::make_unique<RowSource>(open_row_input(o.at, ctx), at_options, Representation{},
                                        std::move(spec), ctx);
      name_ = at_->input_name();
    } else if (!o.times.empty()) {
      list_ = parse_times(o.times);
      name_ = "--times";
    } else {
      name_ = "--rate";
      check_rate_count(o, interp, keyframes, units_per_second);
      clock_ = RateClock::make(keyframes.first_text(), units_per_second, o.rate_hz);
    }
  }

  /// The next query time; nullopt at the end. Throws io::ParseError for a bad --at row.
  std::optional<QueryTime> next() {
    if (at_) return next_at();
    if (!list_.empty()) {
      if (index_ >= list_.size()) return std::nullopt;
      const Timestamp& stamp = list_[index_++];
      text_ = format(stamp);
      return QueryTime{relative(stamp, text_, 0), text_, false, 0, stamp};
    }
    if (clock_) return next_tick();
    // --rate from a time with an exponent: the k-th time is the first keyframe's plus k / HZ
    // seconds, in the keyframes' unit, in doubles.
    double offset = static_cast<double>(index_++) * units_per_second_ / o_.rate_hz;
    if (units_per_second_ == 1e9) offset = std::round(offset);
    const double time_s = offset / units_per_second_;
    if (time_s > interp_.end_time_s()) return std::nullopt;
    text_ = format(add_units(keyframes_.origin(), offset));
    return QueryTime{time_s, text_, false, 0, std::nullopt};
  }

  const std::string& name() const { return name_; }

  /// The --at file's rows (nullptr for --times and --rate), for the block-parallel loop.
  RowSource* at_source() { return at_.get(); }
  const RowSource* at_source() const { return at_.get(); }

  /// The query time of a data row of the --at file (its layout known): its first field, a
  /// finite number read exactly; `text` views the row. Thread-safe.
  QueryTime at_query(const Row& row) const {
    const std::string_view raw = row.fields.empty() ? std::string_view() : row.fields[0];
    const std::string_view field = row.fields.empty() ? raw : at_->field_text(row, 0);
    Timestamp stamp;
    if (!parse_timestamp(field, stamp)) {  // read once; the reason only for a bad one
      double x;
      if (!io::parse_double(field, x) || !std::isfinite(x))
        at_->fail(row, 0,
                  field.empty()
                      ? std::string("empty field, expected a time")
                      : fmt::format("time '{}' is not a finite number", io::printable(field)));
      at_->fail(row, 0, timestamp_error(field));
    }
    const bool json = at_->is_json();
    return QueryTime{relative(stamp, field, row.line), json ? raw : field, json, row.line, stamp};
  }

 private:
  /// --rate's next time, exact in decimal (RateClock); -p rounds it, but whole nanoseconds stay
  /// integers.
  std::optional<QueryTime> next_tick() {
    const std::uint64_t k = index_++;
    const double time_s = clock_->offset_s(k);
    if (time_s > interp_.end_time_s()) return std::nullopt;
    text_ = clock_->text(k);
    const bool whole_ns = units_per_second_ == 1e9 && text_.find('.') == std::string::npos;
    Timestamp t;
    if (o_.common.precision >= 0 && !whole_ns && parse_timestamp(text_, t))
      text_ = format_timestamp(t, o_.common.precision);
    return QueryTime{time_s, text_, false, 0, std::nullopt};
  }

  static constexpr double kMaxRateRows = 1e9;

  /// A --rate that would write more rows than anyone wants is a usage error, not a hang: the
  /// likely cause is a time unit (ns read as seconds).
  static void check_rate_count(const SlerpOptions& o, const KeyframeInterpolator& interp,
                               const KeyframeReader& keyframes, double units_per_second) {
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

  /// The next data row of the --at file.
  std::optional<QueryTime> next_at() {
    while (at_->next(row_)) {
      if (row_.kind != Row::Kind::data) continue;
      if (!at_->has_layout()) {
        at_->resolve_layout(row_);
        warn_other_fields(row_);
      }
      return at_query(row_);
    }
    return std::nullopt;
  }

  /// The --at file's first data row has fields after the query time (a label, or a whole
  /// trajectory given for its times): they are not written, said once.
  void warn_other_fields(const Row& row) const {
    const size_t n = at_->layout().effective_count;
    if (n <= 1) return;
    std::string which = n == 2 ? "field 2" : fmt::format("fields 2-{}", n);
    const std::vector<std::string>& names = at_->field_names();
    if (names.size() >= n) {
      std::vector<std::string_view> others;
      for (size_t i = 1; i < n; ++i)
        others.push_back(trim_blanks(names[i]));
      which += fmt::format(" ({})", fmt::join(others, ","));
    }
    which += n == 2 ? " is" : " are";
    const std::string what = fmt::format(
        "the query time is the row's first field; {} not written (only the time passes through)",
        which);
    at_->context().diag.warn(fmt::format("{}:{}: {}", name_, row.line, what), what);
  }

  /// A computed time: -p decimals, but whole nanoseconds stay integers.
  std::string format(const Timestamp& t) const {
    if (units_per_second_ == 1e9 && t.frac == 0.0) return format_timestamp(t);
    return format_timestamp(t, o_.common.precision);
  }

  /// `stamp` in seconds since the first keyframe's time.
  double relative(const Timestamp& stamp, std::string_view text, size_t line) const {
    const std::optional<double> time_s = keyframes_.axis().relative(stamp);
    if (!time_s)
      throw io::ParseError(name_, line, "",
                           fmt::format("query time {} is too far from the first keyframe's time {}",
                                       io::printable(text), format_timestamp(keyframes_.origin())));
    return *time_s;
  }

  const SlerpOptions& o_;
  const KeyframeInterpolator& interp_;
  const KeyframeReader& keyframes_;
  double units_per_second_;
  std::unique_ptr<RowSource> at_;
  Row row_;
  std::vector<Timestamp> list_;
  size_t index_ = 0;
  std::string text_;
  std::optional<RateClock> clock_;  ///< --rate from a plain decimal time
  std::string name_;
};

/// Why a query time is outside the keyframes' times when the two look like different units (the
/// keyframes in ns, the queries in s: every query is then far before the first keyframe): what
/// to change, as diff's unit diagnosis says it. Empty when the units look alike.
std::string unit_hint(const KeyframeReader& keyframes, const std::optional<Timestamp>& query,
                      double units_per_second) {
  if (!query) return {};
  const std::optional<UnitMismatch> m =
      detect_unit_mismatch(keyframes.origin(), *query, units_per_second, units_per_second);
  if (!m) return {};
  return fmt::format(
      "; it is about {:.0e} times {} than the first keyframe's time: the keyframes and the query "
      "times look like different units (slerp reads both in --time-unit, here {}); write the "
      "query times in the keyframes' unit, or the keyframes in the query times' (the keyframes "
      "look like {} if the query times are {})",
      m->factor, m->a_larger ? "smaller" : "larger", time_unit_name(units_per_second),
      time_unit_name(m->units_per_second_a), time_unit_name(m->units_per_second_b));
}

/// The pose at query time `q`; io::ParseError when `q` is outside the keyframes' times.
Pose pose_at(const KeyframeInterpolator& interp, KeyframeInterpolator::Cursor& cursor,
             const KeyframeReader& keyframes, const QuerySource& queries, const QueryTime& q) {
  const std::optional<Pose> pose = interp.at(q.time_s, cursor);
  if (!pose)
    throw io::ParseError(
        queries.name(), q.line, "",
        fmt::format("query time {} is outside the keyframes' times [{}, {}] "
                    "(--extrapolate hold uses the end keyframes){}",
                    io::printable(q.text), format_timestamp(keyframes.origin()),
                    format_timestamp(keyframes.last()),
                    unit_hint(keyframes, q.stamp, keyframes.axis().units_per_second())));
  return *pose;
}

/// Query blocks of 64 KiB: a row of one time field gives a row about five times as long (a
/// block's output about 330 KB), and 256 KiB blocks took 33 MB of memory against 19 MB for 500k
/// queries on two threads, and no less time.
constexpr size_t kQueryBlockBytes = size_t{1} << 16;

/// The rest of the --at file block-parallel: each block's query rows on a worker thread, as the
/// sequential loop writes them (comments and blank lines left out). Returns the exit status.
int write_queries_parallel(const KeyframeInterpolator& interp, const KeyframeReader& keyframes,
                           QuerySource& queries, RowSink& sink) {
  RowSource& at = *queries.at_source();  // read in blocks here; the workers use it const
  return run_block_parallel(
      at, sink,
      [&](const std::string& chunk, size_t first_line, BlockResult& block) {
        BlockOutput output(sink, block);
        KeyframeInterpolator::Cursor cursor;
        for_each_block_row(at, chunk, first_line, block, [&](Row& row) {
          if (row.kind != Row::Kind::data) return;
          const QueryTime q = queries.at_query(row);
          sink.write_time_pose(q.text, q.json, pose_at(interp, cursor, keyframes, queries, q),
                               queries.name(), q.line, output.writer, block);
        });
      },
      kQueryBlockBytes);
}

/// Writes the pose at each query time: the query time's text, then the rotation with --to.
/// --at's rows after the first are read block-parallel when block_parallel_ok. Returns the exit
/// status (1 after --skip-invalid errors).
int write_queries(const SlerpOptions& o, const KeyframeInterpolator& interp,
                  const KeyframeReader& keyframes, QuerySource& queries, RowSink& sink,
                  Context& ctx) {
  int status = 0;
  KeyframeInterpolator::Cursor cursor;
  bool parallel_decided = false;
  while (true) {
    try {
      const std::optional<QueryTime> q = queries.next();
      if (!q) break;
      sink.write_time_pose(q->text, q->json, pose_at(interp, cursor, keyframes, queries, *q),
                           queries.name(), q->line);
      // Decided once, after the first good query row: nothing it depends on changes later.
      if (!parallel_decided) {
        parallel_decided = true;
        if (queries.at_source() && block_parallel_ok(*queries.at_source(), sink)) {
          status = std::max(status, write_queries_parallel(interp, keyframes, queries, sink));
          break;
        }
      }
    } catch (const io::ParseError& e) {
      if (!o.common.skip_invalid) {
        sink.writer().finish();  // the output ends at the bad row, without the closing note
        throw;
      }
      ctx.diag.error(e.located());
      status = 1;
    }
  }
  return status;
}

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
  RowSink sink(o.common, to, ctx);
  sink.set_time_output(resolve_time_output(o.time_unit_out, units_per_second));
  sink.open(reader.source());
  std::vector<std::string> names = reader.output_names(to);
  if (!names.empty()) names[0] = sink.time_name(names[0]);
  sink.write_headers(reader.source(), names, HeaderLines::names_only);
  status = std::max(status, write_queries(o, *interp, reader, queries, sink, ctx));
  sink.finish();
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
      o.method != "slerp" || !o.time_column.empty() || time_unit_given(o) ||
      !o.time_unit_out.empty())
    throw UsageError(
        "slerp: --at, --times, --rate, --extrapolate, --method, --time-column, --time-unit and "
        "--time-unit-out are for --keyframes");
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
  RowSink sink(o.common, to, ctx);
  return write_argument_rows(sink, o.common, ctx, ts.size(), [&](size_t i, std::string& leading) {
    leading = format_time(ts[i], o.common.precision);
    return interpolate(a, b, ts[i], o.long_path);
  });
}

int run(const SlerpOptions& o, Context& ctx) {
  const Representation to = resolve_output_representation(o.common.to, o.common.degrees);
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
  add_stream_options(app, o->common);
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
                 "through to the output as written; other fields are not written, with a "
                 "warning)")
      ->type_name("FILE");
  app.add_option("--times", o->times, "Keyframes: query times in the keyframes' unit, e.g. 0.5,1.5")
      ->type_name("T[,T...]")
      ->delimiter(',')
      ->allow_extra_args(false);
  app.add_option("--rate", o->rate_hz,
                 "Keyframes: query times from the first keyframe's time every 1/HZ seconds "
                 "(see --time-unit) up to the last one, exact in decimal (to the ns at most); "
                 "more than 1e9 is an error")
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
  add_time_unit_out_option(app, o->time_unit_out, "Keyframes: the query times written.");
  app.add_option("rotations", o->rotations,
                 "Two rotations q0 q1, each [REP=]NUMBERS or bare numbers read with --from")
      ->type_name("ROT");
  return finish_setup(app, stream_footer(kSlerpExamples), o, run);
}

}  // namespace rotkit::cli
