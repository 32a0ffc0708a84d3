#pragma once
/// Trimming the text of a field, header name or option value: the one helper the command-line
/// layer's parsers share.
#include <string_view>

namespace rotkit::cli {

/// `text` without the characters of `leading` at its start and of `trailing` at its end (any
/// number of them, in any order).
inline std::string_view trim_chars(std::string_view text, std::string_view leading,
                                   std::string_view trailing) {
  while (!text.empty() && leading.find(text.front()) != std::string_view::npos)
    text.remove_prefix(1);
  while (!text.empty() && trailing.find(text.back()) != std::string_view::npos)
    text.remove_suffix(1);
  return text;
}

/// `text` without spaces and tabs at either end.
inline std::string_view trim_blanks(std::string_view text) {
  return trim_chars(text, " \t", " \t");
}

}  // namespace rotkit::cli
