#include "kinematics.hpp"

#include "quaternion.hpp"
#include "rotvec.hpp"

namespace rotkit {

namespace {

using Vec4 = Eigen::Vector4d;  // quaternion coefficients in Eigen's order (x, y, z, w)

/// dq/dt = 1/2 q (x) [0, w] (body) or 1/2 [0, w] (x) q (world), on the raw coefficients so that
/// the Runge-Kutta stages may leave the unit sphere.
[[gnu::always_inline]] inline Vec4 derivative(const Vec4& q_coeffs, const Vec3& omega_rad_s,
                                              bool world_frame) {
  const Quat q(q_coeffs);
  const Quat w = pure(0.5 * omega_rad_s);
  return (world_frame ? w * q : q * w).coeffs();
}

Quat normalized(const Vec4& q_coeffs) {
  return Quat(q_coeffs.normalized());
}

/// Lagrange interpolation of the rate at t through n (2 to 4) samples with distinct times.
/// Differences of sample times are formed directly, so a non-uniform grid costs no accuracy.
template <typename SampleAt>
Vec3 lagrange(double t_s, std::size_t first, std::size_t n, const SampleAt& sample_at) {
  Vec3 omega = Vec3::Zero();
  for (std::size_t i = first; i < first + n; ++i) {
    double weight = 1.0;
    for (std::size_t j = first; j < first + n; ++j) {
      if (j == i) continue;
      weight *= (t_s - sample_at(j).t_s) / (sample_at(i).t_s - sample_at(j).t_s);
    }
    omega += weight * sample_at(i).omega_rad_s;
  }
  return omega;
}

/// One step of `method` from q (sample k) over dt_s, with the rates at t_k, t_half and t_{k+1}.
Quat integrate_step(const Quat& q, const Vec3& omega_k, const Vec3& omega_half,
                    const Vec3& omega_k1, double dt_s, IntegrationMethod method, bool world) {
  const Vec4 q0 = q.coeffs();
  switch (method) {
    case IntegrationMethod::euler:
      return normalized(q0 + dt_s * derivative(q0, omega_k, world));
    case IntegrationMethod::midpoint: {
      const Vec4 q_half = q0 + 0.5 * dt_s * derivative(q0, omega_k, world);
      return normalized(q0 + dt_s * derivative(q_half, omega_half, world));
    }
    case IntegrationMethod::rk4: {
      const Vec4 k1 = derivative(q0, omega_k, world);
      const Vec4 k2 = derivative(q0 + 0.5 * dt_s * k1, omega_half, world);
      const Vec4 k3 = derivative(q0 + 0.5 * dt_s * k2, omega_half, world);
      const Vec4 k4 = derivative(q0 + dt_s * k3, omega_k1, world);
      return normalized(q0 + (dt_s / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
    }
    case IntegrationMethod::exp:
    case IntegrationMethod::exp2: {
      const Quat dq = quat_from_rotvec(0.5 * (omega_k + omega_k1) * dt_s);
      if (method == IntegrationMethod::exp) return (world ? dq * q : q * dq).normalized();
      // Second Magnus term: + for q (x) dq (body rates), - for dq (x) q (world rates).
      const double sign = world ? -1.0 : 1.0;
      const Vec3 coning = (sign * dt_s * dt_s / 24.0) * omega_k.cross(omega_k1);
      const Quat dq2(dq.w(), dq.x() + coning.x(), dq.y() + coning.y(), dq.z() + coning.z());
      return (world ? dq2 * q : q * dq2).normalized();
    }
  }
  return q;
}

}  // namespace

StreamingIntegrator::StreamingIntegrator(const IntegratorOptions& options)
    : options_(options), q_world_body_(options.q_initial.normalized()) {}

bool StreamingIntegrator::needs_lookahead() const {
  return options_.interp == RateInterpolation::cubic &&
         (options_.method == IntegrationMethod::midpoint ||
          options_.method == IntegrationMethod::rk4);
}

void StreamingIntegrator::step(std::size_t k, std::size_t first, std::size_t n,
                               std::vector<Output>& ready) {
  const Sample& a = sample(k);
  const Sample& b = sample(k + 1);
  const double dt_s = b.t_s - a.t_s;
  Vec3 omega_half;
  if (options_.interp == RateInterpolation::linear || n <= 2) {
    omega_half = 0.5 * (a.omega_rad_s + b.omega_rad_s);
  } else {
    const double t_half_s = a.t_s + 0.5 * dt_s;
    omega_half =
        lagrange(t_half_s, first, n, [this](std::size_t i) -> const Sample& { return sample(i); });
  }
  q_world_body_ = integrate_step(q_world_body_, a.omega_rad_s, omega_half, b.omega_rad_s, dt_s,
                                 options_.method, options_.world_frame);
  ready.push_back(Output{k + 1, b.t_s, q_world_body_});
}

void StreamingIntegrator::push(double t_s, const Vec3& omega_rad_s, std::vector<Output>& ready) {
  ring_[count_ % ring_.size()] = Sample{t_s, omega_rad_s};
  ++count_;
  const std::size_t n = count_;
  if (n == 1) {
    ready.push_back(Output{0, t_s, q_world_body_});
    return;
  }
  if (!needs_lookahead()) {
    step(n - 2, n - 2, 2, ready);
    return;
  }
  // Step k = n - 3 -> n - 2 with the newest sample as lookahead: quadratic on 0, 1, 2 for the
  // first step, cubic on k-1 .. k+2 afterwards.
  if (n == 3) {
    step(0, 0, 3, ready);
  } else if (n >= 4) {
    step(n - 3, n - 4, 4, ready);
  }
}

void StreamingIntegrator::finish(std::vector<Output>& ready) {
  const std::size_t n = count_;
  if (needs_lookahead() && n >= 2) {
    // Last step k = n - 2 -> n - 1, one-sided: cubic on k-2 .. k+1, or all samples if fewer.
    const std::size_t m = n < 4 ? n : 4;
    step(n - 2, n - m, m, ready);
  }
  count_ = 0;
  q_world_body_ = options_.q_initial.normalized();
}

std::vector<Quat> integrate(const std::vector<double>& t_s, const std::vector<Vec3>& omega_rad_s,
                            const IntegratorOptions& options) {
  std::vector<Quat> q_world_body;
  q_world_body.reserve(t_s.size());
  StreamingIntegrator integrator(options);
  std::vector<StreamingIntegrator::Output> ready;
  ready.reserve(2);
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    ready.clear();
    integrator.push(t_s[i], omega_rad_s[i], ready);
    for (const auto& out : ready)
      q_world_body.push_back(out.q_world_body);
  }
  ready.clear();
  integrator.finish(ready);
  for (const auto& out : ready)
    q_world_body.push_back(out.q_world_body);
  return q_world_body;
}

}  // namespace rotkit
