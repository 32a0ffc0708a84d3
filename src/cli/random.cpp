// rotkit random: uniformly distributed rotations, reproducible from a seed.
#include <array>
#include <charconv>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <string>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "core/random.hpp"
#include "io/errors.hpp"

namespace rotkit::cli {

namespace {

struct RandomOptions {
  std::string count;  ///< N, read by parse_whole (CLI11 would wrap -1 and clamp 1e30)
  std::string seed;   ///< empty: a random seed
  std::string to = "quat";
  bool degrees = false;
  std::string format = "csv";
  int precision = -1;
  bool header = false;
  bool no_header = false;  ///< --no-header: not even text's header
  bool line_buffered = false;
};

const char* const kRandomExamples = R"(
Rotations are uniform on SO(3) (Haar measure): unit quaternions uniform on the 3-sphere by
Marsaglia's method, from std::mt19937_64 seeded with --seed. A seed gives the same quaternions
on every platform, bit for bit; other representations are computed from them with the
platform's libm. Without --seed the seed is drawn from std::random_device.

Examples:
  rotkit random 3 --seed 42
  rotkit random 1000 --seed 7 --to euler:ZYX:deg --format tsv --header
  rotkit random 5 --seed 1 --to matrix --format json)";

/// A whole number 0..2^64-1 written in decimal digits only; throws UsageError naming `what`.
std::uint64_t parse_whole(const std::string& text, const char* what) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
      ec != std::errc() || p != end)
    throw UsageError(fmt::format("{}: '{}' is not a whole number from 0 to {}", what,
                                 io::printable(text), std::numeric_limits<std::uint64_t>::max()));
  return v;
}

int run(const RandomOptions& o, Context& ctx) {
  const std::uint64_t count = parse_whole(o.count, "N");
  const bool seed_given = !o.seed.empty();
  const std::uint64_t seed_value = seed_given ? parse_whole(o.seed, "--seed") : 0;
  const Representation to = resolve_output_representation(o.to, o.degrees);
  io::OutputOptions out_options;
  out_options.precision = o.precision;
  if (!io::parse_output_format(o.format, out_options.format))
    throw UsageError(
        fmt::format("--format: unknown format '{}' (csv, tsv, ssv, json, jsonl, text)", o.format));
  ctx.out.set_line_buffered(o.line_buffered || ctx.out.line_buffered());
  io::RecordWriter writer(ctx.out, out_options);
  const auto names = field_names(to);
  if (writer.is_json() || out_options.format == io::OutputFormat::text) writer.set_names(names);
  if (o.header && o.no_header) throw UsageError("random: give --header or --no-header, not both");
  if (!o.no_header && (o.header || out_options.format == io::OutputFormat::text))
    writer.names_line("", names);
  const std::uint64_t seed = seed_given ? seed_value : std::random_device{}();
  RotationSampler sampler(seed);
  std::array<double, 16> values;
  for (std::uint64_t i = 0; i < count; ++i) {
    const EncodeResult e = encode(to, Pose{sampler.next(), Vec3::Zero()}, values.data());
    writer.begin_row();
    for (int k = 0; k < e.count; ++k)
      writer.number_field(values[k]);
    writer.end_row();
  }
  writer.finish();
  return 0;
}

}  // namespace

Runner setup_random(CLI::App& app) {
  auto o = std::make_shared<RandomOptions>();
  app.add_option("N", o->count, "How many rotations")->type_name("N")->required();
  app.add_option("-s,--seed", o->seed, "Seed of the generator (default: a random one)")
      ->type_name("S");
  app.add_option("-t,--to", o->to, "Representation of the output (see convert --help)")
      ->capture_default_str()
      ->type_name("REP");
  app.add_flag("-d,--degrees", o->degrees, "Angles in degrees (unless --to says :rad)");
  app.add_option("-F,--format", o->format,
                 "Output format: csv, tsv, ssv (space-separated), json, jsonl, text (aligned in "
                 "columns 24 wide)")
      ->capture_default_str()
      ->type_name("FMT");
  add_precision_option(app, o->precision);
  app.add_flag("--header", o->header, "Start csv, tsv and ssv output with a line of field names");
  app.add_flag("--no-header", o->no_header, "No header line, not even text's");
  app.add_flag("--line-buffered", o->line_buffered,
               "Flush after every row (the default when stdout is a terminal)");
  return finish_setup(app, kRandomExamples, o, run);
}

}  // namespace rotkit::cli
