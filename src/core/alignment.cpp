#include "alignment.hpp"

#include <cmath>

#include <Eigen/SVD>

namespace rotkit {

namespace {

/// Point pairs given as two spans.
struct SpanPoints {
  std::span<const Vec3> ref, est;
  std::size_t size() const { return est.size(); }
  const Vec3& ref_at(std::size_t i) const { return ref[i]; }
  const Vec3& est_at(std::size_t i) const { return est[i]; }
};

/// Point pairs given as the matched positions of two trajectories.
struct MatchedPoints {
  const MatchedPositions& m;
  std::size_t size() const { return m.pairs.size(); }
  const Vec3& ref_at(std::size_t i) const { return m.ref[m.pairs[i].ref].translation; }
  const Vec3& est_at(std::size_t i) const { return m.est[m.pairs[i].est].translation; }
};

template <class Points>
void means_of(const Points& p, Vec3& mean_ref, Vec3& mean_est) {
  Vec3 sum_ref = Vec3::Zero(), sum_est = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    sum_ref += p.ref_at(i);
    sum_est += p.est_at(i);
  }
  mean_ref = sum_ref / static_cast<double>(p.size());
  mean_est = sum_est / static_cast<double>(p.size());
}

template <class Points>
std::optional<Similarity> umeyama(const Points& p, bool with_scale) {
  const std::size_t n = p.size();
  if (n < 3) return std::nullopt;
  Vec3 mean_ref, mean_est;
  means_of(p, mean_ref, mean_est);
  // Eq. 36 (the variance of EST's points) and eq. 38 (the cross-covariance of REF and EST).
  double sigma_est = 0.0;
  Mat3 cov = Mat3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = p.est_at(i) - mean_est;
    sigma_est += d.squaredNorm();
    cov += (p.ref_at(i) - mean_ref) * d.transpose();
  }
  sigma_est /= static_cast<double>(n);
  cov /= static_cast<double>(n);
  const Eigen::JacobiSVD<Mat3> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec3 d = svd.singularValues();
  if (!(d(0) > 0.0) || !(d(1) > 1e-12 * d(0))) return std::nullopt;
  // Eq. 43: a reflection in U V^T is turned into the nearest rotation (Kabsch).
  Vec3 s = Vec3::Ones();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) s(2) = -1.0;
  const Mat3 r = svd.matrixU() * s.asDiagonal() * svd.matrixV().transpose();
  double scale = 1.0;
  if (with_scale) {
    if (!(sigma_est > 0.0)) return std::nullopt;
    scale = d.dot(s) / sigma_est;  // eq. 42
  }
  Similarity out;
  out.rotation = Quat(r).normalized();
  out.scale = scale;
  out.translation = mean_ref - scale * (r * mean_est);  // eq. 41
  return out;
}

template <class Points>
std::optional<Similarity> posyaw(const Points& p) {
  const std::size_t n = p.size();
  if (n == 0) return std::nullopt;
  Vec3 mean_ref, mean_est;
  means_of(p, mean_ref, mean_est);
  Mat3 c = Mat3::Zero();  // sum d_i m_i^T
  double spread_est = 0.0, spread_ref = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = p.est_at(i) - mean_est;
    const Vec3 m = p.ref_at(i) - mean_ref;
    c += d * m.transpose();
    spread_est += d.head<2>().squaredNorm();
    spread_ref += m.head<2>().squaredNorm();
  }
  const double a = c(0, 1) - c(1, 0);
  const double b = c(0, 0) + c(1, 1);
  if (!(std::hypot(a, b) > 1e-12 * std::sqrt(spread_est * spread_ref))) return std::nullopt;
  const double yaw = std::atan2(a, b);
  Similarity out;
  out.rotation = Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  out.translation = mean_ref - rotate(out.rotation, mean_est);
  return out;
}

}  // namespace

Pose apply_similarity(const Similarity& ref_S_est, const Pose& world_T_est) {
  return Pose{(ref_S_est.rotation * world_T_est.rotation).normalized(),
              rotate(ref_S_est.rotation, Vec3(ref_S_est.scale * world_T_est.translation)) +
                  ref_S_est.translation};
}

Pose undo_similarity(const Similarity& ref_S_est, const Pose& aligned) {
  const Quat inverse_rotation = ref_S_est.rotation.conjugate();
  return Pose{(inverse_rotation * aligned.rotation).normalized(),
              rotate(inverse_rotation, Vec3(aligned.translation - ref_S_est.translation)) /
                  ref_S_est.scale};
}

std::optional<Similarity> umeyama_alignment(std::span<const Vec3> ref_m,
                                            std::span<const Vec3> est_m, bool with_scale) {
  if (ref_m.size() != est_m.size()) return std::nullopt;
  return umeyama(SpanPoints{ref_m, est_m}, with_scale);
}

std::optional<Similarity> umeyama_alignment(const MatchedPositions& matched, bool with_scale) {
  return umeyama(MatchedPoints{matched}, with_scale);
}

Similarity origin_alignment(const Pose& world_T_ref0, const Pose& world_T_est0) {
  const Pose ref0_T_est0 = world_T_ref0 * inverse(world_T_est0);
  return Similarity{ref0_T_est0.rotation, ref0_T_est0.translation, 1.0};
}

std::optional<Similarity> posyaw_origin_alignment(const Pose& world_T_ref0,
                                                  const Pose& world_T_est0) {
  const Mat3 c = (world_T_est0.rotation * world_T_ref0.rotation.conjugate()).toRotationMatrix();
  const double a = c(0, 1) - c(1, 0);
  const double b = c(0, 0) + c(1, 1);
  if (!(std::hypot(a, b) > 1e-12)) return std::nullopt;
  Similarity out;
  out.rotation = Quat(Eigen::AngleAxisd(std::atan2(a, b), Vec3::UnitZ()));
  out.translation = world_T_ref0.translation - rotate(out.rotation, world_T_est0.translation);
  return out;
}

std::optional<Similarity> posyaw_alignment(std::span<const Vec3> ref_m,
                                           std::span<const Vec3> est_m) {
  if (ref_m.size() != est_m.size()) return std::nullopt;
  return posyaw(SpanPoints{ref_m, est_m});
}

std::optional<Similarity> posyaw_alignment(const MatchedPositions& matched) {
  return posyaw(MatchedPoints{matched});
}

}  // namespace rotkit
