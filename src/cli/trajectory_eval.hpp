#pragma once
/// What the trajectory evaluation subcommands (ape, rpe) share: their options (diff's input
/// options, association, alignment, relation), reading REF and EST whole with the row source,
/// associating them by time (core/association.hpp), aligning EST (core/alignment.hpp), and
/// writing per-pair errors or their summary with the row sink.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/common.hpp"
#include "cli/row_sink.hpp"
#include "cli/row_source.hpp"
#include "core/alignment.hpp"
#include "core/association.hpp"
#include "core/pose_error.hpp"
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
  double max_dt_s = 0.01;
  double offset_s = 0.0;
  std::string assoc = "nearest";  ///< nearest (evo's) or interpolate
  bool by_index = false;          ///< rows paired in order, no time field
  std::string align = "none";
  std::size_t n_to_align = 0;  ///< 0: every pair
  std::string relation = "trans";
  bool summary = false;
  bool verbose = false;
  std::vector<std::string> files;
  std::string plot_path;      ///< --plot: the errors over time (empty: none)
  std::string plot_map_path;  ///< --plot-map: REF with EST coloured by its error (empty: none)
};

/// Registers the shared options on `app`, in --help's order: inputs and association, then with
/// `evaluation` (ape, rpe) --align, --relation, --summary and --verbose.
void add_trajectory_options(CLI::App& app, TrajectoryOptions& o, bool evaluation = true);

/// One input read whole: its poses and exact times in file order, in about 110 bytes a row
/// (REF, with its time texts) or 80 (EST).
struct Trajectory {
  /// EST read on a second thread (read_trajectories): the diagnostics its source reports to, a
  /// recorder replayed after REF's, and the context that holds it. Null otherwise.
  std::unique_ptr<Diagnostics> own_diag;
  std::unique_ptr<Context> own_ctx;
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
/// angle_deg) and scale (degrees for the angle with --degrees).
struct RelationChoice {
  PoseRelation relation = PoseRelation::translation;
  std::string name;
  double scale = 1.0;
};
RelationChoice parse_relation(const TrajectoryOptions& o);

/// Reads REF and EST (o.files) whole. Throws io::ParseError for bad rows, decreasing times
/// (file:line), times that do not fit; UsageError for bad options. With --threads above 1 and two
/// regular files, EST is read on a second thread while REF is read: the result, the messages and
/// their order, and the error thrown (REF's first) are those of reading REF, then EST.
void read_trajectories(const TrajectoryOptions& o, Context& ctx, Trajectory& ref, Trajectory& est);

/// Associates REF and EST (--max-dt, --offset) and aligns EST's poses in place (--align,
/// --n-to-align), printing the alignment with --verbose. Throws io::ParseError when no pair matches
/// (naming the times each input spans, and a unit mix-up when the first times suggest one), for too
/// few pairs or a degenerate point set.
Association associate_and_align(const TrajectoryOptions& o, Context& ctx, const Trajectory& ref,
                                Trajectory& est);

/// Gives the REF row whose time is written with error k.
using TimeRow = std::function<std::size_t(std::size_t k)>;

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
/// `what` names the error in titles ("APE"). Throws io::WriteError.
void write_error_plots(const TrajectoryOptions& o, Context& ctx, const Trajectory& ref,
                       const Trajectory& est, const TimeRow& time_row, const EstRow& est_row,
                       const std::vector<double>& errors, const std::string& error_name,
                       const std::string& what);

}  // namespace rotkit::cli
