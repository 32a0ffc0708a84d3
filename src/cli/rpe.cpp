// rotkit rpe: the relative pose error of an estimated trajectory against a reference, evo's RPE.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/fields.hpp"
#include "cli/plot_output.hpp"
#include "cli/timestamp.hpp"
#include "cli/trajectory_eval.hpp"
#include "core/alignment.hpp"
#include "core/kitti_drift.hpp"
#include "core/pose.hpp"
#include "core/pose_error.hpp"
#include "core/relative_pairs.hpp"
#include "core/statistics.hpp"
#include "core/subtrajectory_error.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"

namespace rotkit::cli {

namespace {

struct RpeOptions {
  TrajectoryOptions t;
  std::string delta = "1";
  std::string delta_unit = "frames";
  bool all_pairs = false;
  bool pairs_from_ref = false;
  bool kitti = false;
  bool rpg = false;
  bool tum = false;
  const CLI::Option* delta_unit_option = nullptr;  ///< given: --tum's unit; else the script's s
  /// Options that --tum has no use for (it associates by itself and does not align).
  std::vector<const CLI::Option*> tum_refused;
  std::string lengths = "10%,20%,30%,40%,50%";
  std::string rpg_pairing = "own";
  std::string plot_metric = "trans";
  /// The options of --rpg alone, to refuse them without it.
  std::vector<const CLI::Option*> rpg_options;
  /// Options that --kitti and --rpg replace, to refuse them beside them.
  std::vector<const CLI::Option*> pair_options;
};

const char* const kRpeHelp = R"(
The relative pose error of EST against REF, as evo's evo_rpe: after association and alignment
(as ape), pairs of poses (i, j) are chosen on EST's matched poses (--pairs-from-ref: on REF's),
and each pair's error pose E = (REF_i^-1 REF_j)^-1 (EST_i^-1 EST_j) is reduced by --relation
(trans, rot, full, angle; as ape). --relation dist (evo's point_distance) is instead
| |p_ref,j - p_ref,i| - |p_est,j - p_est,i| |, the error of the distance travelled (a scale
drift shows, a turn does not); dist_ratio (point_distance_error_ratio) is that in % of REF's
distance, leaving out, with a warning, the pairs REF does not move between.

Pairs (--delta D, --delta-unit): frames (default, D = 1): (0, D), (D, 2D), ...; m: by the
length of the path, deg or rad: by the summed rotation angle, as evo's filters (the first pair
of m starts where the path first reaches D, as in evo); s: by time, which evo lacks (the TUM
benchmark's RPE over a duration): a pair ends at the first pose at least D seconds after its
start (times compared exactly as decimals, to 9 decimal places), the next starts there. --all-pairs: every pose i
with frames (i, i + D); m: the j whose path from i is nearest D, within 10 % (evo's tolerance);
deg/rad: every j whose direct angle from i is within 10 % of D; s: the first pose at least D
later. A --delta that yields no pair is an error naming the trajectory's length.

Output: one row per pair, REF's time of pose i copied byte for byte and the error (rpe_trans,
...), or with --summary the header "count rmse mean median std min max sse" and one row.
--plot FILE also draws the errors over REF's time with lines at their mean, median and RMSE,
--plot-map FILE REF's positions (x, y) with EST's aligned ones at each pair's first pose
coloured by the pair's error, as SVG pictures (see rotkit plot; not with --kitti; --rpg: below).

--kitti: the KITTI odometry benchmark's drift instead (its devkit's evaluate_odometry.cpp):
segments starting every 10th matched pose, of 100, 200, ..., 800 m of REF's path (each ends at
the first pose beyond the length), error E = (EST_i^-1 EST_j)^-1 (REF_i^-1 REF_j); the
translation error |t(E)| / L in % and the rotation error acos((tr R(E) - 1) / 2) / L in degrees
per 100 m. One row per segment length (length_m count trans_pct rot_deg_per_100m), or with
--summary the average over all segments (count trans_pct rot_deg_per_100m). KITTI's poses files
hold no time: --by-index --from transform:3x4 --from-b transform:3x4.

--tum: the TUM RGB-D benchmark's evaluate_rpe.py --fixed_delta instead, with its own rules:
every EST row i is paired with the row j nearest --delta later in --delta-unit (default s, as
the script; frames, m and deg/rad along EST's path or summed rotation), found by the script's
binary search, the pair left out when j is EST's last row; each pose matched to REF's row of
the nearest time (the same search; --offset added) unless it is more than twice REF's median
time step away; error E = (EST_j^-1 EST_i)^-1 (REF_j^-1 REF_i), its translation |t(E)| and angle
acos((tr R(E) - 1) / 2) in degrees. One row per pair (EST's time of i, trans, rot_deg), or with
--summary "error count rmse mean median std min max sse" for both. No alignment or other
association (--align, --assoc, --max-dt, ... are refused). The script's own differences: it
samples 10000 random pairs when there are more (--max_pairs; rotkit keeps all: use its
--max_pairs 0 to compare), drops rows of a repeated time but the last and rows with NaNs or a
zero quaternion (rotkit keeps them or stops), and prints its rotational median in radians.

--rpg: rpg_trajectory_evaluation's relative error instead (Zhang & Scaramuzza 2018, its
compute_relative_error): for each sub-trajectory length L of --lengths (default 10%,20%,30%,40%,
50%: those shares of REF's whole path, truncated to centimetres as rpg; or metres: --lengths
7,14), every matched pose i starts a sub-trajectory ending at the pose j whose path length
along REF's matched positions from i is nearest L, within 0.2 L (none: the pose starts none).
The error E = (REF_i^-1 REF_j)^-1 (EST_i^-1 EST_j), EST's relative translation multiplied by
the alignment's scale (--align sim3 or scale; 1 otherwise), is expressed in EST's world
orientation at j (EST as read: the alignment moves all of EST alike) and reported as rpg's six
metrics: trans |t(E)| (m), trans_perc (% of L), yaw |yaw| of E's intrinsic ZYX angles (deg),
rot acos((tr R(E) - 1) / 2) (deg), gravity sqrt(pitch^2 + roll^2) (deg) and rot_deg_per_m
(rot / L). One row per sub-trajectory (REF's time of pose i, length_m and the six), or with
--summary one row per length and metric: length_m error count rmse mean median std min max sse
(rpg's relative_error_statistics_<L>.yaml, which has all but sse). A length with fewer than two
sub-trajectories is left out with a note, as rpg skips it. rpg's script pairs the k-th end it
finds with pose k, which differs from starting each at its own pose when a pose without an end
comes before poses with one (a step of the matched path longer than 0.4 L): a note tells when,
and --rpg-pairing rpg pairs them as rpg does, to reproduce its numbers. --plot FILE draws rpg's
box plot: a box per length of --plot-metric's values (default trans; quartiles, median, and
whiskers to the furthest values within 1.5 IQR, as matplotlib's boxplot). For rpg's numbers use
its association too: --assoc tum --max-dt 0.02 (rpg's) and its --align (sim3, se3, posyaw,
none; --n-to-align 1 for its align_num_frames 1).

Examples:
  rotkit rpe --relation angle --degrees --summary trajectory_tum.txt estimate_tum.txt
      count rmse mean median std min max sse
      400 0.45254920551369293 0.4196082193469082 0.4122487071809429 0.1694984532896731 0.03810559122028706 0.9512829177465421 81.92031336442987
  rotkit rpe --delta 1 --delta-unit m --all-pairs --summary trajectory_tum.txt estimate_tum.txt
  rotkit rpe --delta 0.5 --delta-unit s --align se3 trajectory_tum.txt estimate_tum.txt
  rotkit rpe --relation angle --degrees --plot rpe.svg --summary trajectory_tum.txt estimate_tum.txt
      count rmse mean median std min max sse
      400 0.45254920551369293 0.4196082193469082 0.4122487071809429 0.1694984532896731 0.03810559122028706 0.9512829177465421 81.92031336442987
  rotkit rpe --time-unit ns --time-unit-b s --from pose --from-b pose:xyzw --delta 10 --delta-unit deg --pairs-from-ref trajectory.csv estimate_tum.txt
  rotkit rpe --kitti --summary --by-index --from transform:3x4 --from-b transform:3x4 00.txt 00_est.txt
      count trans_pct rot_deg_per_100m
      3 1.0100000000000005 0  (a straight 129 m drive seen 1 % too long)
  rotkit rpe --rpg --summary --align posyaw --assoc tum --max-dt 0.02 --plot rpg.svg trajectory_tum.txt estimate_tum.txt
  rotkit rpe --tum --summary --delta 1 --delta-unit s trajectory_tum.txt estimate_tum.txt
      error count rmse mean median std min max sse
      trans 380 0.024730175331554055 0.02266588832019454 0.021826345198678626 0.009891363838514558 0.0025221422174342687 0.052872142469107465 0.2324009973331738
      rot_deg 380 0.464405990770447 0.4278311153660404 0.4071141842302397 0.18064733872418448 0.029860719615899062 1.0466875162283666 81.95571122012258)";

/// --delta as a count of frames (a positive integer).
std::size_t delta_frames(const std::string& text) {
  std::size_t pos = 0;
  unsigned long long n = 0;
  try {
    n = std::stoull(text, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos != text.size() || n == 0 || text[0] == '-')
    throw UsageError(fmt::format("--delta: '{}' is not a positive whole number of frames", text));
  return static_cast<std::size_t>(n);
}

/// --delta as a positive finite number (metres, degrees, radians).
double delta_number(const std::string& text) {
  double x = 0.0;
  if (!io::parse_double(text, x) || !(x > 0.0) || !std::isfinite(x))
    throw UsageError(fmt::format("--delta: '{}' is not a positive number", text));
  return x;
}

/// What the trajectory the pairs are chosen on is, for the error when no pair is found.
std::string length_of(const std::vector<Pose>& poses, const std::vector<Timestamp>& stamps,
                      double units_per_second) {
  double path_m = 0.0;
  for (std::size_t k = 1; k < poses.size(); ++k)
    path_m += (poses[k].translation - poses[k - 1].translation).norm();
  const std::optional<double> duration_s =
      stamps.empty() ? std::nullopt
                     : seconds_since(stamps.back(), stamps.front(), units_per_second);
  std::string what = fmt::format("{} matched poses, a path of {} m", poses.size(), path_m);
  if (duration_s) what += fmt::format(" over {} s", *duration_s);
  return what;
}

std::vector<PosePair> choose_pairs(const RpeOptions& o, const std::vector<Pose>& poses,
                                   const std::vector<Timestamp>& stamps, double ups) {
  const std::string& unit = o.delta_unit;
  if (unit == "frames") return pairs_by_index(poses.size(), delta_frames(o.delta), o.all_pairs);
  if (unit == "s") {
    if (o.t.by_index) throw UsageError("--delta-unit s: the rows of --by-index hold no time");
    Timestamp delta_s;
    if (!parse_timestamp(o.delta, delta_s) || !(delta_s.whole > 0 || delta_s.frac > 0.0))
      throw UsageError(fmt::format("--delta: '{}' is not a positive number of seconds", o.delta));
    const std::optional<Timestamp> delta = convert_time_unit(delta_s, 1.0, ups);
    if (!delta) throw UsageError(fmt::format("--delta: {} s is out of range", o.delta));
    return pairs_by_time(stamps, *delta, o.all_pairs);
  }
  const double delta = delta_number(o.delta);
  if (unit == "m") {
    std::vector<Vec3> positions_m(poses.size());
    for (std::size_t k = 0; k < poses.size(); ++k)
      positions_m[k] = poses[k].translation;
    return pairs_by_path(positions_m, delta, delta * kRelativeDeltaTolerance, o.all_pairs);
  }
  const double limit = unit == "deg" ? 180.0 : std::numbers::pi;
  if (delta > limit)
    throw UsageError(fmt::format("--delta: an angle of {} {} is not within [0, {}]", o.delta, unit,
                                 unit == "deg" ? "180" : "pi"));
  const double to_rad = unit == "deg" ? std::numbers::pi / 180.0 : 1.0;
  std::vector<Quat> rotations(poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k)
    rotations[k] = poses[k].rotation;
  return pairs_by_angle(rotations, delta * to_rad, delta * kRelativeDeltaTolerance * to_rad,
                        o.all_pairs);
}

/// --kitti: the devkit's drift on the matched poses, per segment length or, with --summary,
/// averaged over all segments.
int run_kitti(const RpeOptions& o, Context& ctx, const Trajectory& ref, const Trajectory& est,
              const Association& a) {
  std::vector<Pose> ref_poses(a.pairs.size()), est_poses(a.pairs.size());
  for (std::size_t k = 0; k < a.pairs.size(); ++k) {
    ref_poses[k] = ref.poses[a.pairs[k].ref];
    est_poses[k] = est.poses[a.pairs[k].est];
  }
  const std::vector<DriftSegment> segments = kitti_segments(ref_poses, est_poses);
  if (segments.empty()) {
    std::vector<Timestamp> no_times;
    throw io::ParseError(
        ref.name(), 0, "",
        fmt::format("--kitti: no segment of {} m or more: {} has {}", kKittiSegmentLengthsM[0],
                    ref.name(), length_of(ref_poses, no_times, ref.units_per_second)));
  }
  constexpr double kDegPer100mPerRadPerM = 100.0 * 180.0 / std::numbers::pi;
  RowSink sink(o.t.common, Representation{}, ctx);
  sink.open(*ref.source);
  const auto write = [&](const DriftAverage& d) {
    sink.text_field(std::to_string(d.count), false);
    sink.number_field(100.0 * d.translation_per_m);
    sink.number_field(kDegPer100mPerRadPerM * d.rotation_rad_per_m);
    sink.end_row();
  };
  if (o.t.summary) {
    sink.write_names({"count", "trans_pct", "rot_deg_per_100m"});
    sink.begin_row();
    write(average_drift(segments));
  } else {
    sink.write_names({"length_m", "count", "trans_pct", "rot_deg_per_100m"});
    for (const double length_m : kKittiSegmentLengthsM) {
      std::vector<DriftSegment> of_length;
      for (const DriftSegment& s : segments)
        if (s.length_m == length_m) of_length.push_back(s);
      if (of_length.empty()) continue;
      sink.begin_row();
      sink.number_field(length_m);
      write(average_drift(of_length));
    }
  }
  sink.finish();
  return 0;
}

/// One --lengths item: metres, or a share of REF's path ("10%").
struct SubtrajectoryLength {
  double value = 0.0;
  bool percent = false;
};

std::vector<SubtrajectoryLength> parse_lengths(const std::string& text) {
  std::vector<SubtrajectoryLength> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    std::string_view item = std::string_view(text).substr(start, comma - start);
    SubtrajectoryLength l;
    if (!item.empty() && item.back() == '%') {
      l.percent = true;
      item.remove_suffix(1);
    }
    if (!io::parse_double(item, l.value) || !(l.value > 0.0) || !std::isfinite(l.value) ||
        (l.percent && l.value > 100.0))
      throw UsageError(fmt::format(
          "--lengths: '{}' is not a positive length in metres or a share of REF's path up to "
          "100%",
          std::string_view(text).substr(start, comma - start)));
    out.push_back(l);
    start = comma + 1;
  }
  return out;
}

/// The sub-trajectories of one --rpg length.
struct RpgLength {
  double length_m = 0.0;
  std::vector<SubtrajectoryError> errors;
};

/// rpg's six metrics of one sub-trajectory of length_m: trans (m), trans_perc, yaw (deg), rot
/// (deg), gravity (deg), rot_deg_per_m.
constexpr const char* kRpgMetrics[6] = {"trans", "trans_perc", "yaw",
                                        "rot",   "gravity",    "rot_deg_per_m"};
std::array<double, 6> rpg_metrics(double length_m, const SubtrajectoryError& e) {
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;
  const double rot_deg = e.rotation_rad * kDegPerRad;
  return {e.translation_m, e.translation_m / length_m * 100.0, e.yaw_rad * kDegPerRad,
          rot_deg,         e.gravity_rad * kDegPerRad,         rot_deg / length_m};
}

/// The sub-trajectories of each --lengths length with two or more (the others noted and left
/// out, as rpg), on the matched poses: REF's, and EST's in its own world frame (its aligned
/// poses with the alignment `a` undone: after --assoc interpolate too), relative translations
/// scaled by the alignment's scale.
std::vector<RpgLength> rpg_errors(const RpeOptions& o, Context& ctx, const Trajectory& ref,
                                  const Trajectory& est, const Association& a) {
  std::vector<Pose> ref_poses(a.pairs.size()), est_poses(a.pairs.size());
  for (std::size_t k = 0; k < a.pairs.size(); ++k) {
    ref_poses[k] = ref.poses[a.pairs[k].ref];
    est_poses[k] = undo_similarity(a.alignment, est.poses[a.pairs[k].est]);
  }
  std::vector<Vec3> ref_positions_m(ref.poses.size());
  for (std::size_t k = 0; k < ref.poses.size(); ++k)
    ref_positions_m[k] = ref.poses[k].translation;
  const std::vector<double> ref_path_m = path_lengths(ref_positions_m);
  const double path_m = ref_path_m.empty() ? 0.0 : ref_path_m.back();
  std::vector<RpgLength> results;
  for (const SubtrajectoryLength& l : parse_lengths(o.lengths)) {
    RpgLength r;
    r.length_m = l.percent ? truncated_length_m(l.value / 100.0, path_m) : l.value;
    if (r.length_m > 0.0)
      r.errors = subtrajectory_errors(
          ref_poses, est_poses, r.length_m, kSubtrajectoryTolerance * r.length_m, a.alignment.scale,
          o.rpg_pairing == "rpg" ? SubtrajectoryStart::rpg_list : SubtrajectoryStart::own);
    if (r.errors.size() < 2) {
      ctx.diag.note(fmt::format(
          "--rpg: {} m{}: {} sub-trajector{} within 20 % of the length, fewer than 2: left out, "
          "as rpg_trajectory_evaluation does",
          r.length_m, l.percent ? fmt::format(" ({}% of {} m)", l.value, path_m) : std::string(),
          r.errors.size(), r.errors.size() == 1 ? "y" : "ies"));
      continue;
    }
    // rpg pairs the k-th end found with pose k: the same pairs while the poses without an end
    // are the last ones.
    std::size_t shifted = 0;  // the sub-trajectories rpg would start at another pose
    for (std::size_t k = 0; k < r.errors.size(); ++k)
      if (r.errors[k].first != k) ++shifted;
    if (shifted > 0) {
      const std::size_t without = r.errors.back().first + 1 - r.errors.size();
      ctx.diag.note(fmt::format(
          "--rpg: {} m: {} pose{} without an end within 20 % come{} before poses with one (the "
          "matched path jumps): rpg_trajectory_evaluation starts {} sub-trajector{} at another "
          "pose (--rpg-pairing rpg gives its numbers); here each starts at its own",
          r.length_m, without, without == 1 ? "" : "s", without == 1 ? "s" : "", shifted,
          shifted == 1 ? "y" : "ies"));
    }
    results.push_back(std::move(r));
  }
  if (results.empty())
    throw io::ParseError(
        ref.name(), 0, "",
        fmt::format("--rpg: no length of --lengths {} has 2 sub-trajectories: {} has {}", o.lengths,
                    ref.name(), length_of(ref_poses, {}, ref.units_per_second)));
  return results;
}

/// --rpg --plot: a box per length of --plot-metric's values (rpg's rel_translation_error and
/// rel_yaw_error figures): the box from q1 to q3 with the median across, whiskers to the furthest
/// values within 1.5 IQR (matplotlib's boxplot, which rpg draws with), at x = the length.
io::PlotSpec rpg_boxes(const RpeOptions& o, const Trajectory& ref, const Trajectory& est,
                       const std::vector<RpgLength>& results) {
  const std::size_t m = static_cast<std::size_t>(
      std::find(std::begin(kRpgMetrics), std::end(kRpgMetrics), o.plot_metric) -
      std::begin(kRpgMetrics));
  constexpr const char* kUnits[6] = {"m", "%", "deg", "deg", "deg", "deg/m"};
  double spacing = 0.0;  // the smallest distance of two lengths: the boxes' width is half of it
  for (std::size_t k = 1; k < results.size(); ++k) {
    const double d = std::abs(results[k].length_m - results[k - 1].length_m);
    if (d > 0.0 && (spacing == 0.0 || d < spacing)) spacing = d;
  }
  const double half = 0.25 * (spacing > 0.0 ? spacing : std::max(results[0].length_m, 1.0));
  constexpr double kBreak = std::numeric_limits<double>::quiet_NaN();
  io::PlotSeries boxes;
  boxes.name = o.plot_metric;
  const auto line = [&](double x0, double y0, double x1, double y1) {
    boxes.x.insert(boxes.x.end(), {x0, x1, kBreak});
    boxes.y.insert(boxes.y.end(), {y0, y1, kBreak});
  };
  for (const RpgLength& r : results) {
    std::vector<double> values;
    for (const SubtrajectoryError& e : r.errors)
      values.push_back(rpg_metrics(r.length_m, e)[m]);
    const BoxStatistics b = box_statistics(values);
    const double x = r.length_m;
    boxes.x.insert(boxes.x.end(), {x - half, x + half, x + half, x - half, x - half, kBreak});
    boxes.y.insert(boxes.y.end(), {b.q1, b.q1, b.q3, b.q3, b.q1, kBreak});
    line(x - half, b.median, x + half, b.median);
    line(x, b.q3, x, b.whisker_high);
    line(x, b.q1, x, b.whisker_low);
    line(x - 0.5 * half, b.whisker_high, x + 0.5 * half, b.whisker_high);
    line(x - 0.5 * half, b.whisker_low, x + 0.5 * half, b.whisker_low);
  }
  io::PlotSpec spec;
  spec.series.push_back(std::move(boxes));
  spec.xlabel = "sub-trajectory length [m]";
  spec.ylabel = fmt::format("{} [{}]", o.plot_metric, kUnits[m]);
  spec.title = fmt::format("relative error (rpg) of {} against {}{}", short_name(est.name()),
                           short_name(ref.name()),
                           o.t.align == "none" ? "" : " (" + o.t.align + " aligned)");
  return spec;
}

/// --rpg: rpg_trajectory_evaluation's relative error of the sub-trajectories of each length, a
/// row per sub-trajectory or, with --summary, per length and metric.
int run_rpg(const RpeOptions& o, Context& ctx, const Trajectory& ref, const Trajectory& est,
            const Association& a) {
  const std::vector<RpgLength> results = rpg_errors(o, ctx, ref, est, a);
  RowSink sink(o.t.common, Representation{}, ctx);
  sink.set_time_output(resolve_time_output(o.t.time_unit_out, ref.units_per_second));
  sink.open(*ref.source);
  if (o.t.summary) {
    sink.write_names(statistics_names({"length_m", "error"}));
    for (const RpgLength& r : results) {
      std::array<std::vector<double>, 6> columns;
      for (const SubtrajectoryError& e : r.errors) {
        const std::array<double, 6> v = rpg_metrics(r.length_m, e);
        for (std::size_t m = 0; m < 6; ++m)
          columns[m].push_back(v[m]);
      }
      for (std::size_t m = 0; m < 6; ++m) {
        const SummaryStatistics st = summarize(columns[m]);
        sink.begin_row();
        sink.number_field(r.length_m);
        sink.text_field(kRpgMetrics[m], false);  // a plain name, quoted in JSON output
        write_statistics(sink, st);
        sink.end_row();
      }
    }
  } else {
    const bool timed = ref.keep_time_texts && !ref.time_ends.empty();  // not --by-index
    std::vector<std::string> names;
    if (timed) {
      const std::vector<std::string>& in = ref.source->field_names();
      names.push_back(in.empty() ? "" : sink.time_name(ref.source->field_title(0)));
    }
    names.push_back("length_m");
    names.insert(names.end(), std::begin(kRpgMetrics), std::end(kRpgMetrics));
    sink.write_headers(*ref.source, names, HeaderLines::names_only);
    for (const RpgLength& r : results)
      for (const SubtrajectoryError& e : r.errors) {
        sink.begin_row();
        if (timed) sink.time_field(ref.time_text(a.pairs[e.first].ref), ref.source->is_json());
        sink.number_field(r.length_m);
        for (double x : rpg_metrics(r.length_m, e))
          sink.number_field(x);
        sink.end_row();
      }
  }
  sink.finish();
  if (!o.t.plot_path.empty()) write_plot(o.t.plot_path, rpg_boxes(o, ref, est, results), ctx);
  return 0;
}

/// A trajectory's times as the TUM scripts read them: each time text as a double (Python's
/// float of it), in seconds; a time that is no plain number (a JSON string) from its exact value.
std::vector<double> tum_seconds(const Trajectory& t, double offset_s) {
  std::vector<double> out(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    double x = 0.0;
    if (!io::parse_double(unquote(t.time_text(k)), x))
      x = static_cast<double>(t.stamps[k].whole) + t.stamps[k].frac;
    out[k] = x / t.units_per_second + offset_s;
  }
  return out;
}

/// --tum: the TUM RGB-D benchmark's evaluate_rpe.py --fixed_delta. Pairs on EST (every row i with
/// the row nearest --delta later, tum_fixed_delta_pairs), each pose matched to REF's row of the
/// nearest time (the script's search) unless farther than twice REF's median time step, the
/// error pose (EST_j^-1 EST_i)^-1 (REF_j^-1 REF_i), its translation and its acos-of-trace angle.
int run_tum(const RpeOptions& o, Context& ctx, const Trajectory& ref, const Trajectory& est) {
  const std::vector<double> ref_s = tum_seconds(ref, 0.0);
  const std::vector<double> est_read_s = tum_seconds(est, 0.0);      // the pairs' index with unit s
  const std::vector<double> est_s = tum_seconds(est, o.t.offset_s);  // matched to REF's times
  // The script's default unit is s (rpe's is frames).
  const std::string unit = o.delta_unit_option->count() > 0 ? o.delta_unit : "s";
  const double delta =
      unit == "frames" ? static_cast<double>(delta_frames(o.delta)) : delta_number(o.delta);
  std::vector<double> index(est.size(), 0.0);
  for (std::size_t k = 0; k < est.size(); ++k) {
    if (unit == "s") {
      index[k] = est_read_s[k];
    } else if (unit == "frames") {
      index[k] = static_cast<double>(k);
    } else if (k > 0) {
      const Pose step = between(est.poses[k], est.poses[k - 1]);  // the script's ominus
      index[k] =
          index[k - 1] + (unit == "m" ? step.translation.norm()
                                      : trace_angle_rad(step.rotation) *
                                            (unit == "deg" ? 180.0 / std::numbers::pi : 1.0));
    }
  }
  std::vector<double> steps_s;
  for (std::size_t k = 1; k < ref_s.size(); ++k)
    steps_s.push_back(ref_s[k] - ref_s[k - 1]);
  const double max_dt_s = 2.0 * (steps_s.empty() ? 0.0 : summarize(steps_s).median);
  std::vector<std::size_t> first_rows;
  std::vector<double> trans_m, rot_deg;
  for (const PosePair& p : tum_fixed_delta_pairs(index, delta)) {
    const std::size_t g0 = tum_closest_index(ref_s, est_s[p.i]);
    const std::size_t g1 = tum_closest_index(ref_s, est_s[p.j]);
    if (std::abs(ref_s[g0] - est_s[p.i]) > max_dt_s || std::abs(ref_s[g1] - est_s[p.j]) > max_dt_s)
      continue;
    const Pose e =
        between(between(est.poses[p.j], est.poses[p.i]), between(ref.poses[g1], ref.poses[g0]));
    first_rows.push_back(p.i);
    trans_m.push_back(e.translation.norm());
    rot_deg.push_back(trace_angle_rad(e.rotation) * 180.0 / std::numbers::pi);
  }
  if (trans_m.size() < 2)
    throw io::ParseError(
        est.name(), 0, "",
        fmt::format("--tum: {} pair{} of --delta {} {} with both poses within {} s of a time of {} "
                    "(twice its median step): the script needs 2",
                    trans_m.size(), trans_m.size() == 1 ? "" : "s", o.delta, unit, max_dt_s,
                    ref.name()));
  RowSink sink(o.t.common, Representation{}, ctx);
  sink.set_time_output(resolve_time_output(o.t.time_unit_out, est.units_per_second));
  sink.open(*est.source);
  if (o.t.summary) {
    sink.write_names(statistics_names({"error"}));
    for (const auto& [name, values] :
         {std::pair{"trans", &trans_m}, std::pair{"rot_deg", &rot_deg}}) {
      const SummaryStatistics st = summarize(*values);
      sink.begin_row();
      sink.text_field(name, false);  // a plain name, quoted in JSON output
      write_statistics(sink, st);
      sink.end_row();
    }
  } else {
    const std::vector<std::string>& in = est.source->field_names();
    sink.write_headers(
        *est.source,
        {in.empty() ? "" : sink.time_name(est.source->field_title(0)), "trans", "rot_deg"},
        HeaderLines::names_only);
    for (std::size_t k = 0; k < trans_m.size(); ++k) {
      sink.begin_row();
      sink.time_field(est.time_text(first_rows[k]), est.source->is_json());
      sink.number_field(trans_m[k]);
      sink.number_field(rot_deg[k]);
      sink.end_row();
    }
  }
  sink.finish();
  return 0;
}

// The error of each pair (i, j) of matched rows: of the error pose (REF_i^-1 REF_j)^-1
// (EST_i^-1 EST_j), or of the distances travelled (dist, dist_ratio, as evo: world positions).
// `kept` gets the index of each pair with an error, in order: dist_ratio has none where REF does
// not move between the two poses.
std::vector<double> pair_errors(const RelationChoice& relation, const Trajectory& ref,
                                const Trajectory& est, const Association& a,
                                const std::vector<PosePair>& pairs,
                                std::vector<std::size_t>& kept) {
  const auto ref_of = [&](std::size_t k) -> const Pose& { return ref.poses[a.pairs[k].ref]; };
  const auto est_of = [&](std::size_t k) -> const Pose& { return est.poses[a.pairs[k].est]; };
  std::vector<double> errors;
  errors.reserve(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const PosePair& p = pairs[k];
    if (relation.measure == RelationChoice::Measure::pose) {
      const Pose e = between(between(ref_of(p.i), ref_of(p.j)), between(est_of(p.i), est_of(p.j)));
      errors.push_back(pose_error(e, relation.relation) * relation.scale);
      kept.push_back(k);
      continue;
    }
    const Vec3 ref_delta = ref_of(p.j).translation - ref_of(p.i).translation;
    const Vec3 est_delta = est_of(p.j).translation - est_of(p.i).translation;
    if (relation.measure == RelationChoice::Measure::distance) {
      errors.push_back(distance_error(ref_delta, est_delta) * relation.scale);
      kept.push_back(k);
    } else if (const std::optional<double> r = distance_error_ratio(ref_delta, est_delta)) {
      errors.push_back(*r);
      kept.push_back(k);
    }
  }
  return errors;
}

int run(const RpeOptions& o, Context& ctx) {
  ctx.diag.set_quiet(o.t.common.quiet);
  check_two_inputs(o.t.files, "rpe", "REF and EST");
  check_plot_path(o.t.plot_path, "--plot");
  check_plot_path(o.t.plot_map_path, "--plot-map");
  if (o.kitti + o.rpg + o.tum > 1)
    throw UsageError("rpe: --kitti, --rpg and --tum are different errors: one of them");
  if (o.tum)
    for (const CLI::Option* opt : o.tum_refused)
      if (opt->count() > 0)
        throw UsageError(fmt::format(
            "rpe: --tum associates and pairs as the TUM script, without alignment; {} is for "
            "the other errors",
            opt->get_name()));
  if (o.kitti && (!o.t.plot_path.empty() || !o.t.plot_map_path.empty()))
    throw UsageError("rpe: --plot and --plot-map draw pair errors, not --kitti's segments");
  if (o.rpg && !o.t.plot_map_path.empty())
    throw UsageError("rpe: --plot-map draws pair errors, not --rpg's sub-trajectories");
  if (o.rpg && !o.t.project_to_plane.empty())
    throw UsageError("rpe: --rpg measures yaw and tilt in 3-D, not with --project-to-plane");
  if (!o.rpg)
    for (const CLI::Option* opt : o.rpg_options)
      if (opt->count() > 0)
        throw UsageError(fmt::format("rpe: {} is an option of --rpg; add --rpg", opt->get_name()));
  if (o.rpg) parse_lengths(o.lengths);  // a usage error before the files are read
  const RelationChoice relation = parse_relation(o.t);
  configure_output(o.t.common, ctx);
  if (o.kitti || o.rpg)
    for (const CLI::Option* opt : o.pair_options)
      if (opt->count() > 0)
        throw UsageError(
            fmt::format("rpe: {} chooses its own pairs and errors; {} is for the "
                        "other pairs",
                        o.kitti ? "--kitti" : "--rpg", opt->get_name()));
  Trajectory ref, est;
  ref.keep_time_texts = !o.t.summary;  // REF's times are copied to the rows
  if (o.tum) ref.keep_time_texts = est.keep_time_texts = true;  // its times as the script reads
  read_trajectories(o.t, ctx, ref, est);
  if (o.tum) return run_tum(o, ctx, ref, est);
  const Association a = associate_and_align(o.t, ctx, ref, est);
  if (o.kitti) return run_kitti(o, ctx, ref, est, a);
  if (o.rpg) return run_rpg(o, ctx, ref, est, a);
  // The poses and times the pairs are chosen on: EST's (aligned) or REF's, of the matched rows.
  const Trajectory& on = o.pairs_from_ref ? ref : est;
  std::vector<Pose> poses(a.pairs.size());
  std::vector<Timestamp> stamps(o.t.by_index ? 0 : a.pairs.size());
  for (std::size_t k = 0; k < a.pairs.size(); ++k) {
    const std::size_t row = o.pairs_from_ref ? a.pairs[k].ref : a.pairs[k].est;
    poses[k] = on.poses[row];
    if (!o.t.by_index) stamps[k] = on.stamps[row];
  }
  const std::vector<PosePair> pairs = choose_pairs(o, poses, stamps, on.units_per_second);
  if (pairs.empty())
    throw io::ParseError(
        on.name(), 0, "",
        fmt::format("--delta {} {} yields no pair of poses: {} has {}", o.delta, o.delta_unit,
                    on.name(), length_of(poses, stamps, on.units_per_second)));
  std::vector<std::size_t> kept;  // the pairs with an error: all but dist_ratio's REF at rest
  const std::vector<double> errors = pair_errors(relation, ref, est, a, pairs, kept);
  if (kept.size() < pairs.size()) {
    const std::string what = fmt::format(
        "{} of {} pairs left out of --relation dist_ratio: {} does not move between "
        "their poses",
        pairs.size() - kept.size(), pairs.size(), ref.name());
    if (kept.empty())
      throw io::ParseError(ref.name(), 0, "",
                           fmt::format("--relation dist_ratio divides by the distance REF travels "
                                       "between a pair's poses, and it is 0 for all {} pairs",
                                       pairs.size()));
    if (o.t.common.strict) throw io::ParseError(ref.name(), 0, "", what + " (--strict)");
    ctx.diag.note(what);
  }
  const TimeRow ref_row = [&](std::size_t k) { return a.pairs[pairs[kept[k]].i].ref; };
  write_errors(o.t, ctx, ref, ref_row, errors, "rpe_" + relation.name);
  write_error_plots(
      o.t, ctx, ref, est, ref_row, [&](std::size_t k) { return a.pairs[pairs[kept[k]].i].est; },
      errors, "rpe_" + relation.name, relation.unit, "RPE");
  return 0;
}

}  // namespace

Runner setup_rpe(CLI::App& app) {
  auto o = std::make_shared<RpeOptions>();
  add_trajectory_options(app, o->t);
  o->pair_options.push_back(
      app.add_option("--delta", o->delta, "The distance of a pair's poses, in --delta-unit")
          ->capture_default_str()
          ->type_name("D"));
  o->delta_unit_option =
      app.add_option("--delta-unit", o->delta_unit,
                     "Unit of --delta: frames, m (path length), deg, rad (rotation), s (time)")
          ->capture_default_str()
          ->type_name("UNIT")
          ->check(CLI::IsMember({"frames", "m", "deg", "rad", "s"}));
  o->pair_options.push_back(o->delta_unit_option);
  o->pair_options.push_back(
      app.add_flag("--all-pairs", o->all_pairs,
                   "Every pose starts a pair (default: consecutive pairs, each starting where the "
                   "last ended)"));
  o->pair_options.push_back(app.add_flag(
      "--pairs-from-ref", o->pairs_from_ref,
      "Choose the pairs on REF's poses instead of EST's (evo's --pairs_from_reference)"));
  o->pair_options.push_back(app.get_option("--relation"));
  o->pair_options.push_back(app.get_option("--change-unit"));
  app.add_flag("--kitti", o->kitti,
               "The KITTI odometry benchmark's drift: segments of 100-800 m of REF's path, "
               "translation in %, rotation in deg/100 m (replaces --delta, --relation)");
  app.add_flag("--tum", o->tum,
               "The TUM RGB-D benchmark's evaluate_rpe.py --fixed_delta: its own pairs of EST "
               "(--delta, --delta-unit; default 1 s), association and errors (trans, rot_deg)");
  for (const char* name :
       {"--align", "--assoc", "--max-dt", "--by-index", "--n-to-align", "--project-to-plane",
        "--plot", "--plot-map", "--all-pairs", "--pairs-from-ref", "--relation", "--change-unit"})
    o->tum_refused.push_back(app.get_option(name));
  app.add_flag("--rpg", o->rpg,
               "rpg_trajectory_evaluation's relative error: sub-trajectories of --lengths of "
               "REF's path, its trans, trans_perc, yaw, rot, gravity, rot_deg_per_m (replaces "
               "--delta, --relation)");
  o->rpg_options.push_back(
      app.add_option("--lengths", o->lengths,
                     "--rpg's sub-trajectory lengths: metres, or shares of REF's whole path "
                     "(10%: truncated to cm, as rpg)")
          ->capture_default_str()
          ->type_name("LIST"));
  o->rpg_options.push_back(
      app.add_option("--rpg-pairing", o->rpg_pairing,
                     "--rpg's starts: own (each sub-trajectory starts at the pose its end was "
                     "found for) or rpg (the k-th end found starts at pose k, as rpg's script)")
          ->capture_default_str()
          ->type_name("HOW")
          ->check(CLI::IsMember({"own", "rpg"})));
  o->rpg_options.push_back(
      app.add_option("--plot-metric", o->plot_metric,
                     "--rpg --plot's metric, a box per length: trans, trans_perc, yaw, rot, "
                     "gravity or rot_deg_per_m")
          ->capture_default_str()
          ->type_name("NAME")
          ->check(CLI::IsMember(
              std::vector<std::string>(std::begin(kRpgMetrics), std::end(kRpgMetrics)))));
  return finish_setup(app, std::string(kRpeHelp) + "\n\n" + kRepresentationHelp, o, run);
}

}  // namespace rotkit::cli
