// rotkit apply: rotate (and translate) the 3-vector of every row, by one rotation given as an
// argument or by the rotation on the same row.
#include <memory>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/literal.hpp"
#include "cli/row_pipeline.hpp"
#include "core/pose.hpp"

namespace rotkit::cli {

namespace {

struct ApplyOptions {
  CommonOptions common;
  std::string rotation;
  std::string vector_columns;
  bool frame = false;
  bool direction = false;
  const CLI::Option* to_option = nullptr;
};

const char* const kApplyExamples = R"(
p' = R p = q p q* (active). --frame expresses a fixed vector in the rotated frame instead:
p' = R^T p = q* p q. A transform or pose also translates points, p' = R p + t (with --frame,
p' = R^T (p - t)); --direction leaves the translation out (velocities, normals, gravity).
With ROT, each row's vector is the last three fields unless --vector-columns; without ROT, each
row carries its own rotation (--columns, with --from) and vector (--vector-columns). The vector
fields are replaced in place; every other field passes through, the rotation too unless --to
is given.

Examples:
  rotkit apply -p 3 euler:ZYX:deg=90,0,0 1,0,0
      0.000,1.000,0.000
  rotkit apply -p 3 euler:ZYX:deg=90,0,0 --frame 1,0,0
      0.000,-1.000,0.000
  rotkit apply -p 3 pose=1,2,3,0.7071067811865476,0,0,0.7071067811865476 -i points.csv
  rotkit apply -p 3 --direction transform:3x4=0,-1,0,1,1,0,0,2,0,0,1,3 -i points.csv
  rotkit apply -p 6 --columns 2-5 --vector-columns 6-8 -i imu.csv)";

int run(const ApplyOptions& o, const std::vector<std::string>& values, Context& ctx) {
  const Representation to = resolve_output_representation(o.common.to, o.common.degrees);
  const Representation from = resolve_representation(o.common.from, o.common.degrees, "--from");
  ctx.diag.set_quiet(o.common.quiet);
  configure_output(o.common, ctx);
  RowSpec spec;
  spec.rotation_columns = o.common.columns;
  spec.number_count = 3;
  spec.number_columns = o.vector_columns;
  spec.number_option = "--vector-columns";
  RowRun run;
  run.write_numbers = true;
  run.parallel = true;  // the step only reads what it captured: rows can run on several threads
  Pose fixed;
  if (!o.rotation.empty()) {
    if (!o.common.columns.empty())
      throw UsageError(
          "apply: --columns selects a rotation on each row; with a ROT argument, "
          "--vector-columns selects the vector");
    fixed = parse_rotation_literal(o.rotation, from, o.common.degrees, "rotation", ctx.diag,
                                   o.common.strict)
                .pose;
    spec.rotation = false;
  } else {
    if (o.vector_columns.empty())
      throw UsageError(
          "apply: give a rotation ROT, or --vector-columns (with --columns) to use the rotation "
          "on each row");
    run.write_rotation = o.to_option && o.to_option->count() > 0;
  }
  RowInput input;
  if (!values.empty()) {
    // A vector on the command line.
    reject_input_with_arguments(o.common, "apply", "a VECTOR");
    std::string joined;
    for (const auto& v : values)
      joined += (joined.empty() ? "" : ",") + v;
    input = argument_input(std::move(joined));
  } else {
    input = open_row_input(o.common.input, ctx);
  }
  const bool per_row = spec.rotation;
  const RowStep step = [&](Row& row, RowError&) {
    const Pose& p = per_row ? row.pose : fixed;
    const Vec3 v(row.number(0), row.number(1), row.number(2));
    Vec3 out;
    if (o.frame)
      out = o.direction ? inverse_transform_direction(p, v) : inverse_transform_point(p, v);
    else
      out = o.direction ? transform_direction(p, v) : transform_point(p, v);
    for (int i = 0; i < 3; ++i)
      row.number(i) = out[i];
    return true;
  };
  return run_rows(std::move(input), o.common, from, to, std::move(spec), ctx, step, run);
}

}  // namespace

Runner setup_apply(CLI::App& app) {
  auto o = std::make_shared<ApplyOptions>();
  auto values = std::make_shared<std::vector<std::string>>();
  add_stream_options(app, o->common);
  add_keep_option(app, o->common);
  o->to_option = app.get_option("--to");
  app.add_option("--vector-columns", o->vector_columns,
                 "Fields holding the 3-vector (indices, a range or header names); default with "
                 "ROT: the last three fields")
      ->type_name("LIST");
  app.add_flag("--frame", o->frame,
               "Express the vector in the rotated frame: p' = R^T p (the inverse rotation)");
  app.add_flag("--direction", o->direction,
               "The vectors are directions: a transform's or pose's translation is not added");
  app.add_option("rotation", o->rotation,
                 "The rotation, [REP=]NUMBERS or bare numbers read with --from; without it, "
                 "each row's rotation (--columns) is used")
      ->type_name("ROT");
  app.add_option("vector", *values,
                 "One vector x,y,z (or x y z) on the command line instead of rows from --input")
      ->type_name("VECTOR");
  app.footer(std::string(kRepresentationHelp) + "\n" + kApplyExamples);
  return [o, values](Context& ctx) { return run(*o, *values, ctx); };
}

}  // namespace rotkit::cli
