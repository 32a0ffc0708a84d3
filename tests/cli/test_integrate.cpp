// rotkit integrate through its runner: the equations of each method step by step, the accuracy
// and convergence orders on motions with a closed form, timestamps, units, bias, frames, errors
// and streaming latency.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include "core/quaternion.hpp"
#include "core/rotvec.hpp"
#include "io/number.hpp"
#include "support/run_rotkit.hpp"

using rotkit::testing::Run;
using rotkit::testing::run_rotkit;
using namespace rotkit;

namespace {

using Rate = std::function<Vec3(double)>;
using Trajectory = std::function<Quat(double)>;

/// One output row: the time field as written and the orientation.
struct OutRow {
  std::string time;
  Quat q;
};

std::vector<std::string> split(const std::string& line, char delim) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, delim))
    fields.push_back(field);
  return fields;
}

/// Data rows of CSV output "time,qw,qx,qy,qz" (lines that do not start with a digit or '-' are
/// skipped).
std::vector<OutRow> parse_quat_rows(const std::string& out) {
  std::vector<OutRow> rows;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || !(std::isdigit(static_cast<unsigned char>(line[0])) || line[0] == '-'))
      continue;
    const auto f = split(line, ',');
    REQUIRE(f.size() == 5);
    double v[4];
    for (int i = 0; i < 4; ++i)
      REQUIRE(io::parse_double(f[i + 1], v[i]));
    rows.push_back(OutRow{f[0], Quat(v[0], v[1], v[2], v[3])});
  }
  return rows;
}

/// A gyro log "t,wx,wy,wz" (header line first) with times written by `time_text(k)`, at the
/// times t_s(k), every number printed as its shortest round-trip text.
std::string make_log(size_t n, const std::function<std::string(size_t)>& time_text,
                     const std::function<double(size_t)>& t_s, const Rate& rate,
                     double scale = 1.0) {
  std::string s = "t,wx,wy,wz\n";
  for (size_t k = 0; k < n; ++k) {
    const Vec3 w = rate(t_s(k)) * scale;
    s += fmt::format("{},{},{},{}\n", time_text(k), w.x(), w.y(), w.z());
  }
  return s;
}

/// A log at rate_hz for duration_s seconds with nanosecond timestamps from a EuRoC epoch.
constexpr std::int64_t kEpochNs = 1403636579758555648;
std::string ns_log(double rate_hz, double duration_s, const Rate& rate, double scale = 1.0) {
  const auto step_ns = static_cast<std::int64_t>(std::llround(1e9 / rate_hz));
  const auto n = static_cast<size_t>(std::llround(duration_s * rate_hz)) + 1;
  return make_log(
      n,
      [&](size_t k) { return std::to_string(kEpochNs + static_cast<std::int64_t>(k) * step_ns); },
      [&](size_t k) { return static_cast<double>(k) * static_cast<double>(step_ns) * 1e-9; }, rate,
      scale);
}

/// Non-commuting motion q(t) = Exp(a t z) Exp(b t x), |omega| = 1 rad/s:
/// body rate [b, a sin(bt), a cos(bt)], world rate [b cos(at), b sin(at), a].
constexpr double kA = 0.8, kB = 0.6;
Quat zx_q(double t) {
  return quat_from_rotvec(Vec3(0, 0, kA * t)) * quat_from_rotvec(Vec3(kB * t, 0, 0));
}
Vec3 zx_body(double t) {
  return Vec3(kB, kA * std::sin(kB * t), kA * std::cos(kB * t));
}
Vec3 zx_world(double t) {
  return zx_q(t) * zx_body(t);  // the body rate converted by the orientation
}

/// Classical coning (Savage 1998): c(t) = Exp(W t z) Exp(alpha x) Exp(-W t z), here with
/// |omega| = 2 W sin(alpha / 2) = 1 rad/s; body rate W [-sin a sin Wt, sin a cos Wt, cos a - 1].
/// The solution from the identity is q(t) = c(0)^-1 c(t) (a constant left factor keeps the body
/// rate).
constexpr double kAlpha = 1.0;
const double kConeRate = 1.0 / (2.0 * std::sin(kAlpha / 2.0));
Quat coning_q(double t) {
  return quat_from_rotvec(Vec3(-kAlpha, 0, 0)) * quat_from_rotvec(Vec3(0, 0, kConeRate * t)) *
         quat_from_rotvec(Vec3(kAlpha, 0, 0)) * quat_from_rotvec(Vec3(0, 0, -kConeRate * t));
}
Vec3 coning_body(double t) {
  return kConeRate * Vec3(-std::sin(kAlpha) * std::sin(kConeRate * t),
                          std::sin(kAlpha) * std::cos(kConeRate * t), std::cos(kAlpha) - 1.0);
}

/// Largest angle between the output rows and the closed form (at the rows' times t_s(k)).
double max_error(const std::vector<OutRow>& rows, const Trajectory& truth,
                 const std::function<double(size_t)>& t_s) {
  double e = 0.0;
  for (size_t k = 0; k < rows.size(); ++k)
    e = std::max(e, angle_between(rows[k].q, truth(t_s(k))));
  return e;
}

Run integrate(std::vector<std::string> args, const std::string& log) {
  args.insert(args.begin(), "integrate");
  args.push_back("-i");
  args.push_back("log.csv");
  return run_rotkit(args, {{"log.csv", log}});
}

// The textbook schemes written out, on quaternion coefficients (x, y, z, w in Eigen's order).
Quat f(const Quat& q, const Vec3& w) {  // dq/dt = 1/2 q (x) [0, w]
  return Quat((q * pure(w)).coeffs() * 0.5);
}
Quat add(const Quat& q, double h, const Quat& k) {
  return Quat(q.coeffs() + h * k.coeffs());
}
/// Lagrange interpolation of the rates at time t through the samples first .. first + n - 1.
Vec3 lagrange(const std::vector<double>& t, const std::vector<Vec3>& w, size_t first, size_t n,
              double at) {
  Vec3 r = Vec3::Zero();
  for (size_t i = first; i < first + n; ++i) {
    double l = 1.0;
    for (size_t j = first; j < first + n; ++j)
      if (j != i) l *= (at - t[j]) / (t[i] - t[j]);
    r += l * w[i];
  }
  return r;
}

/// Expected orientations of one method, written from its textbook definition.
std::vector<Quat> by_hand(const std::string& method, bool cubic, const std::vector<double>& t,
                          const std::vector<Vec3>& w) {
  std::vector<Quat> q = {Quat::Identity()};
  const size_t n = t.size();
  for (size_t k = 0; k + 1 < n; ++k) {
    const double dt = t[k + 1] - t[k];
    const Quat& qk = q.back();
    Vec3 wh = (w[k] + w[k + 1]) / 2;
    if (cubic) {
      // Quadratic 0..2 for the first step, cubic k-1 .. k+2 inside, k-2 .. k+1 for the last.
      const double th = (t[k] + t[k + 1]) / 2;
      if (n == 3)
        wh = lagrange(t, w, 0, 3, th);
      else if (k == 0)
        wh = lagrange(t, w, 0, 3, th);
      else if (k + 2 < n)
        wh = lagrange(t, w, k - 1, 4, th);
      else
        wh = lagrange(t, w, k - 2, 4, th);
    }
    Quat next;
    if (method == "euler") {
      next = add(qk, dt, f(qk, w[k]));
    } else if (method == "midpoint") {
      const Quat mid = add(qk, dt / 2, f(qk, w[k]));
      next = add(qk, dt, f(mid, wh));
    } else if (method == "rk4") {
      const Quat k1 = f(qk, w[k]);
      const Quat k2 = f(add(qk, dt / 2, k1), wh);
      const Quat k3 = f(add(qk, dt / 2, k2), wh);
      const Quat k4 = f(add(qk, dt, k3), w[k + 1]);
      next = Quat(qk.coeffs() +
                  dt / 6 * (k1.coeffs() + 2 * k2.coeffs() + 2 * k3.coeffs() + k4.coeffs()));
    } else if (method == "exp") {
      next = qk * quat_from_rotvec((w[k] + w[k + 1]) / 2 * dt);
    } else {  // exp2
      const Quat e = quat_from_rotvec((w[k] + w[k + 1]) / 2 * dt);
      const Quat c = pure(w[k].cross(w[k + 1]) * (dt * dt / 24));
      next = qk * Quat(e.coeffs() + c.coeffs());
    }
    q.push_back(next.normalized());
  }
  return q;
}

/// Convergence order from the errors at rates r and 2r.
double order(double e_coarse, double e_fine) {
  return std::log2(e_coarse / e_fine);
}

}  // namespace

TEST_CASE("integrate: each method is its textbook equation, step by step", "[integrate]") {
  // Non-uniform times, rates that change in size and direction.
  const std::vector<double> t = {0.0, 0.1, 0.25, 0.3, 0.42};
  const std::vector<Vec3> w = {Vec3(0.3, -0.2, 0.5), Vec3(0.4, 0.1, 0.45), Vec3(-0.2, 0.6, 0.3),
                               Vec3(0.1, 0.7, -0.4), Vec3(0.5, 0.2, 0.1)};
  for (size_t n : {3, 5}) {
    std::string log;
    for (size_t k = 0; k < n; ++k)
      log += fmt::format("{},{},{},{}\n", t[k], w[k].x(), w[k].y(), w[k].z());
    const std::vector<double> tn(t.begin(), t.begin() + n);
    const std::vector<Vec3> wn(w.begin(), w.begin() + n);
    for (const std::string method : {"euler", "midpoint", "rk4", "exp", "exp2"}) {
      for (const bool cubic : {false, true}) {
        CAPTURE(n, method, cubic);
        const auto r = integrate({"--method", method, "--interp", cubic ? "cubic" : "linear"}, log);
        REQUIRE(r.status == 0);
        const auto rows = parse_quat_rows(r.out);
        const bool uses_half = method == "midpoint" || method == "rk4";
        const auto want = by_hand(method, cubic && uses_half, tn, wn);
        REQUIRE(rows.size() == n);
        for (size_t k = 0; k < n; ++k) {
          CAPTURE(k);
          CHECK(rows[k].time == fmt::format("{}", t[k]));
          CHECK(angle_between(rows[k].q, want[k]) < 1e-15);
        }
      }
    }
  }
}

TEST_CASE("integrate: one exp step against scipy", "[integrate]") {
  // scipy 1.10: Rotation.from_rotvec((w0 + w1) / 2 * 0.1).as_quat() for w0 = (0.3, -0.2, 0.5),
  // w1 = (0.4, 0.1, 0.45), in w x y z order.
  const Quat scipy(0.9995617507641402, 0.017497443471425424, -0.002499634781632204,
                   0.023746530425505934);
  const auto r = integrate({"--method", "exp"}, "0,0.3,-0.2,0.5\n0.1,0.4,0.1,0.45\n");
  const auto rows = parse_quat_rows(r.out);
  REQUIRE(rows.size() == 2);
  CHECK(angle_between(rows[1].q, scipy) < 1e-15);
}

TEST_CASE("integrate: constant rate, exp is exact at any rate and every method converges",
          "[integrate]") {
  const Vec3 axis = Vec3(3, -4, 12) / 13.0;
  for (double speed : {0.1, 1.0, 10.0, 100.0}) {
    CAPTURE(speed);
    const Rate rate = [&](double) { return Vec3(axis * speed); };
    const Trajectory truth = [&](double t) { return quat_from_rotvec(axis * speed * t); };
    const auto r = integrate({"--method", "exp", "--time-unit", "ns"}, ns_log(100, 2, rate));
    REQUIRE(r.status == 0);
    const auto rows = parse_quat_rows(r.out);
    REQUIRE(rows.size() == 201);
    CHECK(max_error(rows, truth, [](size_t k) { return k * 0.01; }) < 1e-13);
  }
  const Rate rate = [&](double) { return Vec3(axis * 2.0); };
  const Trajectory truth = [&](double t) { return quat_from_rotvec(axis * 2.0 * t); };
  for (const std::string method : {"euler", "midpoint", "rk4", "exp2"}) {
    std::vector<double> errors;
    for (double hz : {100.0, 200.0, 400.0}) {
      const auto r = integrate({"--method", method, "--time-unit", "ns"}, ns_log(hz, 5, rate));
      errors.push_back(max_error(parse_quat_rows(r.out), truth, [hz](size_t k) { return k / hz; }));
    }
    CAPTURE(method, errors);
    CHECK((errors[2] < 1e-12 || (errors[1] < errors[0] / 1.8 && errors[2] < errors[1] / 1.8)));
  }
}

TEST_CASE("integrate: convergence orders on non-commuting motions with a closed form",
          "[integrate][accuracy]") {
  struct Motion {
    const char* name;
    Rate rate;
    Trajectory truth;
  };
  const Motion motions[] = {{"two-axis Exp(a t z) Exp(b t x)", zx_body, zx_q},
                            {"coning", coning_body, coning_q}};
  struct Setting {
    const char* method;
    const char* interp;
    double order;
  };
  const Setting settings[] = {{"euler", "cubic", 1}, {"midpoint", "linear", 2},
                              {"exp", "cubic", 2},   {"rk4", "linear", 2},
                              {"rk4", "cubic", 4},   {"midpoint", "cubic", 2}};
  for (const auto& m : motions) {
    std::map<std::string, std::vector<double>> errors, final_errors;
    for (const auto& s : settings) {
      const std::string name = fmt::format("{}/{}", s.method, s.interp);
      std::vector<double>& e = errors[name];
      for (double hz : {100.0, 200.0, 400.0}) {
        const auto r = integrate({"--method", s.method, "--interp", s.interp, "--time-unit", "ns"},
                                 ns_log(hz, 10, m.rate));
        REQUIRE(r.status == 0);
        const auto rows = parse_quat_rows(r.out);
        REQUIRE(rows.size() == static_cast<size_t>(10 * hz) + 1);
        e.push_back(max_error(rows, m.truth, [hz](size_t k) { return k / hz; }));
        final_errors[name].push_back(angle_between(rows.back().q, m.truth(10.0)));
      }
      const double o1 = order(e[0], e[1]), o2 = order(e[1], e[2]);
      if (std::getenv("ROTKIT_TEST_VERBOSE"))
        fmt::print(
            "{:32} {:16} max error {:.3e} {:.3e} {:.3e}, orders {:.3f} {:.3f}; final "
            "{:.3e}\n",
            m.name, name, e[0], e[1], e[2], o1, o2, final_errors[name][0]);
      CAPTURE(m.name, s.method, s.interp, e, o1, o2);
      CHECK(std::abs(o1 - s.order) < 0.3);
      CHECK(std::abs(o2 - s.order) < 0.3);
    }
    CAPTURE(m.name);
    // rk4 with the cubic: below 1e-8 rad at 100 Hz at the end (t = 10 s).
    CHECK(final_errors["rk4/cubic"][0] < 1e-8);
    // With the textbook average rk4 is no better than midpoint (both 2nd order).
    CHECK(errors["rk4/linear"][0] > errors["midpoint/linear"][0]);
  }
}

TEST_CASE("integrate: nanosecond timestamps are exact and pass through byte for byte",
          "[integrate]") {
  // |omega| = 10 rad/s: with times through a double (256 ns apart near 1.4e18 ns) the final
  // angle would be off by up to 2.6e-6 rad.
  const Vec3 omega = Vec3(3, -4, 12) / 13.0 * 10.0;
  const Rate rate = [&](double) { return omega; };
  const std::string log = ns_log(200, 10, rate);
  const auto r = integrate({"--method", "exp", "--time-unit", "ns"}, log);
  REQUIRE(r.status == 0);
  REQUIRE(r.err.empty());
  const auto rows = parse_quat_rows(r.out);
  REQUIRE(rows.size() == 2001);
  CHECK(rows[0].time == "1403636579758555648");
  CHECK(rows[2000].time == std::to_string(kEpochNs + 2000LL * 5'000'000LL));
  for (size_t k : {1, 7, 1000, 2000})
    CHECK(angle_between(rows[k].q, quat_from_rotvec(omega * (k * 0.005))) < 1e-12);
  // The same times as decimal seconds (TUM style), and as integer microseconds.
  const auto seconds = [](size_t k) {
    const std::int64_t ns = kEpochNs + static_cast<std::int64_t>(k) * 5'000'000;
    return fmt::format("{}.{:09d}", ns / 1'000'000'000, ns % 1'000'000'000);
  };
  const auto rs =
      integrate({"--method", "exp"}, make_log(
                                         2001, seconds, [](size_t k) { return k * 0.005; }, rate));
  const auto rows_s = parse_quat_rows(rs.out);
  REQUIRE(rows_s.size() == 2001);
  CHECK(rows_s[2000].time == seconds(2000));
  CHECK(angle_between(rows_s[2000].q, quat_from_rotvec(omega * 10.0)) < 1e-12);
  const auto rus =
      integrate({"--method", "exp", "--time-unit", "us"},
                make_log(
                    2001, [](size_t k) { return std::to_string(kEpochNs / 1000 + 5000 * k); },
                    [](size_t k) { return k * 0.005; }, rate));
  const auto rows_us = parse_quat_rows(rus.out);
  REQUIRE(rows_us.size() == 2001);
  CHECK(angle_between(rows_us[2000].q, quat_from_rotvec(omega * 10.0)) < 1e-12);
}

TEST_CASE("integrate: a large integer time without --time-unit gets a warning", "[integrate]") {
  const auto r = integrate({}, "1403636579758555648,0,0,0\n1403636579763555648,0,0,0\n");
  CHECK(r.status == 0);
  CHECK(r.err.find("log.csv:1: time 1403636579758555648 read as seconds") != std::string::npos);
}

TEST_CASE("integrate: deg/s input gives the same orientations as rad/s", "[integrate]") {
  const auto rad = integrate({"--time-unit", "ns"}, ns_log(100, 3, zx_body));
  const auto deg = integrate({"--time-unit", "ns", "--gyro-unit", "deg/s"},
                             ns_log(100, 3, zx_body, 180.0 / std::numbers::pi));
  const auto a = parse_quat_rows(rad.out), b = parse_quat_rows(deg.out);
  REQUIRE(a.size() == 301);
  REQUIRE(b.size() == a.size());
  for (size_t k = 0; k < a.size(); ++k)
    CHECK(angle_between(a[k].q, b[k].q) < 1e-13);
  CHECK(angle_between(a.back().q, zx_q(3.0)) < 1e-8);
}

TEST_CASE("integrate: --bias X,Y,Z and --bias mean:N", "[integrate]") {
  const Vec3 bias(0.002, -0.001, 0.0015);
  const Rate biased = [&](double t) { return Vec3(zx_body(t) + bias); };
  const auto clean = parse_quat_rows(integrate({"--time-unit", "ns"}, ns_log(100, 3, zx_body)).out);
  const auto fixed = parse_quat_rows(
      integrate({"--time-unit", "ns", "--bias", "0.002,-0.001,0.0015"}, ns_log(100, 3, biased))
          .out);
  const auto raw = parse_quat_rows(integrate({"--time-unit", "ns"}, ns_log(100, 3, biased)).out);
  REQUIRE(fixed.size() == clean.size());
  for (size_t k = 0; k < clean.size(); ++k)
    CHECK(angle_between(fixed[k].q, clean[k].q) < 1e-12);
  CHECK(angle_between(raw.back().q, clean.back().q) > 1e-3);
  // In deg/s, the bias is in deg/s too.
  const double d = 180.0 / std::numbers::pi;
  const auto fixed_deg =
      parse_quat_rows(integrate({"--time-unit", "ns", "--gyro-unit", "deg/s", "--bias",
                                 fmt::format("{},{},{}", bias.x() * d, bias.y() * d, bias.z() * d)},
                                ns_log(100, 3, biased, d))
                          .out);
  CHECK(angle_between(fixed_deg.back().q, clean.back().q) < 1e-12);

  // mean:N: the log starts at rest for 1 s (the gyro reads the bias only), then moves.
  const Rate rest_then_move = [&](double t) {
    return Vec3(t < 1.0 - 1e-9 ? bias : Vec3(zx_body(t - 1.0) + bias));
  };
  const auto mean =
      integrate({"--time-unit", "ns", "--bias", "mean:100"}, ns_log(100, 4, rest_then_move));
  REQUIRE(mean.status == 0);
  const auto rows = parse_quat_rows(mean.out);
  REQUIRE(rows.size() == 401);
  // At rest until sample 98 (the cubic of steps 98 -> 99 and 99 -> 100 reaches sample 101).
  for (size_t k = 0; k <= 98; ++k)
    CHECK(angle_between(rows[k].q, Quat::Identity()) < 1e-13);
  const auto rows_fixed =
      parse_quat_rows(integrate({"--time-unit", "ns", "--bias", "0.002,-0.001,0.0015"},
                                ns_log(100, 4, rest_then_move))
                          .out);
  for (size_t k = 0; k < rows.size(); ++k)
    CHECK(angle_between(rows[k].q, rows_fixed[k].q) < 1e-12);

  const auto short_log = integrate({"--bias", "mean:10"}, "0,1,0,0\n0.1,1,0,0\n");
  CHECK(short_log.status == 1);
  CHECK(short_log.out.empty());
  CHECK(short_log.err.find("--bias mean:10 needs 10 samples, the input has 2") !=
        std::string::npos);
}

TEST_CASE("integrate: --help says what --bias mean:N does", "[integrate][help]") {
  // Every sample is integrated with the mean as its bias and written, from the first; only the
  // output waits for N samples. The help said "output starts after sample N".
  const Run r = run_rotkit({"integrate", "--help"});
  CHECK(r.status == 0);
  const std::string& help = r.out;
  CHECK(help.find("output starts after sample N") == std::string::npos);
  CHECK(help.find("from every sample, the first N included: the\noutput still starts at the first "
                  "sample, but no row is written before N samples are read.") != std::string::npos);
}

TEST_CASE("integrate: --frame world with world rates", "[integrate]") {
  const auto world = parse_quat_rows(
      integrate({"--time-unit", "ns", "--frame", "world"}, ns_log(100, 10, zx_world)).out);
  const auto body = parse_quat_rows(integrate({"--time-unit", "ns"}, ns_log(100, 10, zx_body)).out);
  REQUIRE(world.size() == 1001);
  REQUIRE(body.size() == world.size());
  double e_world = 0.0, e_between = 0.0;
  for (size_t k = 0; k < world.size(); ++k) {
    e_world = std::max(e_world, angle_between(world[k].q, zx_q(k / 100.0)));
    e_between = std::max(e_between, angle_between(world[k].q, body[k].q));
  }
  CHECK(e_world < 1e-8);
  CHECK(e_between < 2e-8);
  // Body rates read as world rates give another (wrong) trajectory.
  const auto mixed = parse_quat_rows(
      integrate({"--time-unit", "ns", "--frame", "world"}, ns_log(100, 10, zx_body)).out);
  CHECK(angle_between(mixed.back().q, zx_q(10.0)) > 0.1);
}

TEST_CASE("integrate: bad rows are errors naming line and field; earlier rows are written",
          "[integrate]") {
  struct Case {
    std::string log;
    std::string error;
    size_t rows_before;
  };
  const Case cases[] = {
      {"t,wx,wy,wz\n0,1,0,0\n0.1,1,0,0\n0.1,1,0,0\n",
       "log.csv:4:1: time 0.1 is not after the previous sample's time 0.1 (line 3)", 2},
      {"0,1,0,0\n0.2,1,0,0\n0.1,1,0,0\n",
       "log.csv:3:1: time 0.1 is not after the previous sample's time 0.2 (line 2)", 2},
      {"0,1,0,0\n0.1,1,0\n", "log.csv:2:4: missing field: the row has 3 fields", 1},
      {"0,1,0,0\n0.1,1,0,0\n0.2,1,abc,0\n", "log.csv:3:3: 'abc' is not a number", 2},
      {"0,1,0,0\n0.1,1,,0\n", "log.csv:2:3: empty field, expected a number", 1},
      {"0,1,0,0\nx,1,0,0\n", "log.csv:2:1: 'x' is not a time", 1},
      {"0,1,0,0\n0.1,1,nan,0\n", "log.csv:2:3: 'nan' is not a finite number", 1},
  };
  for (const auto& c : cases) {
    CAPTURE(c.log);
    const auto r = integrate({}, c.log);
    CHECK(r.status == 1);
    CHECK(r.err == "rotkit: error: " + c.error + "\n");
    CHECK(parse_quat_rows(r.out).size() == c.rows_before);
  }
  // --skip-invalid leaves the bad rows out and goes on.
  const auto r = integrate({"--skip-invalid", "--method", "exp"},
                           "0,1,0,0\n0.1,x,0,0\n0.2,1,0,0\n0.1,1,0,0\n");
  CHECK(r.status == 1);
  const auto rows = parse_quat_rows(r.out);
  REQUIRE(rows.size() == 2);
  CHECK(rows[1].time == "0.2");
  CHECK(angle_between(rows[1].q, quat_from_rotvec(Vec3(0.2, 0, 0))) < 1e-15);
}

TEST_CASE("integrate: --max-gap warns, or is an error with --strict", "[integrate]") {
  const std::string log = "0,1,0,0\n0.01,1,0,0\n0.5,1,0,0\n0.51,1,0,0\n";
  const auto r = integrate({"--max-gap", "0.1"}, log);
  CHECK(r.status == 0);
  CHECK(r.err ==
        "rotkit: warning: log.csv:3: step of 0.49 s since line 2 exceeds --max-gap 0.1 s\n");
  CHECK(parse_quat_rows(r.out).size() == 4);
  const auto strict = integrate({"--max-gap", "0.1", "--strict"}, log);
  CHECK(strict.status == 1);
  CHECK(parse_quat_rows(strict.out).size() == 2);
}

TEST_CASE("integrate: EuRoC header, names in --columns, other fields ignored", "[integrate]") {
  const std::string log =
      "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],"
      "a_RS_S_x [m s^-2]\n"
      "1403636579758555648,0.5,0,0,9.81\n"
      "1403636579763555648,0.5,0,0,9.81\n";
  for (const std::string cols :
       {"timestamp,w_RS_S_x,w_RS_S_y,w_RS_S_z", "#timestamp,w_RS_S_x,w_RS_S_y,w_RS_S_z", "1-4"}) {
    CAPTURE(cols);
    const auto r = integrate({"--time-unit", "ns", "--columns", cols, "--method", "exp"}, log);
    CHECK(r.status == 0);
    CHECK(
        r.out.starts_with("#timestamp [ns],qw,qx,qy,qz\n1403636579758555648,1,0,0,0\n"
                          "1403636579763555648,"));
    const auto rows = parse_quat_rows(r.out);
    REQUIRE(rows.size() == 2);
    CHECK(angle_between(rows[1].q, Quat(std::cos(0.00125), std::sin(0.00125), 0, 0)) < 1e-15);
  }
  // Rates after the time in another order, by index.
  const auto r = integrate({"--time-unit", "ns", "--columns", "1,5,3,4", "--method", "exp"}, log);
  const auto rows = parse_quat_rows(r.out);
  CHECK(angle_between(rows[1].q, quat_from_rotvec(Vec3(9.81 * 0.005, 0, 0))) < 1e-15);
}

TEST_CASE("integrate: --rate, --every, --initial, --to, JSON", "[integrate]") {
  const std::string rates = "1,0,0\n1,0,0\n1,0,0\n1,0,0\n1,0,0\n";
  const auto r = integrate({"--rate", "10", "--method", "exp", "--to", "rotvec"}, rates);
  const auto lines = split(r.out, '\n');
  REQUIRE(lines.size() == 5);
  for (size_t k = 0; k < 5; ++k) {
    const auto f = split(lines[k], ',');
    REQUIRE(f.size() == 4);
    CHECK(f[0] == fmt::format("{}", k / 10.0));
    CHECK(std::stod(f[1]) == Approx(k / 10.0).margin(1e-15));
    CHECK(f[2] == "0");
  }
  const auto every = integrate(
      {"--rate", "10", "--method", "exp", "--to", "rotvec", "--every", "2", "-p", "6"}, rates);
  CHECK(every.out ==
        "0.000000,0.000000,0.000000,0.000000\n0.200000,0.200000,0.000000,0.000000\n"
        "0.400000,0.400000,0.000000,0.000000\n");
  const auto init =
      integrate({"--initial", "euler:ZYX:deg=90,0,0", "--to", "euler:ZYX:deg", "--method", "exp"},
                "0,0,0,0\n1,0,0,0\n");
  CHECK(init.out == "0,90,0,0\n1,90,0,0\n");
  // Body rates act in the body frame of the initial orientation: about body x = world y here.
  const auto turned =
      integrate({"--initial", "euler:ZYX:deg=90,0,0", "--method", "exp"}, "0,0.5,0,0\n1,0.5,0,0\n");
  const auto rows = parse_quat_rows(turned.out);
  CHECK(angle_between(rows[1].q, quat_from_rotvec(Vec3(0, 0.5, 0)) *
                                     quat_from_rotvec(Vec3(0, 0, std::numbers::pi / 2))) < 1e-15);
  const auto json = integrate({"--method", "exp", "--to", "rotvec"},
                              "[{\"t\": 0, \"x\": 1, \"y\": 0, \"z\": 0},\n"
                              " {\"t\": 0.5, \"x\": 1, \"y\": 0, \"z\": 0}]\n");
  CHECK(json.status == 0);
  CHECK(json.out ==
        "[\n{\"t\":0,\"rx\":0,\"ry\":0,\"rz\":0},\n{\"t\":0.5,\"rx\":0.5,\"ry\":0,\"rz\":0}\n]\n");
  // Comments between rows keep their place.
  const auto comments =
      integrate({"--method", "rk4"}, "# log\n0,1,0,0\n# a comment\n0.1,1,0,0\n0.2,1,0,0\n");
  const auto out_lines = split(comments.out, '\n');
  REQUIRE(out_lines.size() == 5);
  CHECK(out_lines[0] == "# log");
  CHECK(out_lines[1].starts_with("0,"));
  CHECK(out_lines[2] == "# a comment");
  CHECK(out_lines[3].starts_with("0.1,"));
}

namespace {

/// A source that hands out one line per read() and records how many output lines had been
/// written each time it was asked for more: the streaming latency as the runner sees it.
class LineByLine : public io::ByteSource {
 public:
  LineByLine(std::vector<std::string> lines, const std::string& out, std::vector<size_t>& seen)
      : lines_(std::move(lines)), out_(out), seen_(seen) {}
  size_t read(char* buf, size_t n) override {
    seen_.push_back(static_cast<size_t>(std::count(out_.begin(), out_.end(), '\n')));
    if (next_ == lines_.size()) return 0;
    const std::string& l = lines_[next_++];
    REQUIRE(l.size() <= n);
    std::copy(l.begin(), l.end(), buf);
    return l.size();
  }

 private:
  std::vector<std::string> lines_;
  size_t next_ = 0;
  const std::string& out_;
  std::vector<size_t>& seen_;
};

std::vector<size_t> output_lines_seen(const std::string& method, const std::string& interp) {
  std::vector<std::string> lines = {"t,wx,wy,wz\n"};
  for (int k = 0; k < 6; ++k)
    lines.push_back(fmt::format("{},0.1,0.2,0.3\n", k * 0.1));
  std::vector<size_t> seen;
  const Run r = run_rotkit(
      {"integrate", "--line-buffered", "--method", method, "--interp", interp},
      [&](const std::string&, const std::string& out) -> std::unique_ptr<io::ByteSource> {
        return std::make_unique<LineByLine>(lines, out, seen);
      });
  REQUIRE(r.status == 0);
  seen.push_back(static_cast<size_t>(std::count(r.out.begin(), r.out.end(), '\n')));
  return seen;
}

}  // namespace

TEST_CASE("integrate: streaming, at most one sample of latency", "[integrate]") {
  // seen[j]: output lines when input line j + 1 is requested, i.e. after lines 1 .. j were read
  // (line 1 the header, line k + 2 sample k); the last entry is after the end.
  const auto cubic = output_lines_seen("rk4", "cubic");
  REQUIRE(cubic.size() >= 8);
  for (size_t j = 3; j < 8; ++j) {
    CAPTURE(j, cubic);
    CHECK(cubic[j] == j - 1);  // the header and samples 0 .. j-3: sample j-2 is pending
  }
  CHECK(cubic.back() == 7);
  const auto none = output_lines_seen("exp", "cubic");
  for (size_t j = 3; j < 8; ++j) {
    CAPTURE(j, none);
    CHECK(none[j] == j);  // the header and every sample read
  }
}
