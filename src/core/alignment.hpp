#pragma once
/// Aligning an estimated trajectory to a reference one before comparing them: the similarity
/// p_ref ~ s R p_est + t that trajectory evaluation applies to the estimate (evo's
/// PosePath3D.align and align_origin, rpg_trajectory_evaluation's align_posyaw).
#include <cstddef>
#include <optional>
#include <span>

#include "association.hpp"
#include "types.hpp"

namespace rotkit {

/// A similarity ref_S_est: p_ref = scale * rotation p_est + translation; rotations compose as
/// R_ref = rotation * R_est. scale is 1 for a rigid alignment.
struct Similarity {
  Quat rotation = Quat::Identity();
  Vec3 translation = Vec3::Zero();
  double scale = 1.0;
};

/// The matched positions an alignment is computed from, without a copy of them: point k of REF
/// is ref[pairs[k].ref].translation and of EST est[pairs[k].est].translation, for every pair
/// (the first N: pass pairs.first(N)). Precondition: the indices are in range.
struct MatchedPositions {
  std::span<const Pose> ref;
  std::span<const Pose> est;
  std::span<const AssociatedPair> pairs;
};

/// `world_T_est` moved by `ref_S_est`: rotation S.R * R, translation S.s * S.R t + S.t (evo's
/// scale() then transform()).
Pose apply_similarity(const Similarity& ref_S_est, const Pose& world_T_est);

/// The pose before apply_similarity: R = R_s^-1 R', t = R_s^-1 (t' - t_s) / s, so that
/// apply_similarity(S, undo_similarity(S, p)) = p up to rounding. Precondition: s > 0.
Pose undo_similarity(const Similarity& ref_S_est, const Pose& aligned);

/// Umeyama's least squares similarity (Umeyama 1991, eqs. 34-43; evo's
/// geometry.umeyama_alignment) minimizing sum |ref_i - (s R est_i + t)|^2 over rotations R
/// (det +1) and t, and s when `with_scale` (else s = 1). nullopt for a degenerate point set:
/// fewer than 3 points, or points that do not span a plane (all equal or on one line: the
/// second singular value of the cross-covariance at most 1e-12 of the first, where evo tests
/// it against machine epsilon), or with `with_scale` all EST points equal.
/// Precondition: ref_m.size() == est_m.size(), finite points.
std::optional<Similarity> umeyama_alignment(std::span<const Vec3> ref_m,
                                            std::span<const Vec3> est_m, bool with_scale);
/// The same on the matched positions of two trajectories.
std::optional<Similarity> umeyama_alignment(const MatchedPositions& matched, bool with_scale);

/// The rigid motion that maps EST's first pose onto REF's, ref0 est0^-1 (evo's align_origin).
Similarity origin_alignment(const Pose& world_T_ref0, const Pose& world_T_est0);

/// The 4-DoF alignment of visual-inertial odometry (rpg_trajectory_evaluation's align_posyaw,
/// Zhang & Scaramuzza 2018): a rotation about the world z axis only and a translation, scale 1.
/// With centered points m_i (REF) and d_i (EST) and C = sum d_i m_i^T, the yaw maximizes
/// trace(Rz(yaw) C) = cos(yaw) (C00 + C11) + sin(yaw) (C01 - C10): yaw = atan2(C01 - C10,
/// C00 + C11) (rpg's pi/2 - atan2(B, A)); t = mean(ref) - Rz mean(est). nullopt when the yaw is
/// not determined (no point, or C's 2x2 block gives atan2(0, 0): all positions equal in x, y).
/// Precondition: ref_m.size() == est_m.size().
std::optional<Similarity> posyaw_alignment(std::span<const Vec3> ref_m,
                                           std::span<const Vec3> est_m);
/// The same on the matched positions of two trajectories.
std::optional<Similarity> posyaw_alignment(const MatchedPositions& matched);

/// The 4-DoF alignment on the first poses alone (rpg_trajectory_evaluation's
/// alignPositionYawSingle, its posyaw with one frame): the yaw that best turns EST's first
/// orientation onto REF's, maximizing trace(Rz(yaw) C) for C = R_est0 R_ref0^T: yaw =
/// atan2(C01 - C10, C00 + C11); t = p_ref0 - Rz p_est0, scale 1. nullopt when the yaw is not
/// determined (|(C01 - C10, C00 + C11)| <= 1e-12: the two orientations differ by a half turn
/// about a horizontal axis, one upside down against the other, and every yaw is as good).
/// Precondition: unit quaternions.
std::optional<Similarity> posyaw_origin_alignment(const Pose& world_T_ref0,
                                                  const Pose& world_T_est0);

}  // namespace rotkit
