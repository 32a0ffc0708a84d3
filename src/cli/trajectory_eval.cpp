#include "cli/trajectory_eval.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <future>
#include <numbers>
#include <optional>
#include <span>
#include <thread>

#include <sys/stat.h>

#include <fmt/format.h>

#include "cli/literal.hpp"
#include "cli/options.hpp"
#include "cli/parallel.hpp"
#include "cli/plot_output.hpp"
#include "cli/timestamp.hpp"
#include "core/plane_projection.hpp"
#include "core/slerp.hpp"
#include "core/statistics.hpp"
#include "core/trajectory_filter.hpp"
#include "io/errors.hpp"

namespace rotkit::cli {

namespace {

/// REF's and EST's representations, fields and time units, and the association options.
void add_input_and_association_options(CLI::App& app, TrajectoryOptions& o) {
  o.common.from = kTrajectoryFrom;
  app.add_option("-f,--from", o.common.from,
                 "Representation of REF's poses after the time (default: the TUM layout "
                 "tx ty tz qx qy qz qw)")
      ->capture_default_str()
      ->type_name("REP");
  app.add_option("--from-b", o.from_b, "Representation of EST's poses (default: --from)")
      ->type_name("REP");
  app.add_option("-c,--columns", o.common.columns,
                 "REF's pose fields: 1-based indices, ranges (2-8) or header names; default: "
                 "every field after the time")
      ->type_name("LIST");
  app.add_option("--columns-b", o.columns_b, "EST's pose fields (default: after the time)")
      ->type_name("LIST");
  app.add_option("--time-unit", o.time_unit,
                 "Unit of REF's times, and of EST's unless --time-unit-b: s, ms, us, ns "
                 "(EuRoC: ns)")
      ->capture_default_str()
      ->type_name("UNIT")
      ->check(CLI::IsMember({"s", "ms", "us", "ns"}));
  app.add_option("--time-unit-b", o.time_unit_b,
                 "Unit of EST's times when it differs (TUM: s; default: --time-unit)")
      ->type_name("UNIT")
      ->check(CLI::IsMember({"s", "ms", "us", "ns"}));
  app.add_option("--max-dt", o.max_dt_s,
                 "Association: the largest time difference of a matched pair, in seconds")
      ->capture_default_str()
      ->type_name("S")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--t-start", o.t_start,
                 "Only REF's rows at or after time T (in REF's --time-unit, compared exactly), as "
                 "evo's --t_start")
      ->type_name("T");
  app.add_option("--t-end", o.t_end, "Only REF's rows at or before time T, as evo's --t_end")
      ->type_name("T");
  app.add_option("--downsample", o.downsample,
                 "Reduce REF and EST each to at most N evenly spaced rows before the association "
                 "(and before --t-start/--t-end), as evo's --downsample")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  app.add_option("--motion-filter", o.motion_filter,
                 "Keep of REF and EST each only the rows that moved D metres or turned A "
                 "degrees since the last row kept (the first is kept), before the association, "
                 "as evo's --motion_filter")
      ->type_name("D,A");
  app.add_option("--offset", o.offset_s,
                 "Association: seconds added to EST's times before matching")
      ->capture_default_str()
      ->type_name("S");
  app.add_option("--assoc", o.assoc,
                 "Association: nearest (the nearest time within --max-dt, as evo), tum (the "
                 "closest pairs first, each row once, as the TUM benchmark's associate.py and "
                 "rpg_trajectory_evaluation) or interpolate (EST interpolated at every REF time "
                 "inside its span)")
      ->capture_default_str()
      ->type_name("HOW")
      ->check(CLI::IsMember({"nearest", "tum", "interpolate"}));
  app.add_flag("--by-index", o.by_index,
               "Pair the rows in order; the rows hold no time (KITTI: --from transform:3x4)");
}

}  // namespace

void add_trajectory_options(CLI::App& app, TrajectoryOptions& o, bool evaluation) {
  add_input_and_association_options(app, o);
  if (evaluation) {
    add_time_unit_out_option(app, o.time_unit_out, "REF's times of the pairs written.");
    app.add_option("--align", o.align,
                   "Alignment of EST onto REF: none, origin, se3, sim3 (with scale), scale "
                   "(sim3's scale only, as evo's -s without -a), posyaw (translation and yaw "
                   "about z)")
        ->capture_default_str()
        ->type_name("KIND")
        ->check(CLI::IsMember({"none", "origin", "se3", "sim3", "scale", "posyaw"}));
  }
  app.add_option("--n-to-align", o.n_to_align,
                 "Align on the first N matched pairs only (se3, sim3, scale, posyaw; default: "
                 "all); 1: se3 and posyaw on the first pose, as rpg_trajectory_evaluation")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  if (evaluation) {
    app.add_option("--project-to-plane", o.project_to_plane,
                   "Project REF and EST into the plane xy, xz or yz after the alignment, as "
                   "evo's --project_to_plane: positions lose the coordinate along the normal, "
                   "rotations all but their angle about it")
        ->type_name("PLANE")
        ->check(CLI::IsMember({"xy", "xz", "yz"}));
    app.add_option("-r,--relation", o.relation,
                   "Error of a pair: trans (|t|), rot (|R - I|_F), full (|E - I|_F), angle "
                   "(|Log R|, rad or --degrees), dist (evo's point_distance: ape |p_est - "
                   "p_ref|, rpe the difference of the distances travelled), dist_ratio (rpe: dist "
                   "in % of REF's distance)")
        ->capture_default_str()
        ->type_name("REL")
        ->check(CLI::IsMember({"trans", "rot", "full", "angle", "dist", "dist_ratio"}));
    app.add_flag("-d,--degrees", o.common.degrees,
                 "The angle relation in degrees (and the angles of --from/--from-b unless they "
                 "say :rad)");
    app.add_option("--change-unit", o.change_unit,
                   "The errors in UNIT, as evo's --change_unit: mm, cm, m or km for trans and "
                   "dist (default m), deg or rad for angle (default rad, deg with --degrees); "
                   "the error field's name ends with it (ape_trans_cm)")
        ->type_name("UNIT")
        ->check(CLI::IsMember({"mm", "cm", "m", "km", "deg", "rad"}));
    app.add_flag("--summary", o.summary,
                 "Print only count rmse mean median std min max sse of the errors");
    app.add_flag("-v,--verbose", o.verbose,
                 "Print the alignment (rotation, translation, scale) and the pair count on stderr");
    add_plot_option(app, o.plot_path, "the errors over time with their mean, median and RMSE");
    add_plot_option(app, o.plot_map_path,
                    "REF's positions (x, y) with the aligned EST's coloured by their error",
                    "--plot-map");
  } else {
    app.add_flag("-d,--degrees", o.common.degrees,
                 "Angles in degrees: of --to, and of --from/--from-b unless they say :rad");
  }
  app.add_option("--input-format", o.common.input_format,
                 "Input format of REF and EST: auto, csv, semicolon, tsv, ssv, json, jsonl")
      ->capture_default_str()
      ->type_name("FMT");
  app.add_option("--header-lines", o.common.header_lines,
                 "Exactly N leading lines of REF and EST are headers (default: detect)")
      ->type_name("N")
      ->check(CLI::NonNegativeNumber);
  add_output_options(app, o.common);
  app.add_flag("-q,--quiet", o.common.quiet, "No warnings on stderr");
  app.add_flag("--strict", o.common.strict,
               "Warnings about the data (a normalized quaternion, a projected matrix) are errors");
  app.add_option("files", o.files, "REF and EST: two files, or one file and - (stdin)")
      ->type_name("FILE")
      ->expected(2)
      ->required();
}

namespace {

// --change-unit on the relation chosen: its scale and the name's unit. Lengths (trans, dist)
// in metres by default, named without a unit (ape_trans) unless another is chosen
// (ape_trans_cm); angles named with theirs (ape_angle_deg). Throws UsageError for a relation
// without a unit or a unit of the other kind.
void change_unit(const TrajectoryOptions& o, RelationChoice& c) {
  static constexpr std::pair<const char*, double> kLengths[] = {
      {"mm", 1e3}, {"cm", 1e2}, {"m", 1.0}, {"km", 1e-3}};
  const std::string& unit = o.change_unit;
  const bool length = c.name == "trans" || c.name == "dist";
  const bool angle =
      c.relation == PoseRelation::angle && c.measure == RelationChoice::Measure::pose;
  if (!length && !angle)
    throw UsageError(
        fmt::format("--change-unit: --relation {} has no unit to change ({})", o.relation,
                    o.relation == "dist_ratio" ? "a percentage" : "a norm of a matrix difference"));
  const bool is_angle_unit = unit == "deg" || unit == "rad";
  if (length == is_angle_unit)
    throw UsageError(fmt::format("--change-unit: {} is {} unit; --relation {} is {} (use {})", unit,
                                 is_angle_unit ? "an angle" : "a length", o.relation,
                                 length ? "a length" : "an angle",
                                 length ? "mm, cm, m or km" : "deg or rad"));
  c.unit = unit;
  if (angle) {
    c.name = "angle_" + unit;
    c.scale = unit == "deg" ? 180.0 / std::numbers::pi : 1.0;
    return;
  }
  for (const auto& [name, per_metre] : kLengths)
    if (unit == name) c.scale = per_metre;
  if (unit != "m") c.name += "_" + unit;
}

}  // namespace

RelationChoice parse_relation(const TrajectoryOptions& o) {
  RelationChoice c;
  if (o.relation == "trans") {
    c.relation = PoseRelation::translation;
    c.name = "trans";
    c.unit = "m";
  } else if (o.relation == "rot") {
    c.relation = PoseRelation::rotation;
    c.name = "rot";
  } else if (o.relation == "full") {
    c.relation = PoseRelation::full;
    c.name = "full";
  } else if (o.relation == "angle") {
    c.relation = PoseRelation::angle;
    c.name = o.common.degrees ? "angle_deg" : "angle_rad";
    c.scale = o.common.degrees ? 180.0 / std::numbers::pi : 1.0;
    c.unit = o.common.degrees ? "deg" : "rad";
  } else if (o.relation == "dist" || o.relation == "dist_ratio") {
    c.measure = o.relation == "dist" ? RelationChoice::Measure::distance
                                     : RelationChoice::Measure::distance_ratio;
    c.name = o.relation;
    c.unit = o.relation == "dist" ? "m" : "%";
  } else {
    throw UsageError(
        fmt::format("--relation: unknown relation '{}' (trans, rot, full, angle, dist, dist_ratio)",
                    o.relation));
  }
  if (!o.change_unit.empty()) change_unit(o, c);
  return c;
}

namespace {

RowSpec trajectory_spec(const std::string& columns, const char* option, bool timed) {
  RowSpec spec;
  spec.time = timed;
  spec.rotation_columns = columns;
  spec.rotation_option = option;
  if (std::string_view(option) == "--columns-b") spec.from_option = "--from-b";
  spec.json_strings_are_numbers = true;
  return spec;
}

/// REF's (`est` false) or EST's representation: --from, or for EST --from-b when given.
Representation trajectory_rep(const TrajectoryOptions& o, bool est) {
  return resolve_representation(est && !o.from_b.empty() ? o.from_b : o.common.from,
                                o.common.degrees, est ? "--from-b" : "--from");
}

/// REF's (`est` false) or EST's time unit, in units per second: --time-unit, or for EST
/// --time-unit-b when given. Throws UsageError for a unit that is not s, ms, us or ns.
double trajectory_time_unit(const TrajectoryOptions& o, bool est) {
  const std::string& unit = est && !o.time_unit_b.empty() ? o.time_unit_b : o.time_unit;
  double units_per_second = 1.0;
  if (!parse_time_unit(unit, units_per_second))
    throw UsageError(fmt::format("{}: unknown unit '{}' (s, ms, us, ns)",
                                 est ? "--time-unit-b" : "--time-unit", unit));
  return units_per_second;
}

/// a >= b, exactly (a difference beyond int64 is decided by the integer parts).
bool not_before(const Timestamp& a, const Timestamp& b) {
  const std::optional<double> d = seconds_since(a, b, 1.0);
  return d ? *d >= 0.0 : a.whole > b.whole;
}

/// --t-start or --t-end as a time in REF's unit; nullopt when not given. Throws UsageError.
std::optional<Timestamp> time_bound(const std::string& text, const char* option) {
  if (text.empty()) return std::nullopt;
  Timestamp t;
  if (!parse_timestamp(text, t))
    throw UsageError(fmt::format("{}: {}", option, timestamp_error(text)));
  return t;
}

/// `t` is inside [start, end] (an empty bound is open), compared exactly in the input's unit.
bool in_time_range(const Timestamp& t, const TimeRange& range) {
  return (!range.start || not_before(t, *range.start)) && (!range.end || not_before(*range.end, t));
}

/// The data row's time is inside the range (in_time_range). Resolves the source's layout at its
/// first data row.
bool in_time_range(RowSource& source, const Row& row, const TimeRange& range) {
  if (!range.limited()) return true;
  if (!source.has_layout()) source.resolve_layout(row);
  return in_time_range(source.time(row), range);
}

/// What --t-start/--t-end do to `traj`'s rows (`inside` of them kept, `outside` left out): a
/// note when they leave out none, an error when they leave out every one.
void report_time_range(const Trajectory& traj, std::size_t inside, std::size_t outside,
                       Context& ctx) {
  if (inside > 0 && outside == 0)
    ctx.diag.note(
        fmt::format("--t-start/--t-end leave out none of the {} rows of {} (its times "
                    "run from {} to {})",
                    inside, traj.name(), traj.first_time, traj.last_time));
  if (inside == 0 && outside > 0)
    throw io::ParseError(traj.name(), 0, "",
                         fmt::format("none of its {} rows is inside --t-start/--t-end", outside));
}

/// REF's rows that --t-start and --t-end leave in. Throws UsageError.
TimeRange time_range(const TrajectoryOptions& o) {
  const TimeRange r{time_bound(o.t_start, "--t-start"), time_bound(o.t_end, "--t-end")};
  if (r.limited() && o.by_index)
    throw UsageError("--t-start and --t-end select REF's rows by time; --by-index rows have none");
  if (r.start && r.end && !not_before(*r.end, *r.start))
    throw UsageError(fmt::format("--t-start {} is after --t-end {}", o.t_start, o.t_end));
  return r;
}

/// REF's or EST's row source, its poses read as `rep`, its messages to `ctx`.
std::unique_ptr<RowSource> open_trajectory_source(const TrajectoryOptions& o, bool est,
                                                  const Representation& rep, Context& ctx) {
  RowSpec spec = trajectory_spec(est ? o.columns_b : o.common.columns,
                                 est ? "--columns-b" : "--columns", !o.by_index);
  if (spec.time) {
    spec.time_units_per_second = trajectory_time_unit(o, est);
    spec.time_unit_option = est ? "--time-unit-b" : "--time-unit";
  }
  return std::make_unique<RowSource>(open_row_input(o.files[est ? 1 : 0], ctx), o.common, rep,
                                     std::move(spec), ctx);
}

/// `t` (in `from` units per second) in REF's unit, for REF's time line.
Timestamp in_ref_unit(const Trajectory& traj, const Row& row, const Timestamp& t,
                      double ref_units_per_second) {
  const std::optional<Timestamp> converted =
      convert_time_unit(t, traj.units_per_second, ref_units_per_second);
  if (!converted)
    traj.source->fail(
        row, 0,
        fmt::format("time {} {} does not fit in {} (|t| < 9e18)", row.time_text,
                    time_unit_name(traj.units_per_second), time_unit_name(ref_units_per_second)));
  return *converted;
}

}  // namespace

bool regular_file(const std::string& path) {
  struct stat st;
  return path != "-" && ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

namespace {

/// Row `row`'s time checked against the previous row's: decreasing times are an error at their
/// line, repeated ones are counted; the first and last times are kept. Returns its seconds since
/// REF's first time (`axis`, whose origin the first time of all sets).
double checked_time(Trajectory& traj, const Row& row, TimeAxis& axis, double ref_ups,
                    TrajectoryReader::Repeats& repeats) {
  const Timestamp stamp = traj.source->time(row);
  const Timestamp in_ref = in_ref_unit(traj, row, stamp, ref_ups);
  if (!axis.has_origin()) axis.set_origin(in_ref);
  const std::optional<double> t_s = axis.relative(in_ref);
  if (!t_s)
    traj.source->fail(row, 0, fmt::format("time {} is too far from the first time", row.time_text));
  // The order is checked on the input's own times (against the previous row's, in its unit):
  // EST's times on REF's time line may all round to one double when the units are mixed up.
  const bool first = traj.rows == 0;
  const std::optional<double> own = first ? 0.0 : seconds_since(stamp, traj.last_stamp, 1.0);
  if (!own)
    traj.source->fail(row, 0,
                      fmt::format("time {} is too far from the previous row's", row.time_text));
  if (!first && *own <= 0.0) {
    if (*own < 0.0)
      traj.source->fail(row, 0,
                        fmt::format("time {} is before the previous row's (line {})", row.time_text,
                                    traj.last_line));
    if (repeats.count++ == 0) repeats.first_line = row.line;
  }
  if (first) traj.first_stamp = stamp;
  traj.last_stamp = stamp;
  if (traj.first_time.empty()) traj.first_time = row.time_text;
  traj.last_time = row.time_text;
  return *t_s;
}

}  // namespace

bool TrajectoryReader::next_data_row() {
  while (traj_.source->next(row_)) {
    if (row_.kind != Row::Kind::data) continue;
    if (timed_ && !in_time_range(*traj_.source, row_, traj_.time_range)) {
      ++traj_.rows_outside;
      continue;
    }
    return true;
  }
  return false;
}

double TrajectoryReader::read_row() {
  if (!traj_.source->has_layout()) traj_.source->resolve_layout(row_);
  traj_.source->decode(row_);
  const double t_s = timed_ ? checked_time(traj_, row_, axis_, ref_ups_, repeats_) : 0.0;
  ++traj_.rows;
  traj_.last_line = row_.line;
  return t_s;
}

void TrajectoryReader::finish(Context& ctx) {
  if (repeats_.count > 0)
    ctx.diag.note(fmt::format("{}:{}: {} repeated time{} kept (a time equal to the previous row's)",
                              traj_.name(), repeats_.first_line, repeats_.count,
                              repeats_.count == 1 ? "" : "s"));
  if (traj_.time_range.limited()) report_time_range(traj_, traj_.rows, traj_.rows_outside, ctx);
  if (traj_.rows == 0)
    throw io::ParseError(traj_.name(), 0, "", "no data row: nothing to evaluate");
}

bool TrajectoryReader::next(Context& ctx, double& t_s) {
  if (!next_data_row()) {
    finish(ctx);
    return false;
  }
  t_s = read_row();
  return true;
}

namespace {

/// REF's first time on the time line both inputs share, from the thread that reads REF to the
/// one that reads EST: EST's times are relative to it. And REF's failure, which stops EST.
class SharedOrigin {
 public:
  /// REF: the axis has its origin (true), or REF ended without one (false: EST stops).
  void publish(bool known) {
    if (published_) return;
    published_ = true;
    promise_.set_value(known);
  }
  /// REF failed: EST stops at its next row (its result is not used).
  void cancel() {
    cancelled_.store(true, std::memory_order_relaxed);
    publish(false);
  }
  /// EST: waits for publish(); false when REF ended without an origin.
  bool wait() {
    if (!waited_) known_ = future_.get(), waited_ = true;
    return known_;
  }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::promise<bool> promise_;
  std::future<bool> future_ = promise_.get_future();
  std::atomic<bool> cancelled_{false};
  bool published_ = false;               // REF's thread only
  bool waited_ = false, known_ = false;  // EST's thread only
};

/// EST's thread stops: REF failed, or ended without a first time (REF's error is the one thrown).
struct EstStopped {};

/// Reads every data row of `traj` (a TrajectoryReader's arguments): poses, and times (stamps if
/// keep_stamps, t_s, texts if keep_time_texts) unless --by-index. With `origin`, REF publishes
/// the axis' origin once it is set (and EST waits for it before its first row). The reader and
/// its row are on the stack of the thread that reads: the two threads write no shared cache line
/// per row (two readers side by side cost the two-thread read of 1M + 1M rows 8%).
void read_rows(Trajectory& traj, TimeAxis& axis, double ref_ups, bool timed, Context& ctx,
               SharedOrigin* origin = nullptr, bool publishes = false) {
  TrajectoryReader reader(traj, axis, ref_ups, timed);
  while (reader.next_data_row()) {
    if (origin && !publishes && (origin->cancelled() || (reader.timed() && !origin->wait())))
      throw EstStopped{};
    const double t_s = reader.read_row();
    traj.poses.push_back(reader.row().pose);
    if (!reader.timed()) continue;
    if (origin && publishes) origin->publish(true);
    if (traj.keep_stamps) traj.stamps.push_back(traj.last_stamp);
    traj.t_s.push_back(t_s);
    if (traj.keep_time_texts) {
      traj.time_texts.append(reader.row().fields[0]);
      if (traj.time_texts.size() > UINT32_MAX)
        traj.source->fail(reader.row(), 0, "the time texts exceed 4 GiB");
      traj.time_ends.push_back(static_cast<std::uint32_t>(traj.time_texts.size()));
    }
  }
  reader.finish(ctx);
}

}  // namespace

Context& open_trajectories(const TrajectoryOptions& o, Context& ctx, Trajectory& ref,
                           Trajectory& est, bool record_est) {
  const Representation from_ref = trajectory_rep(o, false);
  const Representation from_est = trajectory_rep(o, true);
  ref.units_per_second = trajectory_time_unit(o, false);
  est.units_per_second = trajectory_time_unit(o, true);
  Context* est_ctx = &ctx;
  est.repeats_ref = o.files.size() == 2 && o.files[0] == o.files[1] && o.files[0] != "-" &&
                    (o.from_b.empty() || o.from_b == o.common.from) &&
                    (o.columns_b.empty() || o.columns_b == o.common.columns) &&
                    (o.time_unit_b.empty() || o.time_unit_b == o.time_unit);
  if (record_est || est.repeats_ref) {
    est.own_diag = std::make_unique<Diagnostics>(Diagnostics::recorder());
    est.own_ctx = std::make_unique<Context>(Context{ctx.out, *est.own_diag, ctx.open});
    est_ctx = est.own_ctx.get();
  }
  ref.time_range = time_range(o);
  ref.source = open_trajectory_source(o, false, from_ref, ctx);
  est.source = open_trajectory_source(o, true, from_est, *est_ctx);
  return *est_ctx;
}

void replay_est_messages(Trajectory& est, Context& ctx) {
  if (est.own_diag && !est.repeats_ref) est.own_diag->replay_into(ctx.diag);
}

void check_row_counts(const Trajectory& ref, const Trajectory& est) {
  if (ref.rows != est.rows)
    throw io::ParseError(ref.rows < est.rows ? ref.name() : est.name(), 0, "",
                         fmt::format("--by-index: {} has {} row{} and {} has {}", ref.name(),
                                     ref.rows, ref.rows == 1 ? "" : "s", est.name(), est.rows));
}

std::optional<std::size_t> count_data_rows(const TrajectoryOptions& o, Context& ctx, bool est) {
  Diagnostics discarded = Diagnostics::recorder();  // never replayed
  Context quiet{ctx.out, discarded, ctx.open};
  try {
    const std::unique_ptr<RowSource> source =
        open_trajectory_source(o, est, trajectory_rep(o, est), quiet);
    const TimeRange range = est ? TimeRange{} : time_range(o);  // as REF's reader applies it
    Row row;
    std::size_t rows = 0;
    while (source->next(row)) {
      if (row.kind != Row::Kind::data) continue;
      if (!source->has_layout()) source->resolve_layout(row);  // later comments are not held
      if (!in_time_range(*source, row, range)) continue;
      ++rows;
    }
    return rows;
  } catch (const std::exception&) {
    return std::nullopt;  // the pass that reads the rows reports it
  }
}

void note_left_out(Context& ctx, const Trajectory& ref, std::size_t left_out,
                   const Trajectory& est) {
  ctx.diag.note(
      fmt::format("{}: {} of {} rows outside the times of {} left out "
                  "(--assoc interpolate)",
                  ref.name(), left_out, ref.rows, est.name()));
}

namespace {

/// --motion-filter D,A: the distance in metres and the angle in radians.
std::pair<double, double> motion_thresholds(const TrajectoryOptions& o) {
  std::vector<double> v;
  std::string bad;
  if (!parse_number_list(*o.motion_filter, v, bad) || v.size() != 2 ||
      !(v[0] >= 0.0 && std::isfinite(v[0])) || !(v[1] >= 0.0 && std::isfinite(v[1])))
    throw UsageError(fmt::format(
        "--motion-filter: give D,A, a distance in metres and an angle in degrees, each >= 0 "
        "(as evo's --motion_filter 0.1 5), not '{}'",
        io::printable(*o.motion_filter)));
  return {v[0], v[1] * std::numbers::pi / 180.0};
}

/// Keeps the rows `ids` (increasing) of a trajectory read whole, times and texts included.
void keep_rows(Trajectory& traj, const std::vector<std::size_t>& ids) {
  if (ids.size() == traj.poses.size()) return;
  const bool timed = !traj.t_s.empty();
  std::string texts;
  std::vector<std::uint32_t> ends;
  for (std::size_t n = 0; n < ids.size(); ++n) {
    const std::size_t k = ids[n];
    traj.poses[n] = traj.poses[k];
    if (!timed) continue;
    traj.t_s[n] = traj.t_s[k];
    if (traj.keep_stamps) traj.stamps[n] = traj.stamps[k];
    if (traj.keep_time_texts) {
      texts.append(traj.time_text(k));
      ends.push_back(static_cast<std::uint32_t>(texts.size()));
    }
  }
  traj.poses.resize(ids.size());
  traj.rows = ids.size();
  if (!timed) return;
  traj.t_s.resize(ids.size());
  if (traj.keep_stamps) {
    traj.stamps.resize(ids.size());
    traj.first_stamp = traj.stamps.front();
    traj.last_stamp = traj.stamps.back();
  }
  if (traj.keep_time_texts) {
    traj.time_texts = std::move(texts);
    traj.time_ends = std::move(ends);
    traj.first_time = std::string(traj.time_text(0));
    traj.last_time = std::string(traj.time_text(ids.size() - 1));
  }
}

/// --downsample, then --motion-filter (`motion`: its distance in metres and angle in radians),
/// of one trajectory read whole (evo's order).
void reduce_trajectory(const TrajectoryOptions& o,
                       const std::optional<std::pair<double, double>>& motion, Trajectory& traj) {
  if (o.downsample > 0) keep_rows(traj, downsample_ids(traj.poses.size(), o.downsample));
  if (motion) keep_rows(traj, motion_filter_ids(traj.poses, motion->first, motion->second));
}

/// REF cut to --t-start/--t-end after its reduction (evo cuts after it downsamples), with the
/// messages of a cut while reading (report_time_range).
void cut_to_time_range(Trajectory& ref, const TimeRange& range, Context& ctx) {
  std::vector<std::size_t> ids;
  for (std::size_t k = 0; k < ref.stamps.size(); ++k)
    if (in_time_range(ref.stamps[k], range)) ids.push_back(k);
  const std::size_t outside = ref.stamps.size() - ids.size();
  report_time_range(ref, ids.size(), outside, ctx);        // throws when none is inside
  if (ids.front() != 0) ref.origin_time = ref.first_time;  // t_s stays on its time line
  keep_rows(ref, ids);
  ref.rows_outside = outside;
}

}  // namespace

void read_trajectories(const TrajectoryOptions& o, Context& ctx, Trajectory& ref, Trajectory& est) {
  // EST on a second thread: two files on disk (a pipe or a terminal is read only after REF, as
  // one thread would: REF's error must not wait for input that may never end).
  const bool two_threads =
      resolve_threads(o.common.threads) > 1 && regular_file(o.files[0]) && regular_file(o.files[1]);
  const bool reduce = o.downsample > 0 || o.motion_filter.has_value();
  std::optional<std::pair<double, double>> motion;  // before any input is read: a usage error
  if (reduce) {
    if (o.motion_filter) {
      motion = motion_thresholds(o);
      if (o.by_index)
        throw UsageError(
            "--motion-filter: rows without times (--by-index) cannot be filtered: the rows "
            "would no longer pair in order (evo refuses it too)");
    }
    // Every row's time and text: the reduction and the time range keep some of them.
    ref.keep_stamps = est.keep_stamps = true;
    ref.keep_time_texts = est.keep_time_texts = true;
  }
  Context& est_ctx = open_trajectories(o, ctx, ref, est, two_threads);
  // Reduced first, then cut to --t-start/--t-end (evo's order): REF is read whole.
  const TimeRange range = ref.time_range;
  if (reduce) ref.time_range = TimeRange{};
  // Both time lines in seconds since REF's first time, EST's converted to REF's unit first.
  TimeAxis axis(ref.units_per_second);
  const double ref_ups = ref.units_per_second;
  if (!two_threads) {
    read_rows(ref, axis, ref_ups, !o.by_index, ctx);
    read_rows(est, axis, ref_ups, !o.by_index, est_ctx);
  } else {
    SharedOrigin origin;
    std::exception_ptr est_failure;
    std::thread est_thread([&] {
      try {
        read_rows(est, axis, ref_ups, !o.by_index, est_ctx, &origin, false);
      } catch (...) {
        est_failure = std::current_exception();
      }
    });
    try {
      read_rows(ref, axis, ref_ups, !o.by_index, ctx, &origin, true);
    } catch (...) {
      origin.cancel();
      est_thread.join();
      throw;  // REF's error; EST's messages are dropped, as if it had not been read
    }
    origin.publish(false);  // REF without a timed row (--by-index): nothing to wait for
    est_thread.join();
    replay_est_messages(est, ctx);
    if (est_failure) std::rethrow_exception(est_failure);
  }
  if (o.by_index) check_row_counts(ref, est);
  if (!reduce) return;
  reduce_trajectory(o, motion, ref);
  reduce_trajectory(o, motion, est);
  if (range.limited()) cut_to_time_range(ref, range, ctx);
}

void no_pair(const TrajectoryOptions& o, const Trajectory& ref, const Trajectory& est) {
  const std::string none =
      o.assoc == "interpolate"
          ? fmt::format(
                "no time of {} is inside the times of {} (--assoc interpolate, --offset "
                "{} s)",
                ref.name(), est.name(), o.offset_s)
          : fmt::format("no pose of {} is within --max-dt {} s of a pose of {} (--offset {} s)",
                        est.name(), o.max_dt_s, ref.name(), o.offset_s);
  std::string what =
      fmt::format("{}: {} spans {} to {} {}, {} spans {} to {} {}", none, ref.name(),
                  ref.first_time, ref.last_time, time_unit_name(ref.units_per_second), est.name(),
                  est.first_time, est.last_time, time_unit_name(est.units_per_second));
  const std::optional<Timestamp> est_first =
      convert_time_unit(est.first_stamp, est.units_per_second, ref.units_per_second);
  if (est_first) {
    const std::optional<UnitMismatch> m = detect_unit_mismatch(
        ref.first_stamp, *est_first, ref.units_per_second, est.units_per_second);
    if (m)
      what += fmt::format(
          "; the times look like different units: give each its unit, e.g. --time-unit {} "
          "--time-unit-b {}",
          time_unit_name(m->units_per_second_a), time_unit_name(m->units_per_second_b));
  }
  throw io::ParseError(est.name(), 0, "", what);
}

namespace {

Similarity compute_alignment(const TrajectoryOptions& o, const Trajectory& ref,
                             const Trajectory& est, const std::vector<AssociatedPair>& pairs) {
  if (o.align == "none") return Similarity{};
  // On the first pose alone (rpg's align_num_frames 1) se3 is the origin alignment (rpg's
  // alignSE3Single), posyaw the yaw between the first orientations (alignPositionYawSingle).
  if (o.align == "origin" || (o.n_to_align == 1 && o.align == "se3"))
    return origin_alignment(ref.poses[pairs.front().ref], est.poses[pairs.front().est]);
  const std::size_t n = o.n_to_align == 0 ? pairs.size() : std::min(o.n_to_align, pairs.size());
  if (o.n_to_align == 1 && o.align == "posyaw") {
    const std::optional<Similarity> s =
        posyaw_origin_alignment(ref.poses[pairs.front().ref], est.poses[pairs.front().est]);
    if (!s)
      throw io::ParseError(est.name(), 0, "",
                           "posyaw alignment on the first pose (--n-to-align 1): the first "
                           "orientations differ by a half turn about a horizontal axis, so every "
                           "yaw is as good");
    return *s;
  }
  const MatchedPositions matched{ref.poses, est.poses, std::span(pairs).first(n)};
  const bool scale_only = o.align == "scale";  // evo's -s without -a: sim3's scale alone
  const bool rigid3 = o.align == "se3" || o.align == "sim3" || scale_only;
  if (rigid3 && n < 3)
    throw io::ParseError(
        est.name(), 0, "",
        fmt::format("{} alignment needs at least 3 matched pairs, got {}", o.align, n));
  std::optional<Similarity> s =
      rigid3 ? umeyama_alignment(matched, o.align != "se3") : posyaw_alignment(matched);
  if (!s)
    throw io::ParseError(
        est.name(), 0, "",
        fmt::format("{} alignment: the {} matched positions are degenerate ({}): the alignment is "
                    "not determined",
                    o.align, n, rigid3 ? "all equal or on one line" : "all equal in x and y"));
  if (scale_only) *s = Similarity{Quat::Identity(), Vec3::Zero(), s->scale};
  return *s;
}

}  // namespace

void print_alignment(const TrajectoryOptions& o, Context& ctx, const Similarity& s,
                     std::size_t pairs, std::size_t ref_rows, std::size_t est_rows) {
  ctx.diag.line(fmt::format("rotkit: {} pairs matched ({} rows of REF, {} of EST)", pairs, ref_rows,
                            est_rows));
  const Mat3 r = s.rotation.toRotationMatrix();
  ctx.diag.line(fmt::format("rotkit: alignment {}: p_ref = s R p_est + t", o.align));
  for (int i = 0; i < 3; ++i)
    ctx.diag.line(fmt::format("rotkit:   R[{}] = {} {} {}", i, r(i, 0), r(i, 1), r(i, 2)));
  ctx.diag.line(fmt::format("rotkit:   t = {} {} {}", s.translation.x(), s.translation.y(),
                            s.translation.z()));
  ctx.diag.line(fmt::format("rotkit:   s = {}", s.scale));
  if (!o.project_to_plane.empty())
    ctx.diag.line(fmt::format("rotkit: REF and EST projected to the {} plane after the alignment",
                              o.project_to_plane));
}

namespace {

/// --assoc interpolate: EST replaced by its poses interpolated at the REF times inside its span
/// (slerp and linear, core/slerp.hpp), with REF's times; pair k is REF's row and new EST row k.
std::vector<AssociatedPair> interpolate_est(const TrajectoryOptions& o, Context& ctx,
                                            const Trajectory& ref, Trajectory& est) {
  const std::vector<InterpolatedPair> at = associate_interpolated(ref.t_s, est.t_s, o.offset_s);
  if (at.empty()) return {};
  std::vector<AssociatedPair> pairs(at.size());
  std::vector<Pose> poses(at.size());
  const bool keep_stamps = est.keep_stamps && ref.keep_stamps;  // rpe's pairs by time
  std::vector<Timestamp> stamps(keep_stamps ? at.size() : 0);
  std::vector<double> t_s(at.size());
  for (std::size_t k = 0; k < at.size(); ++k) {
    const InterpolatedPair& p = at[k];
    poses[k] = interpolate(est.poses[p.est0], est.poses[p.est1], p.fraction);
    if (keep_stamps) stamps[k] = ref.stamps[p.ref];
    t_s[k] = ref.t_s[p.ref];
    pairs[k] = {p.ref, k};
  }
  if (at.size() < ref.size()) note_left_out(ctx, ref, ref.size() - at.size(), est);
  est.poses = std::move(poses);
  est.stamps = std::move(stamps);
  est.t_s = std::move(t_s);
  est.units_per_second = ref.units_per_second;
  return pairs;
}

std::vector<AssociatedPair> associate(const TrajectoryOptions& o, Context& ctx,
                                      const Trajectory& ref, Trajectory& est) {
  if (o.by_index) {
    std::vector<AssociatedPair> pairs(ref.size());
    for (std::size_t k = 0; k < pairs.size(); ++k)
      pairs[k] = {k, k};
    return pairs;
  }
  // Before interpolation replaces EST's times: the message names the times as read.
  std::vector<AssociatedPair> pairs;
  if (o.assoc == "interpolate")
    pairs = interpolate_est(o, ctx, ref, est);
  else if (o.assoc == "tum")
    pairs = associate_unique(ref.t_s, est.t_s, o.max_dt_s, o.offset_s);
  else
    pairs = associate_nearest(ref.t_s, est.t_s, o.max_dt_s, o.offset_s);
  if (pairs.empty()) no_pair(o, ref, est);
  return pairs;
}

}  // namespace

std::optional<ProjectionPlane> projection_plane(const TrajectoryOptions& o) {
  if (o.project_to_plane.empty()) return std::nullopt;
  const std::optional<ProjectionPlane> plane = parse_projection_plane(o.project_to_plane);
  if (!plane)
    throw UsageError(fmt::format("--project-to-plane: '{}' is not xy, xz or yz",
                                 io::printable(o.project_to_plane)));
  return plane;
}

Association associate_and_align(const TrajectoryOptions& o, Context& ctx, Trajectory& ref,
                                Trajectory& est) {
  Association a;
  a.pairs = associate(o, ctx, ref, est);
  a.alignment = compute_alignment(o, ref, est, a.pairs);
  // Every row of EST is moved once (a row matched twice is one pose).
  if (o.align != "none")
    for (Pose& pose : est.poses)
      pose = apply_similarity(a.alignment, pose);
  // After the alignment, as evo: the metric (and rpe's pairs) on the projected poses.
  if (const std::optional<ProjectionPlane> plane = projection_plane(o))
    for (std::vector<Pose>* poses : {&ref.poses, &est.poses})
      for (Pose& pose : *poses)
        pose = project_to_plane(pose, *plane);
  if (o.verbose) print_alignment(o, ctx, a.alignment, a.pairs.size(), ref.size(), est.size());
  return a;
}

ErrorRows::ErrorRows(const TrajectoryOptions& o, Context& ctx, const Trajectory& ref, bool timed,
                     std::string error_name)
    : ref_(ref),
      timed_(timed),
      error_name_(std::move(error_name)),
      sink_(o.common, Representation{}, ctx) {
  sink_.set_time_output(resolve_time_output(o.time_unit_out, ref.units_per_second));
}

void ErrorRows::open() {
  if (opened_) return;
  opened_ = true;
  sink_.open(*ref_.source);
  const std::vector<std::string>& names = ref_.source->field_names();
  if (timed_)
    sink_.write_headers(
        *ref_.source,
        {names.empty() ? "" : sink_.time_name(ref_.source->field_title(0)), error_name_},
        HeaderLines::names_only);
  else
    sink_.write_headers(*ref_.source, {error_name_}, HeaderLines::names_only);
}

void ErrorRows::write(std::string_view time_field, double error) {
  open();
  sink_.begin_row();
  if (timed_) sink_.time_field(time_field, ref_.source->is_json());
  sink_.number_field(error);
  sink_.end_row();
}

void write_errors(const TrajectoryOptions& o, Context& ctx, const Trajectory& ref,
                  const TimeRow& time_row, const std::vector<double>& errors,
                  const std::string& error_name) {
  if (!o.summary) {
    const bool timed = ref.keep_time_texts && !ref.time_ends.empty();  // not --by-index
    ErrorRows rows(o, ctx, ref, timed, error_name);
    rows.open();
    for (std::size_t k = 0; k < errors.size(); ++k)
      rows.write(timed ? ref.time_text(time_row(k)) : std::string_view(), errors[k]);
    rows.finish();
    return;
  }
  RowSink sink(o.common, Representation{}, ctx);
  sink.set_time_output(resolve_time_output(o.time_unit_out, ref.units_per_second));
  sink.open(*ref.source);
  sink.write_names(statistics_names());
  sink.begin_row();
  write_statistics(sink, summarize(errors));
  sink.end_row();
  sink.finish();
}

std::vector<std::string> statistics_names(std::vector<std::string> leading) {
  for (const char* name : {"count", "rmse", "mean", "median", "std", "min", "max", "sse"})
    leading.emplace_back(name);
  return leading;
}

void write_statistics(RowSink& sink, const SummaryStatistics& s) {
  sink.text_field(std::to_string(s.count), false);
  for (double x : {s.rms, s.mean, s.median, s.std, s.min, s.max, s.sse})
    sink.number_field(x);
}

}  // namespace rotkit::cli

namespace rotkit::cli {

namespace {

io::PlotSpec error_over_time(const Trajectory& ref, const TimeRow& time_row,
                             const std::vector<double>& errors, const std::string& error_name,
                             const std::string& label) {
  const bool timed = ref.t_s.size() == ref.size();  // not --by-index
  std::vector<double> t(errors.size());
  for (std::size_t k = 0; k < errors.size(); ++k)
    t[k] = timed ? ref.t_s[time_row(k)] : static_cast<double>(k);
  io::PlotSeries s;
  s.name = error_name;
  s.y = errors;
  io::PlotSpec spec = time_series_plot(std::move(t), "", {std::move(s)}, label, "");
  spec.xlabel = timed ? fmt::format("t [s] since {}",
                                    ref.origin_time.empty() ? ref.first_time : ref.origin_time)
                      : "pair";
  const SummaryStatistics st = summarize(errors);
  spec.levels = {{"mean " + legend_number(st.mean), st.mean},
                 {"median " + legend_number(st.median), st.median},
                 {"RMSE " + legend_number(st.rms), st.rms}};
  return spec;
}

io::PlotSpec error_map(const Trajectory& ref, const Trajectory& est, const EstRow& est_row,
                       const std::vector<double>& errors, const std::string& label, bool aligned) {
  const Plane plane = parse_plane("xy");
  io::PlotSpec spec;
  spec.equal_aspect = true;
  io::PlotSeries r = trajectory_series(ref.poses, plane, "REF");  // the title names the files
  r.colour = "#c51b7d";                                           // not on the colour map
  spec.series.push_back(std::move(r));
  io::PlotColoured c;
  c.name = aligned ? "EST, aligned" : "EST";
  for (std::size_t k = 0; k < errors.size(); ++k) {
    const Vec3& p = est.poses[est_row(k)].translation;
    c.x.push_back(p[plane.u]);
    c.y.push_back(p[plane.v]);
  }
  c.value = errors;
  c.value_label = label;
  spec.coloured.push_back(std::move(c));
  spec.xlabel = "x [m]";
  spec.ylabel = "y [m]";
  return spec;
}

}  // namespace

void write_error_plots(const TrajectoryOptions& o, Context& ctx, const Trajectory& ref,
                       const Trajectory& est, const TimeRow& time_row, const EstRow& est_row,
                       const std::vector<double>& errors, const std::string& error_name,
                       const std::string& unit, const std::string& what) {
  const std::string label = unit.empty() ? error_name : error_name + " [" + unit + "]";
  const std::string title =
      fmt::format("{} of {} against {}{}", what, short_name(est.name()), short_name(ref.name()),
                  o.align == "none" ? "" : " (" + o.align + " aligned)");
  if (!o.plot_path.empty()) {
    io::PlotSpec spec = error_over_time(ref, time_row, errors, error_name, label);
    spec.title = title;
    write_plot(o.plot_path, spec, ctx);
  }
  if (!o.plot_map_path.empty()) {
    io::PlotSpec spec = error_map(ref, est, est_row, errors, label, o.align != "none");
    spec.title = title;
    write_plot(o.plot_map_path, spec, ctx);
  }
}

}  // namespace rotkit::cli
