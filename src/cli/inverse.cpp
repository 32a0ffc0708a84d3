// rotkit inverse: the inverse of a rotation or rigid motion, of an argument or of every row.
#include <memory>

#include "cli/commands.hpp"
#include "cli/literal.hpp"
#include "cli/row_pipeline.hpp"

namespace rotkit::cli {

namespace {

struct InverseOptions {
  CommonOptions common;
  std::vector<std::string> rotation;       ///< one rotation: its numbers as one argument or several
  const CLI::Option* to_option = nullptr;  ///< --to: given, or the input's representation
};

const char* const kInverseExamples = R"(
The inverse of a rotation R is R^-1 = R^T (quaternion conjugate); of a rigid motion [R t],
[R^T, -R^T t].

Examples:
  rotkit inverse -p 6 --to euler:ZYX:deg euler:ZYX:deg=30,0,0
      -30.000000,0.000000,0.000000
  rotkit inverse pose=1,2,3,0,0,0,1
      1,2,-3,0,0,0,1
  rotkit inverse --from pose 1,2,3,0,0,0,1
      1,2,-3,0,0,0,1
  rotkit inverse --to transform:3x4 pose=1,2,3,0,0,0,1
      -1,0,0,1,0,-1,0,2,0,0,1,-3
  rotkit inverse --from pose:xyzw --to pose:xyzw -i trajectory_tum.txt)";

int run(const InverseOptions& o, Context& ctx) {
  auto [from, to, to_given] = resolve_in_out(o.common, o.to_option->count() > 0, ctx);
  if (!o.rotation.empty()) {
    reject_input_with_arguments(o.common, "inverse", "a ROT argument");
    std::string literal;  // "1 0 0 0" and "1,0,0,0" alike, as convert's VALUES
    for (const auto& part : o.rotation)
      literal += (literal.empty() ? "" : ",") + part;
    const RotationLiteral rot = parse_rotation_literal(literal, from, o.common.degrees, "rotation",
                                                       ctx.diag, o.common.strict);
    const Pose& pose = rot.pose;
    if (!to_given) to = default_output(from, rot.rep.has_translation());
    return write_argument_pose(o.common, to, ctx, inverse(pose));
  }
  // Rotation rows have no translation to carry: their inverse is the conjugate alone.
  const bool rotations_only = !from.has_translation();
  const RowStep step = [rotations_only](Row& row, RowError&) {
    if (rotations_only)
      row.pose.rotation = row.pose.rotation.conjugate();
    else
      row.pose = inverse(row.pose);
    return true;
  };
  return run_input_rows(o.common, from, to, ctx, step, in_place_rows(true));
}

}  // namespace

Runner setup_inverse(CLI::App& app) {
  auto o = std::make_shared<InverseOptions>();
  o->to_option = add_stream_options_to_from(app, o->common);
  add_keep_option(app, o->common);
  app.add_option("rotation", o->rotation,
                 "One rotation, [REP=]NUMBERS or bare numbers (commas or spaces) read with --from; "
                 "without it, "
                 "each row read from --input or stdin is inverted")
      ->type_name("ROT");
  return finish_setup(app, stream_footer(kInverseExamples), o, run);
}

}  // namespace rotkit::cli
