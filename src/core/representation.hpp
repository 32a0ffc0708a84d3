#pragma once
/// Representations of a rotation or rigid motion as a list of numbers, and the conversion of such
/// a list to and from a Pose. Names and modifiers (see `representation_help`):
///   quat[:wxyz|:xyzw][:jpl]   Hamilton unit quaternion, w x y z by default; jpl is the conjugate
///                             quaternion, x y z w by default
///   matrix[:col]              3x3 rotation matrix, row-major by default
///   transform[:3x4|:4x4][:col] homogeneous [R t; 0 1], 16 numbers or the top 12
///   pose[:xyzw]               tx ty tz qw qx qy qz (xyzw: the TUM order tx ty tz qx qy qz qw)
///   rotvec                    rotation vector theta * axis
///   axis-angle                ax ay az theta
///   euler:SEQ                 an angle per axis of the sequence SEQ: three (see euler.hpp);
///                             one or two (euler:z, euler:ZY) are read, not written
///   mrp                       modified Rodrigues parameters
/// Modifiers on any name: deg / rad (angles of euler, rotvec, axis-angle), passive / inv (the
/// numbers describe the frame transformation: the inverse of the active rotation).
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "euler.hpp"
#include "types.hpp"

namespace rotkit {

enum class RepKind { quat, matrix, transform, pose, rotvec, axis_angle, euler, mrp };

/// How many numbers a transform row holds: decided by the modifier, or by the input (16 when a
/// row has at least 16 numbers, else 12) when `automatic`.
enum class TransformRows { automatic, three, four };

struct Representation {
  RepKind kind = RepKind::quat;
  bool scalar_last = false;   ///< quat / pose: x y z w order
  bool jpl = false;           ///< quat / pose: JPL quaternion = conjugate of the Hamilton one
  bool column_major = false;  ///< matrix / transform
  bool degrees = false;       ///< angles of euler, rotvec, axis-angle
  bool passive = false;       ///< numbers describe the inverse (frame) transformation
  TransformRows transform_rows = TransformRows::automatic;
  EulerSequence euler;

  bool has_translation() const { return kind == RepKind::transform || kind == RepKind::pose; }
  bool has_angles() const {
    return kind == RepKind::euler || kind == RepKind::rotvec || kind == RepKind::axis_angle;
  }
  /// False for an Euler sequence of one or two axes ("euler:z"): read only, as scipy's
  /// from_euler("z"); every other representation is written too.
  bool can_encode() const { return kind != RepKind::euler || euler.count == 3; }
};

struct RepresentationParse {
  std::optional<Representation> rep;
  /// True when the text names the angle unit (:deg or :rad); false when rep.degrees is only the
  /// default (radians).
  bool angle_unit_written = false;
  std::string error;  ///< when rep is empty: what is wrong, with a "did you mean" when one is close
};

/// Parses "name[:modifier...]" as listed above.
RepresentationParse parse_representation(std::string_view text);

/// The canonical spelling, e.g. "euler:ZYX:deg", "quat:xyzw".
std::string to_string(const Representation& rep);

/// Numbers in one value of `rep` (transform: 12 or 16; automatic counts as 16).
int number_count(const Representation& rep);

/// Output field names, e.g. qw qx qy qz; euler:ZYX gives Z1 Y2 X3 (axis and position).
std::vector<std::string> field_names(const Representation& rep);

/// Spellings offered by completions and suggestions: every name, common modifier combinations
/// and all 24 Euler sequences.
const std::vector<std::string>& representation_spellings();

/// The candidate nearest to `text` in Levenshtein distance (the first of equals) when that
/// distance is at most max(`floor`, |text| / 3); else empty. For did-you-mean suggestions.
std::string nearest_spelling(std::string_view text, const std::vector<std::string>& candidates,
                             std::size_t floor);

/// Outcome of reading numbers as a rotation. Warnings leave a usable value; errors do not.
enum class DecodeStatus {
  ok,
  quat_normalized,   ///< warning: |q| was off by more than 1e-6 (detail: |q|)
  matrix_projected,  ///< warning: not orthonormal within 1e-6 (detail: max |R^T R - I|)
  axis_normalized,   ///< warning: axis-angle axis not of unit length (detail: |axis|)
  /// warning of check_turns (not of decode): an angle read in radians (euler, rotvec's norm,
  /// axis-angle's angle) is more than a turn, |a| > 2 pi: degrees read as radians? (detail: the
  /// angle). The rotation is what decode makes of it.
  angle_beyond_turn,
  wrong_count,       ///< error (detail: numbers given)
  not_finite,        ///< error: NaN or infinity
  zero_quaternion,   ///< error
  not_rotation,      ///< error: det <= 0, a reflection or singular matrix (detail: det)
  bad_bottom_row,    ///< error: transform bottom row is not 0 0 0 1
  zero_axis,         ///< error: axis-angle with zero axis and non-zero angle
  inverse_overflow,  ///< error: `:passive` pose whose inverse translation -R^T t overflows
};

inline bool is_error(DecodeStatus c) {
  return c >= DecodeStatus::wrong_count;
}

struct DecodeResult {
  DecodeStatus status = DecodeStatus::ok;
  double detail = 0.0;
};

/// One-line description, e.g. "quaternion norm 2 is not 1 (normalized)". With `corrected` false
/// a warning is described without the correction decode made ("quaternion norm 2 is not 1"): for
/// a caller that rejects the row instead.
std::string describe(const DecodeResult& r, const Representation& rep, bool corrected = true);

/// Tolerances of input validation.
struct Tolerance {
  double quat_norm = 1e-6;       ///< | |q| - 1 | above this warns
  double orthonormality = 1e-6;  ///< max |R^T R - I| above this projects with a warning
  double bottom_row = 1e-9;      ///< | [0 0 0 1] - bottom row | above this is an error
};

/// Reads `values` (as many as number_count, or 12/16 for an automatic transform) as `rep` into a
/// pose (translation zero for rotation-only representations). On an error `out` is unspecified;
/// otherwise it is finite (values that are not finite are an error, not_finite, and so is a
/// passive pose whose inverse overflows, inverse_overflow).
DecodeResult decode(const Representation& rep, std::span<const double> values, Pose& out,
                    const Tolerance& tol = {});

/// The plausibility check of values a user gave, apart from decode (which checks validity):
/// angle_beyond_turn when `rep` reads angles in radians (euler, rotvec, axis-angle) and one is
/// more than a turn (an Euler angle, the first such; a rotation vector's norm; an axis-angle's
/// angle), ok otherwise (also for a count that is not number_count: decode's error).
/// Precondition: `values` finite (as decode checks).
DecodeResult check_turns(const Representation& rep, std::span<const double> values);

/// Whether rounding to the digits written explains decode's quat_normalized or matrix_projected
/// result `r` for `values`, where `half_units[i]` is the most value i can differ from the one it
/// was rounded from (io's rounding_half_unit of its text; 0: exact). A quaternion: some unit
/// quaternion lies within the half units of its four values. A matrix (or a transform's
/// rotation): every entry of R^T R - I is within what the rounding of a rotation matrix gives,
/// 2 H + H^2 for H the largest norm of a column's half units. In either case only a deviation
/// of at most 1e-3 (a value rounded to 3 decimals or more: one written to 1 or 2 decimals is as
/// likely mistyped). False for any other status. Precondition: as many half units as values.
/// TUM RGB-D's ground truth (4 decimals, norms off by up to 3e-5) is explained; "1,1,0,0" is not.
bool explained_by_rounding(const DecodeResult& r, const Representation& rep,
                           std::span<const double> values, std::span<const double> half_units);

struct EncodeResult {
  int count = 0;             ///< numbers written
  bool gimbal_lock = false;  ///< Euler output at a singular middle angle (third angle set to 0)
  /// False when a number written is not finite: a `:passive` pose or transform writes the
  /// inverse translation -R^T t, which overflows for translations near the largest double.
  bool finite = true;
};

/// Writes `pose` as `rep` into out (room for 16), canonical: quaternion w >= 0 (canonical()),
/// rotation-vector and axis-angle angle in [0, pi], Euler angles in their standard ranges.
/// Precondition: rep.can_encode().
EncodeResult encode(const Representation& rep, const Pose& pose, double* out);

}  // namespace rotkit
