#pragma once
/// Random test fixtures that are the same numbers with every standard library: all of them are
/// derived from std::mt19937_64's raw output, which the C++ standard fixes for a seed, never
/// through std::uniform_real_distribution or std::normal_distribution, whose algorithms each
/// library chooses (a fixture drawn through them differs between libstdc++ and libc++).
#include <cstdint>
#include <random>

#include "core/types.hpp"

namespace rotkit::testing {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /// 64 raw bits (any bit pattern, e.g. of a double).
  std::uint64_t bits() { return engine_(); }
  /// Uniform in [0, 1): the top 53 bits of one draw times 2^-53.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [lo, hi] (multiply-shift of 32 bits: a bias below 2^-24 for small
  /// ranges, nothing a fixture notices).
  int integer(int lo, int hi);
  /// A uniform unit quaternion, either sign of w (core's uniform_quaternion).
  Quat quat();
  /// A uniform unit vector (Marsaglia 1972: a point of the unit disk by rejection mapped onto the
  /// sphere).
  Vec3 unit_vector();

  /// A vector with components uniform in [-half_width, half_width), drawn x, y, z in order.
  Vec3 in_cube(double half_width);

  /// A UniformRandomBitGenerator too, for std::shuffle (whose order is the library's own: use it
  /// only where any order will do).
  using result_type = std::mt19937_64::result_type;
  static constexpr result_type min() { return std::mt19937_64::min(); }
  static constexpr result_type max() { return std::mt19937_64::max(); }
  result_type operator()() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace rotkit::testing
