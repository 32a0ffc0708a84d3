#include "cli/common.hpp"

#include <cmath>

#include <fmt/format.h>

#include "cli/parallel.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"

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
                      euler:ZYX is yaw, pitch, roll. One or two axes (euler:z:deg=90, euler:ZY,
                      as scipy's from_euler('z')) are read, never written (--to needs three).
  mrp                 modified Rodrigues parameters
Modifiers: :deg / :rad  angles of euler, rotvec and axis-angle (--degrees sets both sides)
           :passive (or :inv)  the numbers describe the frame (coordinate) transformation,
                      the inverse of the active rotation (world->camera matrices)
Conventions: active rotations of points, Hamilton product, R = R2 R1 applies R1 first.
Outputs are canonical: every quaternion (JPL too) w >= 0, rotation angle in [0, pi], Euler
angles with the first and third in [-pi, pi] and the middle in [-pi/2, pi/2] (Tait-Bryan) or
[0, pi] (proper Euler); at gimbal lock the third angle is set to 0 (one warning per stream).)";

void check_two_inputs(const std::vector<std::string>& files, const std::string& command,
                      const std::string& names) {
  if (files.size() != 2)
    throw UsageError(
        two_inputs_message(command, names, files.empty() ? "none" : std::to_string(files.size())));
  if (files[0] == "-" && files[1] == "-")
    throw UsageError(fmt::format("{}: only one of {} can be - (stdin)", command, names));
}

std::string two_inputs_message(const std::string& command, const std::string& names,
                               std::string_view got) {
  return fmt::format("{}: expected two inputs, {}; got {}", command, names, got);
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

Representation resolve_output_representation(const std::string& text, bool degrees,
                                             const std::string& option) {
  Representation rep = resolve_representation(text, degrees, option);
  if (!rep.can_encode())
    throw UsageError(fmt::format(
        "{}: '{}' has {}: an output needs three (e.g. euler:{}); one or two, as scipy's "
        "from_euler('{}'), are read only",
        option, text, rep.euler.count == 1 ? "one axis" : "two axes",
        rep.euler.intrinsic ? "ZYX" : "zyx", rep.euler.name()));
  return rep;
}

void configure_output(const CommonOptions& o, Context& ctx) {
  ctx.out.set_line_buffered(o.line_buffered || ctx.out.line_buffered());
  ctx.out.set_async(!ctx.out.line_buffered() && resolve_threads(o.threads) > 1);
}

io::OutputOptions output_format_option(const CommonOptions& o) {
  io::OutputOptions out;
  out.precision = o.precision;
  if (!o.format.empty() && !io::parse_output_format(o.format, out.format))
    throw UsageError(
        fmt::format("--format: unknown format '{}' (csv, tsv, ssv, json, jsonl, text)", o.format));
  return out;
}

std::string describe_check(const DecodeResult& d, const Representation& rep, bool strict) {
  if (strict && d.status != DecodeStatus::ok && !is_error(d.status))
    return describe(d, rep, false) + " (--strict)";
  return describe(d, rep);
}

Representation default_output(const Representation& from, bool literal_translation) {
  if (from.has_translation() || !literal_translation) return from;
  Representation pose;
  pose.kind = RepKind::pose;
  pose.scalar_last = from.kind == RepKind::quat && from.scalar_last;
  pose.jpl = from.kind == RepKind::quat && from.jpl;
  return pose;
}

InOut resolve_in_out(const CommonOptions& o, bool to_given, Context& ctx) {
  InOut r;
  r.from = resolve_representation(o.from, o.degrees, "--from");
  r.to_given = to_given;
  r.to = to_given ? resolve_output_representation(o.to, o.degrees)
                  : (r.from.can_encode() ? r.from : Representation{});
  ctx.diag.set_quiet(o.quiet);
  configure_output(o, ctx);
  return r;
}

}  // namespace rotkit::cli
