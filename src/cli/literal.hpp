#pragma once
/// Rotation literals on the command line: `[REP=]NUMBERS`, e.g. `euler:ZYX:deg=90,0,0`,
/// `quat=1,0,0,0`, `quat:inv=...` (the inverse), or bare numbers read as the default
/// representation (--from). Numbers are separated by commas and/or spaces. One parser serves
/// every subcommand.
#include <string>
#include <string_view>
#include <vector>

#include "cli/diagnostics.hpp"
#include "core/representation.hpp"
#include "core/types.hpp"

namespace rotkit::cli {

struct RotationLiteral {
  Pose pose;
  Representation rep;  ///< the representation it was written in (after --degrees)
};

/// Parses one literal. `what` names it in messages (e.g. "--left"). Throws UsageError for a bad
/// representation, a non-number or an invalid rotation; warnings (normalized quaternion) go to
/// diag, or are errors with strict.
RotationLiteral parse_rotation_literal(std::string_view text, const Representation& default_rep,
                                       bool degrees, const std::string& what, Diagnostics& diag,
                                       bool strict = false);

/// Splits numbers separated by commas and/or whitespace; false with `bad` set to the first token
/// that is not a number. `half_units`, when given, gets io's rounding_half_units of them.
bool parse_number_list(std::string_view text, std::vector<double>& out, std::string& bad,
                       std::vector<double>* half_units = nullptr);

}  // namespace rotkit::cli
