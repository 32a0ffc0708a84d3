// Fuzz target: cli::parse_rotation_literal on arbitrary text. Bad input must be a UsageError
// (any other exception, a crash or a hang is a finding); a literal that parses is a unit, finite
// rotation.
//
// Input: byte 0 picks the default representation (--from), byte 1 the flags (bit 0 --degrees,
// bit 1 --strict); the rest is the literal.
#include <cmath>
#include <string>

#include "cli/common.hpp"
#include "cli/diagnostics.hpp"
#include "cli/literal.hpp"
#include "core/representation.hpp"
#include "fuzz_common.hpp"

using rotkit::fuzz::Bytes;
using namespace rotkit;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in(data, size);
  const auto& spellings = representation_spellings();
  const std::string& from = spellings[in.pick(spellings.size())];
  const uint8_t flags = in.byte();
  const bool degrees = flags & 1, strict = flags & 2;
  const std::string_view text = in.rest();
  std::string captured;
  cli::Diagnostics diag(&captured);
  try {
    const Representation def = cli::resolve_representation(from, degrees, "--from");
    const cli::RotationLiteral lit =
        cli::parse_rotation_literal(text, def, degrees, "--left", diag, strict);
    const Quat& q = lit.pose.rotation;
    FUZZ_CHECK(std::isfinite(q.norm()) && std::abs(q.norm() - 1.0) < 1e-12,
               "literal gives |q| = %.17g", q.norm());
    FUZZ_CHECK(lit.pose.translation.allFinite());
    FUZZ_CHECK(!strict || captured.empty(), "--strict printed a warning: %s", captured.c_str());
  } catch (const cli::UsageError& e) {
    FUZZ_CHECK(std::string_view(e.what()).find('\n') == std::string_view::npos,
               "multi-line message: %s", e.what());
  }
  return 0;
}
