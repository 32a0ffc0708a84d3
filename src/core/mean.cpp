#include "mean.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "quaternion.hpp"

namespace rotkit {

namespace {

/// Eigen decomposition of M / W (the scale keeps the entries of order one for any weights).
Eigen::SelfAdjointEigenSolver<Mat4> make_eigensolver(const Mat4& m, double total_weight) {
  return Eigen::SelfAdjointEigenSolver<Mat4>(m / total_weight);
}

}  // namespace

bool QuaternionMean::add(const Quat& q, double weight) {
  if (!std::isfinite(weight) || weight < 0.0) return false;
  if (!q.coeffs().allFinite()) return false;
  const double norm = q.norm();
  if (norm == 0.0) return false;
  const Eigen::Vector4d v = q.coeffs() / norm;
  m_.noalias() += weight * (v * v.transpose());
  total_weight_ += weight;
  ++count_;
  return true;
}

std::optional<Quat> QuaternionMean::result() const {
  if (count_ == 0 || !(total_weight_ > 0.0)) return std::nullopt;
  const Mat4 m = m_ / total_weight_;
  const auto solver = make_eigensolver(m_, total_weight_);
  // Eigenvalues are sorted in increasing order: the last column belongs to the largest.
  Eigen::Vector4d v = solver.eigenvectors().col(3);
  // One step of inverse iteration with the shift just above lambda_1 (relative 1e-9, far above
  // rounding, so M - sigma I is regular): it multiplies the error in the direction of the other
  // eigenvectors by 1e-9 / (lambda_1 - lambda_k) and brings the QR solver's few 1e-15 down to
  // the 1e-16 of the data.
  const double sigma = solver.eigenvalues()(3) * (1.0 + 1e-9);
  const Eigen::Vector4d refined = (m - sigma * Mat4::Identity()).fullPivLu().solve(v);
  if (refined.allFinite() && refined.norm() > 0.0) v = refined.normalized();
  return canonical(Quat(v(3), v(0), v(1), v(2)).normalized());
}

std::optional<double> QuaternionMean::eigenvalue_ratio() const {
  if (count_ == 0 || !(total_weight_ > 0.0)) return std::nullopt;
  const auto solver = make_eigensolver(m_, total_weight_);
  const Eigen::Vector4d lambda = solver.eigenvalues();
  return std::max(0.0, lambda(2)) / lambda(3);
}

bool QuaternionMean::ambiguous() const {
  const std::optional<double> ratio = eigenvalue_ratio();
  return ratio && *ratio > 1.0 - kAmbiguousGap;
}

bool PoseMean::add(const Pose& pose, double weight) {
  if (!pose.translation.allFinite()) return false;
  if (!rotation_.add(pose.rotation, weight)) return false;
  for (int i = 0; i < 3; ++i) {
    int& e = translation_exponent_[i];
    double& sum = weighted_translation_sum_[i];
    double next = sum + std::ldexp(weight, -e) * pose.translation[i];
    if (!std::isfinite(next) && e == 0) {
      // Scaled by a power of two from now on: exact, and 2^64 of headroom.
      e = kScaledExponent;
      next = std::ldexp(sum, -e) + std::ldexp(weight, -e) * pose.translation[i];
    }
    sum = next;
  }
  return true;
}

std::optional<Pose> PoseMean::result() const {
  const std::optional<Quat> q = rotation_.result();
  if (!q) return std::nullopt;
  Vec3 mean = weighted_translation_sum_ / rotation_.total_weight();
  for (int i = 0; i < 3; ++i)
    mean[i] = std::ldexp(mean[i], translation_exponent_[i]);
  return Pose{*q, mean};
}

}  // namespace rotkit
