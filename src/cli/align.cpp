// rotkit align: the similarity that aligns an estimated trajectory onto a reference (Umeyama),
// or with --vectors the rotation that best aligns pairs of vectors (Wahba's problem).
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/columns.hpp"
#include "cli/commands.hpp"
#include "cli/row_sink.hpp"
#include "cli/trajectory_eval.hpp"
#include "core/wahba.hpp"
#include "io/errors.hpp"

namespace rotkit::cli {

namespace {

struct AlignOptions {
  TrajectoryOptions t;
  bool scale = false;
  bool yaw_only = false;
  bool vectors = false;
  bool weights = false;
  std::string input;  ///< --vectors: the input of vector pairs; empty: stdin
  const CLI::Option* to_option = nullptr;
  const CLI::Option* input_option = nullptr;
  /// The options about REF and EST, which --vectors does not read.
  std::vector<const CLI::Option*> trajectory_options;
};

const char* const kAlignHelp = R"(
The alignment ape and rpe apply with --align, printed as one row: the rotation R and
translation t with p_REF ~ s R p_EST + t, in --to (default pose: tx ty tz qw qx qy qz), then
the scale s as the last field, after a header naming the fields. REF and EST are read and
associated as by ape (the time first, by default the TUM layout; --max-dt, --offset, --assoc,
--by-index). The alignment is Umeyama's least squares on the matched positions (evo's
umeyama_alignment; at least 3 pairs not all on one line): rigid (s = 1) by default, with the
scale with --scale (sim3); --yaw-only aligns a translation and a rotation about z only (posyaw,
for visual-inertial odometry). --n-to-align N uses the first N pairs.)";

const char* const kVectorsHelp = R"(
--vectors changes what align reads: one input (FILE or -i FILE, default stdin, any format)
of vector pairs, rows ax ay az bx by bz (with --weights a seventh field w > 0; --columns picks
the 6 or 7 fields, default the first ones), instead of REF and EST. It prints the rotation R
minimizing sum w |a - R b|^2 (Wahba's problem: a = R b, R rotates b onto a; the SVD solution
of Markley 1988, scipy's Rotation.align_vectors(a, b, weights)) in --to (default quat), then
rssd = sqrt(sum w |a - R b|^2) as the last field, after a header naming the fields. Vectors are
not normalized: longer ones weigh more, as in scipy. One pair gives the smallest rotation
taking b onto a (scipy >= 1.11); b antiparallel to a gives pi about b x e, e the coordinate
axis of b's smallest |component|. More pairs that do not determine the rotation (B = sum w a b^T
of rank below 2, as when all a or all b lie on one line) give a warning (--strict: an error)
and one of the best rotations. A zero vector or a weight that is not > 0 is an error at its field.

Examples:
  rotkit align --to pose:xyzw -p 6 trajectory_tum.txt estimate_tum.txt
      tx ty tz qx qy qz qw scale
      0.501450 -0.200990 0.100927 -0.000360 -0.000594 0.259090 0.965853 1.000000
  rotkit align --yaw-only --to euler:ZYX --degrees trajectory_tum.txt estimate_tum.txt
  rotkit align --scale --n-to-align 100 --to transform:3x4 trajectory_tum.txt estimate_tum.txt
  printf '1,0,0,0,1,0\n0,0,1,0,0,1\n' | rotkit align --vectors -p 6
      qw,qx,qy,qz,rssd
      0.707107,0.000000,0.000000,-0.707107,0.000000
  rotkit align --vectors --weights --to rotvec -p 6 -i pairs.csv)";

/// The RowSpec of --vectors: `count` numbers, the fields of --columns or the first `count`.
RowSpec vector_spec(const std::string& columns, int count) {
  RowSpec spec;
  spec.rotation = false;
  spec.number_count = count;
  spec.number_option = "--columns";
  spec.layout_rule = [columns, count](const LayoutInput& in, RowLayout& layout) {
    if (!columns.empty()) {
      try {
        layout.number_cols =
            resolve_columns(columns, in.names, in.field_count, {count}, "--columns");
      } catch (const ColumnError& e) {
        throw UsageError(e.what());
      }
      return;
    }
    if (in.effective_count < static_cast<size_t>(count))
      throw io::ParseError(in.input, in.line, "",
                           fmt::format("expected {} numbers ({}), got {}", count,
                                       count == 7 ? "ax ay az bx by bz w" : "ax ay az bx by bz",
                                       in.effective_count));
    for (int i = 0; i < count; ++i)
      layout.number_cols.push_back(static_cast<size_t>(i));
  };
  return spec;
}

/// Why pairs do not determine the rotation, and which of the best ones is printed.
std::string undetermined(const WahbaSolution& s, size_t pairs) {
  const std::string what =
      s.rank == 0 ? "the products w a b^T sum to zero: every rotation fits as well; printed: "
                    "the identity"
      : s.rank == 1
          ? "B = sum w a b^T has rank 1, as when all a or all b are parallel or antiparallel: "
            "the rotation about that line is free; printed: the smallest rotation that fits"
          : "the best rotations form a one-parameter family (B's two smaller singular values "
            "cancel with the determinant correction); printed: one of them";
  return fmt::format("the {} vector pairs do not determine the rotation ({})", pairs, what);
}

/// align's one output row: a names line of --to's fields and `last_name`, then `pose` in --to
/// and `last_value`, in the format of `source`'s input (or --format). Messages about the pose
/// name `about` (default: the source's input).
void write_result(const CommonOptions& common, const Representation& to, Context& ctx,
                  const RowSource& source, const Pose& pose, const std::string& last_name,
                  double last_value, const std::string& about = {}) {
  RowSink sink(common, to, ctx);
  sink.open(source);
  std::vector<std::string> names = field_names(to);
  names.push_back(last_name);
  sink.write_names(names);
  sink.encode(pose, about.empty() ? source.input_name() : about, 0);
  sink.begin_row();
  sink.rotation_fields();
  sink.number_field(last_value);
  sink.end_row();
  sink.finish();
}

int run_vectors(const AlignOptions& o, Context& ctx) {
  for (const CLI::Option* opt : o.trajectory_options)
    if (opt->count() > 0)
      throw UsageError(
          fmt::format("align: --vectors reads vector pairs, not REF and EST: {} does not apply",
                      opt->get_name()));
  if (o.t.files.size() > 1 || (!o.t.files.empty() && !o.input.empty()))
    throw UsageError(
        "align: --vectors reads one input of vector pairs (FILE, -i FILE, or stdin), not REF and "
        "EST");
  CommonOptions common = o.t.common;
  common.input = !o.t.files.empty() ? o.t.files[0] : (o.input.empty() ? "-" : o.input);
  if (!(o.to_option && o.to_option->count() > 0)) common.to = "quat";
  const Representation to = resolve_output_representation(common.to, common.degrees);
  configure_output(common, ctx);
  const Representation from = resolve_representation("quat", false, "--from");
  RowSource source(open_row_input(common.input, ctx), common, from,
                   vector_spec(common.columns, o.weights ? 7 : 6), ctx);
  std::vector<Vec3> a, b;
  std::vector<double> w;
  Row row;
  while (source.next(row)) {
    if (row.kind != Row::Kind::data) continue;
    if (!source.has_layout()) source.resolve_layout(row);
    source.decode(row);
    const std::vector<size_t>& cols = source.layout().number_cols;
    const Vec3 ai(row.number(0), row.number(1), row.number(2));
    const Vec3 bi(row.number(3), row.number(4), row.number(5));
    if (ai.isZero(0.0)) source.fail(row, cols[0], "a is the zero vector: it has no direction");
    if (bi.isZero(0.0)) source.fail(row, cols[3], "b is the zero vector: it has no direction");
    if (o.weights && !(row.number(6) > 0.0))
      source.fail(row, cols[6], fmt::format("weight {} is not > 0", row.number(6)));
    a.push_back(ai);
    b.push_back(bi);
    if (o.weights) w.push_back(row.number(6));
  }
  if (a.empty()) {
    // Lines whose fields read are not numbers (a label column first) are taken as a header: more
    // than one such line is a data row misread, not a header over no rows.
    size_t headers = 0;
    for (const RowSource::HeldLine& h : source.held_lines())
      headers += h.header ? 1 : 0;
    throw io::ParseError(
        source.input_name(), 0, "",
        headers < 2 ? std::string("no vector pairs: the input has no data row")
                    : fmt::format("no vector pairs: the input has no data row ({} line{} read "
                                  "as a header: the fields read are not all numbers; --columns "
                                  "picks the {} fields)",
                                  headers, headers == 1 ? "" : "s", o.weights ? 7 : 6));
  }
  const std::optional<WahbaSolution> s = solve_wahba(a, b, w);
  if (!s) throw io::ParseError(source.input_name(), 0, "", "the vector pairs are not valid");
  if (a.size() > 1 && !s->determined) {
    const std::string what = undetermined(*s, a.size());
    if (common.strict) throw io::ParseError(source.input_name(), 0, "", what + " (--strict)");
    ctx.diag.note(fmt::format("{}: {}", source.input_name(), what));
  }
  if (!std::isfinite(s->rssd))
    throw io::ParseError(source.input_name(), 0, "", fmt::format("{}: its rssd is inf", kOverflow));
  write_result(common, to, ctx, source, Pose{s->rotation, Vec3::Zero()}, "rssd", s->rssd);
  return 0;
}

int run(const AlignOptions& o, Context& ctx) {
  ctx.diag.set_quiet(o.t.common.quiet);
  if (o.vectors) return run_vectors(o, ctx);
  if (o.weights) throw UsageError("align: --weights is about the pairs of --vectors");
  if (o.input_option && o.input_option->count() > 0)
    throw UsageError("align: -i/--input is the input of --vectors; give REF and EST as files");
  check_two_inputs(o.t.files, "align", "REF and EST");
  if (o.scale && o.yaw_only)
    throw UsageError("align: --scale and --yaw-only exclude each other (posyaw has no scale)");
  TrajectoryOptions t = o.t;
  t.align = o.yaw_only ? "posyaw" : o.scale ? "sim3" : "se3";
  const Representation to = resolve_output_representation(t.common.to, t.common.degrees);
  configure_output(t.common, ctx);
  Trajectory ref, est;
  ref.keep_stamps = est.keep_stamps = false;  // no pairs by time: 16 bytes a row less
  read_trajectories(t, ctx, ref, est);
  const Association a = associate_and_align(t, ctx, ref, est);
  const Pose ref_T_est{a.alignment.rotation, a.alignment.translation};
  write_result(t.common, to, ctx, *ref.source, ref_T_est, "scale", a.alignment.scale, est.name());
  return 0;
}

}  // namespace

Runner setup_align(CLI::App& app) {
  auto o = std::make_shared<AlignOptions>();
  o->t.common.to = "pose";
  add_trajectory_options(app, o->t, false);
  app.add_option("-t,--to", o->t.common.to,
                 "Representation of the alignment's rotation and translation (--vectors: of the "
                 "rotation, default quat)")
      ->capture_default_str()
      ->type_name("REP");
  app.add_flag("--scale", o->scale, "Also fit the scale (sim3); default: s = 1 (se3)");
  app.add_flag("--yaw-only", o->yaw_only,
               "A translation and a rotation about z only (posyaw, for VIO)");
  app.add_flag("--vectors", o->vectors,
               "Read vector pairs ax ay az bx by bz (-i or stdin) instead of REF and EST; print "
               "the rotation R best taking b onto a (Wahba), then rssd");
  app.add_flag("--weights", o->weights,
               "With --vectors: a seventh field w > 0 weighs each pair (default: all 1)");
  o->input_option = app.add_option("-i,--input", o->input,
                                   "With --vectors: the input of vector pairs (default: stdin)")
                        ->type_name("FILE");
  o->to_option = app.get_option("--to");
  for (const char* name :
       {"--from", "--from-b", "--columns-b", "--time-unit", "--time-unit-b", "--max-dt", "--offset",
        "--assoc", "--by-index", "--n-to-align", "--scale", "--yaw-only"})
    o->trajectory_options.push_back(app.get_option(name));
  app.get_option("--columns")
      ->description(
          "REF's pose fields: 1-based indices, ranges (2-8) or header names; default: every "
          "field after the time. With --vectors: ax ay az bx by bz (w), default the first 6 (7)");
  app.get_option("files")->required(false)->expected(1, 2)->description(
      "REF and EST: two files, or one file and - (stdin); with --vectors its one input (or -i, "
      "or stdin)");
  app.get_option("--input-format")
      ->description(
          "Input format of REF and EST (or of --vectors' input): auto, csv, semicolon, tsv, ssv, "
          "json, jsonl");
  app.get_option("--strict")
      ->description(
          "Warnings about the data (a normalized quaternion, a projected matrix; --vectors: "
          "pairs that do not determine the rotation) are errors");
  return finish_setup(
      app, std::string(kAlignHelp) + "\n" + kVectorsHelp + "\n\n" + kRepresentationHelp, o, run);
}

}  // namespace rotkit::cli
