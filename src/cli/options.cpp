#include "cli/options.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "cli/literal.hpp"
#include "cli/plot_output.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"

namespace rotkit::cli {

void add_representation_options(CLI::App& app, CommonOptions& o, const std::string& from_default,
                                const std::string& to_default) {
  o.from = from_default;
  o.to = to_default;
  app.add_option("-f,--from", o.from, "Representation of the input (see below)")
      ->capture_default_str()
      ->type_name("REP");
  app.add_option("-t,--to", o.to, "Representation of the output (see below)")
      ->capture_default_str()
      ->type_name("REP");
  app.add_flag("-d,--degrees", o.degrees,
               "Angles in degrees on both sides (unless a representation says :rad)");
}

void add_input_options(CLI::App& app, CommonOptions& o) {
  app.add_option("-i,--input", o.input, "Input file (- is stdin, the default)")->type_name("FILE");
  app.add_option("--input-format", o.input_format,
                 "Input format: auto (detect from the content), csv, semicolon, tsv, ssv "
                 "(whitespace-separated), json, jsonl")
      ->capture_default_str()
      ->type_name("FMT");
  app.add_option("--header-lines", o.header_lines,
                 "Exactly N leading lines are headers (default: the leading lines before the first "
                 "row with numbers in the rotation's fields; a line that starts like a number is "
                 "data; more than 3 header lines and no data is an error)")
      ->type_name("N")
      ->check(CLI::NonNegativeNumber);
  app.add_option("-c,--columns", o.columns,
                 "Fields holding the rotation: 1-based indices, ranges (2-8, 5,6,7,4) or header "
                 "names (each naming one field); default: the last fields of each row. Other "
                 "fields pass through")
      ->type_name("LIST");
}

void add_precision_option(CLI::App& app, int& precision) {
  app.add_option("-p,--precision", precision,
                 "Print N decimals (default: the shortest text that reads back to the same "
                 "double)")
      ->type_name("N")
      ->check(CLI::Range(0, 17));
}

void add_output_options(CLI::App& app, CommonOptions& o) {
  app.add_option("-F,--format", o.format,
                 "Output format: csv, tsv, ssv (space-separated), json, jsonl, text (aligned in "
                 "columns 24 wide); "
                 "default: the input's format and delimiter (csv for values on the command line)")
      ->type_name("FMT");
  add_precision_option(app, o.precision);
  app.add_flag("--no-header", o.no_header,
               "Write no header lines (the input's header is still read, so --columns can name "
               "its fields): for output split into blocks, e.g. by GNU parallel --pipe --header 1");
  app.add_flag("--line-buffered", o.line_buffered,
               "Flush after every row (the default when stdout is a terminal)");
  app.add_option("-j,--threads", o.threads,
                 "Threads (default: one per core): row-independent subcommands transform blocks "
                 "of rows in parallel, as does slerp --keyframes with its --at times; ape, rpe "
                 "and align read EST while REF is read (two files "
                 "on disk); integrate and fuse parse a file's rows ahead of the filter; with 2 "
                 "or more, a second thread formats and writes the output; 1 does everything on "
                 "one thread. The output is the same")
      ->type_name("N")
      ->check(CLI::NonNegativeNumber);
}

void add_check_options(CLI::App& app, CommonOptions& o) {
  app.add_flag("-q,--quiet", o.quiet, "No warnings on stderr");
  app.add_flag("--strict", o.strict,
               "Warnings about the data (normalized quaternion, projected matrix) are errors");
  app.add_flag("--skip-invalid", o.skip_invalid,
               "Report each bad row and go on (the exit status is still 1)");
}

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double x;
        if (io::parse_double(text, x) && std::isfinite(x) && x > 0.0) return {};
        return fmt::format("'{}' is not a number > 0", io::printable(text));
      },
      "POSITIVE");
}

CLI::Option* add_time_unit_out_option(CLI::App& app, std::string& unit, const std::string& what) {
  return app
      .add_option("--time-unit-out", unit,
                  "Unit of the times written: s, ms, us, ns, converted exactly in decimal from "
                  "--time-unit's (ns to s: 1403715273262142976 is 1403715273.262142976), the "
                  "header's unit renamed; default: copied byte for byte. " +
                      what)
      ->type_name("UNIT")
      ->check(CLI::IsMember({"s", "ms", "us", "ns"}));
}

void add_sample_input_options(CLI::App& app, SampleOptions& o, const std::string& columns_help) {
  add_input_options(app, o.common);
  app.get_option("--columns")->description(columns_help);
  o.common.to = "quat";
  app.add_option("-t,--to", o.common.to, "Representation of the output orientation (see below)")
      ->capture_default_str()
      ->type_name("REP");
  app.add_flag("-d,--degrees", o.common.degrees,
               "Angles of --to and --initial in degrees (unless they say :rad)");
  auto* rate =
      app.add_option("--rate", o.rate_hz, "Sampling rate in Hz when the rows have no time field")
          ->type_name("HZ")
          ->check(positive_number());
  CLI::Option* unit = app.add_option("--time-unit", o.time_unit,
                                     "Unit of the time field: s, ms, us, ns (EuRoC: ns)")
                          ->capture_default_str()
                          ->type_name("UNIT")
                          ->check(CLI::IsMember({"s", "ms", "us", "ns"}));
  rate->excludes(unit);
  add_time_unit_out_option(app, o.time_unit_out,
                           "The time of each row (with --rate: k/HZ, from seconds).");
  o.time_unit_option = unit;
  app.add_option("--gyro-unit", o.gyro_unit,
                 "Unit of the gyroscope rates: rad/s or deg/s (a header naming the other, "
                 "\"gx (deg/s)\", warns)")
      ->capture_default_str()
      ->type_name("UNIT")
      ->check(CLI::IsMember({"rad/s", "deg/s"}));
  app.add_option("--bias", o.bias,
                 "Gyro bias to subtract, X,Y,Z in --gyro-unit, or mean:N for the mean of the "
                 "first N samples (a log that starts at rest), subtracted from every sample")
      ->type_name("X,Y,Z|mean:N");
}

void add_sample_output_options(CLI::App& app, SampleOptions& o, const std::string& strict_help) {
  add_plot_option(app, o.plot_path, "the orientation over time as Euler angles");
  app.add_option("--plot-euler", o.plot_euler,
                 "--plot: the Euler sequence drawn, in degrees (ZYX:rad: radians)")
      ->capture_default_str()
      ->type_name("SEQ");
  app.add_option("--every", o.every, "Write every N-th row only (the first is always written)")
      ->type_name("N")
      ->check(positive_number());
  add_output_options(app, o.common);
  app.add_flag("-q,--quiet", o.common.quiet, "No warnings on stderr");
  app.add_flag("--strict", o.common.strict, strict_help);
  app.add_flag("--skip-invalid", o.common.skip_invalid,
               "Report each bad row, leave it out and go on (the exit status is still 1)");
}

namespace {

/// --bias X,Y,Z or mean:N into `s`.
void resolve_bias(const std::string& bias, SampleSettings& s) {
  if (bias.starts_with("mean:")) {
    const std::string n = bias.substr(5);
    std::size_t count = 0;
    const auto [p, ec] = std::from_chars(n.data(), n.data() + n.size(), count);
    if (ec != std::errc() || p != n.data() + n.size() || count == 0)
      throw UsageError(fmt::format("--bias: '{}' is not mean:N with a count N >= 1", bias));
    s.bias_mean_count = count;
  } else if (!bias.empty()) {
    std::vector<double> v;
    std::string bad;
    if (!parse_number_list(bias, v, bad))
      throw UsageError(fmt::format("--bias: '{}' is not a number", bad));
    if (v.size() != 3)
      throw UsageError(
          fmt::format("--bias: expected X,Y,Z (3 numbers) or mean:N, got {} numbers", v.size()));
    s.correction.bias = Vec3(v[0], v[1], v[2]);
  }
}

}  // namespace

void resolve_sample_settings(const SampleOptions& o, Context& ctx, SampleSettings& s) {
  ctx.diag.set_quiet(o.common.quiet);
  s.to = resolve_output_representation(o.common.to, o.common.degrees);
  if (!parse_time_unit(o.time_unit, s.units_per_second))
    throw UsageError(fmt::format("--time-unit: unknown unit '{}' (s, ms, us, ns)", o.time_unit));
  s.time_unit_given = o.time_unit_option && o.time_unit_option->count() > 0;
  if (o.gyro_unit == "deg/s")
    s.correction.rad_s_per_unit = kRadPerDegree;
  else if (o.gyro_unit != "rad/s")
    throw UsageError(fmt::format("--gyro-unit: unknown unit '{}' (rad/s, deg/s)", o.gyro_unit));
  resolve_bias(o.bias, s);
  if (!o.initial.empty()) {
    const Representation quat = resolve_representation("quat", o.common.degrees, "--initial");
    s.q_initial = parse_rotation_literal(o.initial, quat, o.common.degrees, "--initial", ctx.diag,
                                         o.common.strict)
                      .pose.rotation;
  }
  if (o.every < 1) throw UsageError("--every: N must be at least 1");
  s.every = static_cast<std::size_t>(o.every);
  s.rate_hz = o.rate_hz;
  s.time_out = resolve_time_output(o.time_unit_out, s.rate_hz > 0.0 ? 1.0 : s.units_per_second);
  check_plot_path(o.plot_path, "--plot");
  parse_plot_euler(o.plot_euler);  // a bad sequence fails before the input is read
  configure_output(o.common, ctx);
}

TimeOutput resolve_time_output(const std::string& out_unit, double in_units_per_second) {
  TimeOutput t;
  if (out_unit.empty()) return t;
  t.active = true;
  t.from_units_per_second = in_units_per_second;
  if (!parse_time_unit(out_unit, t.to_units_per_second))
    throw UsageError(fmt::format("--time-unit-out: unknown unit '{}' (s, ms, us, ns)", out_unit));
  return t;
}

constexpr const char* kKeepHelp =
    "Of the other fields (those the rotation is not read from), write only LIST, in their input "
    "order: 1-based indices, ranges or header names, or none (EuRoC to TUM: --keep 1); default: "
    "all pass through";

void add_keep_option(CLI::App& app, CommonOptions& o) {
  app.add_option("--keep", o.keep, kKeepHelp)->type_name("LIST");
}

void add_stream_options(CLI::App& app, CommonOptions& o) {
  add_representation_options(app, o, "quat", "quat");
  add_input_options(app, o);
  add_output_options(app, o);
  add_check_options(app, o);
}

const CLI::Option* add_stream_options_to_from(CLI::App& app, CommonOptions& o) {
  add_stream_options(app, o);
  return app.get_option("--to")->description(kToDefaultsToInput)->default_str("");
}

}  // namespace rotkit::cli
