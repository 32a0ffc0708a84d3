#include "cli/angle_unit.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include "cli/text.hpp"

namespace rotkit::cli {

namespace {

// The unit text of a header name: what the brackets or parentheses at its end hold, else its
// last one or two words (split at '_' or ' '), joined by '/' when two ("rad_s": "rad/s"), in
// lower case without blanks or '*'. Both candidates, the one-word one first.
struct UnitText {
  std::string bracketed;  ///< empty: none
  std::string last_word;
  std::string last_two;  ///< "a/b" of the last two words; empty: fewer than two
};

std::string normalized(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '*') continue;
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

UnitText unit_text(std::string_view name) {
  name = trim_blanks(name);
  UnitText u;
  for (const auto& [open, close] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
    if (name.empty() || name.back() != close) continue;
    const size_t at = name.rfind(open);
    if (at != std::string_view::npos)
      u.bracketed = normalized(name.substr(at + 1, name.size() - at - 2));
    return u;
  }
  const size_t cut = name.find_last_of("_ ");
  if (cut == std::string_view::npos) return u;
  u.last_word = normalized(name.substr(cut + 1));
  const std::string_view rest = name.substr(0, cut);
  const size_t cut2 = rest.find_last_of("_ ");
  if (cut2 != std::string_view::npos)
    u.last_two = normalized(rest.substr(cut2 + 1)) + "/" + u.last_word;
  return u;
}

bool one_of(const std::string& s, std::initializer_list<std::string_view> list) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

NamedUnit angle_unit(const std::string& s) {
  if (one_of(s, {"deg", "degree", "degrees", "\xc2\xb0"})) return NamedUnit::degrees;
  if (one_of(s, {"rad", "radian", "radians"})) return NamedUnit::radians;
  return NamedUnit::none;
}

NamedUnit rate_unit(const std::string& s) {
  if (one_of(s, {"deg/s", "degree/s", "degrees/s", "\xc2\xb0/s", "deg/sec", "degs^-1", "degs-1",
                 "dps"}))
    return NamedUnit::degrees;
  if (one_of(s, {"rad/s", "radian/s", "radians/s", "rad/sec", "rads^-1", "rads-1"}))
    return NamedUnit::radians;
  return NamedUnit::none;
}

}  // namespace

NamedUnit angle_unit_of_name(std::string_view name) {
  const UnitText u = unit_text(name);
  return angle_unit(u.bracketed.empty() ? u.last_word : u.bracketed);
}

NamedUnit rate_unit_of_name(std::string_view name) {
  const UnitText u = unit_text(name);
  if (!u.bracketed.empty()) return rate_unit(u.bracketed);
  const NamedUnit one = rate_unit(u.last_word);  // "gx_dps"
  return one != NamedUnit::none ? one : rate_unit(u.last_two);
}

std::string_view unit_word(NamedUnit unit) {
  return unit == NamedUnit::degrees ? "degrees" : "radians";
}

}  // namespace rotkit::cli
