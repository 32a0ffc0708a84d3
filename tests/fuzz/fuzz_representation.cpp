// Fuzz target: parse_representation on arbitrary text; a parsed representation must print as a
// canonical spelling that parses back to itself, and decode / encode of arbitrary doubles with
// it must give a unit, finite rotation or a reported error, never NaN (and encode, where the
// representation is written, finite numbers).
//
// Input: byte 0 is the length of the representation text that follows (0 to 63); then one byte
// picks the count of numbers (the right one, or a wrong one), then raw doubles.
#include <cmath>
#include <string>
#include <vector>

#include "core/quaternion.hpp"
#include "core/representation.hpp"
#include "fuzz_common.hpp"

using rotkit::fuzz::Bytes;
using namespace rotkit;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in(data, size);
  const size_t len = std::min<size_t>(in.byte() % 64, in.remaining());
  const std::string text(reinterpret_cast<const char*>(data + 1), len);
  for (size_t i = 0; i < len; ++i)
    in.byte();
  const RepresentationParse parsed = parse_representation(text);
  if (!parsed.rep) {
    FUZZ_CHECK(!parsed.error.empty());
    return 0;
  }
  const Representation rep = *parsed.rep;
  const std::string name = to_string(rep);
  const RepresentationParse again = parse_representation(name);
  FUZZ_CHECK(again.rep, "'%s' does not parse: %s", name.c_str(), again.error.c_str());
  FUZZ_CHECK(to_string(*again.rep) == name, "'%s' reprints differently", name.c_str());
  const int count = number_count(rep);
  // Fewer than 3 only for an Euler sequence of one or two axes, which is read, not written.
  FUZZ_CHECK(count >= 1 && count <= 16);
  FUZZ_CHECK(rep.can_encode() == (count >= 3), "'%s': %d numbers", name.c_str(), count);
  FUZZ_CHECK(static_cast<int>(field_names(rep).size()) == count);

  // The right count, 12 for an automatic transform, or a wrong one.
  const uint8_t how = in.byte();
  size_t n = static_cast<size_t>(count);
  if (how % 4 == 1 && rep.kind == RepKind::transform) n = 12;
  if (how % 4 == 2) n = how / 4 % 18;
  std::vector<double> values(n);
  for (auto& v : values)
    v = in.raw_double();
  Pose pose;
  const DecodeResult r = decode(rep, values, pose);
  FUZZ_CHECK(!describe(r, rep).empty());
  const bool count_ok =
      static_cast<int>(n) == count ||
      (n == 12 && rep.kind == RepKind::transform && rep.transform_rows == TransformRows::automatic);
  if (!count_ok) {
    FUZZ_CHECK(r.status == DecodeStatus::wrong_count);
    return 0;
  }
  FUZZ_CHECK(r.status != DecodeStatus::wrong_count);
  if (is_error(r.status)) return 0;
  const Quat& q = pose.rotation;
  FUZZ_CHECK(
      std::isfinite(q.w()) && std::isfinite(q.x()) && std::isfinite(q.y()) && std::isfinite(q.z()),
      "'%s' decodes to a non-finite quaternion", name.c_str());
  FUZZ_CHECK(std::abs(q.norm() - 1.0) < 1e-12, "'%s' decodes to |q| = %.17g", name.c_str(),
             q.norm());
  FUZZ_CHECK(pose.translation.allFinite(), "'%s' decodes to a non-finite translation",
             name.c_str());
  if (!rep.can_encode()) return 0;
  double out[16];
  const EncodeResult e = encode(rep, pose, out);
  FUZZ_CHECK(e.count == count);
  for (int i = 0; i < e.count; ++i)
    FUZZ_CHECK(std::isfinite(out[i]), "'%s' encodes number %d as %g", name.c_str(), i, out[i]);
  return 0;
}
