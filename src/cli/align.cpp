// rotkit align: the similarity that aligns an estimated trajectory onto a reference (Umeyama).
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/row_sink.hpp"
#include "cli/trajectory_eval.hpp"

namespace rotkit::cli {

namespace {

struct AlignOptions {
  TrajectoryOptions t;
  bool scale = false;
  bool yaw_only = false;
};

const char* const kAlignHelp = R"(
The alignment ape and rpe apply with --align, printed as one row: the rotation R and
translation t with p_REF ~ s R p_EST + t, in --to (default pose: tx ty tz qw qx qy qz), then
the scale s as the last field, after a header naming the fields. REF and EST are read and
associated as by ape (the time first, by default the TUM layout; --max-dt, --offset, --assoc,
--by-index). The alignment is Umeyama's least squares on the matched positions (evo's
umeyama_alignment; at least 3 pairs not all on one line): rigid (s = 1) by default, with the
scale with --scale (sim3); --yaw-only aligns a translation and a rotation about z only (posyaw,
for visual-inertial odometry). --n-to-align N uses the first N pairs.

Examples:
  rotkit align --to pose:xyzw -p 6 trajectory_tum.txt estimate_tum.txt
      tx ty tz qx qy qz qw scale
      0.501450 -0.200990 0.100927 -0.000360 -0.000594 0.259090 0.965853 1.000000
  rotkit align --yaw-only --to euler:ZYX --degrees trajectory_tum.txt estimate_tum.txt
  rotkit align --scale --n-to-align 100 --to transform:3x4 trajectory_tum.txt estimate_tum.txt)";

int run(const AlignOptions& o, Context& ctx) {
  ctx.diag.set_quiet(o.t.common.quiet);
  if (o.t.files.size() != 2) throw UsageError("align: expected two inputs, REF and EST");
  if (o.t.files[0] == "-" && o.t.files[1] == "-")
    throw UsageError("align: only one of REF and EST can be - (stdin)");
  if (o.scale && o.yaw_only)
    throw UsageError("align: --scale and --yaw-only exclude each other (posyaw has no scale)");
  TrajectoryOptions t = o.t;
  t.align = o.yaw_only ? "posyaw" : o.scale ? "sim3" : "se3";
  const Representation to = resolve_representation(t.common.to, t.common.degrees, "--to");
  configure_output(t.common, ctx);
  Trajectory ref, est;
  ref.keep_stamps = est.keep_stamps = false;  // no pairs by time: 16 bytes a row less
  read_trajectories(t, ctx, ref, est);
  const Association a = associate_and_align(t, ctx, ref, est);
  RowSink sink(t.common, to, ctx);
  sink.open(*ref.source);
  std::vector<std::string> names = field_names(to);
  names.push_back("scale");
  sink.write_names(names);
  const Pose ref_T_est{a.alignment.rotation, a.alignment.translation};
  sink.encode(ref_T_est, est.name(), 0);
  sink.begin_row();
  sink.rotation_fields();
  sink.number_field(a.alignment.scale);
  sink.end_row();
  sink.finish();
  return 0;
}

}  // namespace

Runner setup_align(CLI::App& app) {
  auto o = std::make_shared<AlignOptions>();
  o->t.common.to = "pose";
  add_trajectory_options(app, o->t, false);
  app.add_option("-t,--to", o->t.common.to,
                 "Representation of the alignment's rotation and translation")
      ->capture_default_str()
      ->type_name("REP");
  app.add_flag("--scale", o->scale, "Also fit the scale (sim3); default: s = 1 (se3)");
  app.add_flag("--yaw-only", o->yaw_only,
               "A translation and a rotation about z only (posyaw, for VIO)");
  app.footer(std::string(kAlignHelp) + "\n\n" + kRepresentationHelp);
  return [o](Context& ctx) { return run(*o, ctx); };
}

}  // namespace rotkit::cli
