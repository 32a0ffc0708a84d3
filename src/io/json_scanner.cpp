#include "json_scanner.hpp"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "number.hpp"

namespace rotkit::io {

namespace {

// JSON's whitespace (RFC 8259): space, tab, CR, LF.
bool is_json_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

void skip_ws(std::string_view text, size_t& i) {
  while (i < text.size() && is_json_space(text[i]))
    ++i;
}

// End of the JSON string starting at text[pos] == '"' (index one past the closing quote), or
// npos if it does not end. A string that ends but is not JSON (RFC 8259: a raw control character
// below 0x20, an escape other than \" \\ \/ \b \f \n \r \t \uXXXX) sets `bad` to what is wrong.
size_t scan_json_string(std::string_view text, size_t pos, const char*& bad) {
  bad = nullptr;
  const auto hex = [](char c) {
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
  };
  for (size_t i = pos + 1; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') return i + 1;
    if (static_cast<unsigned char>(c) < 0x20) {
      if (!bad) bad = "control character in a JSON string (write it as \\u00XX)";
    } else if (c == '\\') {
      if (++i >= text.size()) return std::string_view::npos;
      const char e = text[i];
      if (e == 'u') {
        for (int k = 1; k <= 4; ++k)
          if (i + k >= text.size() || !hex(text[i + k])) {
            if (!bad) bad = "bad \\u escape in a JSON string";
            break;
          }
      } else if (std::strchr("\"\\/bfnrt", e) == nullptr || e == '\0') {
        if (!bad) bad = "bad escape in a JSON string";
      }
    }
  }
  return std::string_view::npos;
}

// End of the array or object starting at text[i] (one past its closing bracket), or npos if it
// does not close. Strings are skipped, not checked: the caller validates the whole value.
size_t nested_end(std::string_view text, size_t i) {
  int depth = 0;
  bool in_str = false;
  for (; i < text.size(); ++i) {
    const char d = text[i];
    if (in_str) {
      if (d == '\\')
        ++i;
      else if (d == '"')
        in_str = false;
    } else if (d == '"') {
      in_str = true;
    } else if (d == '[' || d == '{') {
      ++depth;
    } else if ((d == ']' || d == '}') && --depth == 0) {
      return i + 1;
    }
  }
  return std::string_view::npos;
}

}  // namespace

std::string json_string_value(std::string_view quoted) {
  return nlohmann::json::parse(quoted).get<std::string>();
}

void JsonScanner::fail(size_t line, const std::string& what) const {
  throw ParseError(name_, line, "", what);
}

void JsonScanner::begin_document(std::string_view first_line, size_t line_no) {
  pending_.assign(first_line);
  pending_ += '\n';
  line_ = line_no;
}

bool JsonScanner::next_element(LineReader& lines, std::string& element, size_t& start_line) {
  element.clear();
  bool from_pending = !pending_.empty();
  while (true) {
    const std::string_view chunk = from_pending ? std::string_view(pending_) : lines.peek();
    if (chunk.empty()) {
      // Named: the line where the unfinished row starts, else the last line with text.
      if (!done_)
        fail(!element.empty() ? start_line : last_line_,
             started_ ? "unexpected end of JSON input (truncated document)" : "empty JSON input");
      return false;
    }
    size_t i = 0;
    bool got = false;
    while (i < chunk.size() && !got) {
      const char c = chunk[i++];
      if (c == '\n') ++line_;
      if ((depth_ == 0 || (depth_ == 1 && !in_string_)) && between_elements(c, element, got))
        continue;
      if (element.empty()) start_line = line_;
      element += c;
      inside_element(c);
    }
    if (from_pending) {
      pending_.erase(0, i);
      from_pending = !pending_.empty();
    } else {
      lines.consume(i);
    }
    if (got) return true;
  }
}

bool JsonScanner::between_elements(char c, std::string& element, bool& got) {
  if (is_json_space(c)) {
    if (!element.empty()) element += c;
    return true;
  }
  last_line_ = line_;
  if (depth_ == 0) {
    if (done_) fail(line_, "unexpected text after the JSON array");
    if (c != '[') fail(line_, "expected a JSON array");
    started_ = true;
    depth_ = 1;
    return true;
  }
  if (c != ',' && c != ']') return false;
  if (element.empty() && (c == ',' || expect_element_))
    fail(line_, fmt::format("unexpected '{}' in the JSON array", c));
  expect_element_ = c == ',';
  if (c == ']') {
    depth_ = 0;
    done_ = true;
  }
  got = !element.empty();
  return true;
}

void JsonScanner::inside_element(char c) {
  if (in_string_) {
    if (escape_)
      escape_ = false;
    else if (c == '\\')
      escape_ = true;
    else if (c == '"')
      in_string_ = false;
  } else if (c == '"') {
    in_string_ = true;
  } else if (c == '[' || c == '{') {
    ++depth_;
  } else if (c == ']' || c == '}') {
    --depth_;
  }
}

size_t JsonScanner::string_end(std::string_view text, size_t i, size_t line) const {
  const char* bad;
  const size_t end = scan_json_string(text, i, bad);
  if (end == std::string_view::npos) fail(line, "unterminated JSON string");
  if (bad) fail(line, bad);
  return end;
}

std::string_view JsonScanner::value(std::string_view text, size_t& i, size_t line) const {
  skip_ws(text, i);
  if (i >= text.size()) fail(line, "unexpected end of JSON row");
  const size_t start = i;
  const char c = text[i];
  if (c == '"') {
    i = string_end(text, i, line);
  } else if (c == '[' || c == '{') {
    i = nested_end(text, i);
    if (i == std::string_view::npos) fail(line, "unexpected end of JSON row");
    if (!nlohmann::json::accept(text.substr(start, i - start))) fail(line, "invalid JSON value");
  } else {
    const auto ends_value = [&](size_t k) {
      return k == text.size() || is_json_space(text[k]) || text[k] == ',' || text[k] == ']' ||
             text[k] == '}';
    };
    // A number, read once; otherwise the token up to the next delimiter is a literal or wrong.
    const size_t number = json_number_length(text.substr(i));
    if (number > 0 && ends_value(i + number)) {
      i += number;
    } else {
      while (!ends_value(i))
        ++i;
      const std::string_view v = text.substr(start, i - start);
      if (v != "true" && v != "false" && v != "null")
        fail(line, "invalid JSON value '" + printable(v) + "'");
    }
  }
  return text.substr(start, i - start);
}

void JsonScanner::members(std::string_view text, size_t& i, size_t line, bool object) {
  const char close = object ? '}' : ']';
  while (true) {
    if (object) {
      skip_ws(text, i);
      if (i >= text.size() || text[i] != '"') fail(line, "expected a key in the JSON object");
      const size_t end = string_end(text, i, line);
      keys_.push_back(text.substr(i + 1, end - i - 2));
      i = end;
      skip_ws(text, i);
      if (i >= text.size() || text[i] != ':') fail(line, "expected ':' in the JSON object");
      ++i;
    }
    values_.push_back(value(text, i, line));
    skip_ws(text, i);
    if (i >= text.size()) fail(line, "unexpected end of JSON row");
    if (text[i] == ',') {
      ++i;
      continue;
    }
    if (text[i] != close) fail(line, fmt::format("expected ',' or '{}' in the JSON row", close));
    ++i;
    return;
  }
}

void JsonScanner::parse_row(std::string_view text, size_t line,
                            std::vector<std::string_view>& fields) {
  size_t i = 0;
  skip_ws(text, i);
  if (i >= text.size() || (text[i] != '[' && text[i] != '{'))
    fail(line, "expected a JSON array or object for each row");
  const bool object = text[i] == '{';
  ++i;
  values_.clear();
  keys_.clear();
  skip_ws(text, i);
  if (i < text.size() && text[i] == (object ? '}' : ']'))
    ++i;
  else
    members(text, i, line, object);
  skip_ws(text, i);
  if (i != text.size()) fail(line, "unexpected text after the JSON row");
  if (!object) {
    if (objects_) fail(line, "JSON rows mix arrays and objects");
    fields.assign(values_.begin(), values_.end());
    arrays_seen_ = true;
    return;
  }
  if (arrays_seen_) fail(line, "JSON rows mix arrays and objects");
  if (!objects_) {
    for (size_t k = 1; k < keys_.size(); ++k)
      if (std::find(keys_.begin(), keys_.begin() + k, keys_[k]) != keys_.begin() + k)
        throw ParseError(name_, line, std::string(keys_[k]), "duplicate key");
    objects_ = true;
    for (auto k : keys_) {
      names_.emplace_back(k);
      key_values_.push_back(
          json_string_value(text.substr(k.data() - text.data() - 1, k.size() + 2)));
    }
  }
  map_object(line, fields);
}

void JsonScanner::map_object(size_t line, std::vector<std::string_view>& fields) {
  fields.assign(names_.size(), std::string_view());
  seen_.assign(names_.size(), false);
  for (size_t k = 0; k < keys_.size(); ++k) {
    size_t idx = names_.size();
    if (k < names_.size() && names_[k] == keys_[k]) {
      idx = k;
    } else {
      for (size_t j = 0; j < names_.size(); ++j)
        if (names_[j] == keys_[k]) idx = j;
    }
    if (idx == names_.size())
      throw ParseError(name_, line, std::string(keys_[k]), "unexpected key (not in the first row)");
    if (seen_[idx]) throw ParseError(name_, line, std::string(keys_[k]), "duplicate key");
    seen_[idx] = true;
    fields[idx] = values_[k];
  }
  for (size_t j = 0; j < names_.size(); ++j)
    if (!seen_[j]) throw ParseError(name_, line, names_[j], "missing key");
}

}  // namespace rotkit::io
