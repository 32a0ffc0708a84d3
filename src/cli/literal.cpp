#include "cli/literal.hpp"

#include <fmt/format.h>

#include "cli/common.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"

namespace rotkit::cli {

bool parse_number_list(std::string_view text, std::vector<double>& out, std::string& bad,
                       std::vector<double>* half_units) {
  out.clear();
  std::vector<std::string_view> texts;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ',' || text[i] == ' ' || text[i] == '\t'))
      ++i;
    if (i >= text.size()) break;
    const size_t start = i;
    while (i < text.size() && text[i] != ',' && text[i] != ' ' && text[i] != '\t')
      ++i;
    double x;
    const std::string_view tok = text.substr(start, i - start);
    if (!io::parse_double(tok, x)) {
      bad = std::string(tok);
      return false;
    }
    out.push_back(x);
    texts.push_back(tok);
  }
  if (half_units) {
    half_units->assign(texts.size(), 0.0);
    io::rounding_half_units(texts, *half_units);
  }
  return true;
}

RotationLiteral parse_rotation_literal(std::string_view text, const Representation& default_rep,
                                       bool degrees, const std::string& what, Diagnostics& diag,
                                       bool strict) {
  RotationLiteral lit;
  lit.rep = default_rep;
  std::string_view numbers = text;
  const size_t eq = text.find('=');
  if (eq != std::string_view::npos) {
    lit.rep = resolve_representation(std::string(text.substr(0, eq)), degrees, what);
    numbers = text.substr(eq + 1);
  }
  std::vector<double> values, half_units;
  std::string bad;
  if (!parse_number_list(numbers, values, bad, &half_units))
    throw UsageError(fmt::format("{}: '{}' is not a number in '{}'", what, io::printable(bad),
                                 io::printable(text, 80)));
  DecodeResult r = decode(lit.rep, values, lit.pose);
  // 0.7071,0,0,0.7071: a normalization its 4 decimals explain is not worth a word.
  if (explained_by_rounding(r, lit.rep, values, half_units)) r = {};
  if (r.status == DecodeStatus::ok) r = check_turns(lit.rep, values);
  if (r.status != DecodeStatus::ok) {
    const std::string msg = fmt::format("{}: {}", what, describe_check(r, lit.rep, strict));
    if (is_error(r.status) || strict) throw UsageError(msg);
    diag.warn(msg, msg);
  }
  return lit;
}

}  // namespace rotkit::cli
