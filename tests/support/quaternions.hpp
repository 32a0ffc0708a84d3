#pragma once
/// Comparing quaternions component by component, for tests that check a sign or an exact result
/// (angle_between, in core, compares the rotations).
#include "core/types.hpp"

namespace rotkit::testing {

/// -q: the same rotation, the other sign.
Quat neg(const Quat& q);
/// max |a - b| over the four components.
double distance(const Quat& a, const Quat& b);
/// The smaller of distance(a, b) and distance(a, -b).
double sign_free_distance(const Quat& a, const Quat& b);

}  // namespace rotkit::testing
