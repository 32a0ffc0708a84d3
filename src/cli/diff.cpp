// rotkit diff: the angle between the orientations of two streams, row by row or matched by time.
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "cli/columns.hpp"
#include "cli/commands.hpp"
#include "cli/plot_output.hpp"
#include "cli/row_sink.hpp"
#include "cli/row_source.hpp"
#include "cli/timestamp.hpp"
#include "core/quaternion.hpp"
#include "core/slerp.hpp"
#include "core/statistics.hpp"
#include "core/timestamp.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"

namespace rotkit::cli {

namespace {

struct DiffOptions {
  CommonOptions common;  ///< --from, --columns, --degrees, input, output and check options for A
  std::string from_b;    ///< empty: --from
  std::string columns_b;
  bool by_time = false;
  std::string time_unit = "s";  ///< --by-time: A's times (and B's unless --time-unit-b)
  std::string time_unit_b;      ///< empty: --time-unit
  std::string time_unit_out;    ///< --by-time: --time-unit-out; empty: A's times copied
  bool summary = false;
  std::vector<std::string> files;
  std::string plot_path;  ///< --plot: the angle over time (empty: none)
};

const char* const kDiffHelp = R"(
For each row of A, the angle of the rotation between A's orientation and B's, |Log(qA^-1 qB)|
in [0, pi] (translations are ignored). By default row k of A is compared with row k of B, and
a different number of rows is an error naming the file and line. With --by-time, A's and B's
times (their first fields, B's strictly increasing) match B to each row of A: B is
interpolated by slerp between its two rows around A's time; rows of A outside B's time span are
left out with a warning. A's rows must then be in time order too. Times are read exactly (as
integrate reads them); --time-unit gives their unit (s, ms, us, ns; both files), --time-unit-b
B's when it differs, e.g. A from integrate in ns and a TUM B in seconds: --time-unit ns
--time-unit-b s. First times that differ by a factor of about 1e3, 1e6 or 1e9 are an error
that says which units to give.

Output: A's first field (the time) copied byte for byte unless it is a rotation field, then the
angle (angle_rad, or angle_deg with --degrees), in A's format. --summary prints one row
instead: count, mean, RMS and max of the angles. --plot FILE also draws the angle over A's time
as an SVG picture (see rotkit plot).

Examples:
  rotkit integrate --time-unit ns -i imu.csv | rotkit diff --by-time --summary - groundtruth.csv
  rotkit diff --from quat:xyzw --from-b quat --columns 5-8 --columns-b 5-8 a.txt b.csv
  rotkit diff --degrees --by-time --columns-b 2-5 estimate.csv vicon.csv
  rotkit diff --degrees --from quat:xyzw --columns 5-8 --columns-b 5-8 --plot angle.svg --summary trajectory_tum.txt estimate_tum.txt
  rotkit integrate --time-unit ns -i gyro_log.csv | rotkit diff --by-time --time-unit ns --time-unit-b s --from-b quat:xyzw - trajectory_tum.txt)";

/// A's (`b` false) or B's time unit for --by-time, in units per second: --time-unit, or for B
/// --time-unit-b when given. Throws UsageError for a unit that is not s, ms, us or ns.
double diff_time_unit(const DiffOptions& o, bool b) {
  const bool own = b && !o.time_unit_b.empty();
  const std::string& unit = own ? o.time_unit_b : o.time_unit;
  double units_per_second = 1.0;
  if (!parse_time_unit(unit, units_per_second))
    throw UsageError(fmt::format("{}: unknown unit '{}' (s, ms, us, ns)",
                                 b ? "--time-unit-b" : "--time-unit", unit));
  return units_per_second;
}

/// The layout of one input of diff: the rotation by its --columns option (default: the last
/// fields), and the first field as the time when it is not a rotation field.
RowSpec rotation_rows_spec(std::string columns, std::string columns_option,
                           double time_units_per_second) {
  RowSpec spec;
  spec.time_units_per_second = time_units_per_second;
  if (columns_option == "--columns-b") spec.time_unit_option = "--time-unit-b";
  spec.json_strings_are_numbers = true;
  spec.rotation_columns = columns;  // what the user chose (the layout rule below reads it)
  spec.rotation_option = columns_option;
  if (columns_option == "--columns-b") spec.from_option = "--from-b";
  spec.layout_rule = [columns = std::move(columns), option = std::move(columns_option)](
                         const LayoutInput& in, RowLayout& layout) {
    std::vector<int> counts;
    if (in.from.kind == RepKind::transform && in.from.transform_rows == TransformRows::automatic)
      counts = {16, 12};
    else
      counts = {number_count(in.from)};
    try {
      layout.rotation_cols = resolve_columns(
          columns, in.names, columns.empty() ? in.effective_count : in.field_count, counts, option);
    } catch (const ColumnError& e) {
      throw UsageError(fmt::format("{} ({})", e.what(), in.input));
    }
    if (layout.rotation_cols.empty())
      throw io::ParseError(
          in.input, in.line, "",
          fmt::format("expected {} number{} for {}, got {}", counts.back(),
                      counts.back() == 1 ? "" : "s", to_string(in.from), in.effective_count));
    const auto& cols = layout.rotation_cols;
    if (std::find(cols.begin(), cols.end(), 0) == cols.end()) layout.time_col = 0;
  };
  return spec;
}

/// One input of diff: rows with a rotation (decoded with its --from) and, in the first field, a
/// time. Headers before the first data row are held; comments go to `on_comment`.
class RotationRows {
 public:
  /// `time_units_per_second`: the unit of the times --by-time reads (0: none read).
  RotationRows(RowInput input, const CommonOptions& o, const Representation& from,
               std::string columns, std::string columns_option, double time_units_per_second,
               Context& ctx)
      : source_(std::move(input), o, from,
                rotation_rows_spec(std::move(columns), std::move(columns_option),
                                   time_units_per_second),
                ctx) {}

  /// Called with the text of each comment line after the first data row.
  std::function<void(std::string_view)> on_comment;
  /// Called once, at the first data row, after the rotation fields are known.
  std::function<void()> on_start;

  /// Reads the next data row; false at the end of the input. Throws io::ParseError.
  bool next() {
    while (source_.next(row_)) {
      if (row_.kind != Row::Kind::data) {
        if (on_comment) on_comment(row_.text);
        continue;
      }
      if (!source_.has_layout()) {
        source_.resolve_layout(row_);
        if (on_start) on_start();
      }
      source_.decode(row_);
      q_ = row_.pose.rotation.normalized();
      ++rows_;
      return true;
    }
    return false;
  }

  const RowSource& source() const { return source_; }
  const std::string& name() const { return source_.input_name(); }
  size_t line() const { return row_.line; }
  size_t rows() const { return rows_; }
  const Quat& rotation() const { return q_; }
  /// Whether the first field holds something else than the rotation (a time).
  bool has_time_field() const { return source_.layout().time_col == 0; }
  /// The first field as read (valid until the next call to next()).
  std::string_view time_text() const { return row_.fields[0]; }
  /// The first field without the quotes of a quoted CSV field or JSON string.
  std::string_view time_unquoted() const { return source_.field_text(row_, 0); }
  /// The first field as a time. Throws io::ParseError. Precondition: has_time_field().
  Timestamp time() const { return source_.time(row_); }
  /// The output name of the first field (empty when the input has no header that fits).
  std::string time_name() const {
    return names_fit() && !source_.field_names().empty() ? source_.field_title(0) : "";
  }
  bool names_fit() const { return source_.layout().names_fit; }

 private:
  RowSource source_;
  Row row_;
  size_t rows_ = 0;
  Quat q_ = Quat::Identity();
};

class Diff {
 public:
  Diff(const DiffOptions& o, Context& ctx, RotationRows& a, RotationRows& b)
      : o_(o), ctx_(ctx), a_(a), b_(b), sink_(o.common, Representation{}, ctx) {
    ups_a_ = diff_time_unit(o, false);
    ups_b_ = diff_time_unit(o, true);
    sink_.set_time_output(resolve_time_output(o.time_unit_out, ups_a_));
    scale_ = o.common.degrees ? 180.0 / std::numbers::pi : 1.0;
    unit_ = o.common.degrees ? "deg" : "rad";
    if (!o.summary) {
      a_.on_start = [this] { start_rows(); };
      a_.on_comment = [this](std::string_view text) { sink_.write_comment(text); };
    }
  }

  int run() {
    try {
      if (o_.by_time)
        by_time();
      else
        by_row();
    } catch (const io::ParseError&) {
      if (sink_.is_open()) sink_.finish();
      throw;
    }
    if (o_.summary && summary_.count() == 0)  // no mean, RMS or max to print (not nan)
      throw io::ParseError(a_.name(), 0, "",
                           fmt::format("--summary: no row was compared with {}, no angles to "
                                       "summarize",
                                       b_.name()));
    sink_.open(a_.source());
    if (o_.summary) write_summary();
    sink_.finish();
    if (!o_.plot_path.empty()) write_angle_plot();
    return 0;
  }

 private:
  /// A's first data row: the output's header line (the time's name, then the angle's).
  void start_rows() {
    std::vector<std::string> names;
    sink_.open(a_.source());
    if (a_.has_time_field()) names.push_back(sink_.time_name(a_.time_name()));
    names.push_back("angle_" + unit_);
    sink_.write_headers(a_.source(), names, HeaderLines::names_only);
  }

  void emit(double angle_rad) {
    const double angle = angle_rad * scale_;
    summary_.add(angle);
    if (!o_.plot_path.empty()) record(angle);
    if (o_.summary) return;
    sink_.begin_row();
    if (a_.has_time_field()) sink_.time_field(a_.time_text(), a_.source().is_json());
    sink_.number_field(angle);
    sink_.end_row();
  }

  void by_row() {
    while (true) {
      const bool has_a = a_.next();
      const bool has_b = b_.next();
      if (!has_a && !has_b) return;
      if (!has_b)
        throw io::ParseError(a_.name(), a_.line(), "",
                             fmt::format("row {} has no match: {} ended after {} row{}", a_.rows(),
                                         b_.name(), b_.rows(), b_.rows() == 1 ? "" : "s"));
      if (!has_a)
        throw io::ParseError(b_.name(), b_.line(), "",
                             fmt::format("row {} has no match: {} ended after {} row{}", b_.rows(),
                                         a_.name(), a_.rows(), a_.rows() == 1 ? "" : "s"));
      if (check_row_times_) check_row_times();
      emit(angle_between(a_.rotation(), b_.rotation()));
    }
  }

  /// Rows compared in order are the same instants when both inputs have a time: one warning
  /// (an error with --strict) at the first row whose times differ by more than half of A's step
  /// since its previous row (an estimate that starts a sample late, another rate with the same
  /// row count). The first fields are not both times (an id): no check.
  void check_row_times() {
    Timestamp ta, tb;
    if (!a_.has_time_field() || !b_.has_time_field() || !parse_timestamp(a_.time_unquoted(), ta) ||
        !parse_timestamp(b_.time_unquoted(), tb)) {
      check_row_times_ = false;
      return;
    }
    if (!row_origin_) row_origin_ = ta;
    const std::optional<double> a_s = seconds_since(ta, *row_origin_, 1.0);
    const std::optional<double> b_s = seconds_since(tb, *row_origin_, 1.0);
    if (!a_s || !b_s) {
      check_row_times_ = false;
      return;
    }
    const double step = *a_s - previous_a_;
    previous_a_ = *a_s;
    if (a_.rows() < 2 || !(std::abs(*b_s - *a_s) > 0.5 * std::abs(step))) return;
    check_row_times_ = false;
    const std::string what = fmt::format(
        "row {}: time {} is not {}'s {}, whose rows are {} apart: the rows are compared in order "
        "(--by-time matches B to A's times, in the units --time-unit and --time-unit-b give)",
        b_.rows(), io::printable(b_.time_unquoted()), a_.name(), io::printable(a_.time_unquoted()),
        fmt::format("{:.6g}", std::abs(step)));
    if (o_.common.strict)
      throw io::ParseError(b_.name(), b_.line(), b_.source().field_label(0), what + " (--strict)");
    ctx_.diag.warn(fmt::format("{}:{}: {}", b_.name(), b_.line(), what), what);
  }

  /// A time relative to A's first time, in A's unit (`t` in A's unit).
  double relative(const RotationRows& rows, const Timestamp& t) const {
    const std::optional<double> x = axis_.relative(t);
    if (!x)
      throw io::ParseError(
          rows.name(), rows.line(), rows.source().field_label(0),
          fmt::format("time {} is too far from {}'s first time", rows.time_text(), a_.name()));
    return *x;
  }

  void require_time_field(const RotationRows& rows) const {
    if (!rows.has_time_field())
      throw UsageError(
          fmt::format("--by-time: the first field of {} is a rotation field; it must hold the time",
                      rows.name()));
  }

  bool advance_b() {
    if (!b_.next()) {
      b_done_ = true;
      return false;
    }
    require_time_field(b_);
    const Timestamp stamp = b_time();
    if (b_.rows() == 1) check_units(stamp);
    const double t = relative(b_, stamp);
    if (!b_interp_.push(t, Pose{b_.rotation(), Vec3::Zero()}))
      throw io::ParseError(
          b_.name(), b_.line(), b_.source().field_label(0),
          fmt::format("time {} is not after the previous row's (line {})", b_.time_text(), line1_));
    line1_ = b_.line();
    return true;
  }

  /// B's time in A's unit.
  Timestamp b_time() const {
    const std::optional<Timestamp> t = convert_time_unit(b_.time(), ups_b_, ups_a_);
    if (t) return *t;
    throw io::ParseError(b_.name(), b_.line(), b_.source().field_label(0),
                         fmt::format("time {} {} does not fit in {} (|t| < 9e18)", b_.time_text(),
                                     time_unit_name(ups_b_), time_unit_name(ups_a_)));
  }

  /// B's first time (in A's unit) against A's: first times whose magnitudes differ by a factor
  /// of about 1e3, 1e6 or 1e9 are read in the wrong units (A in ns and B in s: every B time is
  /// then about -1.7e18 relative to A's first, all equal in a double). An error that says so
  /// and which options to give, instead of "not after the previous row's" or every row outside.
  void check_units(const Timestamp& b_first) const {
    const std::optional<UnitMismatch> m =
        detect_unit_mismatch(axis_.origin(), b_first, ups_a_, ups_b_);
    if (!m) return;
    const std::string what = fmt::format(
        "--by-time: the first time {} (in {}) is about {:.0e} times {} than {}'s {} (in {}): "
        "the inputs' times look like different units; give each its unit with --time-unit (A) "
        "and --time-unit-b (B), e.g. --time-unit {} --time-unit-b {}",
        b_.time_unquoted(), time_unit_name(ups_b_), m->factor, m->a_larger ? "smaller" : "larger",
        a_.name(), format_timestamp(axis_.origin()), time_unit_name(ups_a_),
        time_unit_name(m->units_per_second_a), time_unit_name(m->units_per_second_b));
    throw io::ParseError(b_.name(), b_.line(), b_.source().field_label(0), what);
  }

  void outside(const char* where) {
    const std::string what = fmt::format("time {} is {} the times of {}; row left out",
                                         a_.time_unquoted(), where, b_.name());
    ctx_.diag.warn(fmt::format("{}:{}: {}", a_.name(), a_.line(), what),
                   fmt::format("{}: rows {} the times of {}", a_.name(), where, b_.name()));
  }

  void by_time() {
    double prev_a = 0.0;
    size_t prev_line = 0;
    while (a_.next()) {
      require_time_field(a_);
      const Timestamp ta_stamp = a_.time();
      if (a_.rows() == 1) axis_.set_origin(ta_stamp);
      const double ta = relative(a_, ta_stamp);
      if (a_.rows() > 1 && !(ta > prev_a))
        throw io::ParseError(a_.name(), a_.line(), a_.source().field_label(0),
                             fmt::format("time {} is not after the previous row's (line {})",
                                         a_.time_text(), prev_line));
      prev_a = ta;
      prev_line = a_.line();
      while (!b_done_ && b_interp_.needs_sample(ta))
        advance_b();
      const StreamingInterpolator::Result b = b_interp_.at(ta);
      if (b.where == StreamingInterpolator::Where::after)
        outside("after");
      else if (b.where == StreamingInterpolator::Where::before)
        outside("before");
      else
        emit(angle_between(a_.rotation(), b.pose.rotation));
    }
  }

  /// --plot: A's time in seconds (its row number when the first field is not a time).
  void record(double angle) {
    double t = static_cast<double>(plot_angle_.size());
    if (a_.has_time_field() && io::parse_double(a_.time_unquoted(), t)) {
      t /= ups_a_;
      if (plot_t_.empty()) plot_first_time_ = a_.time_unquoted();
    } else {
      plot_timed_ = false;
    }
    plot_t_.push_back(t);
    plot_angle_.push_back(angle);
  }

  void write_angle_plot() {
    if (plot_angle_.size() < 2)
      throw io::ParseError(a_.name(), 0, "",
                           fmt::format("--plot: {} angle{}: a plot needs at least two",
                                       plot_angle_.size(), plot_angle_.size() == 1 ? "" : "s"));
    if (!plot_timed_)
      for (size_t k = 0; k < plot_t_.size(); ++k)
        plot_t_[k] = static_cast<double>(k);
    io::PlotSeries s;
    s.name = "angle_" + unit_;
    s.y = std::move(plot_angle_);
    io::PlotSpec spec = time_series_plot(
        std::move(plot_t_), plot_first_time_, {std::move(s)}, "angle [" + unit_ + "]",
        fmt::format("angle between {} and {}", short_name(a_.name()), short_name(b_.name())));
    if (!plot_timed_) spec.xlabel = "row";
    write_plot(o_.plot_path, spec, ctx_);
  }

  void write_summary() {
    const std::vector<std::string> names = {"count", "mean_" + unit_, "rms_" + unit_,
                                            "max_" + unit_};
    sink_.write_names(names);
    sink_.begin_row();
    sink_.text_field(std::to_string(summary_.count()), false);
    sink_.number_field(summary_.mean());
    sink_.number_field(summary_.rms());
    sink_.number_field(summary_.max());
    sink_.end_row();
  }

  const DiffOptions& o_;
  Context& ctx_;
  RotationRows& a_;
  RotationRows& b_;
  RowSink sink_;
  double scale_ = 1.0;
  std::string unit_;
  RunningStatistics summary_;
  std::vector<double> plot_t_, plot_angle_;  ///< --plot: A's times (s) and the angles
  std::string plot_first_time_;
  bool plot_timed_ = true;  ///< every row's first field is a number (its time)
  // --by-time: the units per second of A's and B's times, the times relative to A's first time
  // in A's unit, and B's rows around A's time (line1_: the line of the last one).
  double ups_a_ = 1.0, ups_b_ = 1.0;
  // check_row_times: on until it warns or finds a first field that is not a time.
  bool check_row_times_ = true;
  std::optional<Timestamp> row_origin_;  // A's first time
  double previous_a_ = 0.0;              // A's previous time since row_origin_, in its unit
  TimeAxis axis_;
  bool b_done_ = false;
  StreamingInterpolator b_interp_;
  size_t line1_ = 0;
};

int run(const DiffOptions& o, Context& ctx) {
  ctx.diag.set_quiet(o.common.quiet);
  check_two_inputs(o.files, "diff", "A and B");
  check_plot_path(o.plot_path, "--plot");
  const Representation from_a = resolve_representation(o.common.from, o.common.degrees, "--from");
  const Representation from_b = resolve_representation(o.from_b.empty() ? o.common.from : o.from_b,
                                                       o.common.degrees, "--from-b");
  configure_output(o.common, ctx);
  // The times' units, for the header checks: only --by-time reads the times.
  const double ups_a = o.by_time ? diff_time_unit(o, false) : 0.0;
  const double ups_b = o.by_time ? diff_time_unit(o, true) : 0.0;
  RotationRows a(open_row_input(o.files[0], ctx), o.common, from_a, o.common.columns, "--columns",
                 ups_a, ctx);
  RotationRows b(open_row_input(o.files[1], ctx), o.common, from_b, o.columns_b, "--columns-b",
                 ups_b, ctx);
  Diff diff(o, ctx, a, b);
  return diff.run();
}

}  // namespace

Runner setup_diff(CLI::App& app) {
  auto o = std::make_shared<DiffOptions>();
  o->common.from = "quat";
  app.add_option("-f,--from", o->common.from, "Representation of A's rotations (see below)")
      ->capture_default_str()
      ->type_name("REP");
  app.add_option("--from-b", o->from_b, "Representation of B's rotations (default: --from)")
      ->type_name("REP");
  app.add_option("-c,--columns", o->common.columns,
                 "A's rotation fields: 1-based indices, ranges (2-5) or header names; default: "
                 "the last fields of each row")
      ->type_name("LIST");
  app.add_option("--columns-b", o->columns_b, "B's rotation fields (default: its last fields)")
      ->type_name("LIST");
  app.add_flag("-d,--degrees", o->common.degrees,
               "Angles in degrees: the output, and the angles of --from/--from-b unless they say "
               ":rad");
  auto* by_time =
      app.add_flag("--by-time", o->by_time,
                   "Match B to A's times (the first fields) by slerp instead of row by row");
  app.add_option("--time-unit", o->time_unit,
                 "--by-time: unit of the times of A, and of B unless --time-unit-b: s, ms, us, "
                 "ns (EuRoC: ns)")
      ->capture_default_str()
      ->type_name("UNIT")
      ->check(CLI::IsMember({"s", "ms", "us", "ns"}))
      ->needs(by_time);
  app.add_option("--time-unit-b", o->time_unit_b,
                 "--by-time: unit of B's times when it differs (TUM: s; default: --time-unit)")
      ->type_name("UNIT")
      ->check(CLI::IsMember({"s", "ms", "us", "ns"}))
      ->needs(by_time);
  add_time_unit_out_option(app, o->time_unit_out, "--by-time: A's times written.")->needs(by_time);
  app.add_flag("--summary", o->summary, "Print only count, mean, RMS and max of the angles");
  add_plot_option(app, o->plot_path, "the angle over A's time (its rows without a time)");
  app.add_option("--input-format", o->common.input_format,
                 "Input format of A and B: auto, csv, semicolon, tsv, ssv, json, jsonl")
      ->capture_default_str()
      ->type_name("FMT");
  app.add_option("--header-lines", o->common.header_lines,
                 "Exactly N leading lines of A and B are headers (default: detect)")
      ->type_name("N")
      ->check(CLI::NonNegativeNumber);
  add_output_options(app, o->common);
  app.add_flag("-q,--quiet", o->common.quiet, "No warnings on stderr");
  app.add_flag("--strict", o->common.strict,
               "Warnings about the data (a normalized quaternion, a projected matrix) are errors");
  app.add_option("files", o->files, "A and B: two files, or one file and - (stdin)")
      ->type_name("FILE")
      ->expected(2)
      ->required();
  return finish_setup(app, std::string(kDiffHelp) + "\n\n" + kRepresentationHelp, o, run);
}

}  // namespace rotkit::cli
