#pragma once
/// Modified Rodrigues parameters p = v / (1 + w) (Shuster 1993; scipy's from_mrp / as_mrp).
#include "types.hpp"

namespace rotkit {

/// q = [(1 - |p|^2), 2 p] / (1 + |p|^2). Any p (|p| > 1 is the shadow set, same rotation).
Quat quat_from_mrp(const Vec3& p);

/// MRP of the canonical quaternion (w >= 0), so |p| <= 1; at 180 degrees |p| = 1.
/// Precondition: |q| = 1.
Vec3 mrp_from_quat(const Quat& q);

}  // namespace rotkit
