#include "support/euler_ranges.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace rotkit::testing {

std::string euler_range_error(const EulerSequence& seq, double a0, double a1, double a2) {
  constexpr double pi = std::numbers::pi;
  std::string error;
  if (std::abs(a0) > pi) error += fmt::format("first angle {} beyond pi; ", a0);
  if (std::abs(a2) > pi) error += fmt::format("third angle {} beyond pi; ", a2);
  if (seq.proper() && (a1 < 0.0 || a1 > pi))
    error += fmt::format("second angle {} of a proper sequence outside [0, pi]", a1);
  if (!seq.proper() && std::abs(a1) > pi / 2)
    error += fmt::format("second angle {} of a Tait-Bryan sequence beyond pi/2", a1);
  return error;
}

}  // namespace rotkit::testing
