// rotkit compose: products of rotations and rigid motions, of arguments or of every row of a
// stream (L R Rr, inverted, or relative to the previous row).
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/literal.hpp"
#include "cli/row_pipeline.hpp"
#include "core/pose.hpp"

namespace rotkit::cli {

namespace {

struct ComposeOptions {
  CommonOptions common;
  std::vector<std::string> rotations;
  std::string left;
  std::string right;
  bool invert = false;
  bool relative = false;
  const CLI::Option* to_option = nullptr;  ///< --to: given, or the input's representation
};

const char* const kComposeExamples = R"(
Order: compose A B C prints A B C (matrix order): C acts first on a point, as T = T2 T1.
Transforms and poses compose as rigid motions (SE(3)); a rotation counts as zero translation,
and the output keeps the translation when --to is transform or pose (the default --to is
--from's, or pose when a ROT has a translation --from lacks).

Examples:
  rotkit compose -p 3 euler:ZYX:deg=90,0,0 euler:ZYX:deg=0,0,90
      0.500,0.500,0.500,0.500        (yaw 90 after roll 90)
  rotkit compose -p 3 euler:ZYX:deg=0,0,90 euler:ZYX:deg=90,0,0
      0.500,0.500,-0.500,0.500       (roll 90 after yaw 90: the order matters)
  rotkit compose -p 3 --to pose pose=1,2,3,1,0,0,0 euler:ZYX:deg=90,0,0 pose=1,0,0,1,0,0,0
      1.000,3.000,3.000,0.707,0.000,0.000,0.707
  rotkit compose --from pose:xyzw --to pose:xyzw --right pose=0.1,0,0,1,0,0,0 -i trajectory_tum.txt
  rotkit compose --relative --from pose:xyzw --to pose:xyzw -i trajectory_tum.txt)";

RotationLiteral literal(const std::string& text, const Representation& from,
                        const ComposeOptions& o, const std::string& what, Context& ctx) {
  return parse_rotation_literal(text, from, o.common.degrees, what, ctx.diag, o.common.strict);
}

int run(const ComposeOptions& o, Context& ctx) {
  auto [from, to, to_given] = resolve_in_out(o.common, o.to_option->count() > 0, ctx);
  if (!o.rotations.empty()) {
    if (!o.left.empty() || !o.right.empty() || o.invert || o.relative)
      throw UsageError(
          "compose: --left, --right, --invert and --relative apply to rows read from the input; "
          "with ROT arguments, write the product out: compose L A R");
    reject_input_with_arguments(o.common, "compose", "ROT arguments");
    if (o.rotations.size() < 2)
      throw UsageError("compose: give two or more rotations (or none, to read rows)");
    Pose product;
    bool translation = false;
    for (size_t i = 0; i < o.rotations.size(); ++i) {
      const RotationLiteral rot =
          literal(o.rotations[i], from, o, fmt::format("rotation {}", i + 1), ctx);
      product = product * rot.pose;
      translation = translation || rot.rep.has_translation();
    }
    if (!to_given) to = default_output(to, translation);
    return write_argument_pose(o.common, to, ctx, product);
  }
  const RotationLiteral left =
      o.left.empty() ? RotationLiteral{Pose{}, from} : literal(o.left, from, o, "--left", ctx);
  const RotationLiteral right =
      o.right.empty() ? RotationLiteral{Pose{}, from} : literal(o.right, from, o, "--right", ctx);
  if (!to_given)
    to = default_output(from, left.rep.has_translation() || right.rep.has_translation());
  // Rotations alone (no translation in the rows, none in --left or --right): only the
  // quaternions are multiplied, and only by the factors given. The result is the same, up to the
  // sign of a zero component, which no output tells apart (a zero translation stays zero).
  const bool rotations_only = !from.has_translation() && left.pose.translation == Vec3::Zero() &&
                              right.pose.translation == Vec3::Zero();
  const bool has_left = !o.left.empty(), has_right = !o.right.empty();
  std::optional<Pose> previous;  // --relative: the previous row, after --invert
  const RowStep step = [&](Row& row, RowError&) {
    Pose& pose = row.pose;
    if (o.invert) pose = inverse(pose);
    if (o.relative) {
      const Pose current = pose;
      pose = previous ? between(*previous, current) : Pose{};
      previous = current;
    }
    if (!rotations_only) {
      pose = left.pose * pose * right.pose;
    } else {
      if (has_left) pose.rotation = left.pose.rotation * pose.rotation;
      if (has_right) pose.rotation = pose.rotation * right.pose.rotation;
    }
    return true;
  };
  // Rows are independent unless --relative links them.
  return run_input_rows(o.common, from, to, ctx, step, in_place_rows(!o.relative));
}

}  // namespace

Runner setup_compose(CLI::App& app) {
  auto o = std::make_shared<ComposeOptions>();
  o->to_option = add_stream_options_to_from(app, o->common);
  add_keep_option(app, o->common);
  app.add_option("--left", o->left,
                 "Stream mode: multiply every row on the left by ROT ([REP=]NUMBERS, bare "
                 "numbers read with --from): L R")
      ->type_name("ROT");
  app.add_option("--right", o->right, "Stream mode: multiply every row on the right by ROT: R Rr")
      ->type_name("ROT");
  app.add_flag("--invert", o->invert, "Stream mode: invert each row first (L R^-1 Rr)");
  app.add_flag("--relative", o->relative,
               "Stream mode: each row becomes R_{i-1}^-1 R_i, the increment from the previous "
               "row (the first row gives the identity)");
  app.add_option("rotations", o->rotations,
                 "Rotations to multiply in written order, each [REP=]NUMBERS (e.g. "
                 "euler:ZYX:deg=90,0,0, quat:inv=1,0,0,0) or bare numbers read with --from; "
                 "without them, rows are read from --input or stdin")
      ->type_name("ROT");
  return finish_setup(app, stream_footer(kComposeExamples), o, run);
}

}  // namespace rotkit::cli
