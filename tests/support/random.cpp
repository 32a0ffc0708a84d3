#include "support/random.hpp"

#include <cmath>

#include "core/random.hpp"

namespace rotkit::testing {

double Random::uniform() {
  return uniform01(engine_);
}

int Random::integer(int lo, int hi) {
  const auto span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo + 1);
  return lo + static_cast<int>(((engine_() >> 32) * span) >> 32);
}

Quat Random::quat() {
  return uniform_quaternion(engine_);
}

Vec3 Random::unit_vector() {
  while (true) {
    const double x = uniform(-1.0, 1.0), y = uniform(-1.0, 1.0);
    const double s = x * x + y * y;
    if (s >= 1.0 || s == 0.0) continue;
    const double r = 2.0 * std::sqrt(1.0 - s);
    return Vec3(x * r, y * r, 1.0 - 2.0 * s);
  }
}

Vec3 Random::in_cube(double half_width) {
  const double x = uniform(-half_width, half_width);
  const double y = uniform(-half_width, half_width);
  return Vec3(x, y, uniform(-half_width, half_width));
}

}  // namespace rotkit::testing
