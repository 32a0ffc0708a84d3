#pragma once
/// What the trajectory evaluation subcommands (ape, rpe) share: their options (diff's input
/// options, association, alignment, relation), reading REF and EST whole with the row source
/// (or row by row: TrajectoryReader, for ape's streaming path in cli/trajectory_stream.hpp),
/// associating them by time (core/association.hpp), aligning EST (core/alignment.hpp), and
/// writing per-pair errors or their summary with the row sink.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/common.hpp"
#include "cli/row_sink.hpp"
#include "cli/row_source.hpp"
#include "core/alignment.hpp"
#include "core/association.hpp"
#include "core/plane_projection.hpp"
#include "core/pose_error.hpp"
#include "core/statistics.hpp"
#include "core/timestamp.hpp"
#include "core/types.hpp"

namespace rotkit::cli {

/// The default representation of REF and EST: the TUM layout after the time.
inline constexpr const char* kTrajectoryFrom = "pose:xyzw";

struct TrajectoryOptions {
  CommonOptions common;  ///< --from, --columns, --degrees, input, output and check options of REF
  std::string from_b;    ///< empty: --from
  std::string columns_b;
  std::string time_unit = "s";  ///< REF's times (and EST's unless --time-unit-b)
  std::string time_unit_b;      ///< empty: --time-unit
  std::string time_unit_out;    ///< ape, rpe: --time-unit-out; empty: REF's times copied
  std::string t_start;          ///< --t-start: REF's rows before it are left out (evo's --t_start)
  std::string t_end;            ///< --t-end: REF's rows after it are left out
  /// --downsample N (evo's): both inputs reduced to at most N evenly spaced rows; 0: not given.
  std::size_t downsample = 0;
  /// --motion-filter D,A (evo's, A in degrees): the rows of both inputs that moved D metres or
  /// turned A degrees since the last row kept; nullopt: not given.
  std::optional<std::string> motion_filter;
  double max_dt_s = 0.01;
  double offset_s = 0.0;
  std::string assoc = "nearest";  ///< nearest (evo's) or interpolate
  bool by_index = false;          ///< rows paired in order, no time field
  std::string align = "none";
  std::size_t n_to_align = 0;  ///< 0: every pair
  /// --project-to-plane: xy, xz or yz (core/plane_projection.hpp), after the alignment; empty:
  /// none.
  std::string project_to_plane;
  std::string relation = "trans";
  /// --change-unit (evo's --change_unit): the errors' unit, mm cm m km (trans, dist) or deg rad
  /// (angle); empty: m, and rad or deg as --degrees says.
  std::string change_unit;
  bool summary = false;
  bool verbose = false;
  std::vector<std::string> files;
  std::string plot_path;      ///< --plot: the errors over time (empty: none)
  std::string plot_map_path;  ///< --plot-map: REF with EST coloured by its error (empty: none)
};

/// Registers the shared options on `app`, in --help's order: inputs and association, then with
/// `evaluation` (ape, rpe) --align, --relation, --summary and --verbose.
void add_trajectory_options(CLI::App& app, TrajectoryOptions& o, bool evaluation = true);

/// --t-start and --t-end as times in REF's unit; a bound not given is open.
struct TimeRange {
  std::optional<Timestamp> start, end;
  bool limited() const { return start || end; }
};

/// One input read whole: its poses and exact times in file order, in about 110 bytes a row
/// (REF, with its time texts) or 80 (EST). Streamed (cli/trajectory_stream.hpp), only its source,
/// units, first and last times, row count and last line are set.
struct Trajectory {
  /// EST read on a second thread (read_trajectories): the diagnostics its source reports to, a
  /// recorder replayed after REF's, and the context that holds it. Null otherwise.
  std::unique_ptr<Diagnostics> own_diag;
  std::unique_ptr<Context> own_ctx;
  /// EST is REF's file read the same way (--from-b, --columns-b, --time-unit-b not other than
  /// REF's): its messages, recorded in own_diag, are REF's again and are not replayed.
  bool repeats_ref = false;
  std::unique_ptr<RowSource> source;
  std::vector<Pose> poses;        ///< EST's aligned in place by associate_and_align
  std::vector<Timestamp> stamps;  ///< as read, in the input's --time-unit (if keep_stamps)
  /// Keep every row's exact time in `stamps` (rpe's pairs by time); ape and align need only
  /// first_stamp and last_stamp, 16 bytes a row less.
  bool keep_stamps = true;
  Timestamp first_stamp, last_stamp;  ///< the first and last rows' times as read
  std::vector<double> t_s;            ///< seconds since REF's first time (EST: in REF's time line)
  /// Keep every row's time text (REF of ape and rpe without --summary: its times are copied to
  /// the output).
  bool keep_time_texts = false;
  std::string time_texts;  ///< the raw time fields, concatenated (time_text(k))
  std::vector<std::uint32_t> time_ends;
  std::string first_time, last_time;  ///< the first and last rows' time texts, for messages
  /// The time text of the time line's origin (t_s 0) when it is no longer the first row's: REF
  /// cut to --t-start/--t-end after --downsample or --motion-filter. Empty: first_time.
  std::string origin_time;
  std::size_t rows = 0;  ///< data rows read
  /// REF with --t-start / --t-end: the range its rows are read in (in its own unit), and how
  /// many rows were outside it (skipped, not decoded).
  TimeRange time_range;
  std::size_t rows_outside = 0;
  std::size_t last_line = 0;
  double units_per_second = 1.0;

  const std::string& name() const { return source->input_name(); }
  std::size_t size() const { return poses.size(); }
  /// Row k's time as read. Precondition: keep_time_texts.
  std::string_view time_text(std::size_t k) const {
    const std::size_t begin = k == 0 ? 0 : time_ends[k - 1];
    return std::string_view(time_texts).substr(begin, time_ends[k] - begin);
  }
};

/// REF and EST associated, EST aligned: pair k is REF's row pairs[k].ref and EST's pairs[k].est.
struct Association {
  std::vector<AssociatedPair> pairs;
  Similarity alignment;
};

/// A parsed --relation: the relation, and the output's name suffix (trans, rot, full, angle_rad,
/// angle_deg, dist, dist_ratio) and scale (degrees for the angle with --degrees). dist and
/// dist_ratio (evo's point_distance and point_distance_error_ratio) measure the positions only
/// (core/pose_error.hpp distance_error), not the error pose.
struct RelationChoice {
  enum class Measure { pose, distance, distance_ratio };
  Measure measure = Measure::pose;
  PoseRelation relation = PoseRelation::translation;  ///< Measure::pose
  std::string name;
  double scale = 1.0;
  std::string unit;  ///< of the errors, for plot labels: m, cm, ..., deg, rad, %; "" for rot, full
};
RelationChoice parse_relation(const TrajectoryOptions& o);

/// Reads one input's data rows one at a time (read_trajectories reads each whole with it, ape's
/// streaming path row by row): each row decoded, its time (unless --by-index: `timed` false)
/// checked: a time before the previous row's is an io::ParseError at its line, repeated times
/// are counted (one note at the end); the first and last times and texts, the row count and the
/// last line are kept in the trajectory. Times in seconds since REF's first time (`axis`, in
/// REF's unit, `ref_units_per_second`): REF's first row must be read before EST's.
class TrajectoryReader {
 public:
  TrajectoryReader(Trajectory& traj, TimeAxis& axis, double ref_units_per_second, bool timed)
      : traj_(traj), axis_(axis), ref_ups_(ref_units_per_second), timed_(timed) {}

  /// Moves to the next data row (comments skipped), not decoded yet: false at the end.
  bool next_data_row();
  /// Decodes the data row of next_data_row() (row().pose) and checks its time: returns its
  /// seconds on REF's time line (0 when not timed). Throws io::ParseError at the row.
  double read_row();
  /// At the end of the input: the note of repeated times ("<input>:<line of the first>: 3
  /// repeated times kept ...") to ctx.diag, and io::ParseError "no data row" for an input
  /// without one.
  void finish(Context& ctx);
  /// next_data_row() and read_row() into `t_s`; at the end finish(ctx) and false.
  bool next(Context& ctx, double& t_s);

  const Row& row() const { return row_; }
  bool timed() const { return timed_; }

  /// Repeated times: how many, and the line of the first.
  struct Repeats {
    std::size_t count = 0;
    std::size_t first_line = 0;
  };

 private:
  Trajectory& traj_;
  TimeAxis& axis_;
  double ref_ups_;
  bool timed_;
  Row row_;
  Repeats repeats_;
};

/// Opens REF and EST (o.files) as row sources of their --from, --columns and --time-unit (set in
/// ref and est: source, units_per_second). With `record_est`, or when EST is REF's file read the
/// same way (est.repeats_ref), EST's messages go to a recorder (est.own_diag, replayed with
/// replay_est_messages) through its own context (est.own_ctx). Returns EST's context. Throws
/// UsageError for bad options, io errors for an input that cannot be read.
Context& open_trajectories(const TrajectoryOptions& o, Context& ctx, Trajectory& ref,
                           Trajectory& est, bool record_est);

/// EST's recorded messages (and those it records later) to ctx, unless they are REF's again
/// (est.repeats_ref: the same file read the same way).
void replay_est_messages(Trajectory& est, Context& ctx);

/// --by-index: REF and EST have as many rows, else io::ParseError "--by-index: ref.txt has 4
/// rows and short.txt has 3" (named after the shorter input).
void check_row_counts(const Trajectory& ref, const Trajectory& est);

/// `path` names a regular file (not "-", a pipe, a terminal or a path that does not exist): it
/// can be read twice.
bool regular_file(const std::string& path);

/// The data rows of input o.files[est ? 1 : 0] by a cheap pass: the row source's classification
/// of its lines (headers, comments, data rows) without decoding poses or times; nothing when it
/// fails (its messages are discarded: the pass that reads the rows reports them).
std::optional<std::size_t> count_data_rows(const TrajectoryOptions& o, Context& ctx, bool est);

/// Reads REF and EST (o.files) whole. Throws io::ParseError for bad rows, decreasing times
/// (file:line), times that do not fit; UsageError for bad options. With --threads above 1 and two
/// regular files, EST is read on a second thread while REF is read: the result, the messages and
/// their order, and the error thrown (REF's first) are those of reading REF, then EST.
void read_trajectories(const TrajectoryOptions& o, Context& ctx, Trajectory& ref, Trajectory& est);

/// Associates REF and EST (--max-dt, --offset) and aligns EST's poses in place (--align,
/// --n-to-align), printing the alignment with --verbose; then, with --project-to-plane, projects
/// the poses of both in place (projected). Throws io::ParseError when no pair matches (naming the
/// times each input spans, and a unit mix-up when the first times suggest one), for too few pairs
/// or a degenerate point set.
Association associate_and_align(const TrajectoryOptions& o, Context& ctx, Trajectory& ref,
                                Trajectory& est);

/// --project-to-plane's plane (nullopt without the option): the poses of both inputs are
/// projected into it after the alignment, as evo projects both trajectories.
std::optional<ProjectionPlane> projection_plane(const TrajectoryOptions& o);

/// The error for no matched pair: io::ParseError naming the times each input spans
/// (first_time, last_time), in its unit, and a unit mix-up when the first times suggest one.
[[noreturn]] void no_pair(const TrajectoryOptions& o, const Trajectory& ref, const Trajectory& est);

/// --assoc interpolate's note: `left_out` of REF's rows (ref.rows) were outside EST's times.
void note_left_out(Context& ctx, const Trajectory& ref, std::size_t left_out,
                   const Trajectory& est);

/// -v: the pair count and the rows of each input, then the alignment `s` (R, t, s) on stderr.
void print_alignment(const TrajectoryOptions& o, Context& ctx, const Similarity& s,
                     std::size_t pairs, std::size_t ref_rows, std::size_t est_rows);

/// The per-pair rows of ape and rpe, in REF's output format: a header line of REF's time name and
/// `error_name` (when REF has a names line; without the time when not `timed`, --by-index), then
/// one row per pair: REF's time field as read (with --time-unit-out converted) and the error.
class ErrorRows {
 public:
  /// Writes to ctx.out; messages (the time name's unit warning) to ctx.diag.
  ErrorRows(const TrajectoryOptions& o, Context& ctx, const Trajectory& ref, bool timed,
            std::string error_name);
  /// Opens the output and writes the header (once; write() opens it too).
  void open();
  /// One row: `time_field` (REF's raw time field; ignored when not timed) and `error`.
  void write(std::string_view time_field, double error);
  bool is_open() const { return opened_; }
  /// Ends the output (a JSON document closed). Also before rethrowing an error.
  void finish() { sink_.finish(); }

 private:
  const Trajectory& ref_;
  bool timed_;
  std::string error_name_;
  RowSink sink_;
  bool opened_ = false;
};

/// Gives the REF row whose time is written with error k.
using TimeRow = std::function<std::size_t(std::size_t k)>;

/// The names of a --summary's statistics, in the order write_statistics writes them: count rmse
/// mean median std min max sse, after the names in `leading` (a --summary row's own fields).
std::vector<std::string> statistics_names(std::vector<std::string> leading = {});
/// The fields of `s` in statistics_names' order, into the row begun on `sink`.
void write_statistics(RowSink& sink, const SummaryStatistics& s);

/// Writes the errors: one row per error (REF's time text of row time_row(k), then the error,
/// named `error_name`), or with --summary the header `count rmse mean median std min max sse`
/// and one row. In REF's output format.
void write_errors(const TrajectoryOptions& o, Context& ctx, const Trajectory& ref,
                  const TimeRow& time_row, const std::vector<double>& errors,
                  const std::string& error_name);

/// Gives the EST row of error k (drawn at that row's aligned position by --plot-map).
using EstRow = std::function<std::size_t(std::size_t k)>;

/// --plot and --plot-map of ape and rpe (either may be empty: not drawn): the errors over REF's
/// time (time_row) with lines at their mean, median and RMSE (evo's layout); REF's positions
/// (plane xy) with EST's aligned positions (est_row) coloured by the errors and a colour bar.
/// `what` names the error in titles ("APE"); the value axes say `error_name [unit]`. Throws
/// io::WriteError.
void write_error_plots(const TrajectoryOptions& o, Context& ctx, const Trajectory& ref,
                       const Trajectory& est, const TimeRow& time_row, const EstRow& est_row,
                       const std::vector<double>& errors, const std::string& error_name,
                       const std::string& unit, const std::string& what);

}  // namespace rotkit::cli
