#include "record_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "number.hpp"
#include "utf8.hpp"

namespace rotkit::io {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && is_space(s.back()))
    s.remove_suffix(1);
  return s;
}

bool is_blank(std::string_view s) {
  return trim(s).empty();
}

// Fast check for the common all-ASCII line, eight bytes at a time; a line with a NUL byte or a
// byte >= 0x80 gets the full UTF-8 validation. Per 8-byte word x: a byte >= 0x80 sets its high
// bit in x; a zero byte (the lowest one, which no borrow reaches) sets it in x - 0x01..01, and a
// borrow only starts at a zero byte: no false negative, and a false positive only costs the
// full check.
bool line_is_text(std::string_view s) {
  constexpr uint64_t kOnes = 0x0101010101010101, kHighs = 0x8080808080808080;
  const char* p = s.data();
  const size_t n = s.size();
  size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    uint64_t x;
    std::memcpy(&x, p + i, 8);
    if (((x - kOnes) | x) & kHighs) return is_text(s);
  }
  for (; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(p[i]);
    if (c == 0 || c >= 0x80) return is_text(s);
  }
  return true;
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

}  // namespace

bool parse_input_format(std::string_view n, InputFormat& out) {
  if (n == "auto")
    out = InputFormat::automatic;
  else if (n == "csv")
    out = InputFormat::csv;
  else if (n == "semicolon" || n == "scsv")
    out = InputFormat::semicolon;
  else if (n == "tsv")
    out = InputFormat::tsv;
  else if (n == "ssv" || n == "whitespace")
    out = InputFormat::whitespace;
  else if (n == "json")
    out = InputFormat::json;
  else if (n == "jsonl" || n == "ndjson")
    out = InputFormat::jsonl;
  else
    return false;
  return true;
}

RecordReader::RecordReader(std::unique_ptr<ByteSource> source, std::string input_name,
                           InputFormat format, int header_lines)
    : lines_(std::move(source)),
      name_(std::move(input_name)),
      format_(format),
      header_lines_(header_lines) {}

char RecordReader::delimiter() const {
  switch (format_) {
    case InputFormat::semicolon:
      return ';';
    case InputFormat::tsv:
      return '\t';
    case InputFormat::whitespace:
      return ' ';
    default:
      return ',';
  }
}

void RecordReader::split(std::string_view line, std::vector<std::string_view>& fields) const {
  fields.clear();
  if (format_ == InputFormat::whitespace) {
    size_t i = 0;
    while (true) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
        ++i;
      if (i >= line.size()) break;
      const size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t')
        ++i;
      fields.push_back(line.substr(start, i - start));
    }
    return;
  }
  const char d = delimiter();
  size_t start = 0;
  while (true) {
    size_t i = start;
    if (i < line.size() && line[i] == '"') {  // quoted field: delimiters inside do not split
      ++i;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        ++i;
      }
    }
    const void* p = std::memchr(line.data() + i, d, line.size() - i);
    if (p == nullptr) {
      fields.push_back(line.substr(start));
      return;
    }
    const size_t end = static_cast<const char*>(p) - line.data();
    fields.push_back(line.substr(start, end - start));
    start = end + 1;
  }
}

bool RecordReader::read_line(std::string_view& line) {
  return lines_.next(line);
}

void RecordReader::check_text(std::string_view line, size_t line_no) const {
  if (!line_is_text(line))
    throw ParseError(name_, line_no, "", "binary data (a NUL byte or invalid UTF-8) in the input");
}

bool RecordReader::looks_numeric(std::string_view line) const {
  std::string_view t = trim(line);
  if (!t.empty() && t.front() == '"') t = trim(t.substr(1));  // a quoted first field: "1.5",...
  if (t.empty()) return false;
  const char c = t.front();
  if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.') return true;
  const auto starts = [&](std::string_view w) {
    if (t.size() < w.size()) return false;
    for (size_t i = 0; i < w.size(); ++i)
      if ((t[i] | 0x20) != w[i]) return false;
    return t.size() == w.size() || !std::isalpha(static_cast<unsigned char>(t[w.size()]));
  };
  return starts("nan") || starts("inf");
}

void RecordReader::detect_from(std::string_view line) {
  if (format_ != InputFormat::automatic) return;
  if (line.find('\t') != std::string_view::npos)
    format_ = InputFormat::tsv;
  else if (line.find(';') != std::string_view::npos)
    format_ = InputFormat::semicolon;
  else if (line.find(',') != std::string_view::npos)
    format_ = InputFormat::csv;
  else
    format_ = InputFormat::whitespace;
}

bool RecordReader::next(Record& rec) {
  if (fatal_) return false;
  const auto pop_held = [&] {
    Held h = std::move(held_.front());
    held_.pop_front();
    if (h.binary) check_text(std::string_view("\0", 1), h.line);  // throws
    held_text_ = std::move(h.text);
    rec.kind = h.kind;
    rec.line = h.line;
    rec.text = held_text_;
    rec.fields.clear();
    return true;
  };
  if (is_json()) return held_.empty() ? next_json(rec) : pop_held();
  if (!started_) {
    started_ = true;
    // Hold back leading header lines until the first data row fixes the dialect.
    std::string_view line;
    int count = 0;
    while (read_line(line)) {
      const size_t no = lines_.line_number();
      if (!line_is_text(line)) {
        // Reported in its place, after the header lines before it, and the search goes on.
        held_.push_back(Held{Record::Kind::comment, no, std::string(), true});
        continue;
      }
      const bool only_blank_held =
          std::all_of(held_.begin(), held_.end(), [](const Held& h) { return is_blank(h.text); });
      if (only_blank_held && format_ == InputFormat::automatic && header_lines_ < 0 &&
          !is_blank(line)) {
        // JSON Lines start with a row; a JSON document with '[' and then a row (or nothing).
        const std::string_view t = trim(line);
        const std::string_view rest = trim(t.substr(1));
        if (t.front() == '{')
          format_ = InputFormat::jsonl;
        else if (t.front() == '[')
          format_ =
              rest.empty() || rest.front() == '[' || rest.front() == '{' || rest.front() == ']'
                  ? InputFormat::json
                  : InputFormat::jsonl;
      }
      if (format_ == InputFormat::json || format_ == InputFormat::jsonl) {
        if (format_ == InputFormat::json) {
          json_pending_.assign(line);
          json_pending_ += '\n';
          json_pending_line_ = no;
        } else {
          first_data_.assign(line);
          first_data_line_ = no;
          first_data_pending_ = true;
        }
        for (auto& h : held_)
          h.kind = Record::Kind::comment;  // blank lines before JSON
        return held_.empty() ? next_json(rec) : pop_held();
      }
      const bool header = header_lines_ >= 0 ? count < header_lines_ : !looks_numeric(line);
      const std::string_view t = trim(line);
      if (!header && (t.empty() || t.front() == '#')) {
        // After --header-lines N headers, blank and '#' lines are comments, as later on.
        held_.push_back(Held{Record::Kind::comment, no, std::string(line)});
        continue;
      }
      if (!header) {
        detect_from(line);
        first_data_.assign(line);
        first_data_line_ = no;
        first_data_pending_ = true;
        break;
      }
      held_.push_back(Held{Record::Kind::header, no, std::string(line)});
      ++count;
      if (held_.size() > 10000)
        throw ParseError(name_, no, "",
                         "no numeric data in the first 10000 lines (use --header-lines N)");
    }
    if (format_ == InputFormat::automatic) format_ = InputFormat::csv;
    // Field names from the last non-blank header line.
    for (auto it = held_.rbegin(); it != held_.rend(); ++it) {
      if (is_blank(it->text)) continue;
      std::string_view t = it->text;
      const size_t lead = t.size() - t.substr(t.find_first_not_of(" \t")).size();
      t.remove_prefix(lead);
      names_prefix_ = std::string(it->text.substr(0, lead));
      if (!t.empty() && t.front() == '#') {
        t.remove_prefix(1);
        names_prefix_ += '#';
        while (!t.empty() && t.front() == ' ') {
          names_prefix_ += ' ';
          t.remove_prefix(1);
        }
      }
      std::vector<std::string_view> parts;
      split(t, parts);
      for (auto p : parts) {
        p = trim(p);
        if (p.size() >= 2 && p.front() == '"' && p.back() == '"') p = p.substr(1, p.size() - 2);
        names_.emplace_back(p);
      }
      while (!names_.empty() && names_.back().empty())
        names_.pop_back();
      names_line_ = it->line;
      break;
    }
  }
  if (!held_.empty()) return pop_held();
  std::string_view line;
  size_t no;
  if (first_data_pending_) {
    first_data_pending_ = false;
    line = first_data_;
    no = first_data_line_;
  } else {
    if (!read_line(line)) return false;
    no = lines_.line_number();
    classify_line(line, no, rec);
    return true;
  }
  rec.kind = Record::Kind::data;
  rec.line = no;
  rec.text = line;
  split(line, rec.fields);
  return true;
}

void RecordReader::classify_line(std::string_view line, size_t no, Record& rec) const {
  check_text(line, no);
  rec.line = no;
  rec.text = line;
  const std::string_view t = trim(line);
  if (t.empty() || t.front() == '#') {
    rec.kind = Record::Kind::comment;
    rec.fields.clear();
    return;
  }
  rec.kind = Record::Kind::data;
  split(line, rec.fields);
}

size_t RecordReader::read_chunk(std::string& out, size_t target_bytes, size_t& first_line) {
  if (fatal_ || is_json() || first_data_pending_ || !held_.empty()) return 0;
  first_line = lines_.line_number() + 1;
  return lines_.read_chunk(out, target_bytes);
}

bool RecordReader::next_json(Record& rec) {
  if (format_ == InputFormat::jsonl) {
    std::string_view line;
    size_t no;
    if (first_data_pending_) {
      first_data_pending_ = false;
      json_buf_ = first_data_;
      no = first_data_line_;
    } else {
      if (!read_line(line)) return false;
      no = lines_.line_number();
      check_text(line, no);
      if (is_blank(line)) {
        rec.kind = Record::Kind::comment;
        rec.line = no;
        rec.text = line;
        rec.fields.clear();
        return true;
      }
      json_buf_.assign(line);
    }
    parse_json_row(json_buf_, no, rec);
    return true;
  }
  size_t start_line = 0;
  if (!next_json_document_element(json_buf_, start_line)) return false;
  parse_json_row(json_buf_, start_line, rec);
  return true;
}

void RecordReader::fail_document(std::string input, size_t line, std::string field,
                                 const std::string& what) {
  fatal_ = true;
  throw ParseError(std::move(input), line, std::move(field), what);
}

bool RecordReader::next_json_document_element(std::string& element, size_t& start_line) {
  // A small state machine over the bytes of a JSON document `[ row, row, ... ]`, so that a
  // document of any size, on one line or many, is read in constant memory.
  element.clear();
  bool from_pending = !json_pending_.empty();
  while (true) {
    std::string_view chunk;
    if (from_pending) {
      chunk = json_pending_;
    } else {
      chunk = lines_.peek();
      if (chunk.empty()) {
        // Named: the line where the unfinished row starts, else the last line with text.
        if (!json_done_)
          fail_document(name_, !element.empty() ? start_line : json_last_line_, "",
                        json_doc_started_ ? "unexpected end of JSON input (truncated document)"
                                          : "empty JSON input");
        return false;
      }
    }
    size_t i = 0;
    bool got = false;
    for (; i < chunk.size(); ++i) {
      const char c = chunk[i];
      if (c == '\n') ++json_pending_line_;
      if (json_depth_ == 0 || (json_depth_ == 1 && !json_in_string_)) {
        if (is_space(c)) {
          if (!element.empty()) element += c;
          continue;
        }
        json_last_line_ = json_pending_line_;
        if (json_depth_ == 0) {
          if (json_done_)
            fail_document(name_, json_pending_line_, "", "unexpected text after the JSON array");
          if (c != '[') fail_document(name_, json_pending_line_, "", "expected a JSON array");
          json_doc_started_ = true;
          json_depth_ = 1;
          continue;
        }
        if (c == ',' || c == ']') {
          if (element.empty() && (c == ',' || json_expect_element_))
            fail_document(name_, json_pending_line_, "",
                          fmt::format("unexpected '{}' in the JSON array", c));
          json_expect_element_ = c == ',';
          if (c == ']') {
            json_depth_ = 0;
            json_done_ = true;
          }
          if (!element.empty()) {
            ++i;
            got = true;
            break;
          }
          continue;
        }
      }
      if (element.empty()) start_line = json_pending_line_;
      element += c;
      if (json_in_string_) {
        if (json_escape_)
          json_escape_ = false;
        else if (c == '\\')
          json_escape_ = true;
        else if (c == '"')
          json_in_string_ = false;
      } else if (c == '"') {
        json_in_string_ = true;
      } else if (c == '[' || c == '{') {
        ++json_depth_;
      } else if (c == ']' || c == '}') {
        --json_depth_;
      }
    }
    if (from_pending) {
      json_pending_.erase(0, i);
      from_pending = !json_pending_.empty();
    } else {
      lines_.consume(i);
    }
    if (got) return true;
  }
}

void RecordReader::parse_json_row(std::string_view text, size_t line, Record& rec) {
  rec.kind = Record::Kind::data;
  rec.line = line;
  rec.text = text;
  rec.fields.clear();
  check_text(text, line);
  const auto fail = [&](const std::string& what) { throw ParseError(name_, line, "", what); };
  size_t i = 0;
  const auto skip_ws = [&] {
    while (i < text.size() && is_space(text[i]))
      ++i;
  };
  // Scans one JSON value at i; returns its text.
  const auto value = [&]() -> std::string_view {
    skip_ws();
    if (i >= text.size()) fail("unexpected end of JSON row");
    const size_t start = i;
    const char c = text[i];
    if (c == '"') {
      const char* bad;
      const size_t end = scan_json_string(text, i, bad);
      if (end == std::string_view::npos) fail("unterminated JSON string");
      if (bad) fail(bad);
      i = end;
    } else if (c == '[' || c == '{') {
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
          ++i;
          break;
        }
      }
      if (depth != 0) fail("unexpected end of JSON row");
      if (!nlohmann::json::accept(text.substr(start, i - start))) fail("invalid JSON value");
    } else {
      while (i < text.size() && !is_space(text[i]) && text[i] != ',' && text[i] != ']' &&
             text[i] != '}')
        ++i;
      const std::string_view v = text.substr(start, i - start);
      if (v != "true" && v != "false" && v != "null" && !is_json_number(v))
        fail("invalid JSON value '" + printable(v) + "'");
    }
    return text.substr(start, i - start);
  };
  skip_ws();
  if (i >= text.size() || (text[i] != '[' && text[i] != '{'))
    fail("expected a JSON array or object for each row");
  const bool object = text[i] == '{';
  const char close = object ? '}' : ']';
  ++i;
  scratch_.clear();
  scratch_keys_.clear();
  skip_ws();
  if (i < text.size() && text[i] == close) {
    ++i;
  } else {
    while (true) {
      if (object) {
        skip_ws();
        if (i >= text.size() || text[i] != '"') fail("expected a key in the JSON object");
        const char* bad;
        const size_t end = scan_json_string(text, i, bad);
        if (end == std::string_view::npos) fail("unterminated JSON string");
        if (bad) fail(bad);
        scratch_keys_.push_back(text.substr(i + 1, end - i - 2));
        i = end;
        skip_ws();
        if (i >= text.size() || text[i] != ':') fail("expected ':' in the JSON object");
        ++i;
      }
      scratch_.push_back(value());
      skip_ws();
      if (i >= text.size()) fail("unexpected end of JSON row");
      if (text[i] == ',') {
        ++i;
        continue;
      }
      if (text[i] != close) fail(fmt::format("expected ',' or '{}' in the JSON row", close));
      ++i;
      break;
    }
  }
  skip_ws();
  if (i != text.size()) fail("unexpected text after the JSON row");
  if (!object) {
    if (!names_.empty() || json_objects_) fail("JSON rows mix arrays and objects");
    rec.fields.assign(scratch_.begin(), scratch_.end());
    json_arrays_seen_ = true;
    return;
  }
  if (json_arrays_seen_) fail("JSON rows mix arrays and objects");
  if (!json_objects_) {
    for (size_t k = 1; k < scratch_keys_.size(); ++k)
      if (std::find(scratch_keys_.begin(), scratch_keys_.begin() + k, scratch_keys_[k]) !=
          scratch_keys_.begin() + k)
        throw ParseError(name_, line, std::string(scratch_keys_[k]), "duplicate key");
    json_objects_ = true;
    for (auto k : scratch_keys_)
      names_.emplace_back(k);
  }
  // Fields in the first row's key order.
  rec.fields.assign(names_.size(), std::string_view());
  std::vector<bool>& seen = json_seen_;
  seen.assign(names_.size(), false);
  for (size_t k = 0; k < scratch_keys_.size(); ++k) {
    size_t idx = names_.size();
    if (k < names_.size() && names_[k] == scratch_keys_[k]) {
      idx = k;
    } else {
      for (size_t j = 0; j < names_.size(); ++j)
        if (names_[j] == scratch_keys_[k]) idx = j;
    }
    if (idx == names_.size())
      throw ParseError(name_, line, std::string(scratch_keys_[k]),
                       "unexpected key (not in the first row)");
    if (seen[idx]) throw ParseError(name_, line, std::string(scratch_keys_[k]), "duplicate key");
    seen[idx] = true;
    rec.fields[idx] = scratch_[k];
  }
  for (size_t j = 0; j < names_.size(); ++j)
    if (!seen[j]) throw ParseError(name_, line, names_[j], "missing key");
}

}  // namespace rotkit::io
