#include "cli/columns.hpp"

#include <algorithm>
#include <charconv>
#include <optional>

#include <fmt/format.h>

#include "cli/text.hpp"

namespace rotkit::cli {

namespace {

bool parse_index(std::string_view s, size_t& out) {
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size() && out > 0;
}

// Indices of the header fields called `name`, exactly, else before a " [unit]" / " (unit)"
// suffix; more than one is ambiguous (resolve_field's error).
std::vector<size_t> find_name(std::string_view name, const std::vector<std::string>& names) {
  std::vector<size_t> found;
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) found.push_back(i);
  if (!found.empty()) return found;
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string_view n = names[i];
    if (n.size() > name.size() && n.substr(0, name.size()) == name &&
        (n[name.size()] == ' ' || n[name.size()] == '[' || n[name.size()] == '('))
      found.push_back(i);
  }
  return found;
}

// "5, 9 and 13": 1-based indices.
std::string index_list(const std::vector<size_t>& cols) {
  std::string s;
  for (size_t k = 0; k < cols.size(); ++k)
    s += fmt::format("{}{}", k == 0 ? "" : (k + 1 == cols.size() ? " and " : ", "), cols[k] + 1);
  return s;
}

std::string known_names(const std::vector<std::string>& names) {
  if (names.empty()) return " (the input has no header line; use 1-based indices)";
  std::string s = " (fields: ";
  for (size_t i = 0; i < names.size(); ++i)
    s += (i ? ", " : "") + names[i];
  return s + ")";
}

}  // namespace

size_t resolve_field(std::string_view entry, const std::vector<std::string>& names,
                     size_t field_count, std::string_view what) {
  entry = trim_blanks(entry);
  size_t idx;
  if (parse_index(entry, idx)) {
    if (idx > field_count)
      throw ColumnError(
          fmt::format("{}: field {} does not exist: rows have {} fields", what, idx, field_count));
    return idx - 1;
  }
  if (const std::vector<size_t> found = find_name(entry, names); !found.empty()) {
    if (found.size() > 1)
      throw ColumnError(
          fmt::format("{}: '{}' names {} fields of the header, {}: pick one by its 1-based index",
                      what, entry, found.size(), index_list(found)));
    if (found[0] >= field_count)
      throw ColumnError(
          fmt::format("{}: field '{}' is beyond the {} fields of a row", what, entry, field_count));
    return found[0];
  }
  throw ColumnError(fmt::format("{}: no field named '{}'{}", what, entry, known_names(names)));
}

std::vector<size_t> resolve_columns(std::string_view spec, const std::vector<std::string>& names,
                                    size_t field_count, const std::vector<int>& counts,
                                    std::string_view what) {
  std::vector<size_t> cols;
  spec = trim_blanks(spec);
  if (spec.empty()) {
    for (int c : counts) {  // counts are listed largest first
      if (static_cast<size_t>(c) <= field_count) {
        for (size_t i = field_count - c; i < field_count; ++i)
          cols.push_back(i);
        return cols;
      }
    }
    return cols;  // too few fields: the caller reports it on the row
  }
  size_t start = 0;
  while (start <= spec.size()) {
    size_t end = spec.find(',', start);
    if (end == std::string_view::npos) end = spec.size();
    const std::string_view item = trim_blanks(spec.substr(start, end - start));
    start = end + 1;
    if (item.empty()) throw ColumnError(fmt::format("{}: empty entry in '{}'", what, spec));
    // A range a-b of indices or names, unless the whole item is itself a name.
    const size_t dash = item.find('-', 1);
    if (dash != std::string_view::npos && find_name(item, names).empty()) {
      const size_t a = resolve_field(item.substr(0, dash), names, field_count, what);
      const size_t b = resolve_field(item.substr(dash + 1), names, field_count, what);
      if (b < a) throw ColumnError(fmt::format("{}: range '{}' runs backwards", what, item));
      for (size_t i = a; i <= b; ++i)
        cols.push_back(i);
    } else {
      cols.push_back(resolve_field(item, names, field_count, what));
    }
    if (end == spec.size()) break;
  }
  std::vector<size_t> sorted = cols;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    throw ColumnError(fmt::format("{}: a field is selected twice in '{}'", what, spec));
  if (!counts.empty() &&
      std::find(counts.begin(), counts.end(), static_cast<int>(cols.size())) == counts.end()) {
    std::string want;
    for (size_t i = 0; i < counts.size(); ++i)
      want += (i ? " or " : "") + std::to_string(counts[i]);
    throw ColumnError(
        fmt::format("{}: '{}' selects {} fields, expected {}", what, spec, cols.size(), want));
  }
  return cols;
}

std::string without_hash(std::string_view spec) {
  std::string out;
  bool entry_start = true;
  for (char c : spec) {
    if (!(entry_start && c == '#')) out += c;
    entry_start = c == ',' || (entry_start && c == ' ');
  }
  return out;
}

}  // namespace rotkit::cli
