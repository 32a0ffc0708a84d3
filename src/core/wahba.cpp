#include "wahba.hpp"

#include <cmath>
#include <cstddef>

#include <Eigen/SVD>

#include "matrix.hpp"
#include "quaternion.hpp"

namespace rotkit {

namespace {

/// The power of two 2^-e with 2^e the binade of `largest` (> 0): largest * scale in [1, 2).
double power_of_two_scale(double largest) {
  return std::ldexp(1.0, -std::ilogb(largest));
}

bool valid_vector(const Vec3& v) {
  return v.allFinite() && (v.array() != 0.0).any();
}

}  // namespace

Quat shortest_arc(const Vec3& from, const Vec3& to) {
  // Unit vectors first (stableNormalized: no overflow or underflow in the norm of 1e200 or
  // 1e-200), then the cross and dot products neither overflow nor underflow.
  const Vec3 f = from.stableNormalized();
  const Vec3 t = to.stableNormalized();
  const Vec3 axis = f.cross(t);
  const double s = axis.norm();
  const double c = f.dot(t);
  if (s == 0.0) {
    if (c >= 0.0) return Quat::Identity();
    int k = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(f[i]) < std::abs(f[k])) k = i;
    Vec3 perpendicular = f.cross(Vec3::Unit(k));
    perpendicular.normalize();
    return canonical(Quat(0.0, perpendicular.x(), perpendicular.y(), perpendicular.z()));
  }
  const double half = 0.5 * std::atan2(s, c);
  const Vec3 v = std::sin(half) * (axis / s);
  return canonical(Quat(std::cos(half), v.x(), v.y(), v.z()).normalized());
}

std::optional<WahbaSolution> solve_wahba(std::span<const Vec3> a, std::span<const Vec3> b,
                                         std::span<const double> weights) {
  const std::size_t n = a.size();
  if (n == 0 || b.size() != n || (!weights.empty() && weights.size() != n)) return std::nullopt;
  const auto weight = [&](std::size_t i) { return weights.empty() ? 1.0 : weights[i]; };
  double max_a = 0.0, max_b = 0.0, max_w = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weight(i);
    if (!valid_vector(a[i]) || !valid_vector(b[i]) || !std::isfinite(w) || !(w > 0.0))
      return std::nullopt;
    max_a = std::max(max_a, a[i].cwiseAbs().maxCoeff());
    max_b = std::max(max_b, b[i].cwiseAbs().maxCoeff());
    max_w = std::max(max_w, w);
  }
  // B and sum w |a| |b| of the vectors and weights scaled into [1, 2) (powers of two: exact
  // unless a component falls below the normal range): the same singular vectors as unscaled.
  const double sa = power_of_two_scale(max_a), sb = power_of_two_scale(max_b);
  const double sw = power_of_two_scale(max_w);
  Mat3 bm = Mat3::Zero();
  double magnitude = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 ai = a[i] * sa, bi = b[i] * sb;
    const double wi = weight(i) * sw;
    bm += (wi * ai) * bi.transpose();
    magnitude += wi * ai.norm() * bi.norm();
  }
  const Eigen::JacobiSVD<Mat3> svd(bm, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec3 s = svd.singularValues();
  const double d = svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0 ? -1.0 : 1.0;
  WahbaSolution out;
  if (s(0) > 1e-12 * magnitude) out.rank = 1 + (s(1) > 1e-12 * s(0)) + (s(2) > 1e-12 * s(0));
  out.determined = out.rank >= 2 && s(1) + d * s(2) > 1e-12 * s(0);
  if (n == 1) {
    out.rotation = shortest_arc(b[0], a[0]);
  } else if (out.rank == 1) {
    out.rotation = shortest_arc(svd.matrixV().col(0), svd.matrixU().col(0));
  } else if (out.rank >= 2) {
    const Vec3 corrected(1.0, 1.0, d);
    const Mat3 r = svd.matrixU() * corrected.asDiagonal() * svd.matrixV().transpose();
    out.rotation = canonical(quat_from_matrix(r).normalized());
  }
  // rssd with one scale for a and b (their difference), and the weights scaled by an even power
  // of two (its square root is exact).
  const double sv = power_of_two_scale(std::max(max_a, max_b));
  const int we = std::ilogb(max_w) & ~1;
  const Mat3 r = matrix_from_quat(out.rotation);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    sum += std::ldexp(weight(i), -we) * (a[i] * sv - r * (b[i] * sv)).squaredNorm();
  out.rssd = std::ldexp(std::sqrt(sum), we / 2) / sv;
  return out;
}

}  // namespace rotkit
