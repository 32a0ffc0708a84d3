#pragma once
/// The scalar error of one pose pair, evo's PoseRelation (evo/core/metrics.py), on the error pose
/// E = REF^-1 EST (APE) or (REF_i^-1 REF_j)^-1 (EST_i^-1 EST_j) (RPE), or on the distances
/// travelled (point_distance). Each relation is the
/// same for E and E^-1 (evo's APE uses EST^-1 REF): the norms below are invariant under it.
#include <cstdint>
#include <optional>

#include "types.hpp"

namespace rotkit {

enum class PoseRelation : std::uint8_t {
  translation,  ///< |t(E)| (evo's translation_part)
  rotation,     ///< |R(E) - I|_F (rotation_part)
  full,         ///< |E - I_4|_F (full_transformation)
  angle,        ///< |Log R(E)| in [0, pi], radians (rotation_angle_rad)
};

/// The error of `e` reduced by `relation`. From the unit quaternion q of R(E):
/// |R - I|_F^2 = 2 (3 - tr R) = 8 |q.vec|^2, so |R - I|_F = 2 sqrt(2) |q.vec|, which keeps full
/// relative precision for tiny rotations (the matrix difference loses it); |E - I_4|_F =
/// sqrt(|R - I|_F^2 + |t|^2); the angle is 2 atan2(|q.vec|, |q.w|). Precondition: e.rotation unit.
double pose_error(const Pose& e, PoseRelation relation);

/// The rotation angle of a unit quaternion as the KITTI devkit and rpg_trajectory_evaluation
/// compute it, from the rotation matrix: acos((tr R - 1) / 2), the argument clamped to [-1, 1].
/// Less precise than pose_error's angle below about 1e-7 rad (the trace is 3 - angle^2 / 2 and
/// keeps 1e-16 of it); for their figures, not instead of it.
double trace_angle_rad(const Quat& q);

/// evo's point_distance of a pair of positions: for RPE, with the distances d_ref and d_est that
/// REF and EST travel between the pair's poses (d = p_j - p_i, in the world frame),
/// | |d_ref| - |d_est| |, the error of the distance travelled whatever its direction (a scale
/// error shows; the direction of the motion does not). For APE, with d = p_est - p_ref and the
/// other 0, the distance of the positions.
double distance_error(const Vec3& ref_delta, const Vec3& est_delta);

/// evo's point_distance_error_ratio: distance_error as a percentage of |d_ref|; nullopt when REF
/// does not move between the poses (|d_ref| = 0: evo leaves such a pair out with a warning).
std::optional<double> distance_error_ratio(const Vec3& ref_delta, const Vec3& est_delta);

}  // namespace rotkit
