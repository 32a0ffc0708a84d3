#include <algorithm>
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/quaternion.hpp"
#include "core/random.hpp"
#include "core/representation.hpp"
#include "support/run_rotkit.hpp"

using rotkit::testing::error_message;
using rotkit::testing::run_rotkit;
using namespace rotkit;

TEST_CASE("random: uniform01 is in 0 (included) to 1 (excluded) with 53 random bits", "[random]") {
  std::mt19937_64 engine(5);
  double lo = 1, hi = 0;
  for (int i = 0; i < 10000; ++i) {
    const double u = uniform01(engine);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  CHECK(lo >= 0.0);
  CHECK(lo < 1e-3);
  CHECK(hi < 1.0);
  CHECK(hi > 1 - 1e-3);
}

TEST_CASE("random: quaternions are unit and the rotations uniform", "[random]") {
  constexpr int n = 100000;
  RotationSampler sampler(2024);
  Vec3 mean_x = Vec3::Zero(), mean_y = Vec3::Zero(), mean_z = Vec3::Zero();
  std::vector<double> angles;
  angles.reserve(n);
  double worst_norm = 0;
  for (int i = 0; i < n; ++i) {
    const Quat q = sampler.next();
    worst_norm = std::max(worst_norm, std::abs(q.norm() - 1.0));
    mean_x += q * Vec3::UnitX();
    mean_y += q * Vec3::UnitY();
    mean_z += q * Vec3::UnitZ();
    angles.push_back(rotation_angle(q));
  }
  CHECK(worst_norm < 1e-15);
  // E[R v] = 0 for the Haar measure; each component has variance 1/3, so the mean of n has a
  // standard deviation of 0.0018: 0.01 is more than 5 sigma.
  CHECK((mean_x / n).norm() < 0.01);
  CHECK((mean_y / n).norm() < 0.01);
  CHECK((mean_z / n).norm() < 0.01);
  // The rotation angle has the CDF (theta - sin theta) / pi. Kolmogorov-Smirnov at 1%:
  // sup |F_n - F| < 1.63 / sqrt(n).
  std::sort(angles.begin(), angles.end());
  double ks = 0;
  for (int i = 0; i < n; ++i) {
    const double f = (angles[i] - std::sin(angles[i])) / std::numbers::pi;
    ks = std::max({ks, std::abs(f - double(i) / n), std::abs(f - double(i + 1) / n)});
  }
  CHECK(ks < 1.63 / std::sqrt(double(n)));
  CHECK(angles.back() <= std::numbers::pi);
}

TEST_CASE("random: the same seed gives the same rotations, another seed others", "[random]") {
  const auto a = run_rotkit({"random", "100", "--seed", "7"});
  const auto b = run_rotkit({"random", "100", "-s", "7"});
  const auto c = run_rotkit({"random", "100", "--seed", "8"});
  CHECK(a.status == 0);
  CHECK(a.out == b.out);
  CHECK(a.out != c.out);
  CHECK(std::count(a.out.begin(), a.out.end(), '\n') == 100);
  // Seeds are unsigned 64-bit.
  CHECK(run_rotkit({"random", "1", "--seed", "18446744073709551615"}).status == 0);
  // The output equals the sampler's quaternions, canonical.
  RotationSampler sampler(7);
  const Quat q = canonical(sampler.next());
  CHECK(a.out.starts_with(fmt::format("{},{},{},{}\n", q.w(), q.x(), q.y(), q.z())));
}

TEST_CASE("random: the stream is fixed for a seed (platform-independent)", "[random]") {
  // The golden test tests/golden/random/seed puts the printed numbers on record.
  RotationSampler sampler(1);
  const Quat q = sampler.next();
  std::mt19937_64 engine;
  engine.discard(9999);
  CHECK(engine() == 9981545732273789042ULL);  // the value the C++ standard requires
  CHECK(std::abs(q.norm() - 1.0) < 1e-15);
  const auto r = run_rotkit({"random", "1", "--seed", "1"});
  CHECK(r.out == fmt::format("{},{},{},{}\n", canonical(q).w(), canonical(q).x(), canonical(q).y(),
                             canonical(q).z()));
}

TEST_CASE("random: --to, --format and --header", "[random]") {
  const auto j = nlohmann::json::parse(
      run_rotkit({"random", "5", "--seed", "3", "--to", "euler:ZYX:deg", "-F", "json"}).out);
  REQUIRE(j.size() == 5);
  const auto names = field_names(*parse_representation("euler:ZYX").rep);
  for (const auto& row : j) {
    REQUIRE(row.size() == 3);
    for (const auto& name : names)
      CHECK(row.contains(name));
    CHECK(std::abs(row[names[1]].get<double>()) <= 90.0);
  }
  const auto h = run_rotkit({"random", "2", "--seed", "3", "--to", "matrix", "--header"});
  CHECK(h.out.starts_with("r11,r12,r13,r21,r22,r23,r31,r32,r33\n"));
  CHECK(std::count(h.out.begin(), h.out.end(), '\n') == 3);
  const auto none = run_rotkit({"random", "0", "--seed", "3", "-F", "json"});
  CHECK(nlohmann::json::parse(none.out).empty());
  CHECK_THAT(error_message(run_rotkit({"random", "1", "-F", "xml"})), Catch::Contains("--format"));
  CHECK_THAT(error_message(run_rotkit({"random", "1", "--to", "quat:xyz"})),
             Catch::Contains("did you mean"));
}
