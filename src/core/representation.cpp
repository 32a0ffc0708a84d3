#include "representation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <numbers>

#include "matrix.hpp"
#include "mrp.hpp"
#include "quaternion.hpp"
#include "rotvec.hpp"

namespace rotkit {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTurn = 2.0 * std::numbers::pi;  // a full turn, in radians

// Concatenation without `"literal" + std::string`, which trips a false -Wrestrict in g++ 12.
std::string cat(std::initializer_list<std::string_view> parts) {
  std::string s;
  for (auto p : parts)
    s.append(p);
  return s;
}

std::vector<std::string_view> split_colon(std::string_view text) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  while (true) {
    const size_t pos = text.find(':', start);
    parts.push_back(text.substr(start, pos == std::string_view::npos ? pos : pos - start));
    if (pos == std::string_view::npos) break;
    start = pos + 1;
  }
  return parts;
}

size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j)
    prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string suggestion(std::string_view text) {
  const std::string best = nearest_spelling(text, representation_spellings(), 3);
  return best.empty() ? std::string() : cat({" (did you mean ", best, "?)"});
}

std::string lowercase(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

// The modifiers after the name (":deg:passive"), to carry into a suggestion.
std::string modifiers_of(const std::vector<std::string_view>& parts, size_t from) {
  std::string out;
  for (size_t i = from; i < parts.size(); ++i)
    out += cat({":", parts[i]});
  return out;
}

// The suggestion for a name that other tools use: roll-pitch-yaw (ROS: R = Rz(yaw) Ry(pitch)
// Rx(roll), fixed axes x, y, z = scipy's from_euler('xyz', [roll, pitch, yaw]) = 'ZYX' with
// [yaw, pitch, roll]; checked with scipy), yaw-pitch-roll, a quaternion order without quat.
// Empty for other names.
std::string alias_suggestion(const std::vector<std::string_view>& parts) {
  const std::string n = lowercase(parts[0]);
  std::string compact;
  for (char c : n)
    if (c != '-' && c != '_') compact += c;
  const std::string mods = modifiers_of(parts, 1);
  if (compact == "rpy" || compact == "rollpitchyaw")
    return cat({" (did you mean euler:xyz", mods,
                "? ROS roll-pitch-yaw: angles roll, pitch, yaw about the fixed axes x, y, z, "
                "R = Rz(yaw) Ry(pitch) Rx(roll); the same rotation is euler:ZYX",
                mods, " with the angles in the order yaw, pitch, roll)"});
  if (compact == "ypr" || compact == "yawpitchroll")
    return cat({" (did you mean euler:ZYX", mods,
                "? yaw, pitch, roll about the rotating axes Z, Y, X, R = Rz(yaw) Ry(pitch) "
                "Rx(roll): ROS's roll-pitch-yaw with the angles reversed, which euler:xyz",
                mods, " reads in the order roll, pitch, yaw)"});
  const bool quat_name = compact.rfind("quat", 0) == 0 || compact.rfind("q", 0) == 0 ||
                         compact == "xyzw" || compact == "wxyz";
  if (quat_name && compact.find("xyzw") != std::string::npos)
    return cat({" (did you mean quat:xyzw", mods, "?)"});
  if (quat_name && compact.find("wxyz") != std::string::npos)
    return cat({" (did you mean quat", mods, "?)"});
  if (n == "quat" || n == "quaternion") return cat({" (did you mean quat", mods, "?)"});
  return {};
}

std::optional<RepKind> kind_from_name(std::string_view n) {
  if (n == "quat" || n == "quaternion") return RepKind::quat;
  if (n == "matrix" || n == "rotmat" || n == "dcm") return RepKind::matrix;
  if (n == "transform" || n == "se3") return RepKind::transform;
  if (n == "pose") return RepKind::pose;
  if (n == "rotvec" || n == "rotation-vector") return RepKind::rotvec;
  if (n == "axis-angle" || n == "axisangle") return RepKind::axis_angle;
  if (n == "euler") return RepKind::euler;
  if (n == "mrp") return RepKind::mrp;
  return std::nullopt;
}

const char* kind_name(RepKind k) {
  switch (k) {
    case RepKind::quat:
      return "quat";
    case RepKind::matrix:
      return "matrix";
    case RepKind::transform:
      return "transform";
    case RepKind::pose:
      return "pose";
    case RepKind::rotvec:
      return "rotvec";
    case RepKind::axis_angle:
      return "axis-angle";
    case RepKind::euler:
      return "euler";
    case RepKind::mrp:
      return "mrp";
  }
  return "?";
}

// "r12", "T34": a letter and two one-digit indices.
std::string indexed_name(char letter, int i, int j) {
  return std::string{letter, static_cast<char>('0' + i), static_cast<char>('0' + j)};
}

bool has_quaternion(RepKind k) {
  return k == RepKind::quat || k == RepKind::pose;
}
bool has_matrix(RepKind k) {
  return k == RepKind::matrix || k == RepKind::transform;
}

void write_quat(const Representation& rep, const Quat& q_hamilton, double* out) {
  // The sign is fixed on the quaternion as written (the JPL one is the conjugate): w > 0, or at
  // w = 0 the first non-zero of x, y, z positive, in the output's own components.
  const Quat q = canonical(rep.jpl ? q_hamilton.conjugate() : q_hamilton);
  if (rep.scalar_last) {
    out[0] = q.x(), out[1] = q.y(), out[2] = q.z(), out[3] = q.w();
  } else {
    out[0] = q.w(), out[1] = q.x(), out[2] = q.y(), out[3] = q.z();
  }
}

// Norm of v without overflow or underflow: scaled by its largest component first, so that
// components near 1e200 or 1e-200 normalize to a unit vector too. v becomes v / |v| (when not 0).
template <typename V>
double normalize_scaled(V&& v) {
  const double m = v.cwiseAbs().maxCoeff();
  if (m == 0.0) return 0.0;
  v /= m;
  const double n = v.norm();
  v /= n;
  return m * n;  // may be inf: only reported
}

/// v[i], read on its own. decode's numbers were just stored one at a time (by the number parser);
/// reading two of them as one 16-byte load, as Eigen's packets and the compiler's vectorizer do,
/// waits for both stores to retire (a store-to-load forwarding stall: about 2% of a quat->euler
/// row, measured with perf's cpu-clock samples; callgrind counts no cycles). A volatile read is
/// never merged with its neighbour's.
double scalar_at(const double* v, int i) {
  return static_cast<const volatile double*>(v)[i];
}

/// q / |q| as scipy's Rotation.from_quat computes it (numpy's norm of x y z w: the squares summed
/// in that order, one sqrt, each component divided by it): the same bits as scipy, and a
/// quaternion whose squares sum to exactly 1 passes unchanged. Where the squares would overflow
/// or the norm be lost to underflow (|q| beyond about 2^±450), scaled by the largest component
/// first (normalize_scaled).
[[gnu::always_inline]] inline DecodeResult check_quat(double w, double x, double y, double z,
                                                      Quat& q, const Tolerance& tol) {
  const double n2 = ((x * x + y * y) + z * z) + w * w;
  double n;
  if (n2 >= 0x1p-900 && n2 <= 0x1p900) {
    n = std::sqrt(n2);
    q = Quat(w / n, x / n, y / n, z / n);
  } else {
    q = Quat(w, x, y, z);
    n = normalize_scaled(q.coeffs());
  }
  if (n == 0.0) return {DecodeStatus::zero_quaternion, 0.0};
  if (std::abs(n - 1.0) > tol.quat_norm) return {DecodeStatus::quat_normalized, n};
  return {};
}

/// The quaternion numbers v[0..3] in the representation's order and convention as a unit
/// Hamilton quaternion (check_quat), each number read on its own (scalar_at).
[[gnu::always_inline]] inline DecodeResult read_unit_quat(const Representation& rep,
                                                          const double* v, Quat& q,
                                                          const Tolerance& tol) {
  const int first = rep.scalar_last ? 0 : 1;  // of x y z
  const double w = scalar_at(v, rep.scalar_last ? 3 : 0);
  const double x = scalar_at(v, first), y = scalar_at(v, first + 1), z = scalar_at(v, first + 2);
  if (rep.jpl) return check_quat(w, -x, -y, -z, q, tol);  // the Hamilton conjugate
  return check_quat(w, x, y, z, q, tol);
}

DecodeResult check_matrix(Mat3& R, const Tolerance& tol) {
  const double det = R.determinant();
  if (!(det > 0.0)) return {DecodeStatus::not_rotation, det};
  const double err = orthonormality_error(R);
  if (err > tol.orthonormality) {
    R = nearest_rotation(R);
    return {DecodeStatus::matrix_projected, err};
  }
  return {};
}

Mat3 read_matrix3(const double* v, bool column_major, int row_stride) {
  Mat3 R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      R(r, c) = scalar_at(v, column_major ? c * row_stride + r : r * row_stride + c);
  return R;
}

}  // namespace

std::string nearest_spelling(std::string_view text, const std::vector<std::string>& candidates,
                             std::size_t floor) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(floor, text.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(text, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

RepresentationParse parse_representation(std::string_view text) {
  RepresentationParse result;
  const auto parts = split_colon(text);
  const auto kind = kind_from_name(parts[0]);
  if (!kind) {
    const std::string alias = alias_suggestion(parts);
    result.error =
        cat({"unknown representation '", text, "'", alias.empty() ? suggestion(text) : alias});
    return result;
  }
  Representation rep;
  rep.kind = *kind;
  size_t first_modifier = 1;
  if (rep.kind == RepKind::euler) {
    if (parts.size() < 2 || parts[1].empty()) {
      result.error =
          "euler needs an axis sequence, e.g. euler:xyz (extrinsic, static axes: ROS "
          "roll-pitch-yaw, angles roll, pitch, yaw) or euler:ZYX (intrinsic, rotating axes: "
          "the same rotation with the angles yaw, pitch, roll)";
      return result;
    }
    const auto seq = parse_euler_sequence(parts[1]);
    if (!seq) {
      result.error = cat({"'", parts[1],
                          "' is not an Euler axis sequence: one to three of x, y, z with no "
                          "two consecutive equal, all uppercase (intrinsic) or all lowercase "
                          "(extrinsic), or transforms3d's sxyz / rzyx",
                          suggestion(text)});
      return result;
    }
    rep.euler = *seq;
    first_modifier = 2;
  }
  bool order_set = false, unit_set = false;
  for (size_t i = first_modifier; i < parts.size(); ++i) {
    const std::string_view m = parts[i];
    const auto bad = [&](const std::string& why) {
      result.error = cat({"modifier '", m, "' ", why, " in '", text, "'", suggestion(text)});
    };
    if (m == "deg" || m == "rad") {
      if (unit_set) return bad("repeats the angle unit"), result;
      rep.degrees = m == "deg";
      unit_set = true;
    } else if (m == "passive" || m == "inv") {
      rep.passive = true;
    } else if ((m == "xyzw" || m == "wxyz") && has_quaternion(rep.kind)) {
      if (order_set) return bad("repeats the quaternion order"), result;
      rep.scalar_last = m == "xyzw";
      order_set = true;
    } else if ((m == "jpl" || m == "hamilton") && rep.kind == RepKind::quat) {
      rep.jpl = m == "jpl";
    } else if ((m == "col" || m == "row") && has_matrix(rep.kind)) {
      rep.column_major = m == "col";
    } else if ((m == "3x4" || m == "4x4") && rep.kind == RepKind::transform) {
      rep.transform_rows = m == "3x4" ? TransformRows::three : TransformRows::four;
    } else {
      return bad(cat({"does not apply to ", kind_name(rep.kind)})), result;
    }
  }
  // JPL quaternions are conventionally written scalar last (Trawny & Roumeliotis 2005).
  if (rep.jpl && !order_set) rep.scalar_last = true;
  result.rep = rep;
  result.angle_unit_written = unit_set;
  return result;
}

std::string to_string(const Representation& rep) {
  std::string s = kind_name(rep.kind);
  if (rep.kind == RepKind::euler) s += cat({":", rep.euler.name()});
  if (rep.kind == RepKind::quat && rep.jpl) {
    s += ":jpl";
    if (!rep.scalar_last) s += ":wxyz";
  } else if (has_quaternion(rep.kind) && rep.scalar_last) {
    s += ":xyzw";
  }
  if (has_matrix(rep.kind) && rep.column_major) s += ":col";
  if (rep.kind == RepKind::transform && rep.transform_rows == TransformRows::three) s += ":3x4";
  if (rep.has_angles() && rep.degrees) s += ":deg";
  if (rep.passive) s += ":passive";
  return s;
}

int number_count(const Representation& rep) {
  switch (rep.kind) {
    case RepKind::quat:
    case RepKind::axis_angle:
      return 4;
    case RepKind::matrix:
      return 9;
    case RepKind::transform:
      return rep.transform_rows == TransformRows::three ? 12 : 16;
    case RepKind::pose:
      return 7;
    case RepKind::euler:
      return rep.euler.count;
    case RepKind::rotvec:
    case RepKind::mrp:
      return 3;
  }
  return 0;
}

std::vector<std::string> field_names(const Representation& rep) {
  std::vector<std::string> names;
  const auto quat_names = [&] {
    if (rep.scalar_last)
      names.insert(names.end(), {"qx", "qy", "qz", "qw"});
    else
      names.insert(names.end(), {"qw", "qx", "qy", "qz"});
  };
  switch (rep.kind) {
    case RepKind::quat:
      quat_names();
      break;
    case RepKind::matrix:
      for (int r = 1; r <= 3; ++r)
        for (int c = 1; c <= 3; ++c)
          names.push_back(indexed_name('r', rep.column_major ? c : r, rep.column_major ? r : c));
      break;
    case RepKind::transform: {
      const int rows = number_count(rep) / 4;
      for (int i = 0; i < rows * 4; ++i) {
        const int r = rep.column_major ? i % rows : i / 4, c = rep.column_major ? i / rows : i % 4;
        names.push_back(indexed_name('T', r + 1, c + 1));
      }
      break;
    }
    case RepKind::pose:
      names.insert(names.end(), {"tx", "ty", "tz"});
      quat_names();
      break;
    case RepKind::rotvec:
      names.insert(names.end(), {"rx", "ry", "rz"});
      break;
    case RepKind::axis_angle:
      names.insert(names.end(), {"ax", "ay", "az", "angle"});
      break;
    case RepKind::euler: {
      const std::string seq = rep.euler.name();
      for (int i = 0; i < rep.euler.count; ++i)
        names.push_back(std::string{seq[i], static_cast<char>('1' + i)});
      break;
    }
    case RepKind::mrp:
      names.insert(names.end(), {"p1", "p2", "p3"});
      break;
  }
  return names;
}

const std::vector<std::string>& representation_spellings() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> v = {"quat",       "quat:xyzw",      "quat:jpl",  "quat:jpl:wxyz",
                                  "matrix",     "matrix:col",     "transform", "transform:3x4",
                                  "pose",       "pose:xyzw",      "rotvec",    "rotvec:deg",
                                  "axis-angle", "axis-angle:deg", "mrp"};
    for (const auto& seq : all_euler_sequences()) {
      v.push_back(cat({"euler:", seq.name()}));
      v.push_back(cat({"euler:", seq.name(), ":deg"}));
    }
    return v;
  }();
  return all;
}

std::string describe(const DecodeResult& r, const Representation& rep, bool corrected) {
  const auto num = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.7g", x);
    return std::string(buf);
  };
  switch (r.status) {
    case DecodeStatus::ok:
      return "ok";
    case DecodeStatus::quat_normalized:
      return cat(
          {"quaternion norm ", num(r.detail), corrected ? " is not 1 (normalized)" : " is not 1"});
    case DecodeStatus::matrix_projected:
      return cat({"matrix is not orthonormal (max |R^T R - I| = ", num(r.detail),
                  corrected ? "); projected to the nearest rotation" : ")"});
    case DecodeStatus::axis_normalized:
      return cat(
          {"axis length ", num(r.detail), corrected ? " is not 1 (normalized)" : " is not 1"});
    case DecodeStatus::angle_beyond_turn: {
      Representation degrees = rep;
      degrees.degrees = true;
      return cat({"angle ", num(r.detail), " read in radians is more than a turn: degrees? (",
                  to_string(degrees), ")"});
    }
    case DecodeStatus::wrong_count:
      return cat({"expected ", std::to_string(number_count(rep)),
                  number_count(rep) == 1 ? " number for " : " numbers for ", to_string(rep),
                  ", got ", num(r.detail)});
    case DecodeStatus::not_finite:
      return "non-finite value (NaN or infinity)";
    case DecodeStatus::zero_quaternion:
      return "zero quaternion";
    case DecodeStatus::not_rotation:
      return cat(
          {"matrix determinant ", num(r.detail), " is not positive (a reflection or singular)"});
    case DecodeStatus::bad_bottom_row:
      return "bottom row of the transform is not 0 0 0 1";
    case DecodeStatus::zero_axis:
      return "axis-angle has a zero axis and a non-zero angle";
    case DecodeStatus::inverse_overflow:
      return "the inverse of the passive pose overflows the range of a double";
  }
  return "?";
}

DecodeResult decode(const Representation& rep, std::span<const double> values, Pose& out,
                    const Tolerance& tol) {
  const double* const v = values.data();
  const auto at = [v](int i) { return scalar_at(v, i); };
  const size_t size = values.size();
  int expected = number_count(rep);
  if (rep.kind == RepKind::transform && rep.transform_rows == TransformRows::automatic)
    expected = size == 12 ? 12 : 16;
  if (static_cast<int>(size) != expected)
    return {DecodeStatus::wrong_count, static_cast<double>(size)};
  for (double x : values)
    if (!std::isfinite(x)) return {DecodeStatus::not_finite, 0.0};
  const double angle_scale = rep.degrees ? kDeg : 1.0;
  DecodeResult res;
  out.translation.setZero();
  switch (rep.kind) {
    case RepKind::quat:
      res = read_unit_quat(rep, v, out.rotation, tol);
      break;
    case RepKind::pose:
      out.translation = Vec3(at(0), at(1), at(2));
      res = read_unit_quat(rep, v + 3, out.rotation, tol);
      break;
    case RepKind::matrix: {
      Mat3 R = read_matrix3(v, rep.column_major, 3);
      res = check_matrix(R, tol);
      if (!is_error(res.status)) out.rotation = quat_from_matrix(R);
      break;
    }
    case RepKind::transform: {
      const int rows = expected / 4;
      // Row-major: row r starts at 4 r. Column-major: column c starts at rows * c.
      Mat3 R;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          R(r, c) = rep.column_major ? at(c * rows + r) : at(r * 4 + c);
      for (int r = 0; r < 3; ++r)
        out.translation[r] = rep.column_major ? at(3 * rows + r) : at(r * 4 + 3);
      if (rows == 4) {
        const double b[4] = {rep.column_major ? at(3) : at(12), rep.column_major ? at(7) : at(13),
                             rep.column_major ? at(11) : at(14), at(15)};
        const double want[4] = {0, 0, 0, 1};
        for (int i = 0; i < 4; ++i)
          if (std::abs(b[i] - want[i]) > tol.bottom_row) return {DecodeStatus::bad_bottom_row, 0.0};
      }
      res = check_matrix(R, tol);
      if (!is_error(res.status)) out.rotation = quat_from_matrix(R);
      break;
    }
    case RepKind::rotvec: {
      const Vec3 r = Vec3(at(0), at(1), at(2)) * angle_scale;
      if (!std::isfinite(r.stableNorm()))
        return {DecodeStatus::not_finite, 0.0};  // angle overflows
      out.rotation = quat_from_rotvec(r);
      break;
    }
    case RepKind::axis_angle: {
      Vec3 axis(at(0), at(1), at(2));
      const double angle = at(3) * angle_scale;
      const double n = normalize_scaled(axis);
      if (n == 0.0) {
        if (angle != 0.0) return {DecodeStatus::zero_axis, 0.0};
        out.rotation = Quat::Identity();
        break;
      }
      if (std::abs(n - 1.0) > tol.quat_norm) res = {DecodeStatus::axis_normalized, n};
      out.rotation = quat_from_axis_angle(axis, angle);
      break;
    }
    case RepKind::euler: {
      // A sequence of fewer axes: the missing angles are 0 (v has only the ones given).
      const int n = rep.euler.count;
      const Vec3 angles(at(0), n > 1 ? at(1) : 0.0, n > 2 ? at(2) : 0.0);
      out.rotation = quat_from_euler(rep.euler, angles * angle_scale);
      break;
    }
    case RepKind::mrp:
      out.rotation = quat_from_mrp(Vec3(at(0), at(1), at(2)));
      break;
  }
  if (is_error(res.status)) return res;
  if (rep.passive) {
    out = inverse(out);
    if (!out.translation.allFinite()) return {DecodeStatus::inverse_overflow, 0.0};
  }
  return res;
}

bool explained_by_rounding(const DecodeResult& r, const Representation& rep,
                           std::span<const double> v, std::span<const double> half_units) {
  constexpr double kMostDeviation = 1e-3;
  constexpr double kSlack = 4e-16;  // the rounding of the sums below
  if (half_units.size() != v.size()) return false;
  if (r.status == DecodeStatus::quat_normalized) {
    if (!(std::abs(r.detail - 1.0) <= kMostDeviation)) return false;
    const size_t first = rep.kind == RepKind::pose ? 3 : 0;
    if (rep.kind != RepKind::quat && rep.kind != RepKind::pose) return false;
    if (v.size() < first + 4) return false;
    // The box of values within the half units meets the unit sphere: its nearest point to the
    // origin is inside the sphere and its farthest outside.
    double nearest2 = 0.0, farthest2 = 0.0;
    for (size_t i = first; i < first + 4; ++i) {
      const double a = std::abs(v[i]), h = half_units[i];
      nearest2 += std::max(0.0, a - h) * std::max(0.0, a - h);
      farthest2 += (a + h) * (a + h);
    }
    return nearest2 <= 1.0 + kSlack && farthest2 >= 1.0 - kSlack;
  }
  if (r.status == DecodeStatus::matrix_projected) {
    if (!(r.detail <= kMostDeviation)) return false;
    if (rep.kind != RepKind::matrix && rep.kind != RepKind::transform) return false;
    const int stride = rep.kind == RepKind::matrix ? 3 : static_cast<int>(v.size()) / 4;
    if (v.size() < 9) return false;
    // Column c of R: entry (row, c) is value c * stride + row column-major, row * (3 or 4) + c
    // row-major (as decode reads them).
    const int row_step = rep.kind == RepKind::matrix ? 3 : 4;
    double most = 0.0;
    for (int c = 0; c < 3; ++c) {
      double h2 = 0.0;
      for (int row = 0; row < 3; ++row) {
        const size_t k =
            static_cast<size_t>(rep.column_major ? c * stride + row : row * row_step + c);
        if (k >= half_units.size()) return false;
        h2 += half_units[k] * half_units[k];
      }
      most = std::max(most, std::sqrt(h2));
    }
    return r.detail <= 2.0 * most + most * most + kSlack;
  }
  return false;
}

DecodeResult check_turns(const Representation& rep, std::span<const double> v) {
  if (rep.degrees || static_cast<int>(v.size()) != number_count(rep)) return {};
  switch (rep.kind) {
    case RepKind::euler:
      for (int i = 0; i < rep.euler.count; ++i)
        if (std::abs(v[i]) > kTurn) return {DecodeStatus::angle_beyond_turn, v[i]};
      return {};
    case RepKind::rotvec: {
      const double angle = Vec3(v[0], v[1], v[2]).stableNorm();
      if (angle > kTurn) return {DecodeStatus::angle_beyond_turn, angle};
      return {};
    }
    case RepKind::axis_angle:
      if (std::abs(v[3]) > kTurn) return {DecodeStatus::angle_beyond_turn, v[3]};
      return {};
    default:
      return {};
  }
}

namespace {

/// encode's numbers of `pose` as it is (the caller inverts a passive one first).
EncodeResult encode_numbers(const Representation& rep, const Pose& pose, double* out) {
  const double angle_scale = rep.degrees ? 1.0 / kDeg : 1.0;
  EncodeResult res;
  res.count = number_count(rep);
  switch (rep.kind) {
    case RepKind::quat:
      write_quat(rep, pose.rotation, out);
      break;
    case RepKind::pose:
      for (int i = 0; i < 3; ++i)
        out[i] = pose.translation[i];
      write_quat(rep, pose.rotation, out + 3);
      break;
    case RepKind::matrix: {
      const Mat3 R = matrix_from_quat(pose.rotation);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          out[rep.column_major ? c * 3 + r : r * 3 + c] = R(r, c);
      break;
    }
    case RepKind::transform: {
      const int rows = res.count / 4;
      Mat4 T = Mat4::Identity();
      T.topLeftCorner<3, 3>() = matrix_from_quat(pose.rotation);
      T.topRightCorner<3, 1>() = pose.translation;
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < 4; ++c)
          out[rep.column_major ? c * rows + r : r * 4 + c] = T(r, c);
      break;
    }
    case RepKind::rotvec: {
      const Vec3 r = rotvec_from_quat(pose.rotation) * angle_scale;
      for (int i = 0; i < 3; ++i)
        out[i] = r[i];
      break;
    }
    case RepKind::axis_angle: {
      const AxisAngle aa = axis_angle_from_quat(pose.rotation);
      for (int i = 0; i < 3; ++i)
        out[i] = aa.axis[i];
      out[3] = aa.angle * angle_scale;
      break;
    }
    case RepKind::euler: {
      const EulerAngles e = euler_from_quat(rep.euler, pose.rotation);
      for (int i = 0; i < 3; ++i)
        out[i] = e.angles_rad[i] * angle_scale;
      res.gimbal_lock = e.gimbal_lock;
      break;
    }
    case RepKind::mrp: {
      const Vec3 p = mrp_from_quat(pose.rotation);
      for (int i = 0; i < 3; ++i)
        out[i] = p[i];
      break;
    }
  }
  return res;
}

}  // namespace

EncodeResult encode(const Representation& rep, const Pose& pose, double* out) {
  if (!rep.passive) return encode_numbers(rep, pose, out);
  EncodeResult res = encode_numbers(rep, inverse(pose), out);
  if (rep.has_translation())
    for (int i = 0; i < res.count; ++i)
      res.finite = res.finite && std::isfinite(out[i]);
  return res;
}

}  // namespace rotkit
