#pragma once
/// The ranges rotkit's Euler angles are in, checked by the core tests of every path that
/// produces them (euler_from_quat, the representation encoder).
#include <string>

#include "core/euler.hpp"

namespace rotkit::testing {

/// What is out of range in angles `a` (radians, in sequence order) of `seq`: the first and third
/// must be in [-pi, pi], the second in [0, pi] for a proper sequence (ZXZ) and in [-pi/2, pi/2]
/// for a Tait-Bryan one (ZYX). "" when all three are in range.
std::string euler_range_error(const EulerSequence& seq, double a0, double a1, double a2);

}  // namespace rotkit::testing
