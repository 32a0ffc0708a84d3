#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include "core/kinematics.hpp"
#include "core/quaternion.hpp"
#include "core/rotvec.hpp"

namespace {

using rotkit::angle_between;
using rotkit::IntegrationMethod;
using rotkit::IntegratorOptions;
using rotkit::pure;
using rotkit::Quat;
using rotkit::quat_from_rotvec;
using rotkit::RateInterpolation;
using rotkit::Vec3;

using Trajectory = std::function<Quat(double)>;
using Rate = std::function<Vec3(double)>;

/// Non-commuting test motion q_world_body(t) = Exp(a t z) (x) Exp(b t x), |omega| = sqrt(a^2+b^2).
/// Body rate q^-1 dq/dt: R_x(bt)^T R_z(at)^T [0, 0, a] + [b, 0, 0] = [b, a sin(bt), a cos(bt)].
/// World rate dq/dt q^-1: [0, 0, a] + R_z(at) [b, 0, 0].
constexpr double kA = 0.8;
constexpr double kB = 0.6;

Quat zx_q(double t) {
  return quat_from_rotvec(Vec3(0, 0, kA * t)) * quat_from_rotvec(Vec3(kB * t, 0, 0));
}
Vec3 zx_omega_body(double t) {
  return Vec3(kB, kA * std::sin(kB * t), kA * std::cos(kB * t));
}
Vec3 zx_omega_world(double t) {
  return Vec3(kB * std::cos(kA * t), kB * std::sin(kA * t), kA);
}

/// Classical coning motion (Savage 1998): the body z axis precesses about the world z axis with
/// half-cone angle alpha at rate Omega, q(t) = Exp(Omega t z) (x) Exp(alpha x) (x) Exp(-Omega t z).
/// Body rate: Omega [-sin(alpha) sin(Omega t), sin(alpha) cos(Omega t), cos(alpha) - 1].
constexpr double kAlpha = 0.05;
constexpr double kOmega = 2.0 * std::numbers::pi * 2.0;

Quat coning_q(double t) {
  return quat_from_rotvec(Vec3(0, 0, kOmega * t)) * quat_from_rotvec(Vec3(kAlpha, 0, 0)) *
         quat_from_rotvec(Vec3(0, 0, -kOmega * t));
}
Vec3 coning_omega_body(double t) {
  return kOmega * Vec3(-std::sin(kAlpha) * std::sin(kOmega * t),
                       std::sin(kAlpha) * std::cos(kOmega * t), std::cos(kAlpha) - 1.0);
}
Vec3 coning_omega_world(double t) {
  return coning_q(t) * coning_omega_body(t);
}

/// Body rate by central differences: Log(q(t-h)^-1 q(t+h)) / 2h = omega(t) + O(h^2).
Vec3 fd_omega_body(const Trajectory& q, double t) {
  const double h = 1e-5;
  return rotkit::rotvec_from_quat(q(t - h).conjugate() * q(t + h)) / (2 * h);
}
Vec3 fd_omega_world(const Trajectory& q, double t) {
  const double h = 1e-5;
  return rotkit::rotvec_from_quat(q(t + h) * q(t - h).conjugate()) / (2 * h);
}

/// Times 0 .. duration at rate_hz; with jitter > 0 the interior times move by up to
/// +-jitter/rate_hz (deterministic: a fixed-seed mt19937, scaled by hand for portability).
std::vector<double> sample_times(double duration_s, double rate_hz, double jitter) {
  const auto n = static_cast<std::size_t>(std::llround(duration_s * rate_hz));
  std::mt19937 gen(12345);
  std::vector<double> t(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const double u = static_cast<double>(gen()) / 4294967296.0 * 2.0 - 1.0;
    t[k] = static_cast<double>(k) / rate_hz;
    if (k > 0 && k < n) t[k] += jitter * u / rate_hz;
  }
  t[n] = duration_s;
  return t;
}

IntegratorOptions options(IntegrationMethod method, RateInterpolation interp, bool world = false) {
  IntegratorOptions o;
  o.method = method;
  o.interp = interp;
  o.world_frame = world;
  return o;
}

struct Errors {
  double max_rad = 0.0;
  double final_rad = 0.0;
};

/// Integrates the sampled rate of a closed-form trajectory starting at q(0) and compares.
Errors errors(const Trajectory& q, const Rate& omega, const std::vector<double>& t,
              IntegratorOptions o) {
  std::vector<Vec3> w(t.size());
  for (std::size_t k = 0; k < t.size(); ++k)
    w[k] = omega(t[k]);
  o.q_initial = q(0.0);
  const std::vector<Quat> q_est = rotkit::integrate(t, w, o);
  REQUIRE(q_est.size() == t.size());
  Errors e;
  double norm_error = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    norm_error = std::max(norm_error, std::abs(q_est[k].norm() - 1.0));
    const double err = angle_between(q_est[k], q(t[k]));
    e.max_rad = std::max(e.max_rad, err);
    e.final_rad = err;
  }
  CHECK(norm_error < 1e-15);
  return e;
}

struct Order {
  IntegrationMethod method;
  RateInterpolation interp;
  double min_order;
  double max_order;
  const char* name;
};

const Order kOrders[] = {
    {IntegrationMethod::euler, RateInterpolation::cubic, 0.8, 1.2, "euler"},
    {IntegrationMethod::midpoint, RateInterpolation::linear, 1.7, 2.3, "midpoint linear"},
    {IntegrationMethod::midpoint, RateInterpolation::cubic, 1.7, 2.3, "midpoint cubic"},
    {IntegrationMethod::exp, RateInterpolation::cubic, 1.7, 2.3, "exp"},
    {IntegrationMethod::exp2, RateInterpolation::cubic, 1.7, 4.5, "exp2"},
    {IntegrationMethod::rk4, RateInterpolation::linear, 1.7, 2.3, "rk4 linear"},
    {IntegrationMethod::rk4, RateInterpolation::cubic, 3.5, 4.5, "rk4 cubic"},
};

/// Measured orders log2(e_100 / e_200) and log2(e_200 / e_400) from the max errors over 10 s.
void check_orders(const Trajectory& q, const Rate& omega, bool world, double jitter) {
  for (const Order& c : kOrders) {
    double e[3];
    for (int i = 0; i < 3; ++i) {
      const auto t = sample_times(10.0, 100.0 * (1 << i), jitter);
      e[i] = errors(q, omega, t, options(c.method, c.interp, world)).max_rad;
    }
    const double p1 = std::log2(e[0] / e[1]);
    const double p2 = std::log2(e[1] / e[2]);
    INFO(c.name << ": max errors " << e[0] << " " << e[1] << " " << e[2] << ", orders " << p1 << " "
                << p2);
    CHECK(p1 > c.min_order);
    CHECK(p1 < c.max_order);
    CHECK(p2 > c.min_order);
    CHECK(p2 < c.max_order);
    if (c.method == IntegrationMethod::rk4 && c.interp == RateInterpolation::cubic) {
      CHECK(e[0] < 1e-8);
    }
  }
}

}  // namespace

TEST_CASE("kinematics: closed-form test rates match finite differences", "[kinematics]") {
  for (double t : {0.0, 0.3, 1.7, 4.2, 9.9}) {
    INFO("t = " << t);
    CHECK((fd_omega_body(zx_q, t) - zx_omega_body(t)).norm() < 1e-8);
    CHECK((fd_omega_world(zx_q, t) - zx_omega_world(t)).norm() < 1e-8);
    CHECK((fd_omega_body(coning_q, t) - coning_omega_body(t)).norm() < 1e-7);
    CHECK((fd_omega_world(coning_q, t) - coning_omega_world(t)).norm() < 1e-7);
    CHECK((zx_q(t) * zx_omega_body(t) - zx_omega_world(t)).norm() < 1e-14);
  }
}

TEST_CASE("kinematics: constant rate, exp is exact and every method converges", "[kinematics]") {
  const Vec3 axis = Vec3(1.0, -2.0, 0.5).normalized();
  for (double rate : {1e-9, 1e-3, 0.5, 1.0, 5.0, 20.0}) {
    const Vec3 w = rate * axis;
    const Trajectory q = [&](double t) { return quat_from_rotvec(w * t); };
    const Rate omega = [&](double) { return w; };
    INFO("rate " << rate << " rad/s");
    const auto t100 = sample_times(10.0, 100.0, 0.0);
    const auto t100j = sample_times(10.0, 100.0, 0.3);
    CHECK(
        errors(q, omega, t100, options(IntegrationMethod::exp, RateInterpolation::cubic)).max_rad <
        1e-13);
    CHECK(
        errors(q, omega, t100j, options(IntegrationMethod::exp, RateInterpolation::cubic)).max_rad <
        1e-13);
    CHECK(
        errors(q, omega, t100, options(IntegrationMethod::exp2, RateInterpolation::cubic)).max_rad <
        1e-13);
    for (const Order& c : kOrders) {
      INFO(c.name);
      const double e_coarse =
          errors(q, omega, sample_times(1.0, 100.0, 0.0), options(c.method, c.interp)).final_rad;
      const double e_fine =
          errors(q, omega, sample_times(1.0, 1000.0, 0.0), options(c.method, c.interp)).final_rad;
      CHECK(e_fine <= e_coarse + 1e-13);
      CHECK(e_fine < 1e-3 * rate + 1e-14);
      if (e_coarse > 1e-12) CHECK(e_fine < 0.1 * e_coarse);
    }
  }
}

TEST_CASE("kinematics: convergence orders on a non-commuting motion", "[kinematics]") {
  SECTION("uniform sampling") {
    check_orders(zx_q, zx_omega_body, false, 0.0);
  }
  SECTION("jittered timestamps") {
    check_orders(zx_q, zx_omega_body, false, 0.3);
  }
  SECTION("world-frame rates") {
    check_orders(zx_q, zx_omega_world, true, 0.0);
  }
  SECTION("world-frame rates, jittered") {
    check_orders(zx_q, zx_omega_world, true, 0.3);
  }
}

TEST_CASE("kinematics: world-frame rates give the body-frame trajectory", "[kinematics]") {
  const auto t = sample_times(10.0, 200.0, 0.3);
  std::vector<Vec3> w_body(t.size()), w_world(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    w_body[k] = zx_omega_body(t[k]);
    w_world[k] = zx_q(t[k]) * w_body[k];
  }
  for (const Order& c : kOrders) {
    if (c.method == IntegrationMethod::euler) continue;
    INFO(c.name);
    IntegratorOptions o = options(c.method, c.interp);
    const auto q_body = rotkit::integrate(t, w_body, o);
    o.world_frame = true;
    const auto q_world = rotkit::integrate(t, w_world, o);
    const bool rk4_cubic =
        c.method == IntegrationMethod::rk4 && c.interp == RateInterpolation::cubic;
    double d = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k)
      d = std::max(d, angle_between(q_body[k], q_world[k]));
    CHECK(d < (rk4_cubic ? 1e-10 : 1e-4));
  }
}

TEST_CASE("kinematics: exp2 commutation term, local error on a linear rate", "[kinematics]") {
  // For a rate linear in time the second Magnus term dt^2/12 w0 x w1 is exact up to O(dt^5), so
  // one exp2 step has a local error of order 5 while exp (no commutation term) has order 3; the
  // wrong sign of the term would leave exp2 at order 3 too. Reference: rk4 on 2000 substeps of
  // the same linear rate (linear interpolation is exact there).
  const Vec3 w_a(0.7, -0.4, 1.1), w_b(-2.0, 3.0, 1.5);  // omega(t) = w_a + w_b t
  for (bool world : {false, true}) {
    double e_exp[3], e_exp2[3];
    for (int i = 0; i < 3; ++i) {
      const double dt = 0.2 / (1 << i);
      const std::vector<double> t{0.0, dt};
      const std::vector<Vec3> w{w_a, Vec3(w_a + dt * w_b)};
      std::vector<double> t_fine(2001);
      std::vector<Vec3> w_fine(2001);
      for (std::size_t k = 0; k <= 2000; ++k) {
        t_fine[k] = dt * static_cast<double>(k) / 2000.0;
        w_fine[k] = w_a + t_fine[k] * w_b;
      }
      const Quat q_ref = rotkit::integrate(
          t_fine, w_fine, options(IntegrationMethod::rk4, RateInterpolation::linear, world))[2000];
      e_exp[i] = angle_between(
          rotkit::integrate(t, w,
                            options(IntegrationMethod::exp, RateInterpolation::linear, world))[1],
          q_ref);
      e_exp2[i] = angle_between(
          rotkit::integrate(t, w,
                            options(IntegrationMethod::exp2, RateInterpolation::linear, world))[1],
          q_ref);
    }
    INFO((world ? "world" : "body")
         << " frame: exp " << e_exp[0] << " " << e_exp[1] << " " << e_exp[2] << ", exp2 "
         << e_exp2[0] << " " << e_exp2[1] << " " << e_exp2[2]);
    for (int i = 0; i < 2; ++i) {
      CHECK(std::log2(e_exp[i] / e_exp[i + 1]) == Approx(3.0).margin(0.3));
      CHECK(std::log2(e_exp2[i] / e_exp2[i + 1]) == Approx(5.0).margin(0.5));
    }
  }
}

TEST_CASE("kinematics: exp2 on coning motion", "[kinematics]") {
  // Coning at 2 Hz sampled at 100 Hz for 10 s. exp misses the intra-step coning and drifts
  // about the cone axis. exp2 restores it; its remaining drift comes from the trapezoidal mean
  // (w_k + w_{k+1})/2, i.e. from treating the sampled rate as piecewise linear: it then agrees
  // with rk4 on linearly interpolated rates, both being 4th order on that piecewise-linear rate.
  // With the wrong sign of the commutation term exp2 would be worse than exp.
  for (bool world : {false, true}) {
    INFO((world ? "world" : "body") << " frame");
    const Rate omega = world ? Rate(coning_omega_world) : Rate(coning_omega_body);
    const auto t = sample_times(10.0, 100.0, 0.0);
    std::vector<Vec3> w(t.size());
    for (std::size_t k = 0; k < t.size(); ++k)
      w[k] = omega(t[k]);
    auto run = [&](IntegrationMethod m, RateInterpolation r) {
      IntegratorOptions o = options(m, r, world);
      o.q_initial = coning_q(0.0);
      return rotkit::integrate(t, w, o);
    };
    const auto q_exp = run(IntegrationMethod::exp, RateInterpolation::linear);
    const auto q_exp2 = run(IntegrationMethod::exp2, RateInterpolation::linear);
    const auto q_rk4 = run(IntegrationMethod::rk4, RateInterpolation::linear);
    double e_exp = 0, e_exp2 = 0, d_rk4 = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      e_exp = std::max(e_exp, angle_between(q_exp[k], coning_q(t[k])));
      e_exp2 = std::max(e_exp2, angle_between(q_exp2[k], coning_q(t[k])));
      d_rk4 = std::max(d_rk4, angle_between(q_exp2[k], q_rk4[k]));
    }
    INFO("max errors: exp " << e_exp << " exp2 " << e_exp2 << ", |exp2 - rk4 linear| " << d_rk4);
    CHECK(e_exp2 < 0.6 * e_exp);
    CHECK(d_rk4 < 0.01 * e_exp2);
  }
}

TEST_CASE("kinematics: one step of each scheme by hand", "[kinematics]") {
  const Quat q0 = quat_from_rotvec(Vec3(0.3, -0.2, 0.9));
  const Vec3 w0(0.4, -1.1, 0.7), w1(0.9, 0.2, -0.5);
  const double dt = 0.05;
  const std::vector<double> t{0.0, dt};
  const std::vector<Vec3> w{w0, w1};
  auto run = [&](IntegrationMethod m, bool world) {
    IntegratorOptions o = options(m, RateInterpolation::cubic, world);
    o.q_initial = q0;
    const auto q = rotkit::integrate(t, w, o);
    REQUIRE(q.size() == 2);
    CHECK(angle_between(q[0], q0) == 0.0);
    return q[1];
  };
  auto add = [](const Quat& a, const Quat& b, double s) {
    return Quat(a.coeffs() + s * b.coeffs());
  };
  auto qdot = [](const Quat& q, const Vec3& v) { return Quat(0.5 * (q * pure(v)).coeffs()); };
  const Vec3 wm = 0.5 * (w0 + w1);  // with two samples the half-step rate is linear

  const Quat euler = add(q0, qdot(q0, w0), dt).normalized();
  CHECK(angle_between(run(IntegrationMethod::euler, false), euler) < 1e-15);

  const Quat mid = add(q0, qdot(add(q0, qdot(q0, w0), dt / 2), wm), dt).normalized();
  CHECK(angle_between(run(IntegrationMethod::midpoint, false), mid) < 1e-15);

  const Quat k1 = qdot(q0, w0);
  const Quat k2 = qdot(add(q0, k1, dt / 2), wm);
  const Quat k3 = qdot(add(q0, k2, dt / 2), wm);
  const Quat k4 = qdot(add(q0, k3, dt), w1);
  const Quat rk4 =
      add(add(add(add(q0, k1, dt / 6), k2, dt / 3), k3, dt / 3), k4, dt / 6).normalized();
  CHECK(angle_between(run(IntegrationMethod::rk4, false), rk4) < 1e-15);

  const Quat dq = quat_from_rotvec(wm * dt);
  CHECK(angle_between(run(IntegrationMethod::exp, false), q0 * dq) < 1e-15);
  CHECK(angle_between(run(IntegrationMethod::exp, true), dq * q0) < 1e-15);

  const Quat c = pure(dt * dt / 24 * w0.cross(w1));
  CHECK(angle_between(run(IntegrationMethod::exp2, false), (q0 * add(dq, c, 1.0)).normalized()) <
        1e-15);
  CHECK(angle_between(run(IntegrationMethod::exp2, true), (add(dq, c, -1.0) * q0).normalized()) <
        1e-15);

  // World frame: dq/dt = 1/2 [0, w] (x) q.
  const Quat euler_world = add(q0, Quat(0.5 * (pure(w0) * q0).coeffs()), dt).normalized();
  CHECK(angle_between(run(IntegrationMethod::euler, true), euler_world) < 1e-15);
}

TEST_CASE("kinematics: half-step rate interpolation on non-uniform times", "[kinematics]") {
  // Each rk4 step, started from the integrator's own previous output, must equal the scheme fed
  // with the exact half-step rate whenever the rate is a polynomial the interpolant reproduces:
  // the cubic through k-1 .. k+2 (k-2 .. k+1 at the last step), the quadratic at the first step.
  const std::vector<double> t{0.0, 0.011, 0.019, 0.032, 0.040, 0.0535};
  const Rate cubic = [](double s) {
    return Vec3(1.0 + 2.0 * s - 30.0 * s * s, -0.5 + 4000.0 * s * s * s, 0.3 - 3.0 * s);
  };
  const Rate quadratic = [](double s) {
    return Vec3(1.0 + 2.0 * s - 30.0 * s * s, -0.5 + 4.0 * s, 0.3 - 300.0 * s * s);
  };
  auto f = [](const Eigen::Vector4d& p, const Vec3& v) {
    return Eigen::Vector4d(0.5 * (Quat(p) * pure(v)).coeffs());
  };
  auto rk4_step = [&](const Quat& q, const Rate& rate, double ta, double tb) {
    const double dt = tb - ta;
    const Vec3 wh = rate(ta + dt / 2);
    const Eigen::Vector4d p0 = q.coeffs();
    const Eigen::Vector4d k1 = f(p0, rate(ta));
    const Eigen::Vector4d k2 = f(p0 + dt / 2 * k1, wh);
    const Eigen::Vector4d k3 = f(p0 + dt / 2 * k2, wh);
    const Eigen::Vector4d k4 = f(p0 + dt * k3, rate(tb));
    return Quat(Eigen::Vector4d(p0 + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4))).normalized();
  };
  auto linear_step = [&](const Quat& q, const Rate& rate, double ta, double tb) {
    const Rate mean = [&](double s) {
      return s == ta ? rate(ta) : s == tb ? rate(tb) : Vec3(0.5 * (rate(ta) + rate(tb)));
    };
    return rk4_step(q, mean, ta, tb);
  };
  for (std::size_t n = 2; n <= t.size(); ++n) {
    for (int which = 0; which < 2; ++which) {
      const Rate& rate = which == 0 ? quadratic : cubic;
      const std::vector<double> tn(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
      std::vector<Vec3> w(n);
      for (std::size_t k = 0; k < n; ++k)
        w[k] = rate(tn[k]);
      const auto q =
          rotkit::integrate(tn, w, options(IntegrationMethod::rk4, RateInterpolation::cubic));
      REQUIRE(q.size() == n);
      for (std::size_t k = 0; k + 1 < n; ++k) {
        INFO(n << " samples, " << (which == 0 ? "quadratic" : "cubic") << " rate, step " << k);
        const bool exact = which == 0 ? n >= 3 : n >= 4 && k > 0;
        if (n == 2) {
          CHECK(angle_between(q[1], linear_step(q[0], rate, tn[0], tn[1])) < 1e-15);
        } else if (exact) {
          CHECK(angle_between(q[k + 1], rk4_step(q[k], rate, tn[k], tn[k + 1])) < 1e-15);
        } else {
          // The quadratic at the first step misses the cubic term: a small, non-zero error.
          const double e = angle_between(q[k + 1], rk4_step(q[k], rate, tn[k], tn[k + 1]));
          CHECK(e > 1e-12);
          CHECK(e < 1e-4);
        }
      }
    }
  }
}

TEST_CASE("kinematics: streaming equals batch, with at most one sample of latency",
          "[kinematics]") {
  const auto t = sample_times(2.0, 100.0, 0.3);
  std::vector<Vec3> w(t.size());
  for (std::size_t k = 0; k < t.size(); ++k)
    w[k] = zx_omega_body(t[k]);
  for (const Order& c : kOrders) {
    for (bool world : {false, true}) {
      INFO(c.name << (world ? " world" : " body"));
      IntegratorOptions o = options(c.method, c.interp, world);
      o.q_initial = quat_from_rotvec(Vec3(0.1, 0.2, -0.3));
      const auto batch = rotkit::integrate(t, w, o);
      rotkit::StreamingIntegrator integrator(o);
      std::vector<rotkit::StreamingIntegrator::Output> ready;
      std::vector<rotkit::StreamingIntegrator::Output> all;
      for (std::size_t k = 0; k < t.size(); ++k) {
        ready.clear();
        integrator.push(t[k], w[k], ready);
        CHECK(ready.size() <= 1);
        all.insert(all.end(), ready.begin(), ready.end());
        // After pushing sample k, the orientations of samples 0 .. k-1 are out, and 0 .. k when
        // no half-step rate is interpolated by the cubic.
        const bool lookahead =
            c.interp == RateInterpolation::cubic &&
            (c.method == IntegrationMethod::midpoint || c.method == IntegrationMethod::rk4);
        CHECK(all.size() == (lookahead && k > 0 ? k : k + 1));
        CHECK(integrator.count() == k + 1);
      }
      ready.clear();
      integrator.finish(ready);
      all.insert(all.end(), ready.begin(), ready.end());
      CHECK(integrator.count() == 0);
      REQUIRE(all.size() == t.size());
      for (std::size_t k = 0; k < t.size(); ++k) {
        CHECK(all[k].index == k);
        CHECK(all[k].t_s == t[k]);
        CHECK(all[k].q_world_body.coeffs() == batch[k].coeffs());
      }
      CHECK(all[0].q_world_body.coeffs() == o.q_initial.normalized().coeffs());
      // After finish the integrator starts a new stream.
      ready.clear();
      integrator.push(0.0, w[0], ready);
      integrator.push(t[1], w[1], ready);
      integrator.finish(ready);
      REQUIRE(ready.size() == 2);
      CHECK(ready[0].q_world_body.coeffs() == o.q_initial.normalized().coeffs());
      CHECK(ready[1].q_world_body.coeffs() ==
            rotkit::integrate({0.0, t[1]}, {w[0], w[1]}, o)[1].coeffs());
    }
  }
}

TEST_CASE("kinematics: degenerate streams", "[kinematics]") {
  const IntegratorOptions o;
  CHECK(rotkit::integrate({}, {}, o).empty());
  const auto one = rotkit::integrate({0.0}, {Vec3(1, 2, 3)}, o);
  REQUIRE(one.size() == 1);
  CHECK(angle_between(one[0], Quat::Identity()) == 0.0);
  const auto three =
      rotkit::integrate({0.0, 0.1, 0.25}, {Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0)}, o);
  REQUIRE(three.size() == 3);
  CHECK(angle_between(three[2], quat_from_rotvec(Vec3(0.25, 0, 0))) < 1e-6);
}
