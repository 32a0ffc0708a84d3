#pragma once
/// The scalar error of one pose pair, evo's PoseRelation (evo/core/metrics.py), on the error pose
/// E = REF^-1 EST (APE) or (REF_i^-1 REF_j)^-1 (EST_i^-1 EST_j) (RPE). Each relation is the
/// same for E and E^-1 (evo's APE uses EST^-1 REF): the norms below are invariant under it.
#include <cstdint>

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

}  // namespace rotkit
