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
  const Representation from = resolve_representation(o.common.from, o.common.degrees, "--from");
  const bool to_given = o.to_option->count() > 0;
  Representation to =
      to_given ? resolve_representation(o.common.to, o.common.degrees, "--to") : from;
  ctx.diag.set_quiet(o.common.quiet);
  configure_output(o.common, ctx);
  if (!o.rotation.empty()) {
    reject_input_with_arguments(o.common, "inverse", "a ROT argument");
    std::string literal;  // "1 0 0 0" and "1,0,0,0" alike, as convert's VALUES
    for (const auto& part : o.rotation)
      literal += (literal.empty() ? "" : ",") + part;
    const RotationLiteral rot = parse_rotation_literal(literal, from, o.common.degrees, "rotation",
                                                       ctx.diag, o.common.strict);
    const Pose& pose = rot.pose;
    if (!to_given) to = default_output(from, rot.rep.has_translation());
    RowSink sink(o.common, to, ctx);
    return write_argument_rows(sink, o.common, ctx, 1,
                               [&](size_t, std::string&) { return inverse(pose); });
  }
  const RowStep step = [](Row& row, RowError&) {
    row.pose = inverse(row.pose);
    return true;
  };
  RowRun run;
  run.parallel = true;
  return run_input_rows(o.common, from, to, ctx, step, run);
}

}  // namespace

Runner setup_inverse(CLI::App& app) {
  auto o = std::make_shared<InverseOptions>();
  add_stream_options(app, o->common);
  o->to_option = app.get_option("--to")->description(kToDefaultsToInput)->default_str("");
  app.add_option("rotation", o->rotation,
                 "One rotation, [REP=]NUMBERS or bare numbers (commas or spaces) read with --from; "
                 "without it, "
                 "each row read from --input or stdin is inverted")
      ->type_name("ROT");
  app.footer(std::string(kRepresentationHelp) + "\n" + kInverseExamples);
  return [o](Context& ctx) { return run(*o, ctx); };
}

}  // namespace rotkit::cli
