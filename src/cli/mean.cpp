// rotkit mean: the chordal L2 mean of every rotation of the input (and the mean translation of
// poses), optionally weighted; one output row.
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/row_pipeline.hpp"
#include "core/mean.hpp"

namespace rotkit::cli {

namespace {

struct MeanOptions {
  CommonOptions common;
  std::string weights_column;
};

const char* const kMeanExamples = R"(
The mean is the rotation R minimizing sum_i w_i |R - R_i|_F^2 (chordal L2 mean): the
eigenvector of the largest eigenvalue of sum_i w_i q_i q_i^T (Markley et al. 2007); it does not
depend on the quaternion signs. Poses and transforms also get the weighted mean translation.
The output is one row: the mean, in --to (other fields of the rows do not pass through).

Examples:
  rotkit mean --from euler:ZYX:deg --to euler:ZYX:deg -p 6 -i headings.csv
      20.000000,0.000000,0.000000
  rotkit mean --from euler:ZYX:deg --to euler:ZYX:deg -p 6 --weights-column 4 -i headings_weighted.csv
  rotkit mean --from pose:xyzw --columns 2-8 --to pose -i trajectory_tum.txt)";

int run(const MeanOptions& o, Context& ctx) {
  const Representation to = resolve_output_representation(o.common.to, o.common.degrees);
  const Representation from = resolve_representation(o.common.from, o.common.degrees, "--from");
  ctx.diag.set_quiet(o.common.quiet);
  RowSpec spec;
  if (!o.weights_column.empty()) {
    spec.number_count = 1;
    spec.number_columns = o.weights_column;
    spec.number_option = "--weights-column";
  }
  RowRun run;
  run.write_rows = false;
  PoseMean mean;
  size_t rows = 0;
  const RowStep step = [&](Row& row, RowError& error) {
    const bool weighted = row.number_count() > 0;
    const double weight = weighted ? row.number(0) : 1.0;
    if (weighted) error.number = 0;  // an error is about the weight's field
    if (!std::isfinite(mean.rotation_mean().total_weight() + weight) && weight >= 0.0) {
      error.what = fmt::format("weight {} makes the sum of the weights overflow", weight);
      return false;
    }
    if (!mean.add(row.pose, weight)) {
      error.what = fmt::format("weight {} is not a finite number >= 0", weight);
      return false;
    }
    ++rows;
    return true;
  };
  run.summary = [&](Pose& pose, std::string& error) {
    const std::optional<Pose> result = mean.result();
    if (!result) {
      error = rows == 0 ? "no rotations to average" : "the weights sum to zero";
      return false;
    }
    pose = *result;
    if (mean.rotation_mean().ambiguous())
      ctx.diag.note(fmt::format(
          "the mean is not unique (the two largest eigenvalues agree to {:.3g}): the rotations "
          "are spread too evenly for one average",
          1.0 - *mean.rotation_mean().eigenvalue_ratio()));
    return true;
  };
  return run_input_rows(o.common, from, to, ctx, step, run, std::move(spec));
}

}  // namespace

Runner setup_mean(CLI::App& app) {
  auto o = std::make_shared<MeanOptions>();
  add_stream_options(app, o->common);
  app.add_option("-w,--weights-column", o->weights_column,
                 "The field holding each row's weight (>= 0; 1-based index or header name); "
                 "default: equal weights")
      ->type_name("FIELD");
  return finish_setup(app, stream_footer(kMeanExamples), o, run);
}

}  // namespace rotkit::cli
