#pragma once
/// Averages of rotations and poses: the chordal L2 mean of unit quaternions (Markley, Cheng,
/// Crassidis & Oshman, "Averaging quaternions", J. Guidance, Control, and Dynamics 30(4), 2007),
/// as a streaming accumulator.
#include <array>
#include <cstddef>
#include <optional>

#include "types.hpp"

namespace rotkit {

/// Weighted chordal L2 mean of rotations: the unit quaternion q maximizing q^T M q with
/// M = sum_i w_i q_i q_i^T (4x4), i.e. the eigenvector of the largest eigenvalue of M, computed
/// with Eigen::SelfAdjointEigenSolver (Markley et al. 2007) and refined by one step of inverse
/// iteration (error ~1e-16 against a 40-digit solution, where the solver alone leaves up to a
/// few 1e-15 when the two largest eigenvalues are close). It minimizes
/// sum_i w_i |R(q) - R(q_i)|_F^2 and does not depend on the signs of the q_i. Memory O(1):
/// add() accumulates M, result() solves a 4x4 eigenproblem.
class QuaternionMean {
 public:
  /// Adds a rotation with a weight. The quaternion is normalized. Rejected (returns false, the
  /// mean is unchanged): a negative or non-finite weight, a zero or non-finite quaternion.
  bool add(const Quat& q, double weight = 1.0);

  /// canonical() mean; nullopt when nothing was added or the weights sum to zero. When the two
  /// largest eigenvalues are equal (e.g. two rotations pi apart with equal weights) the mean is
  /// not unique and an arbitrary one of the minimizers is returned: see ambiguous().
  std::optional<Quat> result() const;

  /// lambda_2 / lambda_1 in [0, 1] for the two largest eigenvalues of M: 0 when all rotations
  /// are equal, near 1 when the mean is ill-defined (no unique minimizer). nullopt as result().
  std::optional<double> eigenvalue_ratio() const;

  /// The relative gap 1 - eigenvalue_ratio() below which the mean counts as ambiguous.
  static constexpr double kAmbiguousGap = 1e-9;

  /// True when the mean is not unique to working precision: the two largest eigenvalues agree
  /// to a relative kAmbiguousGap (eigenvalue_ratio() > 1 - 1e-9). At a zero gap every unit
  /// vector in the span of their eigenvectors is a minimizer; below 1e-9 the eigenvector moves
  /// by about (rounding of M, 1e-16) / gap, 1e-7 rad and more, and the shift of result()'s
  /// inverse iteration (1e-9 above lambda_1) no longer separates lambda_1 from lambda_2.
  /// False when result() is nullopt.
  bool ambiguous() const;

  /// Number of accepted add() calls, zero weights included.
  std::size_t count() const { return count_; }
  double total_weight() const { return total_weight_; }

 private:
  Mat4 m_ = Mat4::Zero();  // sum w_i q_i q_i^T over the coefficients (x, y, z, w)
  double total_weight_ = 0.0;
  std::size_t count_ = 0;
};

/// Weighted mean of rigid motions: the QuaternionMean of the rotations and the weighted
/// arithmetic mean of the translations (the two are averaged independently). The translation
/// sum does not overflow: once a coordinate's sum would exceed the range of a double (two
/// 1.7e308), that coordinate's sum is kept scaled by 2^-64 (exact: a power of two), so that a
/// mean that is representable is returned finite; the other coordinates are not scaled.
class PoseMean {
 public:
  /// Rejected (returns false, the mean is unchanged) as QuaternionMean::add, or when the
  /// translation is not finite.
  bool add(const Pose& pose, double weight = 1.0);

  /// nullopt when nothing was added or the weights sum to zero.
  std::optional<Pose> result() const;

  const QuaternionMean& rotation_mean() const { return rotation_; }
  std::size_t count() const { return rotation_.count(); }

 private:
  QuaternionMean rotation_;
  /// Coordinate i times 2^-translation_exponent_[i].
  Vec3 weighted_translation_sum_ = Vec3::Zero();
  std::array<int, 3> translation_exponent_{};  ///< 0, or kScaledExponent after an overflow
  static constexpr int kScaledExponent = 64;
};

}  // namespace rotkit
