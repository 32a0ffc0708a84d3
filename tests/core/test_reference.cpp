// rotkit's core against reference vectors from independent implementations (scipy 1.10.1,
// transforms3d 0.4): tests/reference/*.json, made by tests/reference/gen_reference.py (see the
// README there). Quaternions in the JSON are Hamilton [w, x, y, z], matrices row-major.
//
// Tolerances are a few ulp above the largest error measured (set ROTKIT_REFERENCE_VERBOSE=1 to
// print the maxima); the values found are noted next to each constant.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/euler.hpp"
#include "core/matrix.hpp"
#include "core/mrp.hpp"
#include "core/quaternion.hpp"
#include "core/representation.hpp"
#include "core/rotvec.hpp"
#include "core/types.hpp"
#include "support/constants.hpp"
#include "support/euler_ranges.hpp"
#include "support/reference.hpp"

using json = nlohmann::json;
using namespace rotkit;
using rotkit::testing::euler_range_error;
using rotkit::testing::quat_wxyz;
using rotkit::testing::reference;

namespace {

using std::numbers::pi;

// --- tolerances (measured maxima against scipy 1.10.1 / transforms3d 0.4 in comments) --------
// |matrix_from_quat(q) - scipy as_matrix|: same formula, different operation order. Measured
// 2.2e-16 (rotations.json), 4.6e-16 (from_euler.json), 5.6e-16 (transforms3d.json).
constexpr double kMatrixTol = 1e-15;
// Rotation angle between rotkit's quaternion and the reference one (quat_from_matrix,
// quat_from_euler, quat_from_rotvec, quat_from_mrp, decode). Measured 6.9e-16 (quat_from_rotvec),
// 5.3e-16 (quat_from_mrp), 4.5e-16 (transforms3d), 4.0e-16 (quat_from_matrix).
constexpr double kQuatAngleTol = 2e-15;
// Components of canonical quaternions (when |w| is not near 0, so the sign is not in doubt).
// Measured 2.2e-16.
constexpr double kQuatComponentTol = 1e-15;
// rotvec_from_quat vs scipy as_rotvec, absolute (|r| up to pi). Measured 4.4e-16.
constexpr double kRotvecTol = 1e-15;
// mrp_from_quat vs scipy as_mrp, absolute (|p| <= 1). Measured 0 (the same formula).
constexpr double kMrpTol = 1e-15;
// euler_from_quat vs scipy as_euler, per angle (mod 2 pi). scipy 1.10 is matrix/acos based; it
// is only compared more than 1e-3 rad away from the singular middle angle, where its own error
// is below ~1e-13. Measured 4.7e-15 (random 19, ZXY; scipy's angles there give the rotation only
// to 4.8e-15 themselves, rotkit's to 1e-15).
constexpr double kEulerAngleTol = 1e-13;
// Round trip: angle_between(quat_from_euler(seq, euler_from_quat(seq, q)), q). Euler output is
// exact to rounding away from gimbal lock; at lock euler.hpp promises < 1e-14. Measured 1.2e-15,
// 8.1e-16 at gimbal lock.
constexpr double kEulerRoundTripTol = 1e-14;

bool verbose() {
  static const bool v = [] {
    const char* e = std::getenv("ROTKIT_REFERENCE_VERBOSE");
    return e && *e && *e != '0';
  }();
  return v;
}

// Largest error seen per quantity, printed at exit when verbose.
struct MaxErrors {
  std::map<std::string, std::pair<double, std::string>> m;
  void note(const std::string& what, double err, const std::string& where) {
    auto& e = m[what];
    if (err > e.first || e.second.empty()) e = {err, where};
  }
  ~MaxErrors() {
    if (!verbose()) return;
    for (const auto& [k, v] : m)
      std::printf("reference max %-40s %.3g  (%s)\n", k.c_str(), v.first, v.second.c_str());
  }
};
MaxErrors& max_errors() {
  static MaxErrors m;
  return m;
}

Vec3 vec_of(const json& a) {
  return Vec3(a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>());
}
Mat3 mat_of(const json& a) {
  Mat3 R;
  for (int i = 0; i < 9; ++i)
    R(i / 3, i % 3) = a.at(i).get<double>();
  return R;
}
Mat4 mat4_of(const json& a) {
  Mat4 T;
  for (int i = 0; i < 16; ++i)
    T(i / 4, i % 4) = a.at(i).get<double>();
  return T;
}

/// A case of rotations.json: scipy's quaternion, matrix, rotation vector and MRP of a rotation.
struct RotationCase {
  std::string name;
  Quat q;
  Mat3 R;
  Vec3 rv, p;
};
RotationCase rotation_case(const json& c) {
  return {c.at("name"), quat_wxyz(c.at("quat_wxyz")), mat_of(c.at("matrix")),
          vec_of(c.at("rotvec")), vec_of(c.at("mrp"))};
}
std::vector<RotationCase> rotation_cases() {
  std::vector<RotationCase> cases;
  for (const auto& c : reference("rotations.json").at("cases"))
    cases.push_back(rotation_case(c));
  return cases;
}

double max_abs(const Mat3& a, const Mat3& b) {
  return (a - b).cwiseAbs().maxCoeff();
}
double max_abs(const Vec3& a, const Vec3& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// Components of two quaternions of the same rotation, up to sign.
double quat_component_error(const Quat& a, const Quat& b) {
  const double plus = (a.coeffs() - b.coeffs()).cwiseAbs().maxCoeff();
  const double minus = (a.coeffs() + b.coeffs()).cwiseAbs().maxCoeff();
  return std::min(plus, minus);
}

// Angle difference modulo 2 pi, in [0, pi].
double angle_diff(double a, double b) {
  return std::abs(std::remainder(a - b, 2 * pi));
}

EulerSequence seq_of(const std::string& name) {
  const auto s = parse_euler_sequence(name);
  REQUIRE(s);
  return *s;
}

Representation rep_of(const std::string& text) {
  const auto p = parse_representation(text);
  INFO(text << ": " << p.error);
  REQUIRE(p.rep);
  return *p.rep;
}

Pose decode_ok(const std::string& rep_text, const std::vector<double>& values) {
  Pose p;
  const auto res = decode(rep_of(rep_text), values, p);
  INFO(rep_text);
  CHECK(res.status == DecodeStatus::ok);
  return p;
}

std::vector<double> encode_values(const std::string& rep_text, const Quat& q,
                                  EncodeResult* result = nullptr) {
  double out[16];
  const Representation rep = rep_of(rep_text);
  const EncodeResult r = encode(rep, Pose{q, Vec3::Zero()}, out);
  REQUIRE(r.count == number_count(rep));
  if (result) *result = r;
  return std::vector<double>(out, out + r.count);
}

std::vector<double> values_of(const Quat& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}
std::vector<double> values_of(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}
std::vector<double> values_of(const Mat3& R) {
  std::vector<double> v;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      v.push_back(R(r, c));
  return v;
}
Vec3 vec_of(const std::vector<double>& v) {
  return Vec3(v.at(0), v.at(1), v.at(2));
}

using rotkit::testing::kDeg;

}  // namespace

TEST_CASE("reference files load", "[reference]") {
  for (const char* f : {"rotations.json", "from_euler.json", "transforms3d.json"})
    CHECK(reference(f).at("scipy") == "1.10.1");
  for (const char* k : {"compose", "inverse", "apply", "slerp", "mean", "se3"})
    CHECK(!reference("operations.json").at(k).empty());
  CHECK(reference("rotations.json").at("cases").size() >= 100);
  CHECK(reference("from_euler.json").at("cases").size() == 24 * 12);
  CHECK(reference("transforms3d.json").at("cases").size() == 24 * 4);
}

TEST_CASE("reference rotations: matrix <-> quaternion", "[reference]") {
  for (const auto& [name, q, R, rv, p] : rotation_cases()) {
    INFO(name);

    const double em = max_abs(matrix_from_quat(q), R);
    max_errors().note("matrix_from_quat", em, name);
    CHECK(em <= kMatrixTol);

    const Quat qm = quat_from_matrix(R);
    const double ea = angle_between(qm, q);
    max_errors().note("quat_from_matrix angle", ea, name);
    CHECK(ea <= kQuatAngleTol);
    CHECK(std::abs(qm.norm() - 1.0) <= 1e-15);
    if (std::abs(q.w()) > 1e-6) {
      const double ec = (canonical(qm).coeffs() - q.coeffs()).cwiseAbs().maxCoeff();
      max_errors().note("quat_from_matrix canonical components", ec, name);
      CHECK(ec <= kQuatComponentTol);
    }
    // The JSON quaternion is scipy's, canonicalized as canonical() does.
    CHECK(canonical(q).coeffs() == q.coeffs());
  }
}

TEST_CASE("reference rotations: rotation vector and MRP", "[reference]") {
  for (const auto& [name, q, R, rv, p] : rotation_cases()) {
    INFO(name);

    // At exactly pi (w == 0), r and -r (p and -p) are the same rotation; scipy 1.10 keeps the
    // sign of the quaternion as given there, rotkit follows canonical(q) (rotvec.hpp, mrp.hpp).
    const bool at_pi = q.w() == 0.0;

    const Vec3 r = rotvec_from_quat(q);
    double er = max_abs(r, rv);
    if (at_pi) er = std::min(er, max_abs(r, -rv));
    max_errors().note("rotvec_from_quat", er, name);
    CHECK(er <= kRotvecTol);
    CHECK(r.norm() <= pi * (1 + 4e-16));  // |r| may exceed pi by an ulp (rounding of the norm)
    if (at_pi) {
      // canonical(q)'s vector part points along r
      CHECK(r.dot(canonical(q).vec()) > 0);
    }
    // also -q gives the same rotation vector (the sign of w is fixed first)
    if (!at_pi) CHECK(max_abs(rotvec_from_quat(Quat(-q.w(), -q.x(), -q.y(), -q.z())), r) == 0.0);

    const double eqr = angle_between(quat_from_rotvec(rv), q);
    max_errors().note("quat_from_rotvec angle", eqr, name);
    CHECK(eqr <= kQuatAngleTol);

    const Vec3 pm = mrp_from_quat(q);
    double ep = max_abs(pm, p);
    if (at_pi) ep = std::min(ep, max_abs(pm, -p));
    max_errors().note("mrp_from_quat", ep, name);
    CHECK(ep <= kMrpTol);
    CHECK(pm.norm() <= 1.0 + 1e-15);

    const double eqp = angle_between(quat_from_mrp(p), q);
    max_errors().note("quat_from_mrp angle", eqp, name);
    CHECK(eqp <= kQuatAngleTol);
  }
}

TEST_CASE("reference rotations: Euler angles in all 24 sequences", "[reference]") {
  int compared = 0, locked_checked = 0;
  for (const auto& c : reference("rotations.json").at("cases")) {
    const std::string name = c.at("name");
    const Quat q = quat_wxyz(c.at("quat_wxyz"));
    const auto& euler = c.at("euler");
    std::set<std::string> locked;
    for (const auto& s : c.at("locked_seqs"))
      locked.insert(s.get<std::string>());
    CHECK(c.at("gimbal").get<bool>() == !locked.empty());

    for (const auto& seq : all_euler_sequences()) {
      const std::string sn = seq.name();
      INFO(name << " " << sn);
      const EulerAngles e = euler_from_quat(seq, q);
      const Vec3& a = e.angles_rad;
      CHECK(euler_range_error(seq, a[0], a[1], a[2]).empty());
      // round trip, every sequence (also those scipy 1.10 cannot be compared on)
      const double rt = angle_between(quat_from_euler(seq, a), q);
      max_errors().note(locked.count(sn) ? "euler round trip (locked)" : "euler round trip", rt,
                        name + " " + sn);
      CHECK(rt <= kEulerRoundTripTol);
      // the flag is set exactly for the locked sequences
      CHECK(e.gimbal_lock == (locked.count(sn) == 1));
      if (locked.count(sn)) {
        ++locked_checked;
        CHECK(a[2] == 0.0);
        const double singular =
            seq.proper() ? (a[1] < 1.0 ? 0.0 : pi) : std::copysign(pi / 2, a[1]);
        CHECK(a[1] == singular);
      }
      if (euler.contains(sn)) {
        ++compared;
        const Vec3 ref = vec_of(euler.at(sn));
        double err = 0;
        for (int i = 0; i < 3; ++i)
          err = std::max(err, angle_diff(a[i], ref[i]));
        max_errors().note("euler_from_quat vs scipy", err, name + " " + sn);
        CHECK(err <= kEulerAngleTol);
        // scipy's angles give the rotation too
        const double rs = angle_between(quat_from_euler(seq, ref), q);
        max_errors().note("quat_from_euler(scipy angles)", rs, name + " " + sn);
        CHECK(rs <= 1e-13);
      }
    }
  }
  CHECK(compared > 2000);
  CHECK(locked_checked > 100);
}

TEST_CASE("reference from_euler: quat_from_euler", "[reference]") {
  for (const auto& c : reference("from_euler.json").at("cases")) {
    const std::string sn = c.at("seq");
    const bool deg = c.at("degrees");
    const Vec3 ang = vec_of(c.at("angles"));
    INFO(sn << " " << ang.transpose() << (deg ? " deg" : " rad"));
    const Quat q = quat_wxyz(c.at("quat_wxyz"));
    const Mat3 R = mat_of(c.at("matrix"));
    const Quat qe = quat_from_euler(seq_of(sn), deg ? Vec3(ang * kDeg) : ang);
    const double ea = angle_between(qe, q);
    max_errors().note("from_euler angle", ea, sn);
    CHECK(ea <= kQuatAngleTol);
    const double ec = quat_component_error(qe, q);
    max_errors().note("from_euler components (up to sign)", ec, sn);
    CHECK(ec <= kQuatComponentTol);
    const double em = max_abs(matrix_from_quat(qe), R);
    max_errors().note("from_euler matrix", em, sn);
    CHECK(em <= 2 * kMatrixTol);

    // representation layer: euler:SEQ[:deg] decodes to the same rotation
    const Pose p = decode_ok("euler:" + sn + (deg ? ":deg" : ""), values_of(ang));
    CHECK(angle_between(p.rotation, q) <= kQuatAngleTol);
    CHECK(p.translation == Vec3::Zero());
    // and with an explicit :rad, radians
    if (!deg)
      CHECK(angle_between(decode_ok("euler:" + sn + ":rad", values_of(ang)).rotation, q) <=
            kQuatAngleTol);
    // encoded as a canonical quaternion, it is the reference one
    const auto qv = encode_values("quat", p.rotation);
    const double eq = (quat_wxyz(json(qv)).coeffs() - q.coeffs()).cwiseAbs().maxCoeff();
    if (std::abs(q.w()) > 1e-6) CHECK(eq <= kQuatComponentTol);
    const auto mv = encode_values("matrix", p.rotation);
    CHECK(max_abs(mat_of(json(mv)), R) <= 2 * kMatrixTol);
  }
}

TEST_CASE("reference from_euler: sequences of one or two axes", "[reference]") {
  const json& cases = reference("from_euler.json").at("short_cases");
  CHECK(cases.size() == 18 * 5 + 2);
  for (const auto& c : cases) {
    const std::string sn = c.at("seq");
    const bool deg = c.at("degrees");
    const std::vector<double> ang = c.at("angles").get<std::vector<double>>();
    INFO(sn << " " << c.at("angles").dump() << (deg ? " deg" : " rad"));
    const EulerSequence seq = seq_of(sn);
    REQUIRE(seq.count == static_cast<int>(sn.size()));
    REQUIRE(ang.size() == sn.size());
    CHECK(seq.name() == sn);
    const Quat q = quat_wxyz(c.at("quat_wxyz"));
    const Mat3 R = mat_of(c.at("matrix"));
    // The representation layer: euler:SEQ[:deg] takes exactly that many numbers.
    const Representation rep = rep_of("euler:" + sn + (deg ? ":deg" : ""));
    CHECK(number_count(rep) == seq.count);
    CHECK_FALSE(rep.can_encode());
    CHECK(field_names(rep).size() == sn.size());
    const Pose p = decode_ok(to_string(rep), ang);
    const double ea = angle_between(p.rotation, q);
    max_errors().note("from_euler short angle", ea, sn);
    CHECK(ea <= kQuatAngleTol);
    CHECK(quat_component_error(p.rotation, q) <= kQuatComponentTol);
    CHECK(max_abs(matrix_from_quat(p.rotation), R) <= 2 * kMatrixTol);
    // Three numbers are not a value of a shorter sequence.
    Pose unused;
    const double three[3] = {0.1, 0.2, 0.3};
    CHECK(decode(rep, three, unused).status == DecodeStatus::wrong_count);
    // The same rotation as the three-axis sequence it is completed to, its missing angles 0.
    EulerSequence full = seq;
    full.count = 3;
    Vec3 padded = Vec3::Zero();
    for (size_t i = 0; i < ang.size(); ++i)
      padded[static_cast<Eigen::Index>(i)] = deg ? ang[i] * kDeg : ang[i];
    CHECK(quat_from_euler(full, padded).coeffs() == p.rotation.coeffs());
  }
}

TEST_CASE("reference transforms3d: sxyz / rzyx spellings", "[reference]") {
  std::set<std::string> seen;
  for (const auto& c : reference("transforms3d.json").at("cases")) {
    const std::string axes = c.at("axes"), scipy_seq = c.at("scipy_seq");
    const Vec3 ang = vec_of(c.at("angles"));
    INFO(axes << " (" << scipy_seq << ") " << ang.transpose());
    seen.insert(axes);
    const auto parsed = parse_euler_sequence(axes);
    REQUIRE(parsed);
    CHECK(*parsed == seq_of(scipy_seq));
    CHECK(parsed->name() == scipy_seq);
    const Quat q = quat_wxyz(c.at("quat_wxyz"));  // transforms3d's, not canonicalized
    const Mat3 R = mat_of(c.at("matrix"));
    const Quat qe = quat_from_euler(*parsed, ang);
    const double ea = angle_between(qe, q);
    max_errors().note("transforms3d angle", ea, axes);
    CHECK(ea <= kQuatAngleTol);
    CHECK(quat_component_error(qe, q) <= kQuatComponentTol);
    const double em = max_abs(matrix_from_quat(qe), R);
    max_errors().note("transforms3d matrix", em, axes);
    CHECK(em <= 2 * kMatrixTol);

    // representation layer accepts the transforms3d spelling, and its canonical name is scipy's
    const Representation rep = rep_of("euler:" + axes);
    CHECK(rep.euler == *parsed);
    CHECK(to_string(rep) == "euler:" + scipy_seq);
    const Pose p = decode_ok("euler:" + axes, values_of(ang));
    CHECK(angle_between(p.rotation, q) <= kQuatAngleTol);
    const Pose pd = decode_ok("euler:" + axes + ":deg", values_of(Vec3(ang / kDeg)));
    CHECK(angle_between(pd.rotation, q) <= 4 * kQuatAngleTol);
    // encode back: the angles give the same rotation (they may differ from the input's: ranges)
    EncodeResult er;
    const auto out = encode_values("euler:" + axes, p.rotation, &er);
    CHECK(angle_between(quat_from_euler(*parsed, vec_of(out)), q) <= kEulerRoundTripTol);
  }
  CHECK(seen.size() == 24);
}

TEST_CASE("reference normalize: quaternion input is scipy's from_quat bit for bit", "[reference]") {
  // normalize.json (gen_normalize_reference.py): scipy's q / |q| of unit quaternions as files
  // hold them, of scaled ones and of special values. rotkit's decoded quaternion (sign as given,
  // before any output canonicalization) has the same bits; so a quaternion that scipy leaves
  // unchanged is passed through unchanged, in every quaternion spelling.
  const nlohmann::json& ref = reference("normalize.json");
  CHECK(ref.at("scipy") == "1.10.1");
  size_t cases = 0, unchanged = 0;
  for (const char* section : {"unit", "scaled", "special"}) {
    for (const auto& c : ref.at(section)) {
      const std::vector<double> in = c.at("quat_wxyz_in");
      const Quat want = quat_wxyz(c.at("quat_wxyz"));
      INFO(section << ": " << c.dump());
      Pose p;
      const DecodeResult r = decode(rep_of("quat"), in, p);
      REQUIRE_FALSE(is_error(r.status));
      CHECK(p.rotation.coeffs() == want.coeffs());
      CHECK(
          decode(rep_of("quat:xyzw"), std::vector<double>{in[1], in[2], in[3], in[0]}, p).status ==
          r.status);
      CHECK(p.rotation.coeffs() == want.coeffs());
      // quat:jpl: scalar last, the conjugate of the Hamilton quaternion.
      CHECK(decode(rep_of("quat:jpl"), std::vector<double>{-in[1], -in[2], -in[3], in[0]}, p)
                .status == r.status);
      CHECK(p.rotation.coeffs() == want.coeffs());
      // The status: normalized (a warning) exactly when |q| is off 1 by more than the tolerance.
      const double norm = std::sqrt(in[0] * in[0] + in[1] * in[1] + in[2] * in[2] + in[3] * in[3]);
      CHECK((r.status == DecodeStatus::quat_normalized) ==
            (std::abs(norm - 1.0) > Tolerance{}.quat_norm));
      ++cases;
      unchanged += Quat(in[0], in[1], in[2], in[3]).coeffs() == p.rotation.coeffs();
    }
  }
  CHECK(cases == 520);
  CHECK(unchanged == 220);  // 206 of the 300 unit rotations and 14 special values
}

TEST_CASE("reference rotations: representation encode and decode", "[reference]") {
  for (const auto& c : reference("rotations.json").at("cases")) {
    const auto [name, q, R, rv, p] = rotation_case(c);
    INFO(name);
    const bool at_pi = q.w() == 0.0;

    // decode each representation of the reference: same rotation
    // (decode divides by the norm, which may move the quaternion by an ulp)
    CHECK(angle_between(decode_ok("quat", values_of(q)).rotation, q) <= kQuatAngleTol);
    const Quat qx = decode_ok("quat:xyzw", {q.x(), q.y(), q.z(), q.w()}).rotation;
    CHECK(angle_between(qx, q) <= kQuatAngleTol);
    const Quat qj = decode_ok("quat:jpl", {-q.x(), -q.y(), -q.z(), q.w()}).rotation;
    CHECK(angle_between(qj, q) <= kQuatAngleTol);
    CHECK(angle_between(decode_ok("matrix", values_of(R)).rotation, q) <= kQuatAngleTol);
    CHECK(angle_between(decode_ok("matrix:col", values_of(Mat3(R.transpose()))).rotation, q) <=
          kQuatAngleTol);
    CHECK(angle_between(decode_ok("rotvec", values_of(rv)).rotation, q) <= kQuatAngleTol);
    CHECK(angle_between(decode_ok("rotvec:deg", values_of(Vec3(rv / kDeg))).rotation, q) <=
          2 * kQuatAngleTol);
    CHECK(angle_between(decode_ok("mrp", values_of(p)).rotation, q) <= kQuatAngleTol);
    // passive: the numbers are the inverse rotation
    CHECK(angle_between(decode_ok("matrix:passive", values_of(Mat3(R.transpose()))).rotation, q) <=
          kQuatAngleTol);

    // encode the reference quaternion: the reference numbers
    const auto qv = encode_values("quat", q);
    CHECK(quat_wxyz(json(qv)).coeffs() == q.coeffs());  // already canonical: unchanged
    const auto qxv = encode_values("quat:xyzw", q);
    CHECK(Quat(qxv[3], qxv[0], qxv[1], qxv[2]).coeffs() == q.coeffs());
    const auto qmv = encode_values("quat", Quat(-q.w(), -q.x(), -q.y(), -q.z()));
    CHECK(quat_wxyz(json(qmv)).coeffs() == q.coeffs());  // -q encodes canonical
    CHECK(max_abs(mat_of(json(encode_values("matrix", q))), R) <= kMatrixTol);
    {
      Vec3 r = vec_of(encode_values("rotvec", q));
      double e = max_abs(r, rv);
      if (at_pi) e = std::min(e, max_abs(r, -rv));
      CHECK(e <= kRotvecTol);
      r = vec_of(encode_values("rotvec:deg", q)) * kDeg;
      e = max_abs(r, rv);
      if (at_pi) e = std::min(e, max_abs(r, -rv));
      CHECK(e <= 2 * kRotvecTol);
    }
    {
      const auto aa = encode_values("axis-angle", q);
      CHECK(angle_between(quat_from_axis_angle(Vec3(aa[0], aa[1], aa[2]), aa[3]), q) <=
            kQuatAngleTol);
      CHECK(std::abs(aa[3] - rv.norm()) <= kRotvecTol);
    }
    {
      const Vec3 pm = vec_of(encode_values("mrp", q));
      double e = max_abs(pm, p);
      if (at_pi) e = std::min(e, max_abs(pm, -p));
      CHECK(e <= kMrpTol);
    }

    // Euler through the representation layer, all 24 sequences, radians and degrees
    const auto& euler = c.at("euler");
    std::set<std::string> locked;
    for (const auto& s : c.at("locked_seqs"))
      locked.insert(s.get<std::string>());
    for (const auto& seq : all_euler_sequences()) {
      const std::string sn = seq.name();
      INFO(sn);
      EncodeResult er;
      const Vec3 a = vec_of(encode_values("euler:" + sn, q, &er));
      CHECK(er.gimbal_lock == (locked.count(sn) == 1));
      CHECK(angle_between(quat_from_euler(seq, a), q) <= kEulerRoundTripTol);
      EncodeResult erd;
      const Vec3 ad = vec_of(encode_values("euler:" + sn + ":deg", q, &erd));
      CHECK(erd.gimbal_lock == er.gimbal_lock);
      CHECK(max_abs(Vec3(ad * kDeg), a) <= 4e-16 * pi);
      if (euler.contains(sn)) {
        const Vec3 ref = vec_of(euler.at(sn));
        for (int i = 0; i < 3; ++i)
          CHECK(angle_diff(a[i], ref[i]) <= kEulerAngleTol);
        const Pose pd = decode_ok("euler:" + sn, values_of(ref));
        CHECK(angle_between(pd.rotation, q) <= 1e-13);
        const Pose pdd = decode_ok("euler:" + sn + ":deg", values_of(Vec3(ref / kDeg)));
        CHECK(angle_between(pdd.rotation, q) <= 1e-13);
      }
    }
  }
}

TEST_CASE("reference operations: compose, inverse, apply, se3 with the core types", "[reference]") {
  const json& ops = reference("operations.json");
  for (const auto& c : ops.at("compose")) {
    // scipy's r1 * r2 * r3 is the written-order product R1 R2 R3: so is the Hamilton product.
    Quat prod = Quat::Identity();
    Mat3 M = Mat3::Identity();
    for (const auto& qj : c.at("quats_wxyz")) {
      prod = prod * quat_wxyz(qj);
      M = M * matrix_from_quat(quat_wxyz(qj));
    }
    const Quat ref = quat_wxyz(c.at("product_wxyz"));
    CHECK(angle_between(prod, ref) <= 4 * kQuatAngleTol);
    CHECK(quat_component_error(canonical(prod), ref) <= 4 * kQuatComponentTol);
    CHECK(max_abs(M, matrix_from_quat(ref)) <= 4 * kMatrixTol);
    // Pose composition agrees
    Pose p;
    for (const auto& qj : c.at("quats_wxyz"))
      p = p * Pose{quat_wxyz(qj), Vec3::Zero()};
    CHECK(angle_between(p.rotation, ref) <= 4 * kQuatAngleTol);
  }
  for (const auto& c : ops.at("inverse")) {
    const Quat q = quat_wxyz(c.at("quat_wxyz")), ref = quat_wxyz(c.at("inverse_wxyz"));
    CHECK(quat_component_error(q.conjugate(), ref) <= kQuatComponentTol);
    CHECK(angle_between(inverse(Pose{q, Vec3::Zero()}).rotation, ref) <= kQuatAngleTol);
  }
  for (const auto& c : ops.at("apply")) {
    const Quat q = quat_wxyz(c.at("quat_wxyz"));
    const Mat3 R = matrix_from_quat(q);
    const auto& vs = c.at("vectors");
    for (size_t i = 0; i < vs.size(); ++i) {
      const Vec3 v = vec_of(vs.at(i));
      const Vec3 a = vec_of(c.at("applied").at(i)), b = vec_of(c.at("applied_inverse").at(i));
      const double scale = std::max(1.0, v.norm());
      CHECK(max_abs(q * v, a) <= 4e-15 * scale);
      CHECK(max_abs(R * v, a) <= 4e-15 * scale);
      CHECK(max_abs(q.conjugate() * v, b) <= 4e-15 * scale);
      CHECK(max_abs(R.transpose() * v, b) <= 4e-15 * scale);
    }
  }
  for (const auto& c : ops.at("se3")) {
    const Mat4 T1 = mat4_of(c.at("T1")), T2 = mat4_of(c.at("T2")), T = mat4_of(c.at("product"));
    CHECK((T1 * T2 - T).cwiseAbs().maxCoeff() <= 1e-14);
    // through the representation layer and Pose
    const auto rows = [](const Mat4& M) {
      std::vector<double> v;
      for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k)
          v.push_back(M(r, k));
      return v;
    };
    const Pose a = decode_ok("transform", rows(T1)), b = decode_ok("transform", rows(T2));
    double out[16];
    const Representation rep = rep_of("transform:4x4");
    REQUIRE(encode(rep, a * b, out).count == 16);
    Mat4 got;
    for (int i = 0; i < 16; ++i)
      got(i / 4, i % 4) = out[i];
    CHECK((got - T).cwiseAbs().maxCoeff() <= 1e-14 * std::max(1.0, T.cwiseAbs().maxCoeff()));
  }
}
