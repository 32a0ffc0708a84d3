#pragma once
/// Angle constants the tests share (one definition: the test files compile as unity sources).
#include <numbers>

namespace rotkit::testing {

inline constexpr double kPi = std::numbers::pi;
/// Radians per degree.
inline constexpr double kDeg = kPi / 180.0;

}  // namespace rotkit::testing
