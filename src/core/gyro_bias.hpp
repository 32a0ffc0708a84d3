#pragma once
/// Gyroscope rate correction before integration (kinematics.hpp): a constant bias, given or
/// estimated as the mean of the first samples of a log that starts at rest, and the scaling from
/// the gyroscope's unit to rad/s. omega_rad_s = (raw - bias) * rad_s_per_unit, the bias in the raw
/// unit and subtracted first, so a bias copied from the log's own numbers is applied exactly.
#include <cstddef>
#include <numbers>

#include "types.hpp"

namespace rotkit {

/// rad/s per deg/s.
inline constexpr double kRadPerDegree = std::numbers::pi / 180.0;

/// The correction of raw gyroscope rates: bias subtraction, then unit scaling.
struct GyroCorrection {
  Vec3 bias = Vec3::Zero();     ///< in the raw unit
  double rad_s_per_unit = 1.0;  ///< 1 for rad/s, kRadPerDegree for deg/s

  /// (raw - bias) * rad_s_per_unit, in rad/s.
  Vec3 rad_s(const Vec3& raw) const { return (raw - bias) * rad_s_per_unit; }
};

/// Bias of a gyroscope at rest: the mean of its first N samples, sum / N with the sum taken in
/// sample order (the static-interval estimate of a stationary alignment; it assumes the rotation
/// during those samples, Earth's included, is negligible). Precondition: N >= 1.
class StaticBiasEstimator {
 public:
  explicit StaticBiasEstimator(std::size_t sample_count) : sample_count_(sample_count) {}

  /// Adds the next raw sample; true when it completes the N samples (and from then on, when
  /// samples are ignored: the bias is known).
  bool add(const Vec3& raw) {
    if (done()) return true;
    sum_ += raw;
    ++samples_;
    if (done()) bias_ = sum_ / static_cast<double>(sample_count_);
    return done();
  }

  bool done() const { return samples_ >= sample_count_; }
  std::size_t samples() const { return samples_; }
  std::size_t sample_count() const { return sample_count_; }
  /// The mean of the N samples, in their unit. Precondition: done().
  const Vec3& bias() const { return bias_; }

 private:
  std::size_t sample_count_;
  std::size_t samples_ = 0;
  Vec3 sum_ = Vec3::Zero();
  Vec3 bias_ = Vec3::Zero();
};

}  // namespace rotkit
