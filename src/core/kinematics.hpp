#pragma once
/// Attitude kinematics: integrating sampled angular rates into orientations.
/// Conventions (see types.hpp): Hamilton quaternions, active rotations, q_world_body maps body
/// coordinates to world coordinates. The kinematic equations are (Sola 2017, section 4.6)
///   body-frame rates (default):  dq/dt = 1/2 q (x) [0, omega_body],
///   world-frame rates:           dq/dt = 1/2 [0, omega_world] (x) q,
/// with omega_world = R(q) omega_body. Rates are in rad/s, times in seconds.
#include <array>
#include <cstddef>
#include <vector>

#include "types.hpp"

namespace rotkit {

/// One step from sample k to sample k+1, dt = t_{k+1} - t_k, Omega(w) = 1/2 [0, w]; every step
/// ends with a normalization:
/// - euler:    q+ = normalize(q + dt f(q, w_k)), f(q, w) = q (x) Omega(w) (world: Omega(w) (x) q).
/// - midpoint: q_half = q + dt/2 f(q, w_k); q+ = normalize(q + dt f(q_half, w_half)).
/// - rk4:      the classical Runge-Kutta scheme with stage rates w_k, w_half, w_half, w_{k+1};
///             normalized after the step.
/// - exp:      q+ = q (x) Exp(wbar dt) (world: Exp(wbar dt) (x) q), wbar = (w_k + w_{k+1}) / 2;
///             exact for a constant rate (zeroth-order midward integrator, Sola 2017 section 4.6).
/// - exp2:     q+ = normalize(q (x) (Exp(wbar dt) + dt^2/24 [0, w_k x w_{k+1}])); world frame:
///             q+ = normalize((Exp(wbar dt) - dt^2/24 [0, w_k x w_{k+1}]) (x) q). The first-order
///             integrator of Trawny & Roumeliotis 2005 (JPL) and Sola 2017 section 4.6.2, written
///             for Hamilton quaternions: the term is the second Magnus term (the coning correction,
///             theta = wbar dt + dt^2/12 w_k x w_{k+1} for a linearly varying rate; Bortz 1971),
///             whose sign flips between right (body) and left (world) multiplication.
/// Global orders on sampled smooth rates: euler 1, midpoint 2, rk4 4 with cubic rate interpolation
/// (2 with linear), exp 2, exp2 2. exp2 has an O(dt^5) local error when the rate is linear within
/// the step, but the trapezoidal mean wbar treats the samples as a piecewise-linear rate, which
/// limits it to order 2 (it then agrees with rk4 on linearly interpolated rates); on classical
/// coning it halves the drift of exp. The small-angle branch of Exp is quat_from_rotvec's.
enum class IntegrationMethod { euler, midpoint, rk4, exp, exp2 };

/// How midpoint and rk4 get the rate w_half at t_half = (t_k + t_{k+1}) / 2 (the other methods use
/// the samples only and ignore this setting):
/// - linear: (w_k + w_{k+1}) / 2, the textbook choice; it limits rk4 to order 2 on sampled data.
/// - cubic: Lagrange interpolation on the actual (possibly non-uniform) times of the four samples
///   k-1, k, k+1, k+2, which keeps rk4 of order 4. One-sided at the ends: the first step uses the
///   quadratic through samples 0, 1, 2 (sample 3 is not yet available within the one-sample latency
///   below; a single step of O(dt^4) error does not lower the global order), the last step the
///   cubic through samples k-2 .. k+1. With 3 samples the quadratic, with 2 the linear rate.
enum class RateInterpolation { cubic, linear };

struct IntegratorOptions {
  IntegrationMethod method = IntegrationMethod::rk4;
  RateInterpolation interp = RateInterpolation::cubic;
  /// false: the rates are body-frame (gyroscope) rates; true: world-frame rates.
  bool world_frame = false;
  /// Orientation q_world_body at the first sample. Normalized by the integrator.
  Quat q_initial = Quat::Identity();
};

/// Streaming integrator with constant memory (the last four samples) and no heap allocation of its
/// own. Push the samples in order, then call finish(); every call appends to `ready` (it does not
/// clear it, so a caller that clears and reuses one vector allocates nothing per sample) the
/// orientations that became final, in sample order, each orientation exactly once: push() appends
/// at most one, finish() at most one.
/// Latency: the orientation of sample 0 is ready when sample 0 is pushed. With midpoint or rk4 and
/// cubic interpolation, the step k -> k+1 needs sample k+2, so the orientation of sample k+1 is
/// ready when sample k+2 is pushed (one sample of latency) or at finish(); with any other setting
/// the orientation of sample k is ready when sample k is pushed. Hence after pushing sample k+1
/// the orientations of samples 0 .. k are always ready.
/// Preconditions (not checked, the caller validates and reports): times strictly increasing and
/// finite, rates finite. Times should be seconds relative to the first sample (convert integer
/// nanosecond timestamps exactly, e.g. subtract in integers first): only differences of times are
/// used, and small magnitudes keep them exact.
class StreamingIntegrator {
 public:
  struct Output {
    std::size_t index = 0;  ///< index of the sample, 0 for the first one pushed
    double t_s = 0.0;       ///< its time, as pushed
    Quat q_world_body = Quat::Identity();
  };

  explicit StreamingIntegrator(const IntegratorOptions& options);

  /// Adds sample `index = count()` with body rate (or world rate if options.world_frame).
  void push(double t_s, const Vec3& omega_rad_s, std::vector<Output>& ready);

  /// Ends the stream: emits the orientations still pending, then resets the integrator so that it
  /// accepts a new stream starting again at q_initial.
  void finish(std::vector<Output>& ready);

  /// Number of samples pushed since construction or the last finish().
  std::size_t count() const { return count_; }

 private:
  struct Sample {
    double t_s = 0.0;
    Vec3 omega_rad_s = Vec3::Zero();
  };

  const Sample& sample(std::size_t index) const { return ring_[index % ring_.size()]; }
  bool needs_lookahead() const;
  /// Integrates from sample k to k+1 using the samples first .. first+n-1 for the half-step rate.
  void step(std::size_t k, std::size_t first, std::size_t n, std::vector<Output>& ready);

  IntegratorOptions options_;
  std::array<Sample, 4> ring_{};
  std::size_t count_ = 0;
  Quat q_world_body_ = Quat::Identity();  ///< orientation of the last emitted sample
};

/// Batch form of StreamingIntegrator (for tests and small inputs): the orientation at every sample.
/// Preconditions: t_s.size() == omega_rad_s.size(), times strictly increasing.
std::vector<Quat> integrate(const std::vector<double>& t_s, const std::vector<Vec3>& omega_rad_s,
                            const IntegratorOptions& options);

}  // namespace rotkit
