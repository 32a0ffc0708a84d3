// Fuzz target: numbers -> a representation -> Pose -> every representation -> back. For every
// valid decode, each encode is finite and decodes again to the same rotation (angle_between
// < 1e-9) and translation.
//
// Input: byte 0 picks the source representation, byte 1 how the numbers are made (raw doubles,
// small fixed-point values, or special values such as 0, ±1, ±pi, ±pi/2 with tiny offsets), then
// the bytes of the numbers.
#include <cfloat>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/quaternion.hpp"
#include "core/representation.hpp"
#include "fuzz_common.hpp"

using rotkit::fuzz::Bytes;
using namespace rotkit;

namespace {

const std::vector<std::pair<std::string, Representation>>& all_representations() {
  static const auto reps = [] {
    std::vector<std::string> names = representation_spellings();
    for (const char* extra :
         {"matrix:col", "transform:col", "transform:3x4:col", "transform:4x4", "quat:jpl:wxyz",
          "pose:xyzw", "rotvec:rad", "euler:sxyz", "euler:rzxz"})
      names.emplace_back(extra);
    const size_t base = names.size();
    for (size_t i = 0; i < base; ++i)
      names.push_back(names[i] + ":passive");
    std::vector<std::pair<std::string, Representation>> out;
    for (const auto& n : names) {
      const auto p = parse_representation(n);
      FUZZ_CHECK(p.rep, "'%s': %s", n.c_str(), p.error.c_str());
      out.emplace_back(n, *p.rep);
    }
    return out;
  }();
  return reps;
}

double special(Bytes& in) {
  constexpr double pi = std::numbers::pi;
  static const double table[] = {0,      1,    -1,  pi,  -pi,  pi / 2,         -pi / 2,
                                 180,    90,   -90, 0.5, 1e-9, std::sqrt(0.5), 2 * pi,
                                 1e-300, 1e300};
  const uint8_t b = in.byte();
  double x = table[b % 16];
  const int offset = static_cast<int8_t>(in.byte());
  if (b & 0x10) x += offset * 1e-12;
  if (b & 0x20) x = std::nextafter(x, b & 0x40 ? 1e308 : -1e308);
  return x;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in(data, size);
  const auto& reps = all_representations();
  const auto& [name, rep] = reps[in.pick(reps.size())];
  const uint8_t mode = in.byte() % 3;
  int n = number_count(rep);
  if (rep.kind == RepKind::transform && rep.transform_rows == TransformRows::automatic &&
      (mode & 1))
    n = 12;
  std::vector<double> values(n);
  for (auto& v : values) {
    if (mode == 0) {
      v = in.raw_double();
    } else if (mode == 1) {
      v = static_cast<int16_t>(in.byte() | in.byte() << 8) / 1024.0;
    } else {
      v = special(in);
    }
  }
  Pose pose;
  const DecodeResult r = decode(rep, values, pose);
  if (is_error(r.status)) return 0;
  const Quat q0 = pose.rotation;
  FUZZ_CHECK(std::abs(q0.norm() - 1.0) < 1e-12, "'%s' decodes to |q| = %.17g", name.c_str(),
             q0.norm());
  const double tnorm = pose.translation.norm();
  for (const auto& [to_name, to] : reps) {
    double out[16];
    const EncodeResult e = encode(to, pose, out);
    if (!e.finite) {  // only the inverse of a translation near the largest double overflows
      FUZZ_CHECK(to.passive && tnorm > 1e307, "'%s' -> '%s' is not finite, |t| = %g", name.c_str(),
                 to_name.c_str(), tnorm);
      continue;
    }
    for (int i = 0; i < e.count; ++i)
      FUZZ_CHECK(std::isfinite(out[i]), "'%s' -> '%s': number %d is %g", name.c_str(),
                 to_name.c_str(), i, out[i]);
    Pose back;
    const DecodeResult b = decode(to, std::span<const double>(out, e.count), back);
    // Decoding a :passive value inverts it again: -R' (-R^T t) with R' read back from the
    // numbers. That is t again up to rounding, so it overflows only for a component of t within
    // rounding of the largest double.
    const bool at_the_edge = b.status == DecodeStatus::inverse_overflow &&
                             pose.translation.cwiseAbs().maxCoeff() > 0.999999 * DBL_MAX;
    if (at_the_edge) continue;
    FUZZ_CHECK(!is_error(b.status), "'%s' -> '%s' does not decode: %s", name.c_str(),
               to_name.c_str(), describe(b, to).c_str());
    const double err = angle_between(q0, back.rotation);
    FUZZ_CHECK(err < 1e-9, "'%s' -> '%s': rotation error %g", name.c_str(), to_name.c_str(), err);
    if (to.has_translation()) {
      const double terr = (back.translation - pose.translation).norm();
      FUZZ_CHECK(terr <= 1e-12 * std::max(1.0, tnorm), "'%s' -> '%s': translation error %g",
                 name.c_str(), to_name.c_str(), terr);
    }
  }
  return 0;
}
