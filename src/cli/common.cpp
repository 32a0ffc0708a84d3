#include "cli/common.hpp"

#include <cmath>

#include <fmt/format.h>

#include "cli/parallel.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"
#include "io/record_reader.hpp"

namespace rotkit::cli {

const char* const kRepresentationHelp =
    R"(Representations (REP, for --from and --to), with optional :modifiers:
  quat                Hamilton unit quaternion, order w x y z (the default)
  quat:xyzw           Hamilton, scalar last (ROS, Eigen coeffs, scipy)
  quat:jpl            JPL quaternion = conjugate of the Hamilton one, order x y z w
                      (quat:jpl:wxyz for scalar first)
  matrix              3x3 rotation matrix, row-major (matrix:col for column-major)
  transform           4x4 homogeneous [R t; 0 1], row-major, 16 numbers, or the top three
                      rows (12); transform:3x4 writes 12; translation is carried through
  pose                tx ty tz qw qx qy qz (pose:xyzw: tx ty tz qx qy qz qw, the TUM order)
  rotvec              rotation vector: angle times unit axis
  axis-angle          ax ay az angle (unit axis)
  euler:SEQ           three angles in the order of the axis sequence SEQ; uppercase =
                      intrinsic (rotating axes), lowercase = extrinsic (static axes); all 24:
                      XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ and the same in
                      lowercase; transforms3d's sxyz (static) and rzyx (rotating) work too.
                      euler:ZYX is yaw, pitch, roll.
  mrp                 modified Rodrigues parameters
Modifiers: :deg / :rad  angles of euler, rotvec and axis-angle (--degrees sets both sides)
           :passive (or :inv)  the numbers describe the frame (coordinate) transformation,
                      the inverse of the active rotation (world->camera matrices)
Conventions: active rotations of points, Hamilton product, R = R2 R1 applies R1 first.
Outputs are canonical: quaternion w >= 0, rotation angle in [0, pi], Euler angles with the
first and third in [-pi, pi] and the middle in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper
Euler); at gimbal lock the third angle is set to 0 (one warning per stream).)";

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
                 "Exactly N leading lines are headers (default: the leading lines that do not "
                 "start like a number)")
      ->type_name("N")
      ->check(CLI::NonNegativeNumber);
  app.add_option("-c,--columns", o.columns,
                 "Fields holding the rotation: 1-based indices, ranges (2-8, 5,6,7,4) or header "
                 "names; default: the last fields of each row. Other fields pass through")
      ->type_name("LIST");
}

void add_output_options(CLI::App& app, CommonOptions& o) {
  app.add_option("-F,--format", o.format,
                 "Output format: csv, tsv, ssv (space-separated), json, jsonl, text (aligned); "
                 "default: the input's format and delimiter (csv for values on the command line)")
      ->type_name("FMT");
  app.add_option("-p,--precision", o.precision,
                 "Print N decimals (default: the shortest text that reads back to the same "
                 "double)")
      ->type_name("N")
      ->check(CLI::Range(0, 17));
  app.add_flag("--line-buffered", o.line_buffered,
               "Flush after every row (the default when stdout is a terminal)");
  app.add_option("-j,--threads", o.threads,
                 "Threads (default: one per core): row-independent subcommands transform blocks "
                 "of rows in parallel; with 2 or more, a second thread formats and writes the "
                 "output; 1 does everything on one thread. The output is the same")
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

void reject_input_with_arguments(const CommonOptions& o, const std::string& command,
                                 const std::string& what) {
  if (o.input != "-")
    throw UsageError(fmt::format("{}: give either {} or -i/--input, not both", command, what));
}

Representation resolve_representation(const std::string& text, bool degrees,
                                      const std::string& option) {
  if (io::printable(text, text.size() + 1) != text)
    throw UsageError(
        fmt::format("{}: '{}' is not a representation name", option, io::printable(text)));
  auto parsed = parse_representation(text);
  if (!parsed.rep) throw UsageError(fmt::format("{}: {}", option, parsed.error));
  Representation rep = *parsed.rep;
  if (degrees && !parsed.angle_unit_written) rep.degrees = true;
  return rep;
}

void configure_output(const CommonOptions& o, Context& ctx) {
  ctx.out.set_line_buffered(o.line_buffered || ctx.out.line_buffered());
  ctx.out.set_async(!ctx.out.line_buffered() && resolve_threads(o.threads) > 1);
}

std::string describe_check(const DecodeResult& d, const Representation& rep, bool strict) {
  if (strict && d.check != Check::ok && !is_error(d.check))
    return describe(d, rep, false) + " (--strict)";
  return describe(d, rep);
}

}  // namespace rotkit::cli
