// rotkit convert: any representation to any other, from arguments or a stream.
#include <memory>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/literal.hpp"
#include "cli/row_pipeline.hpp"

namespace rotkit::cli {

namespace {

struct ConvertOptions {
  CommonOptions common;
  std::vector<std::string> values;
  std::string time_unit;      ///< --time-unit (empty: not given)
  std::string time_unit_out;  ///< --time-unit-out (empty: not given)
};

const char* const kConvertExamples = R"(
Examples:
  rotkit convert --from euler:ZYX --degrees --to quat 90 0 0
      0.7071067811865476,0,0,0.7071067811865475
  rotkit convert --to euler:ZYX:deg quat=0.7071067811865476,0,0,0.7071067811865475
  rotkit convert --from quat --to matrix -- -0.5,0.5,0.5,0.5
  rotkit convert --from pose:xyzw --to transform:3x4 -i trajectory_tum.txt
  rotkit convert --columns qw,qx,qy,qz --to euler:ZYX:deg -i groundtruth.csv
  rotkit convert --time-unit ns --time-unit-out s --from pose --to pose:xyzw -F ssv -i trajectory.csv)";

int run(const ConvertOptions& o, Context& ctx) {
  const Representation to = resolve_output_representation(o.common.to, o.common.degrees);
  Representation from = resolve_representation(o.common.from, o.common.degrees, "--from");
  configure_output(o.common, ctx);
  ctx.diag.set_quiet(o.common.quiet);
  CommonOptions common = o.common;
  RowInput input;
  if (o.values.empty()) {
    input = open_row_input(o.common.input, ctx);
  } else {
    // Values on the command line: a literal REP=NUMBERS, or bare numbers read with --from.
    reject_input_with_arguments(o.common, "convert", "VALUES");
    std::string joined;
    for (const auto& v : o.values) {
      if (!joined.empty()) joined += ',';
      joined += v;
    }
    const size_t eq = joined.find('=');
    if (eq != std::string::npos) {
      from = resolve_representation(joined.substr(0, eq), o.common.degrees, "value");
      joined = joined.substr(eq + 1);
    }
    input = argument_input(std::move(joined));
    common.columns.clear();
  }
  RowSpec spec;
  spec.rotation_columns = common.columns;
  RowRun run;
  // A time: the first field, the rotation the fields after it unless --columns.
  spec.time = !o.time_unit.empty() || !o.time_unit_out.empty();
  if (spec.time) {
    if (!o.values.empty())
      throw UsageError("convert: --time-unit and --time-unit-out are for rows read from an input");
    double units_per_second = 1.0;
    parse_time_unit(o.time_unit.empty() ? "s" : o.time_unit, units_per_second);
    run.time_out = resolve_time_output(o.time_unit_out, units_per_second);
    spec.time_units_per_second = units_per_second;
  }
  return run_rows(std::move(input), common, from, to, std::move(spec), ctx, nullptr, run);
}

}  // namespace

Runner setup_convert(CLI::App& app) {
  auto o = std::make_shared<ConvertOptions>();
  add_stream_options(app, o->common);
  add_keep_option(app, o->common);
  app.add_option("values", o->values,
                 "One rotation: numbers (commas or spaces) read with --from, or REP=NUMBERS; "
                 "without values, rows are read from --input or stdin")
      ->type_name("VALUES");
  app.add_option("--time-unit", o->time_unit,
                 "The first field is a time in this unit: s, ms, us, ns (EuRoC: ns); with it or "
                 "--time-unit-out the rotation is the fields after the time unless --columns")
      ->type_name("UNIT")
      ->check(CLI::IsMember({"s", "ms", "us", "ns"}));
  add_time_unit_out_option(app, o->time_unit_out,
                           "The time is the first field (unit: --time-unit, default s).");
  return finish_setup(app, stream_footer(kConvertExamples), o, run);
}

}  // namespace rotkit::cli
