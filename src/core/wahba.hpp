#pragma once
/// Wahba's problem: the rotation that best aligns vectors b_i onto vectors a_i, a_i ~ R b_i
/// (scipy's Rotation.align_vectors(a, b, weights)). Solved with the SVD of the attitude profile
/// matrix B = sum_i w_i a_i b_i^T (Markley, "Attitude determination using vector observations
/// and the singular value decomposition", J. Astronautical Sciences 36(3), 1988; the Kabsch
/// algorithm), with the determinant correction that keeps R a proper rotation.
#include <optional>
#include <span>

#include "types.hpp"

namespace rotkit {

/// The smallest rotation taking the direction of `from` onto the direction of `to` (the
/// shortest arc): about the axis from x to, by the angle atan2(|from x to|, from . to) in
/// [0, pi]. When the two are antiparallel (from x to = 0 exactly, from . to < 0) it is the
/// rotation by pi about from x e_k / |from x e_k|, e_k the coordinate axis along which `from`
/// has its smallest |component| (the first such): b = x gives pi about z, b = z pi about y.
/// The identity when they are parallel. Precondition: both finite and non-zero.
Quat shortest_arc(const Vec3& from, const Vec3& to);

/// The solution of Wahba's problem for pairs (a_i, b_i) with weights w_i.
struct WahbaSolution {
  /// The rotation R minimizing sum_i w_i |a_i - R b_i|^2 (canonical sign: w >= 0).
  Quat rotation = Quat::Identity();
  /// sqrt(sum_i w_i |a_i - R b_i|^2), scipy's rssd, summed from its definition (not as
  /// sqrt(sum w (|a|^2 + |b|^2) - 2 trace), which loses its digits when it is small). inf when
  /// it is beyond the range of a double.
  double rssd = 0.0;
  /// The numerical rank of B: 0 when its largest singular value s1 is at most 1e-12 of
  /// sum_i w_i |a_i| |b_i| (the products cancel), else 1 + the number of s2, s3 above 1e-12 s1.
  /// Rank 1 when the a_i or the b_i all lie on one line (parallel or antiparallel).
  int rank = 0;
  /// The pairs determine the rotation: rank >= 2 and s2 + d s3 > 1e-12 s1, d = det(U) det(V)
  /// (Markley 1988: the minimizer is unique exactly when s2 + d s3 > 0). False for one pair.
  bool determined = false;
};

/// Wahba's problem for the pairs (a[i], b[i]) with weights[i] (empty: all 1): R = U diag(1, 1,
/// d) V^T from the SVD B = U S V^T (Eigen::JacobiSVD), d = det(U) det(V). When B has rank 1
/// (one pair, or all a_i or all b_i on one line) the rotation is shortest_arc(v1, u1) of B's
/// first singular vectors: for one pair the smallest rotation taking b onto a (scipy >= 1.11;
/// scipy 1.10 returns an arbitrary minimizer); rank 0: the identity. Every minimizer gives the
/// same rssd. The vectors and weights are scaled by powers of two inside, so that neither B nor
/// the rssd overflows or underflows for vectors near the limits of a double.
/// nullopt for invalid data: no pair, a.size() != b.size(), weights neither empty nor as many,
/// a vector that is zero or not finite, a weight that is not finite and > 0.
std::optional<WahbaSolution> solve_wahba(std::span<const Vec3> a, std::span<const Vec3> b,
                                         std::span<const double> weights = {});

}  // namespace rotkit
