#pragma once
/// Euler and Tait-Bryan angles in all 24 conventions, with scipy's spelling: uppercase letters are
/// intrinsic (rotating axes), lowercase extrinsic (static axes); angles are given in sequence
/// order. Active rotations: intrinsic "XYZ" (a, b, c) is R = Rx(a) Ry(b) Rz(c); extrinsic "xyz"
/// (a, b, c) is R = Rz(c) Ry(b) Rx(a). transforms3d's spelling is accepted too: "sxyz" (static)
/// is "xyz", "rzyx" (rotating) is "ZYX". As scipy's from_euler, a sequence may also have one or
/// two axes ("z", "ZY"): the rotation of that many angles, read only (an output needs three).
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "types.hpp"

namespace rotkit {

struct EulerSequence {
  std::array<int, 3> axes{2, 1, 0};  ///< 0 = x, 1 = y, 2 = z, in sequence order
  bool intrinsic = true;
  /// Axes named, 1 to 3. With fewer than 3 the rest of `axes` completes a valid three-axis
  /// sequence whose missing angles are 0 (a rotation about the named axes only).
  int count = 3;

  /// Proper Euler (first axis = third, e.g. ZXZ) as opposed to Tait-Bryan (ZYX).
  bool proper() const { return axes[0] == axes[2]; }
  /// scipy's spelling: "ZYX", "xyz"; "z", "ZY" for one or two axes.
  std::string name() const;
  friend bool operator==(const EulerSequence&, const EulerSequence&) = default;
};

/// Parses "ZYX", "xyz", "Z", "zy" (scipy) or "sxyz", "rzyx" (transforms3d). Consecutive axes must
/// differ; mixed case is rejected. Returns nullopt when the text is not a sequence.
std::optional<EulerSequence> parse_euler_sequence(std::string_view text);

/// All 24 sequences: the 12 intrinsic ones then the 12 extrinsic ones.
const std::array<EulerSequence, 24>& all_euler_sequences();

/// Quaternion of Euler angles (radians) as the product of elementary quaternions. For a sequence
/// of fewer than 3 axes, angles_rad's trailing entries must be 0 (their factors are then exactly
/// the identity).
Quat quat_from_euler(const EulerSequence& seq, const Vec3& angles_rad);

struct EulerAngles {
  Vec3 angles_rad = Vec3::Zero();
  bool gimbal_lock = false;  ///< the middle angle is at its singular value; third angle set to 0
};

/// Euler angles of a unit quaternion by the direct method of Bernardes & Viollet (2022), the one
/// newer scipy uses, with the middle angle from 2 atan2(hypot(c, d), hypot(a, b)) so that it keeps
/// full precision near 0 and pi. Ranges: first and third in [-pi, pi]; middle in [-pi/2, pi/2]
/// (Tait-Bryan) or [0, pi] (proper Euler). At gimbal lock (the degenerate pair below 2e-15 of the
/// norm, so the rotation error of dropping it is below 1e-14 rad) the third angle is set to 0, as
/// scipy does. Precondition: |q| = 1 and seq.count == 3 (fewer angles cannot describe every
/// rotation: scipy's as_euler takes three axes too).
EulerAngles euler_from_quat(const EulerSequence& seq, const Quat& q);

}  // namespace rotkit
