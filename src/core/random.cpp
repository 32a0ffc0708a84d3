#include "random.hpp"

#include <cmath>

// Compiled with -ffp-contract=off (as all of rotkit, CMakeLists.txt): a fused multiply-add
// would round differently and change which points are rejected: the stream would depend on
// the CPU.

namespace rotkit {

double uniform01(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

namespace {

// A point uniform in the open unit disk, not at the origin; returns x² + y². Each coordinate is
// 2u - 1 (exact in binary), so the disk is sampled without bias.
double point_in_disk(std::mt19937_64& engine, double& x, double& y) {
  while (true) {
    x = 2.0 * uniform01(engine) - 1.0;
    y = 2.0 * uniform01(engine) - 1.0;
    const double s = x * x + y * y;
    if (s < 1.0 && s > 0.0) return s;
  }
}

}  // namespace

Quat uniform_quaternion(std::mt19937_64& engine) {
  double x1, x2, x3, x4;
  const double s1 = point_in_disk(engine, x1, x2);
  const double s2 = point_in_disk(engine, x3, x4);
  const double t = std::sqrt((1.0 - s1) / s2);
  const double y = x3 * t;
  const double z = x4 * t;
  return Quat(x1, x2, y, z);
}

}  // namespace rotkit
