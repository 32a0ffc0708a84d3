#include "slerp.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "quaternion.hpp"
#include "rotvec.hpp"

namespace rotkit {

namespace {

double dot(const Quat& a, const Quat& b) {
  return a.coeffs().dot(b.coeffs());
}

Quat negated(const Quat& q) {
  return Quat(-q.w(), -q.x(), -q.y(), -q.z());
}

bool is_finite(const Vec3& v) {
  return v.allFinite();
}

}  // namespace

SlerpArc::SlerpArc(const Quat& q0_in, const Quat& q1_in, bool long_path) {
  const Quat q0 = q0_in.normalized();
  Quat q1 = q1_in.normalized();
  // Antipodal case: choose the representative of q1 on the requested arc.
  const bool short_needs_flip = dot(q0, q1) < 0.0;
  if (short_needs_flip != long_path) q1 = negated(q1);
  // Relative rotation in the body frame of q0; its w has the sign of the chosen arc.
  const Quat d = q0.conjugate() * q1;
  if (!long_path) {
    r_ = rotvec_from_quat(d);  // d.w >= 0: the arc of angle theta <= pi
  } else {
    // d.w <= 0: Log(-d) = theta_s axis (theta_s <= pi) is the short arc; -d = Exp(r_s) and
    // d = Exp((theta_s - 2 pi) axis), the long way round the same axis.
    const Vec3 r_short = rotvec_from_quat(negated(d));
    const double theta_short = r_short.norm();
    const Vec3 axis = theta_short > 0.0 ? Vec3(r_short / theta_short) : Vec3(Vec3::UnitX());
    r_ = (theta_short - 2.0 * std::numbers::pi) * axis;
  }
  q0_ = q0;
}

Quat SlerpArc::at(double t) const {
  return (q0_ * quat_from_rotvec(t * r_)).normalized();
}

Quat slerp(const Quat& q0, const Quat& q1, double t, bool long_path) {
  return SlerpArc(q0, q1, long_path).at(t);
}

Pose interpolate(const Pose& a, const Pose& b, double t, bool long_path) {
  return Pose{slerp(a.rotation, b.rotation, t, long_path),
              (1.0 - t) * a.translation + t * b.translation};
}

Quat slerp_on_sphere(const Quat& q0, const Quat& q1, double t) {
  return slerp(q0, q1, t, dot(q0, q1) < 0.0);
}

Quat squad(const Quat& q0, const Quat& q1, const Quat& s0, const Quat& s1, double u) {
  return slerp_on_sphere(slerp_on_sphere(q0, q1, u), slerp_on_sphere(s0, s1, u),
                         2.0 * u * (1.0 - u));
}

std::optional<std::size_t> KeyframeInterpolator::find_invalid_keyframe(
    const std::vector<Keyframe>& keyframes) {
  if (keyframes.empty()) return 0;
  for (std::size_t i = 0; i < keyframes.size(); ++i) {
    const Keyframe& k = keyframes[i];
    if (!std::isfinite(k.time_s)) return i;
    if (i > 0 && !(k.time_s > keyframes[i - 1].time_s)) return i;
    if (!k.pose.rotation.coeffs().allFinite() || k.pose.rotation.norm() == 0.0) return i;
    if (!is_finite(k.pose.translation)) return i;
  }
  return std::nullopt;
}

std::optional<KeyframeInterpolator> KeyframeInterpolator::create(std::vector<Keyframe> keyframes,
                                                                 InterpolationMethod method,
                                                                 Extrapolation extrapolation) {
  if (find_invalid_keyframe(keyframes)) return std::nullopt;
  KeyframeInterpolator k;
  k.method_ = method;
  k.extrapolation_ = extrapolation;
  // Sign continuity: each rotation in the hemisphere of its predecessor.
  for (std::size_t i = 0; i < keyframes.size(); ++i) {
    Quat& q = keyframes[i].pose.rotation;
    q.normalize();
    if (i > 0 && dot(keyframes[i - 1].pose.rotation, q) < 0.0) q = negated(q);
  }
  k.keyframes_ = std::move(keyframes);
  if (method != InterpolationMethod::squad) return k;

  const std::vector<Keyframe>& kf = k.keyframes_;
  const std::size_t n = kf.size();
  k.control_start_.resize(n);
  k.control_end_.resize(n);
  k.velocity_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Quat& q = kf[i].pose.rotation;
    k.control_start_[i] = q;
    k.control_end_[i] = q;
    if (n == 1) {
      k.velocity_[i] = Vec3::Zero();
    } else if (i == 0) {
      k.velocity_[i] =
          (kf[1].pose.translation - kf[0].pose.translation) / (kf[1].time_s - kf[0].time_s);
    } else if (i == n - 1) {
      k.velocity_[i] =
          (kf[i].pose.translation - kf[i - 1].pose.translation) / (kf[i].time_s - kf[i - 1].time_s);
    } else {
      // Secant through the neighbours (non-uniform Catmull-Rom; in the tangent space at q_i for
      // the rotation): exact for constant velocity, the central difference for uniform spacing,
      // and it keeps the control offsets below 1.5 pi for any spacing (see the header).
      const double h_prev = kf[i].time_s - kf[i - 1].time_s;
      const double h_next = kf[i + 1].time_s - kf[i].time_s;
      const double inv_span = 1.0 / (h_prev + h_next);
      k.velocity_[i] = inv_span * (kf[i + 1].pose.translation - kf[i - 1].pose.translation);
      const Vec3 log_next = rotvec_from_quat(q.conjugate() * kf[i + 1].pose.rotation);
      const Vec3 log_prev = rotvec_from_quat(q.conjugate() * kf[i - 1].pose.rotation);
      const Vec3 omega_body_rad_s = inv_span * (log_next - log_prev);
      k.control_start_[i] = q * quat_from_rotvec(0.5 * (h_next * omega_body_rad_s - log_next));
      k.control_end_[i] = q * quat_from_rotvec(-0.5 * (h_prev * omega_body_rad_s + log_prev));
    }
  }
  return k;
}

std::size_t KeyframeInterpolator::find_segment(double time_s, std::size_t hint) const {
  const std::size_t last_segment = keyframes_.size() - 2;
  std::size_t i = std::min(hint, last_segment);
  auto time = [this](std::size_t j) { return keyframes_[j].time_s; };
  // Galloping search from the hint: bracket [lo, hi] with t_lo <= time_s < t_hi, doubling the
  // step, then bisect. O(log distance to the hint).
  std::size_t lo;
  std::size_t hi;
  if (time(i) <= time_s) {
    lo = i;
    std::size_t step = 1;
    hi = i + 1;
    while (time(hi) <= time_s) {  // time(n - 1) > time_s by precondition
      lo = hi;
      hi = std::min(hi + step, keyframes_.size() - 1);
      step *= 2;
    }
  } else {
    hi = i;
    std::size_t step = 1;
    lo = i - std::min<std::size_t>(1, i);
    while (time(lo) > time_s) {  // time(0) <= time_s by precondition
      hi = lo;
      lo = lo - std::min(step, lo);
      step *= 2;
    }
  }
  // Invariant: time(lo) <= time_s < time(hi).
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (time(mid) <= time_s) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

std::optional<Pose> KeyframeInterpolator::at(double time_s) const {
  const auto it = std::upper_bound(keyframes_.begin(), keyframes_.end(), time_s,
                                   [](double t, const Keyframe& k) { return t < k.time_s; });
  // it - 1 is the last keyframe with t_i <= time_s; used as the cursor so find_segment returns
  // at once.
  Cursor cursor;
  cursor.segment = it == keyframes_.begin() ? 0 : std::size_t(it - keyframes_.begin()) - 1;
  return evaluate(time_s, cursor);
}

std::optional<Pose> KeyframeInterpolator::at(double time_s, Cursor& cursor) const {
  return evaluate(time_s, cursor);
}

std::optional<Pose> KeyframeInterpolator::evaluate(double time_s, Cursor& cursor) const {
  if (std::isnan(time_s)) return std::nullopt;
  if (time_s < start_time_s() || time_s > end_time_s()) {
    if (extrapolation_ == Extrapolation::none) return std::nullopt;
    return time_s < start_time_s() ? keyframes_.front().pose : keyframes_.back().pose;
  }
  if (time_s == end_time_s()) return keyframes_.back().pose;  // also the single-keyframe case
  const std::size_t i = find_segment(time_s, cursor.segment);
  cursor.segment = i;
  const Keyframe& k0 = keyframes_[i];
  const Keyframe& k1 = keyframes_[i + 1];
  if (time_s == k0.time_s) return k0.pose;
  const double h = k1.time_s - k0.time_s;
  const double u = (time_s - k0.time_s) / h;
  if (method_ == InterpolationMethod::slerp) {
    // interpolate(k0.pose, k1.pose, u), its arc kept for the segment's next queries.
    if (cursor.arc_segment != i) {
      cursor.arc = SlerpArc(k0.pose.rotation, k1.pose.rotation);
      cursor.arc_segment = i;
    }
    return Pose{cursor.arc.at(u), (1.0 - u) * k0.pose.translation + u * k1.pose.translation};
  }

  const Quat q =
      squad(k0.pose.rotation, k1.pose.rotation, control_start_[i], control_end_[i + 1], u);
  // Cubic Hermite basis.
  const double u2 = u * u;
  const double u3 = u2 * u;
  const double h00 = 2.0 * u3 - 3.0 * u2 + 1.0;
  const double h10 = u3 - 2.0 * u2 + u;
  const double h01 = -2.0 * u3 + 3.0 * u2;
  const double h11 = u3 - u2;
  const Vec3 p = h00 * k0.pose.translation + (h10 * h) * velocity_[i] + h01 * k1.pose.translation +
                 (h11 * h) * velocity_[i + 1];
  return Pose{q, p};
}

bool StreamingInterpolator::push(double time_s, const Pose& pose) {
  if (std::isnan(time_s) || (has_last_ && !(time_s > last_.time_s))) return false;
  if (has_last_) {
    previous_ = last_;
    has_previous_ = true;
  }
  last_ = Keyframe{time_s, pose};
  has_last_ = true;
  ++count_;
  return true;
}

StreamingInterpolator::Result StreamingInterpolator::at(double time_s) const {
  if (needs_sample(time_s) || std::isnan(time_s)) return Result{Where::after, Pose{}};
  if (time_s == last_.time_s) return Result{Where::inside, last_.pose};
  if (!has_previous_ || time_s < previous_.time_s) return Result{Where::before, Pose{}};
  if (time_s == previous_.time_s) return Result{Where::inside, previous_.pose};
  const double u = (time_s - previous_.time_s) / (last_.time_s - previous_.time_s);
  return Result{Where::inside, interpolate(previous_.pose, last_.pose, u)};
}

}  // namespace rotkit
