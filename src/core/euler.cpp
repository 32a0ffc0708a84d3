#include "euler.hpp"

#include <cctype>
#include <cmath>
#include <numbers>

#include "quaternion.hpp"

namespace rotkit {

namespace {

/// sqrt(x^2 + y^2), as std::hypot and as accurate (the sum of squares is carried to twice the
/// precision and the square root gets one Newton correction, so the result is the correctly
/// rounded one but for about 2 in 10^4 arguments, 1 ulp off), with a few multiply-adds instead
/// of glibc's general-purpose routine. While the sum of squares is a normal number far from
/// overflow, as it is for the components of a unit quaternion; std::hypot otherwise.
[[gnu::always_inline]] inline double compensated_hypot(double x, double y) {
  const double x2 = x * x, y2 = y * y;
  const double s = x2 + y2;
  if (!(s > 1e-290 && s < 1e290)) return std::hypot(x, y);
  const double ex = std::fma(x, x, -x2), ey = std::fma(y, y, -y2);  // exact errors of x2, y2
  const double es = x2 >= y2 ? (x2 - s) + y2 : (y2 - s) + x2;       // exact error of the sum
  const double r = std::sqrt(s);
  return r + (std::fma(-r, r, s) + (ex + ey + es)) / (2.0 * r);
}

int axis_index(char c) {
  switch (c) {
    case 'x':
    case 'X':
      return 0;
    case 'y':
    case 'Y':
      return 1;
    case 'z':
    case 'Z':
      return 2;
    default:
      return -1;
  }
}

/// A quaternion's w x y z as four scalars, kept in registers: Eigen's product reads each operand
/// as two 16-byte packets, which stall on the scalar stores that have just built the operand.
struct QuatParts {
  double w, x, y, z;
};

/// The rotation by `angle` (radians) about coordinate axis `axis` (0 = x, 1 = y, 2 = z).
[[gnu::always_inline]] inline QuatParts elementary(int axis, double angle) {
  const double s = std::sin(0.5 * angle), c = std::cos(0.5 * angle);
  return {c, axis == 0 ? s : 0.0, axis == 1 ? s : 0.0, axis == 2 ? s : 0.0};
}

/// The Hamilton product a b, each component summed as Eigen's SIMD quaternion product (x86-64,
/// arm64) sums it (two products, then their pairs), so the result is that product's to the bit.
/// With an elementary operand each sum has at most two terms that are not zero: any order gives
/// the same values, and only a zero's sign depends on it.
[[gnu::always_inline]] inline QuatParts hamilton_product(const QuatParts& a, const QuatParts& b) {
  return {(a.w * b.w - a.y * b.y) - (a.z * b.z + a.x * b.x),
          (a.w * b.x + a.y * b.z) - (a.z * b.y - a.x * b.w),
          (a.w * b.y + a.y * b.w) + (a.z * b.x - a.x * b.z),
          (a.w * b.z - a.y * b.x) + (a.z * b.w + a.x * b.y)};
}

double wrap_pi(double a) {
  constexpr double pi = std::numbers::pi;
  if (a < -pi) return a + 2 * pi;
  if (a > pi) return a - 2 * pi;
  return a;
}

}  // namespace

std::string EulerSequence::name() const {
  std::string s(count, ' ');
  for (int i = 0; i < count; ++i)
    s[i] = static_cast<char>((intrinsic ? 'X' : 'x') + axes[i]);
  return s;
}

std::optional<EulerSequence> parse_euler_sequence(std::string_view text) {
  bool intrinsic;
  if (text.size() == 4 && (text[0] == 's' || text[0] == 'r')) {
    intrinsic = text[0] == 'r';
    for (int i = 1; i < 4; ++i)
      if (!std::islower(static_cast<unsigned char>(text[i]))) return std::nullopt;
    text.remove_prefix(1);
  } else if (text.size() >= 1 && text.size() <= 3) {
    const bool upper = std::isupper(static_cast<unsigned char>(text[0]));
    for (char c : text)
      if (static_cast<bool>(std::isupper(static_cast<unsigned char>(c))) != upper)
        return std::nullopt;
    intrinsic = upper;
  } else {
    return std::nullopt;
  }
  EulerSequence seq;
  seq.intrinsic = intrinsic;
  seq.count = static_cast<int>(text.size());
  for (int i = 0; i < seq.count; ++i) {
    seq.axes[i] = axis_index(text[i]);
    if (seq.axes[i] < 0) return std::nullopt;
  }
  // A shorter sequence is completed with the axes it does not end with (their angles are 0).
  if (seq.count == 1) seq.axes[1] = (seq.axes[0] + 1) % 3;
  if (seq.count <= 2) seq.axes[2] = 3 - seq.axes[0] - seq.axes[1];
  if (seq.axes[0] == seq.axes[1] || seq.axes[1] == seq.axes[2]) return std::nullopt;
  return seq;
}

const std::array<EulerSequence, 24>& all_euler_sequences() {
  static const std::array<EulerSequence, 24> all = [] {
    std::array<EulerSequence, 24> a{};
    const char* names[12] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
                             "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};
    for (int i = 0; i < 12; ++i) {
      a[i] = *parse_euler_sequence(names[i]);
      a[12 + i] = a[i];
      a[12 + i].intrinsic = false;
    }
    return a;
  }();
  return all;
}

Quat quat_from_euler(const EulerSequence& seq, const Vec3& angles_rad) {
  const QuatParts q1 = elementary(seq.axes[0], angles_rad[0]);
  const QuatParts q2 = elementary(seq.axes[1], angles_rad[1]);
  const QuatParts q3 = elementary(seq.axes[2], angles_rad[2]);
  // Intrinsic: rotate about the moving axes, first axis first: R = R1 R2 R3.
  // Extrinsic: rotate about the fixed axes, first axis first: R = R3 R2 R1.
  const QuatParts q = seq.intrinsic ? hamilton_product(hamilton_product(q1, q2), q3)
                                    : hamilton_product(hamilton_product(q3, q2), q1);
  return Quat(q.w, q.x, q.y, q.z);
}

EulerAngles euler_from_quat(const EulerSequence& seq, const Quat& q_in) {
  constexpr double pi = std::numbers::pi;
  const Quat q = canonical(q_in);
  // The method is stated for extrinsic sequences; an intrinsic one is the reversed extrinsic one.
  int i = seq.axes[0], j = seq.axes[1], k = seq.axes[2];
  if (seq.intrinsic) std::swap(i, k);
  const bool proper = i == k;
  if (proper) k = 3 - i - j;
  const int sign = (i - j) * (j - k) * (k - i) / 2;  // +1 for an even permutation, -1 odd

  const double w = q.w();
  const auto& v = q.vec();
  double a, b, c, d;
  if (proper) {
    a = w;
    b = v[i];
    c = v[j];
    d = v[k] * sign;
  } else {
    a = w - v[j];
    b = v[i] + v[k] * sign;
    c = v[j] + w;
    d = v[k] * sign - v[i];
  }
  const double ab = compensated_hypot(a, b), cd = compensated_hypot(c, d);
  // Only compared with ab and cd at a threshold of 2e-15: no need for the last bit here.
  const double n = std::sqrt(ab * ab + cd * cd);
  double theta1, theta3;
  double theta2 = 2.0 * std::atan2(cd, ab);
  const bool lock_zero = cd <= 2e-15 * n;  // middle angle 0 (proper) / -pi/2 (Tait-Bryan)
  const bool lock_pi = ab <= 2e-15 * n;    // middle angle pi (proper) / +pi/2 (Tait-Bryan)
  const double half_sum = std::atan2(b, a);
  const double half_diff = std::atan2(-d, c);
  EulerAngles out;
  if (!lock_zero && !lock_pi) {
    theta1 = half_sum + half_diff;
    theta3 = half_sum - half_diff;
  } else if (!seq.intrinsic) {
    theta3 = 0.0;
    theta1 = lock_zero ? 2.0 * half_sum : 2.0 * half_diff;
    out.gimbal_lock = true;
  } else {
    // Intrinsic: the third angle of the reversed sequence is the first here; zero it so that
    // after the reversal below the reported third angle is zero.
    theta1 = 0.0;
    theta3 = lock_zero ? 2.0 * half_sum : -2.0 * half_diff;
    out.gimbal_lock = true;
  }
  if (lock_zero) theta2 = 0.0;
  if (lock_pi) theta2 = pi;
  theta1 = wrap_pi(theta1);
  theta3 = wrap_pi(theta3);
  if (!proper) {
    theta3 *= sign;
    theta2 -= 0.5 * pi;
  }
  if (seq.intrinsic) std::swap(theta1, theta3);
  out.angles_rad = Vec3(theta1, theta2, theta3);
  return out;
}

}  // namespace rotkit
