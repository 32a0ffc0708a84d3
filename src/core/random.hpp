#pragma once
/// Uniformly distributed random rotations (the Haar measure on SO(3)), reproducible bit for bit
/// on every IEEE-754 platform: std::mt19937_64 (whose output the C++ standard fixes for a seed)
/// feeds a uniform transform of our own (std:: distributions are implementation-defined), and
/// the sampler uses only +, -, *, / and sqrt, which IEEE-754 rounds exactly (no libm).
#include <cstdint>
#include <random>

#include "types.hpp"

namespace rotkit {

/// A uniform double in [0, 1): the top 53 bits of one 64-bit draw times 2^-53.
double uniform01(std::mt19937_64& engine);

/// A uniform unit quaternion (Marsaglia 1972, "Choosing a point from the surface of a sphere",
/// in 4D): (x1, x2) and (x3, x4) uniform in the unit disk by rejection, s1 = x1² + x2²,
/// s2 = x3² + x4², q = (x1, x2, x3 t, x4 t) with t = sqrt((1 - s1) / s2); as w x y z. Uniform
/// on S³, hence a uniform rotation. Not canonicalized (w has either sign).
Quat uniform_quaternion(std::mt19937_64& engine);

/// The stream of uniform rotations for a seed: the same seed gives the same quaternions.
class RotationSampler {
 public:
  explicit RotationSampler(std::uint64_t seed) : engine_(seed) {}
  Quat next() { return uniform_quaternion(engine_); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace rotkit
