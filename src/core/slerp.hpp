#pragma once
/// Interpolation of rotations and poses: slerp (Shoemake 1985), and keyframe interpolation with
/// piecewise slerp or SQUAD (Shoemake 1985, with tangents for non-uniform keyframe spacing).
/// Hamilton quaternions, active rotations; tangent vectors are rotation vectors in the body frame
/// of the left operand, q(t) = q0 * Exp(t r) (Sola 2017, section 4.4).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "types.hpp"

namespace rotkit {

/// Spherical linear interpolation q(t) = q0 * (q0^-1 * q1)^t (Shoemake 1985), computed as
/// q0 * Exp(t Log(q0^-1 * q1)) with the small-angle branches of rotvec.hpp, so it keeps full
/// relative precision when q0 and q1 are close (no division by sin(theta)). Constant angular
/// speed; t outside [0, 1] extrapolates along the same great circle. Antipodal case: q1 is
/// negated when q0 . q1 < 0, so the shorter arc (rotation angle <= pi) is taken; with
/// `long_path` the other arc (angle 2 pi - theta) is taken instead; for q1 = +-q0 that is a full
/// turn about the x axis, as the axis is otherwise undefined. At exactly pi (q0 . q1 = 0) the
/// direction follows canonical(q0^-1 * q1). Ends: t = 0 gives q0, t = 1 gives q1 or -q1, both
/// to rounding of the normalization. Result unit norm, not canonicalized (it is continuous in
/// t). Precondition: q0, q1 non-zero (they are normalized); t finite.
Quat slerp(const Quat& q0, const Quat& q1, double t, bool long_path = false);

/// One arc of slerp, for many fractions t between the same two rotations: the normalization of
/// q0 and q1 and the relative rotation's Log are computed once (at construction), and at(t) is
/// exactly slerp(q0, q1, t, long_path), bit for bit. Precondition: as slerp.
class SlerpArc {
 public:
  SlerpArc() = default;  ///< the identity's arc to itself
  SlerpArc(const Quat& q0, const Quat& q1, bool long_path = false);
  Quat at(double t) const;

 private:
  Quat q0_ = Quat::Identity();  ///< q0, normalized
  Vec3 r_ = Vec3::Zero();       ///< the arc's rotation vector: q1 = q0 Exp(r)
};

/// Interpolation of rigid motions: slerp(a.rotation, b.rotation, t, long_path) of the rotations
/// (the shorter arc, or with `long_path` the other one) and linear interpolation
/// (1 - t) a.t + t b.t of the translations, exact at t = 0 and t = 1; t outside [0, 1]
/// extrapolates both. This is the decoupled (R3 x SO(3)) interpolation of scipy and ROS tf, not
/// the SE(3) screw motion. Precondition: as slerp.
Pose interpolate(const Pose& a, const Pose& b, double t, bool long_path = false);

/// Slerp along the great circle of the unit sphere S3 through q0 and q1, without the hemisphere
/// flip: the path from q0 to q1 itself (rotation angle up to 2 pi), so the signs of q0 and q1
/// matter; slerp(q0, q1, t, q0 . q1 < 0). Undefined direction for q1 = -q0. Precondition: as
/// slerp.
Quat slerp_on_sphere(const Quat& q0, const Quat& q1, double t);

/// SQUAD curve of one segment (Shoemake 1985): slerp(slerp(q0, q1, u), slerp(s0, s1, u),
/// 2 u (1 - u)) with slerp_on_sphere, as Shoemake (and Ogre) do, so that a control quaternion
/// more than pi away from its keyframe (w < 0 relative to it) keeps its meaning. s0, s1 are the
/// control quaternions at the start and end. Passes through q0 at u = 0 and q1 at u = 1.
/// Precondition: unit quaternions; q0 . q1 >= 0 for the shorter arc between the keyframes.
Quat squad(const Quat& q0, const Quat& q1, const Quat& s0, const Quat& s1, double u);

enum class InterpolationMethod {
  slerp,  ///< piecewise slerp of rotations, linear translations: C0, the default
  squad,  ///< SQUAD rotations, cubic Hermite translations: C1 through the keyframes
};

/// What a query outside [first time, last time] returns.
enum class Extrapolation {
  none,  ///< no pose (std::nullopt): the caller reports the error
  hold,  ///< the pose of the nearest end keyframe
};

struct Keyframe {
  double time_s = 0.0;
  Pose pose;
};

/// Interpolates a trajectory through keyframes at strictly increasing times.
///
/// Keyframe signs are made continuous first: each rotation is negated when needed to lie in the
/// same hemisphere as its predecessor, so every segment takes the shorter arc and the returned
/// quaternions are continuous in time (they are not canonicalized).
///
/// squad: segment i from t_i to t_{i+1} (length h_i, u = (t - t_i) / h_i) is
/// squad(q_i, q_{i+1}, a_i, b_{i+1}, u). With L+ = Log(q_i^-1 q_{i+1}), L- = Log(q_i^-1 q_{i-1})
/// (body frame of q_i) and the body angular velocity at the keyframe
///   w_i = (L+ - L-) / (h_{i-1} + h_i)
/// (the secant through the neighbours in the tangent space, as non-uniform Catmull-Rom; exact for
/// a constant angular velocity), the control points are
///   a_i = q_i Exp((h_i w_i - L+) / 2),   b_i = q_i Exp(-(h_{i-1} w_i + L-) / 2),
/// which make the angular velocity at t_i the same, w_i, on both sides (the derivative of squad at
/// u = 0 is L+ + 2 Log(q_i^-1 a_i), at u = 1 the mirror image). For uniform spacing both reduce
/// to Shoemake's s_i = q_i Exp(-(L+ + L-) / 4). End keyframes: a_0 = q_0, b_n = q_n.
/// The curve is C1 at every interior keyframe for any spacing: the sign alignment keeps
/// |L+|, |L-| <= pi, so the control offsets stay below 1.5 pi, inside the 2 pi that squad's
/// slerp_on_sphere can represent. The (parabolic) three-point derivative would be more accurate
/// for uneven spacing but can push the offsets past 2 pi and break C1.
/// Translations use cubic Hermite segments with the same secant tangents (one-sided at the
/// ends), so two keyframes give exactly `interpolate`.
class KeyframeInterpolator {
 public:
  /// Index of the first keyframe that makes `keyframes` invalid: a time that is not finite or
  /// not greater than the previous time, a rotation that is zero or not finite, or a translation
  /// that is not finite. nullopt when valid; an empty list is reported as index 0.
  static std::optional<std::size_t> find_invalid_keyframe(const std::vector<Keyframe>& keyframes);

  /// nullopt when find_invalid_keyframe reports an index. Rotations are normalized. O(n).
  static std::optional<KeyframeInterpolator> create(
      std::vector<Keyframe> keyframes, InterpolationMethod method = InterpolationMethod::slerp,
      Extrapolation extrapolation = Extrapolation::none);

  /// Pose at `time_s`: exactly the (sign-aligned) keyframe at a keyframe time; outside the
  /// keyframe times, nullopt or the end keyframe depending on the extrapolation. Finds the
  /// segment by binary search, O(log n). NaN times give nullopt.
  std::optional<Pose> at(double time_s) const;

  /// Where the last query was, for the next: its segment, and (slerp) that segment's arc.
  struct Cursor {
    std::size_t segment = 0;             ///< the search starts here (any value: it is clamped)
    std::size_t arc_segment = SIZE_MAX;  ///< the segment `arc` belongs to (SIZE_MAX: none)
    SlerpArc arc;
  };

  /// Same, with a cursor (start it default-constructed) for sorted queries: the segment is
  /// searched from the cursor outwards with doubling steps and the cursor is updated, so a sweep
  /// of m increasing times costs O(m + n) in total, and any query at most O(log n); queries in
  /// the same segment reuse its arc (the same poses as without the cursor, bit for bit).
  std::optional<Pose> at(double time_s, Cursor& cursor) const;

  /// Keyframes after sign alignment and normalization.
  const std::vector<Keyframe>& keyframes() const { return keyframes_; }
  double start_time_s() const { return keyframes_.front().time_s; }
  double end_time_s() const { return keyframes_.back().time_s; }
  InterpolationMethod method() const { return method_; }
  Extrapolation extrapolation() const { return extrapolation_; }

 private:
  KeyframeInterpolator() = default;
  /// Segment i with t_i <= time_s < t_{i+1}, searched from `hint`. Precondition: time_s in
  /// [start_time_s(), end_time_s()), at least two keyframes.
  std::size_t find_segment(double time_s, std::size_t hint) const;
  std::optional<Pose> evaluate(double time_s, Cursor& cursor) const;

  std::vector<Keyframe> keyframes_;
  InterpolationMethod method_ = InterpolationMethod::slerp;
  Extrapolation extrapolation_ = Extrapolation::none;
  // squad only: control quaternions a_i (segment start) and b_i (segment end), and the
  // translation tangents in m/s (the unit of the translations per second).
  std::vector<Quat> control_start_;
  std::vector<Quat> control_end_;
  std::vector<Vec3> velocity_;
};

/// Interpolation of a stream of timed poses at increasing query times, holding only the two
/// samples around the query: associates one trajectory with another's times (diff --by-time) in
/// constant memory. Between the samples (t0, pose0) and (t1, pose1) with t0 < t <= t1 the pose
/// is interpolate(pose0, pose1, (t - t0) / (t1 - t0)), the shorter arc (as KeyframeInterpolator's
/// slerp method); at a sample's time it is that sample as pushed. No extrapolation.
/// Use: for each query time, push samples while needs_sample(time) and the stream has more, then
/// call at(time). Precondition: query times non-decreasing; rotations non-zero.
class StreamingInterpolator {
 public:
  enum class Where {
    before,  ///< before the earlier held sample: with increasing queries, the stream's first
    inside,  ///< between two samples or at a sample's time: `pose` is set
    after,   ///< after the last sample pushed (none pushed yet included)
  };
  struct Result {
    Where where = Where::after;
    Pose pose;
  };

  /// Whether a query at `time_s` needs the next sample: no sample yet, or the last one is
  /// before `time_s`.
  bool needs_sample(double time_s) const { return !has_last_ || last_.time_s < time_s; }

  /// Adds the next sample, which becomes the last; the previous last becomes the earlier one.
  /// False, and nothing changes, when `time_s` is not after the last sample's time (or is NaN).
  bool push(double time_s, const Pose& pose);

  /// The pose at `time_s` (see Where).
  Result at(double time_s) const;

  /// The number of samples pushed.
  std::size_t count() const { return count_; }

 private:
  Keyframe previous_, last_;
  bool has_previous_ = false, has_last_ = false;
  std::size_t count_ = 0;
};

}  // namespace rotkit
