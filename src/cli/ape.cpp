// rotkit ape: the absolute pose error of an estimated trajectory against a reference, evo's APE.
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/plot_output.hpp"
#include "cli/trajectory_eval.hpp"
#include "cli/trajectory_stream.hpp"
#include "core/pose.hpp"
#include "core/pose_error.hpp"

namespace rotkit::cli {

namespace {

const char* const kApeHelp = R"(
The absolute pose error of EST against REF, as evo's evo_ape: for each matched pair the error
pose E = REF^-1 EST (after the alignment), reduced by --relation: trans |t(E)| (the distance of
the positions), rot |R(E) - I|_F, full |E - I_4|_F, angle |Log R(E)| (radians, or degrees with
--degrees) - evo's translation_part, rotation_part, full_transformation, rotation_angle_rad/deg.

Input: a time in the first field of each row, then the pose; by default the TUM layout
"t tx ty tz qx qy qz qw" (--from pose:xyzw). Times are read exactly and must not decrease
(repeated times are kept, with one note). --time-unit / --time-unit-b give their units.

Association (evo's sync.associate_trajectories): for each time of the input with fewer rows
(EST when both have as many), the nearest time of the other within --max-dt seconds (default
0.01), a tie going to the earlier row; --offset seconds are added to EST's times. No pair at all
is an error naming the times each input spans. --assoc tum is the TUM benchmark's associate.py
(and rpg_trajectory_evaluation's): of all pairs strictly within --max-dt the closest first, each
row of either input in at most one pair. --assoc interpolate instead interpolates EST at
every REF time inside EST's span (slerp, linear positions; the REF rows outside are left out, with
a note). --by-index pairs the rows in order, which then hold no time (KITTI's 12 numbers a row:
--from transform:3x4); different row counts are an error (after the rows written: see below).

Alignment of EST before the errors (--align, default none): origin maps EST's first pose onto
REF's; se3 and sim3 are Umeyama's least squares on the matched positions (sim3 with scale; at
least 3 pairs that do not lie on one line); scale applies sim3's scale alone, about the world's
origin (evo's -s without -a, monocular VO); posyaw a translation and a rotation about z only (VIO).
--n-to-align N aligns on the first N pairs; --n-to-align 1 aligns se3 and posyaw on the first
pose alone, as rpg_trajectory_evaluation's align_num_frames 1: se3 as origin, posyaw with the yaw
that best turns EST's first orientation onto REF's. -v prints the alignment on stderr. Then
--project-to-plane xy (xz, yz) projects both, as evo: positions lose z, rotations keep only their
yaw (the extrinsic xyz angle about the normal), for a 2-D evaluation.

Output: one row per pair, REF's time copied byte for byte and the error (ape_trans,
ape_rot, ape_full, ape_angle_rad or ape_angle_deg), in REF's format. --summary prints a header
"count rmse mean median std min max sse" and one row instead (std: the population std, as
evo's and numpy's). --plot FILE also draws the errors over time with lines at their mean,
median and RMSE, --plot-map FILE REF's positions (x, y) with EST's aligned ones coloured by
their error, as SVG pictures (see rotkit plot).

Streaming: with --align none or origin and without --summary, --plot and --plot-map, the rows
are written while REF and EST are read, in constant memory whatever their length. --by-index
reads them in lockstep; --assoc interpolate reads EST only as far as each REF time. Nearest
needs both row counts first (they choose the input whose times are matched): when REF and EST
are both files, a quick pass counts their data rows, then the rows stream; with stdin or a pipe
(which cannot be read twice) both are read whole first. The rows and messages are those of
reading whole, but an error in a later row (a bad field, a decreasing time, --by-index's row
counts) comes after the rows before it were written.

Examples:
  rotkit ape --align se3 --summary trajectory_tum.txt estimate_tum.txt
      count rmse mean median std min max sse
      401 0.01723757890612635 0.01576790903649151 0.015198706464818128 0.006964708978978323 0.002079091542830395 0.04303933570483615 0.11915078474451776
  rotkit ape --relation angle --degrees --align posyaw trajectory_tum.txt estimate_tum.txt
  rotkit ape --time-unit ns --time-unit-b s --from pose --from-b pose:xyzw --align se3 --summary trajectory.csv estimate_tum.txt
  rotkit ape --align se3 --plot ape.svg --plot-map ape_map.svg trajectory_tum.txt estimate_tum.txt >ape.txt
  rotkit ape --align sim3 -v --n-to-align 100 --max-dt 0.02 --offset 0.001 trajectory_tum.txt estimate_tum.txt)";

int run(const TrajectoryOptions& o, Context& ctx) {
  ctx.diag.set_quiet(o.common.quiet);
  check_two_inputs(o.files, "ape", "REF and EST");
  check_plot_path(o.plot_path, "--plot");
  check_plot_path(o.plot_map_path, "--plot-map");
  const RelationChoice relation = parse_relation(o);
  configure_output(o.common, ctx);
  if (relation.measure == RelationChoice::Measure::distance_ratio)
    throw UsageError(
        "ape: --relation dist_ratio divides by the distance REF travels between two poses: it is "
        "rpe's (ape's dist is the distance of the positions)");
  const PairError error_of = [&](const Pose& world_T_ref, const Pose& world_T_est) {
    if (relation.measure == RelationChoice::Measure::distance)
      return distance_error(world_T_est.translation - world_T_ref.translation, Vec3::Zero()) *
             relation.scale;
    return pose_error(between(world_T_ref, world_T_est), relation.relation) * relation.scale;
  };
  if (streamable(o) && stream_errors(o, ctx, error_of, "ape_" + relation.name)) return 0;
  Trajectory ref, est;
  ref.keep_stamps = est.keep_stamps = false;  // no pairs by time: 16 bytes a row less
  ref.keep_time_texts = !o.summary;           // REF's times are copied to the rows
  read_trajectories(o, ctx, ref, est);
  const Association a = associate_and_align(o, ctx, ref, est);
  std::vector<double> errors(a.pairs.size());
  for (std::size_t k = 0; k < a.pairs.size(); ++k)
    errors[k] = error_of(ref.poses[a.pairs[k].ref], est.poses[a.pairs[k].est]);
  const TimeRow ref_row = [&](std::size_t k) { return a.pairs[k].ref; };
  write_errors(o, ctx, ref, ref_row, errors, "ape_" + relation.name);
  write_error_plots(
      o, ctx, ref, est, ref_row, [&](std::size_t k) { return a.pairs[k].est; }, errors,
      "ape_" + relation.name, relation.unit, "APE");
  return 0;
}

}  // namespace

Runner setup_ape(CLI::App& app) {
  auto o = std::make_shared<TrajectoryOptions>();
  add_trajectory_options(app, *o);
  app.footer(std::string(kApeHelp) + "\n\n" + kRepresentationHelp);
  return [o](Context& ctx) { return run(*o, ctx); };
}

}  // namespace rotkit::cli
