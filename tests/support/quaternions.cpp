#include "support/quaternions.hpp"

#include <algorithm>

namespace rotkit::testing {

Quat neg(const Quat& q) {
  return Quat(-q.w(), -q.x(), -q.y(), -q.z());
}

double distance(const Quat& a, const Quat& b) {
  return (a.coeffs() - b.coeffs()).cwiseAbs().maxCoeff();
}

double sign_free_distance(const Quat& a, const Quat& b) {
  return std::min(distance(a, b), (a.coeffs() + b.coeffs()).cwiseAbs().maxCoeff());
}

}  // namespace rotkit::testing
