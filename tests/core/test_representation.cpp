// Properties of the representation layer over every representation and modifier: round trips
// at identity, near identity, random rotations, pi, near pi and gimbal lock; canonical outputs;
// the source text's two world->camera Euler matrices reproduced with :passive; parse errors.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include <catch2/catch.hpp>

#include "core/matrix.hpp"
#include "core/pose.hpp"
#include "core/quaternion.hpp"
#include "core/representation.hpp"
#include "core/rotvec.hpp"
#include "support/constants.hpp"
#include "support/euler_ranges.hpp"
#include "support/random.hpp"

using namespace rotkit;

namespace {

using rotkit::testing::kPi;

Representation rep(const std::string& s) {
  const auto p = parse_representation(s);
  INFO(s << ": " << p.error);
  REQUIRE(p.rep);
  return *p.rep;
}

// The fixtures every property runs over.
std::vector<std::pair<std::string, Quat>> fixtures() {
  std::vector<std::pair<std::string, Quat>> f;
  const Vec3 oblique = Vec3(1, -2, 3).normalized();
  f.emplace_back("identity", Quat::Identity());
  for (double a : {1e-9, 1e-12, 1e-6})
    f.emplace_back("small " + std::to_string(a), quat_from_rotvec(a * oblique));
  f.emplace_back("pi about x", Quat(0, 1, 0, 0));
  f.emplace_back("pi about y", Quat(0, 0, 1, 0));
  f.emplace_back("pi about z", Quat(0, 0, 0, 1));
  f.emplace_back("pi oblique", quat_from_axis_angle(oblique, kPi));
  f.emplace_back("pi - 1e-9 oblique", quat_from_axis_angle(oblique, kPi - 1e-9));
  f.emplace_back("pi/2 about y", quat_from_axis_angle(Vec3::UnitY(), kPi / 2));
  // Gimbal lock for every Tait-Bryan and proper sequence.
  for (const auto& seq : all_euler_sequences()) {
    const double mid = seq.proper() ? 0.0 : kPi / 2;
    f.emplace_back("lock " + seq.name(), quat_from_euler(seq, Vec3(0.3, mid, -0.4)));
    f.emplace_back("lock2 " + seq.name(),
                   quat_from_euler(seq, Vec3(-1.1, seq.proper() ? kPi : -kPi / 2, 0.7)));
    f.emplace_back("near lock " + seq.name(), quat_from_euler(seq, Vec3(0.3, mid + 1e-9, -0.4)));
  }
  rotkit::testing::Random rng(42);
  for (int i = 0; i < 40; ++i)
    f.emplace_back("random " + std::to_string(i), rng.quat());
  return f;
}

std::vector<std::string> all_spellings() {
  std::vector<std::string> s = {"quat",          "quat:xyzw",  "quat:jpl",       "quat:jpl:wxyz",
                                "matrix",        "matrix:col", "transform",      "transform:3x4",
                                "transform:col", "pose",       "pose:xyzw",      "rotvec",
                                "rotvec:deg",    "axis-angle", "axis-angle:deg", "mrp",
                                "quat:passive",  "matrix:inv", "rotvec:passive"};
  for (const auto& seq : all_euler_sequences()) {
    s.push_back("euler:" + seq.name());
    s.push_back("euler:" + seq.name() + ":deg");
    s.push_back("euler:" + seq.name() + ":passive");
  }
  return s;
}

}  // namespace

TEST_CASE("every representation round-trips every fixture below 1e-14 rad", "[representation]") {
  const auto fx = fixtures();
  double worst = 0;
  for (const auto& name : all_spellings()) {
    const Representation r = rep(name);
    for (const auto& [label, q] : fx) {
      Pose p;
      p.rotation = q;
      p.translation = Vec3(1.5, -2, 0.25);
      double buf[16];
      const EncodeResult e = encode(r, p, buf);
      Pose back;
      const DecodeResult d = decode(r, std::span<const double>(buf, e.count), back);
      INFO(name << " / " << label);
      REQUIRE(d.status == DecodeStatus::ok);
      const double err = angle_between(q, back.rotation);
      worst = std::max(worst, err);
      CHECK(err < 1e-14);
      if (r.has_translation()) CHECK((back.translation - p.translation).norm() < 1e-14);
    }
  }
  CHECK(worst < 1e-14);
}

TEST_CASE("JPL outputs with w = 0 are canonical in their own components", "[representation]") {
  // Hamilton (0, 1, 0, 0) is JPL (0, -1, 0, 0): written with x > 0, as scipy's canonical rule.
  for (const Quat& h : {Quat(0, 1, 0, 0), Quat(0, -1, 0, 0), Quat(0, 0, -1, 0), Quat(0, 0, 0, 1),
                        Quat(0, 0.6, -0.8, 0), Quat(0, 0, 0.6, -0.8)}) {
    Pose p;
    p.rotation = h;
    double b[16];
    encode(rep("quat:jpl"), p, b);
    const Quat jpl(b[3], b[0], b[1], b[2]);
    // The same rotation (the conjugate of h, up to sign) with its first non-zero vector part > 0.
    CHECK(std::abs(std::abs(jpl.coeffs().dot(h.conjugate().coeffs())) - 1.0) < 1e-15);
    const double first = b[0] != 0 ? b[0] : (b[1] != 0 ? b[1] : b[2]);
    CHECK(b[3] == 0);
    CHECK(first > 0);
    encode(rep("quat:jpl:wxyz"), p, b);
    CHECK(Quat(b[0], b[1], b[2], b[3]).coeffs() == jpl.coeffs());
  }
}

TEST_CASE("outputs are canonical", "[representation]") {
  for (const auto& [label, q] : fixtures()) {
    INFO(label);
    Pose p;
    p.rotation = Quat(-q.w(), -q.x(), -q.y(), -q.z());  // the sign must not matter
    double b[16];
    // Every quaternion output, as written: w >= 0, at w = 0 the first non-zero of x, y, z > 0.
    const auto canonical_as_written = [](double w, double x, double y, double z) {
      if (w != 0) return w > 0;
      const double first = x != 0 ? x : (y != 0 ? y : z);
      return first > 0;
    };
    encode(rep("quat"), p, b);
    CHECK(canonical_as_written(b[0], b[1], b[2], b[3]));
    encode(rep("quat:xyzw"), p, b);
    CHECK(canonical_as_written(b[3], b[0], b[1], b[2]));
    encode(rep("quat:jpl"), p, b);
    CHECK(canonical_as_written(b[3], b[0], b[1], b[2]));
    encode(rep("quat:jpl:wxyz"), p, b);
    CHECK(canonical_as_written(b[0], b[1], b[2], b[3]));
    encode(rep("pose"), p, b);
    CHECK(canonical_as_written(b[3], b[4], b[5], b[6]));
    encode(rep("pose:xyzw"), p, b);
    CHECK(canonical_as_written(b[6], b[3], b[4], b[5]));
    encode(rep("rotvec"), p, b);
    CHECK(Vec3(b[0], b[1], b[2]).norm() <= kPi * (1 + 4e-16));
    encode(rep("axis-angle"), p, b);
    CHECK(b[3] >= 0);
    CHECK(b[3] <= kPi * (1 + 4e-16));
    CHECK(Vec3(b[0], b[1], b[2]).norm() == Approx(1.0).epsilon(1e-15));
    encode(rep("mrp"), p, b);
    CHECK(Vec3(b[0], b[1], b[2]).norm() <= 1 + 1e-15);
    for (const auto& seq : all_euler_sequences()) {
      Representation e = rep("euler:" + seq.name());
      encode(e, p, b);
      CHECK(rotkit::testing::euler_range_error(seq, b[0], b[1], b[2]).empty());
    }
  }
}

TEST_CASE("gimbal lock sets the third angle to 0 and is flagged", "[representation]") {
  for (const auto& seq : all_euler_sequences()) {
    INFO(seq.name());
    const double mid = seq.proper() ? 0.0 : kPi / 2;
    const Quat q = quat_from_euler(seq, Vec3(0.3, mid, -0.4));
    const EulerAngles e = euler_from_quat(seq, q);
    CHECK(e.gimbal_lock);
    CHECK(e.angles_rad[2] == 0.0);
    CHECK(angle_between(quat_from_euler(seq, e.angles_rad), q) < 1e-14);
    // 1e-9 rad away from the lock is not a lock, and is exact.
    const Quat near = quat_from_euler(seq, Vec3(0.3, mid + 1e-9, -0.4));
    const EulerAngles en = euler_from_quat(seq, near);
    CHECK_FALSE(en.gimbal_lock);
    CHECK(angle_between(quat_from_euler(seq, en.angles_rad), near) < 1e-14);
  }
}

TEST_CASE("the source text's world->camera Euler matrices are euler:...:passive",
          "[representation]") {
  // The tutorial's matrices are passive (world->camera) matrices of intrinsic sequences, the
  // transposes of the active ones; written out entry by entry here as printed there.
  const double a = 0.3, b = -1.1, c = 2.4;
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b),
               cc = std::cos(c), sc = std::sin(c);
  Mat3 xyz;  // R(a, b, c) for the sequence X, Y, Z
  xyz << cb * cc, ca * sc + sa * sb * cc, sa * sc - ca * sb * cc,  //
      -cb * sc, ca * cc - sa * sb * sc, sa * cc + ca * sb * sc,    //
      sb, -sa * cb, ca * cb;
  Mat3 zxz;  // R(a, b, c) for the sequence Z, X, Z (the text's "zxx" is a typo for zxz)
  zxz << ca * cc - sa * cb * sc, sa * cc + ca * cb * sc, sb * sc,  //
      -ca * sc - sa * cb * cc, -sa * sc + ca * cb * cc, sb * cc,   //
      sa * sb, -ca * sb, cb;
  for (const auto& [name, want] :
       {std::pair{"euler:XYZ:passive", xyz}, {"euler:ZXZ:passive", zxz}}) {
    INFO(name);
    Pose p;
    const double v[3] = {a, b, c};
    REQUIRE(decode(rep(name), v, p).status == DecodeStatus::ok);
    double m[9];
    encode(rep("matrix"), p, m);
    for (int i = 0; i < 9; ++i)
      CHECK(m[i] == Approx(want(i / 3, i % 3)).margin(1e-15));
    // And the active reading is the transpose.
    Pose active;
    REQUIRE(decode(rep(std::string(name).substr(0, 9)), v, active).status == DecodeStatus::ok);
    CHECK((matrix_from_quat(active.rotation) - want.transpose()).cwiseAbs().maxCoeff() < 1e-15);
  }
}

TEST_CASE("the quaternion of a matrix is not its conjugate (source text trap)",
          "[representation]") {
  // 90 degrees about z: R maps x to y. Its quaternion is (cos 45, 0, 0, +sin 45).
  Mat3 R;
  R << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const Quat q = quat_from_matrix(R);
  CHECK(q.w() == Approx(std::sqrt(0.5)));
  CHECK(q.z() == Approx(std::sqrt(0.5)));
  CHECK((matrix_from_quat(q) - R).cwiseAbs().maxCoeff() < 1e-15);
  // 180 degrees, where the text's formula divides by q0 = 0.
  Mat3 Rpi;
  Rpi << -1, 0, 0, 0, 1, 0, 0, 0, -1;
  const Quat qpi = quat_from_matrix(Rpi);
  CHECK(std::abs(qpi.y()) == Approx(1.0));
  CHECK((matrix_from_quat(qpi) - Rpi).cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("the inverse is the conjugate: q^-1 q = 1 (not q*/|q|)", "[representation]") {
  Pose p;
  const double v[4] = {2, 0, 0, 2};  // |q| = 2*sqrt(2): normalized with a warning
  const DecodeResult d = decode(rep("quat"), v, p);
  CHECK(d.status == DecodeStatus::quat_normalized);
  CHECK(d.detail == Approx(std::sqrt(8.0)));
  const Pose inv = inverse(p);
  CHECK(angle_between(inv.rotation * p.rotation, Quat::Identity()) < 1e-15);
}

TEST_CASE("describe: a warning with or without the correction decode made", "[representation]") {
  Pose p;
  const double q[4] = {2, 0, 0, 0};
  const DecodeResult dq = decode(rep("quat"), q, p);
  CHECK(describe(dq, rep("quat")) == "quaternion norm 2 is not 1 (normalized)");
  CHECK(describe(dq, rep("quat"), false) == "quaternion norm 2 is not 1");
  const double m[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1.01};
  const DecodeResult dm = decode(rep("matrix"), m, p);
  REQUIRE(dm.status == DecodeStatus::matrix_projected);
  CHECK(describe(dm, rep("matrix")) ==
        "matrix is not orthonormal (max |R^T R - I| = 0.0201); projected to the nearest rotation");
  CHECK(describe(dm, rep("matrix"), false) ==
        "matrix is not orthonormal (max |R^T R - I| = 0.0201)");
  const double a[4] = {0, 0, 2, 0.5};
  const DecodeResult da = decode(rep("axis-angle"), a, p);
  REQUIRE(da.status == DecodeStatus::axis_normalized);
  CHECK(describe(da, rep("axis-angle"), false) == "axis length 2 is not 1");
  // An error reads the same either way: nothing was corrected.
  const double z[4] = {0, 0, 0, 0};
  const DecodeResult dz = decode(rep("quat"), z, p);
  CHECK(describe(dz, rep("quat"), false) == describe(dz, rep("quat")));
}

TEST_CASE("check_turns: an angle read in radians beyond a turn warns, degrees?",
          "[representation]") {
  const double turn = 2 * kPi;
  struct Case {
    const char* rep;
    std::vector<double> v;
    DecodeStatus status;
    double detail;
  };
  const double just_over = std::nextafter(turn, 4.0 * kPi);
  for (const Case& c : {
           Case{"euler:ZYX", {90, 0, 0}, DecodeStatus::angle_beyond_turn, 90},
           Case{"euler:ZYX", {0, 0.5, -7}, DecodeStatus::angle_beyond_turn, -7},
           Case{"euler:zxz", {1, just_over, 0}, DecodeStatus::angle_beyond_turn, just_over},
           Case{"euler:ZYX", {turn, -turn, 3}, DecodeStatus::ok, 0},  // a turn exactly
           Case{"euler:ZYX:deg", {720, 90, 0}, DecodeStatus::ok, 0},  // degrees: no check
           Case{"rotvec", {0, 6, 3}, DecodeStatus::angle_beyond_turn, std::hypot(6.0, 3.0)},
           Case{"rotvec", {6, 0, 0}, DecodeStatus::ok, 0},
           Case{"rotvec:deg", {0, 0, 400}, DecodeStatus::ok, 0},
           Case{"axis-angle", {0, 0, 1, -7}, DecodeStatus::angle_beyond_turn, -7},
           Case{"axis-angle:deg", {0, 1, 0, 540}, DecodeStatus::ok, 0},
           Case{"quat", {90, 0, 0, 0}, DecodeStatus::ok, 0},  // no angles
           Case{"euler:ZYX", {90, 0}, DecodeStatus::ok, 0},   // the count: decode's error
           Case{"euler:z", {7}, DecodeStatus::angle_beyond_turn, 7},
           Case{"euler:ZY", {1, -7}, DecodeStatus::angle_beyond_turn, -7},
           Case{"euler:ZY:deg", {400, 0}, DecodeStatus::ok, 0},
       }) {
    INFO(c.rep << " " << c.v[0]);
    const DecodeResult d = check_turns(rep(c.rep), c.v);
    CHECK(d.status == c.status);
    if (c.status != DecodeStatus::ok) CHECK(d.detail == Approx(c.detail).epsilon(1e-15));
  }
  // decode itself does not make the check: the rotation of 90 rad, as read.
  Pose p;
  const double v[3] = {90, 0, 0};
  CHECK(decode(rep("euler:ZYX"), v, p).status == DecodeStatus::ok);
  const DecodeResult d = check_turns(rep("euler:ZYX"), v);
  CHECK(describe(d, rep("euler:ZYX")) ==
        "angle 90 read in radians is more than a turn: degrees? (euler:ZYX:deg)");
  CHECK(!is_error(d.status));
}

TEST_CASE("input validation", "[representation]") {
  Pose p;
  const double zero[4] = {0, 0, 0, 0};
  CHECK(decode(rep("quat"), zero, p).status == DecodeStatus::zero_quaternion);
  const double nan[4] = {NAN, 0, 0, 1};
  CHECK(decode(rep("quat"), nan, p).status == DecodeStatus::not_finite);
  const double slightly[4] = {1 + 1e-7, 0, 0, 0};
  CHECK(decode(rep("quat"), slightly, p).status == DecodeStatus::ok);
  const double reflection[9] = {1, 0, 0, 0, 1, 0, 0, 0, -1};
  CHECK(decode(rep("matrix"), reflection, p).status == DecodeStatus::not_rotation);
  const double skewed[9] = {1, 0.01, 0, 0, 1, 0, 0, 0, 1};
  CHECK(decode(rep("matrix"), skewed, p).status == DecodeStatus::matrix_projected);
  CHECK(orthonormality_error(matrix_from_quat(p.rotation)) < 1e-15);
  const double bottom[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1};
  CHECK(decode(rep("transform"), bottom, p).status == DecodeStatus::bad_bottom_row);
  const double zero_axis[4] = {0, 0, 0, 1};
  CHECK(decode(rep("axis-angle"), zero_axis, p).status == DecodeStatus::zero_axis);
  const double three[3] = {1, 2, 3};
  CHECK(decode(rep("quat"), three, p).status == DecodeStatus::wrong_count);
  const double t12[12] = {1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7};
  REQUIRE(decode(rep("transform"), t12, p).status == DecodeStatus::ok);
  CHECK(p.translation == Vec3(5, 6, 7));
}

TEST_CASE("representation names: spellings, errors and suggestions", "[representation]") {
  CHECK(to_string(rep("euler:ZYX:deg")) == "euler:ZYX:deg");
  CHECK(to_string(rep("euler:rzyx")) == "euler:ZYX");
  CHECK(to_string(rep("euler:sxyz")) == "euler:xyz");
  CHECK(to_string(rep("quat:jpl")) == "quat:jpl");
  CHECK(rep("quat:jpl").scalar_last);
  CHECK_FALSE(rep("quat:jpl:wxyz").scalar_last);
  CHECK(rep("matrix:inv").passive);
  CHECK(number_count(rep("transform:3x4")) == 12);
  const auto bad = parse_representation("qaut:xyzw");
  CHECK_FALSE(bad.rep);
  CHECK(bad.error.find("did you mean quat:xyzw?") != std::string::npos);
  CHECK(parse_representation("euler").error.find("axis sequence") != std::string::npos);
  CHECK_FALSE(parse_representation("euler:ZZY").rep);
  CHECK_FALSE(parse_representation("euler:ZyX").rep);
  CHECK(parse_representation("matrix:xyzw").error.find("does not apply to matrix") !=
        std::string::npos);
  CHECK(field_names(rep("euler:ZYX")) == std::vector<std::string>{"Z1", "Y2", "X3"});
  CHECK(field_names(rep("pose:xyzw")) ==
        std::vector<std::string>{"tx", "ty", "tz", "qx", "qy", "qz", "qw"});
}

TEST_CASE("encode reports a passive translation that overflows", "[representation]") {
  // -R^T t for t = (1.5e308, 1.5e308, 0) under a 135 degree yaw: |y| = 2.1e308 > DBL_MAX.
  Pose p;
  p.rotation = Quat(0.3826834323650898, 0, 0, 0.9238795325112867);
  p.translation = Vec3(1.5e308, 1.5e308, 0);
  double out[16];
  CHECK(encode(rep("pose"), p, out).finite);  // active: t itself
  for (const char* name : {"pose:passive", "transform:passive", "pose:xyzw:inv"}) {
    INFO(name);
    CHECK_FALSE(encode(rep(name), p, out).finite);
  }
  // And read: a passive pose whose inverse overflows is an error, not an infinite translation.
  const double passive[7] = {1.5e308, 1.5e308, 0, 0.3826834323650898, 0, 0, 0.9238795325112867};
  Pose back;
  CHECK(decode(rep("pose:passive"), passive, back).status == DecodeStatus::inverse_overflow);
  CHECK(decode(rep("pose"), passive, back).status == DecodeStatus::ok);
  p.translation = Vec3(1e307, -1e307, 5);  // large but representable: finite
  CHECK(encode(rep("transform:passive"), p, out).finite);
  CHECK(encode(rep("quat:passive"), p, out).finite);  // no translation written
}

TEST_CASE("decode gives a finite pose or an error for any finite values", "[representation]") {
  // run_rows trusts it: a row without a step is written as decoded, with no finiteness check.
  const double extremes[] = {0.0, -0.0, 1e-308, 5e-324, 1.0, -1.0, 1e154, 1e200, -1e300, 1.7e308};
  Pose yaw135;  // -R^T t overflows for t = (1.7e308, 1.7e308, z)
  yaw135.rotation = Quat(0.3826834323650898, 0, 0, 0.9238795325112867);
  Pose tilted;
  tilted.rotation = Quat(0.5, 0.1, -0.7, 0.5).normalized();
  int checked = 0;
  for (const char* name :
       {"quat", "quat:xyzw", "quat:jpl", "quat:passive", "pose", "pose:passive", "matrix",
        "matrix:passive", "transform", "transform:3x4", "transform:passive", "rotvec", "rotvec:deg",
        "axis-angle", "axis-angle:deg", "euler:ZYX", "euler:zxz:deg", "mrp"}) {
    INFO(name);
    const Representation r = rep(name);
    const int n = r.kind == RepKind::transform && r.transform_rows == TransformRows::automatic
                      ? 16
                      : number_count(r);
    // The translation's positions: where a translated identity's numbers differ.
    std::vector<double> plain(n), moved(n);
    Pose shifted;
    shifted.translation = Vec3(1, 2, 3);
    REQUIRE(encode(r, Pose{}, plain.data()).finite);
    REQUIRE(encode(r, shifted, moved.data()).finite);
    for (const Pose& base : {Pose{}, yaw135, tilted}) {
      std::vector<double> numbers(n);
      REQUIRE(encode(r, base, numbers.data()).finite);
      for (int pos = 0; pos < n; ++pos)
        for (double x : extremes)
          for (bool whole_translation : {false, true}) {
            std::vector<double> v = numbers;
            v[pos] = x;
            if (whole_translation)
              for (int t = 0; t < n; ++t)
                if (moved[t] != plain[t]) v[t] = x;
            Pose out;
            const DecodeResult d = decode(r, v, out);
            if (is_error(d.status)) continue;
            INFO("position " << pos << " value " << x << " translation " << whole_translation);
            CHECK(all_finite(out));
            ++checked;
          }
    }
  }
  CHECK(checked > 2000);  // most of them decode
}

TEST_CASE("roll-pitch-yaw and yaw-pitch-roll point at euler:xyz and euler:ZYX",
          "[representation]") {
  const auto error = [](const std::string& s) {
    const auto p = parse_representation(s);
    CHECK_FALSE(p.rep);
    return p.error;
  };
  for (const char* s : {"rpy", "RPY", "roll-pitch-yaw", "roll_pitch_yaw"})
    CHECK(error(s).find("(did you mean euler:xyz? ROS roll-pitch-yaw") != std::string::npos);
  CHECK(error("rpy:deg").find("did you mean euler:xyz:deg?") != std::string::npos);
  CHECK(error("rpy:deg").find("euler:ZYX:deg with the angles in the order yaw, pitch, roll") !=
        std::string::npos);
  for (const char* s : {"ypr", "YPR", "yaw-pitch-roll"})
    CHECK(error(s).find("(did you mean euler:ZYX? yaw, pitch, roll") != std::string::npos);
  CHECK(error("euler").find("euler:xyz (extrinsic, static axes: ROS roll-pitch-yaw") !=
        std::string::npos);
  for (const char* s : {"xyzw", "quaternion_xyzw", "QUAT:xyzw", "Quaternion_XYZW"})
    CHECK(error(s).find("(did you mean quat:xyzw?)") != std::string::npos);
  CHECK(error("Quaternion").find("(did you mean quat?)") != std::string::npos);
  CHECK(error("wxyz").find("(did you mean quat?)") != std::string::npos);
  CHECK(rep("quaternion:xyzw").scalar_last);  // an accepted spelling

  // What the messages say: ROS's R = Rz(yaw) Ry(pitch) Rx(roll) (tf2 Matrix3x3::setRPY, fixed
  // axes) is euler:xyz of (roll, pitch, yaw) and euler:ZYX of (yaw, pitch, roll); scipy agrees
  // (from_euler('xyz', [r, p, y]) == from_euler('ZYX', [y, p, r]), tests/reference).
  const double roll = 0.1, pitch = -0.7, yaw = 2.9;
  const Quat ros = quat_from_axis_angle(Vec3::UnitZ(), yaw) *
                   quat_from_axis_angle(Vec3::UnitY(), pitch) *
                   quat_from_axis_angle(Vec3::UnitX(), roll);
  Pose xyz, zyx;
  const double a[3] = {roll, pitch, yaw}, b[3] = {yaw, pitch, roll};
  REQUIRE(decode(rep("euler:xyz"), std::span<const double>(a, 3), xyz).status == DecodeStatus::ok);
  REQUIRE(decode(rep("euler:ZYX"), std::span<const double>(b, 3), zyx).status == DecodeStatus::ok);
  CHECK(angle_between(xyz.rotation, ros) < 1e-15);
  CHECK(angle_between(zyx.rotation, ros) < 1e-15);
}

TEST_CASE("Euler sequences of one or two axes: read only, scipy's from_euler('z')",
          "[representation]") {
  for (const char* text : {"x", "Y", "z", "xy", "ZX", "yz", "YX"}) {
    INFO(text);
    const auto seq = parse_euler_sequence(text);
    REQUIRE(seq);
    CHECK(seq->count == static_cast<int>(std::string_view(text).size()));
    CHECK(seq->name() == text);
    CHECK(seq->intrinsic == (std::isupper(static_cast<unsigned char>(text[0])) != 0));
    // Completed to a valid three-axis sequence that starts with the named axes.
    CHECK(seq->axes[0] != seq->axes[1]);
    CHECK(seq->axes[1] != seq->axes[2]);
  }
  for (const char* bad : {"", "zz", "Zy", "xyzx", "w", "s", "sz", "XX"}) {
    INFO(bad);
    CHECK_FALSE(parse_euler_sequence(bad));
  }
  CHECK(parse_euler_sequence("ZYX")->count == 3);
  CHECK(parse_euler_sequence("rzyx")->count == 3);
  // Only three-axis sequences are listed (completions, show, the header checks).
  for (const auto& seq : all_euler_sequences())
    CHECK(seq.count == 3);

  const Representation yaw = rep("euler:z:deg");
  CHECK(number_count(yaw) == 1);
  CHECK(field_names(yaw) == std::vector<std::string>{"z1"});
  CHECK(field_names(rep("euler:ZY")) == std::vector<std::string>{"Z1", "Y2"});
  CHECK(to_string(yaw) == "euler:z:deg");
  CHECK_FALSE(yaw.can_encode());
  CHECK(rep("euler:ZYX").can_encode());
  CHECK(rep("quat").can_encode());
  // 90 degrees about z, as from_euler("z", 90, degrees=True): the elementary quaternion.
  Pose p;
  const double ninety[1] = {90};
  REQUIRE(decode(yaw, ninety, p).status == DecodeStatus::ok);
  CHECK(p.rotation.coeffs() == Quat(std::cos(kPi / 4), 0, 0, std::sin(kPi / 4)).coeffs());
  // Two axes: intrinsic ZY (a, b) is Rz(a) Ry(b); extrinsic zy (a, b) is Ry(b) Rz(a).
  const double ab[2] = {0.5, -0.25};
  const Quat rz = quat_from_axis_angle(Vec3::UnitZ(), 0.5);
  const Quat ry = quat_from_axis_angle(Vec3::UnitY(), -0.25);
  REQUIRE(decode(rep("euler:ZY"), ab, p).status == DecodeStatus::ok);
  CHECK(angle_between(p.rotation, rz * ry) < 1e-15);
  REQUIRE(decode(rep("euler:zy"), ab, p).status == DecodeStatus::ok);
  CHECK(angle_between(p.rotation, ry * rz) < 1e-15);
  const double three[3] = {1, 2, 3};
  const DecodeResult wrong = decode(yaw, three, p);
  CHECK(wrong.status == DecodeStatus::wrong_count);
  CHECK(describe(wrong, yaw) == "expected 1 number for euler:z:deg, got 3");
  const auto parsed = parse_representation("euler:zz");
  CHECK_FALSE(parsed.rep);
  CHECK_THAT(parsed.error, Catch::Contains("one to three of x, y, z"));
}

TEST_CASE("quat_from_euler is Eigen's product of the three elementary quaternions, to the bit",
          "[representation]") {
  // quat_from_euler multiplies scalars in registers; its sums are ordered as Eigen's quaternion
  // product orders them, so its results (and every Euler input's output) are that product's.
  const auto elementary = [](int axis, double angle) {
    Quat q(std::cos(0.5 * angle), 0, 0, 0);
    q.vec()[axis] = std::sin(0.5 * angle);
    return q;
  };
  rotkit::testing::Random rng(24);
  std::vector<Vec3> angles = {Vec3(0, 0, 0), Vec3(-0.0, 0.0, -0.0), Vec3(kPi, -kPi, kPi / 2),
                              Vec3(1e-9, -1e-9, 0), Vec3(0.3, kPi / 2, -0.4)};
  for (int i = 0; i < 200; ++i)
    angles.push_back(rng.in_cube(7.0));
  for (const EulerSequence& seq : all_euler_sequences()) {
    for (const Vec3& a : angles) {
      INFO(seq.name() << " " << a.transpose());
      const Quat q1 = elementary(seq.axes[0], a[0]), q2 = elementary(seq.axes[1], a[1]),
                 q3 = elementary(seq.axes[2], a[2]);
      const Quat want = seq.intrinsic ? q1 * q2 * q3 : q3 * q2 * q1;
      const Quat got = quat_from_euler(seq, a);
      for (int k = 0; k < 4; ++k) {
        // Bits, not values: the sign of a zero is printed ("-0"). Where Eigen has no SIMD
        // quaternion product (its generic one sums in another order), only the zeros' signs
        // can differ: each sum has at most two terms that are not zero.
#if defined(EIGEN_VECTORIZE_SSE) || EIGEN_ARCH_ARM64
        CHECK(std::signbit(got.coeffs()[k]) == std::signbit(want.coeffs()[k]));
#endif
        CHECK(got.coeffs()[k] == want.coeffs()[k]);
      }
    }
  }
}

TEST_CASE("nearest_spelling: the nearest candidate within max(floor, |text|/3) edits",
          "[representation]") {
  const std::vector<std::string> names = {"convert", "compose", "inverse"};
  CHECK(rotkit::nearest_spelling("convet", names, 2) == "convert");  // one edit
  CHECK(rotkit::nearest_spelling("cmpose", names, 2) == "compose");  // one edit
  CHECK(rotkit::nearest_spelling("xyz", names, 2).empty());          // far from all
  CHECK(rotkit::nearest_spelling("cnvrt", names, 2) == "convert");   // two edits: the floor
  CHECK(rotkit::nearest_spelling("cnvrt", names, 1).empty());        // floor 1: too far
  CHECK(rotkit::nearest_spelling("", names, 2).empty());
  CHECK(rotkit::nearest_spelling("quatt", rotkit::representation_spellings(), 3) == "quat");
}

TEST_CASE("explained_by_rounding: a normalization or projection the digits written explain",
          "[representation][rounding]") {
  const auto check = [](const std::string& r, const std::vector<double>& v,
                        const std::vector<double>& half_units) {
    Pose p;
    const DecodeResult d = decode(rep(r), v, p);
    return std::pair(d.status, explained_by_rounding(d, rep(r), v, half_units));
  };
  const double h4 = 5e-5;  // 4 decimals
  // TUM RGB-D freiburg1_xyz's ground truth, line 4: norm 0.9999889.
  const std::vector<double> tum = {0.6132, 0.5962, -0.3311, -0.3986};
  CHECK(check("quat:xyzw", tum, {h4, h4, h4, h4}) ==
        std::pair(DecodeStatus::quat_normalized, true));
  // The same numbers as exact values (integers' half unit 0), or with 6 decimals: not explained.
  CHECK(!check("quat:xyzw", tum, {0, 0, 0, 0}).second);
  CHECK(!check("quat:xyzw", tum, {5e-7, 5e-7, 5e-7, 5e-7}).second);
  // Norm 1.00015 at 4 decimals: within 1e-3, but no unit quaternion rounds to these digits.
  CHECK(!check("quat", {0.5, 0.5, 0.5, 0.5003}, {h4, h4, h4, h4}).second);
  // 0.7071,0,0,0.7071 (the zeros exact).
  CHECK(check("quat", {0.7071, 0, 0, 0.7071}, {h4, 0, 0, h4}).second);
  // Two decimals: norm 1.0041 is beyond the 1e-3 that rounding is trusted with.
  CHECK(!check("quat", {0.71, 0, 0, 0.71}, {5e-3, 0, 0, 5e-3}).second);
  CHECK(!check("quat", {1, 1, 0, 0}, {0, 0, 0, 0}).second);
  // A pose's quaternion is its last four values; its translation's digits do not count.
  CHECK(check("pose", {1.5, 2.5, 3.5, 0.7071, 0, 0, 0.7071}, {0.05, 0.05, 0.05, h4, 0, 0, h4})
            .second);
  CHECK(!check("pose", {1.5, 2.5, 3.5, 0.5, 0.5, 0.5, 0.5003}, {0.05, 0.05, 0.05, h4, h4, h4, h4})
             .second);

  // 45 degrees about z at 4 decimals: max |R^T R - I| 1.9e-5, the rounding's bound 2 H + H^2.
  const std::vector<double> m = {0.7071, -0.7071, 0, 0.7071, 0.7071, 0, 0, 0, 1};
  const std::vector<double> hm = {h4, h4, 0, h4, h4, 0, 0, 0, 0};
  CHECK(check("matrix", m, hm) == std::pair(DecodeStatus::matrix_projected, true));
  CHECK(check("matrix:col", m, hm).second);
  CHECK(!check("matrix", m, std::vector<double>(9, 0.0)).second);
  // The same rotation in a transform: the rotation's entries are read where decode reads them,
  // row-major 3x4 (the translation, given 1 decimal, does not count) and column-major.
  const std::vector<double> t = {0.7071, -0.7071, 0, 0.5, 0.7071, 0.7071, 0, 1.5, 0, 0, 1, 2.5};
  std::vector<double> ht = {h4, h4, 0, 0.05, h4, h4, 0, 0.05, 0, 0, 0, 0.05};
  CHECK(check("transform:3x4", t, ht).second);
  std::vector<double> ht_exact = {0, 0, 0, 0.05, 0, 0, 0, 0.05, 0, 0, 0, 0.05};
  CHECK(check("transform:3x4", t, ht_exact) == std::pair(DecodeStatus::matrix_projected, false));
  const std::vector<double> tc = {0.7071, 0.7071, 0, -0.7071, 0.7071, 0, 0, 0, 1, 0.5, 1.5, 2.5};
  CHECK(check("transform:3x4:col", tc, {h4, h4, 0, h4, h4, 0, 0, 0, 0, 0.05, 0.05, 0.05}).second);
  CHECK(!check("transform:3x4:col", tc, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0.05, 0.05, 0.05}).second);
  // A matrix far from a rotation (error 0.1 at 1 decimal) is not rounding.
  CHECK(!check("matrix", {1, 0.1, 0, 0, 1, 0, 0, 0, 1}, std::vector<double>(9, 0.05)).second);
  // Other statuses: never.
  CHECK(!check("quat", {0, 0, 0, 0}, {h4, h4, h4, h4}).second);
  CHECK(!check("quat", {1, 0, 0, 0}, {h4, h4, h4, h4}).second);
}
