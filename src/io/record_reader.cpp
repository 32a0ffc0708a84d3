#include "record_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>

#include <fmt/format.h>

#include "errors.hpp"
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

// One past the closing quote of the quoted field at line[i] (a doubled quote inside is one
// quote), or the line's end.
size_t quoted_end(std::string_view line, size_t i) {
  for (++i; i < line.size(); ++i) {
    if (line[i] != '"') continue;
    if (i + 1 < line.size() && line[i + 1] == '"') {
      ++i;
      continue;
    }
    return i + 1;
  }
  return line.size();
}

// `c` occurs in `line` outside double quotes.
bool has_unquoted(std::string_view line, char c) {
  bool quoted = false;
  for (char ch : line) {
    if (ch == '"') quoted = !quoted;
    if (ch == c && !quoted) return true;
  }
  return false;
}

// A byte that makes a text line binary data unless the full check clears it: below 0x20 (a
// control character; tab is allowed) or 0x80 and above (UTF-8 to validate).
bool suspect(unsigned char c) {
  return c < 0x20 || c >= 0x80;
}

// What is binary in a line, the first problem in it, or empty: a NUL byte or invalid UTF-8, or
// a control character other than tab (the CR of a CRLF line end is not part of the line).
std::string binary_data_error(std::string_view s) {
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c != 0 && c < 0x20 && c != '\t')
      return fmt::format("binary data (control character 0x{:02X}) in the input", c);
    const size_t n = c != 0 && c < 0x80 ? 1 : utf8_sequence_length(s.substr(i));
    if (n == 0) return "binary data (a NUL byte or invalid UTF-8) in the input";
    i += n;
  }
  return {};
}

// Fast check for the common all-ASCII line, eight bytes at a time; a word with a byte below 0x20
// or >= 0x80 gets a byte-wise look, and a line with a suspect byte other than tab gets the full
// check (binary_data_error). Per 8-byte word x: a byte >= 0x80 sets its high bit in x; a byte
// below 0x20 (the lowest such one, which no borrow reaches) sets it in x - 0x20..20, and a borrow
// only starts at such a byte: no false negative, and a false positive only costs the byte-wise
// look.
bool line_is_text(std::string_view s) {
  constexpr uint64_t kSpaces = 0x2020202020202020, kHighs = 0x8080808080808080;
  const char* p = s.data();
  const size_t n = s.size();
  size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    uint64_t x;
    std::memcpy(&x, p + i, 8);
    if (((x - kSpaces) | x) & kHighs) {
      for (size_t k = i; k < i + 8; ++k) {
        const unsigned char c = static_cast<unsigned char>(p[k]);
        if (c != '\t' && suspect(c)) return binary_data_error(s).empty();
      }
    }
  }
  for (; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(p[i]);
    if (c != '\t' && suspect(c)) return binary_data_error(s).empty();
  }
  return true;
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
      json_(name_),
      format_(format),
      format_detected_(format == InputFormat::automatic),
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
      if (line[i] == '"') i = quoted_end(line, i);  // "a b": the spaces inside do not split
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
    if (i < line.size() && line[i] == '"') i = quoted_end(line, i);  // delimiters inside stay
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
  if (!line_is_text(line)) throw ParseError(name_, line_no, "", binary_data_error(line));
}

void RecordReader::check_json_text(std::string_view text, size_t line_no) const {
  // JSON text spans lines: its whitespace (newlines included) is the JSON scanner's to check.
  if (!is_text(text))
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
  // Delimiters inside quoted fields ("a;b" in a CSV row) are data, not the dialect's.
  if (has_unquoted(line, '\t'))
    format_ = InputFormat::tsv;
  else if (has_unquoted(line, ';'))
    format_ = InputFormat::semicolon;
  else if (has_unquoted(line, ','))
    format_ = InputFormat::csv;
  else
    format_ = InputFormat::whitespace;
}

bool RecordReader::next(Record& rec) {
  if (fatal_) return false;
  if (is_json()) return held_.empty() ? next_json(rec) : pop_held(rec);
  if (!started_) {
    started_ = true;
    read_leading_lines();
    if (is_json()) return held_.empty() ? next_json(rec) : pop_held(rec);
    take_field_names(first_data_pending_ ? std::string_view(first_data_) : std::string_view());
  }
  if (!held_.empty()) return pop_held(rec);
  if (first_data_pending_) {
    first_data_pending_ = false;
    rec.kind = Record::Kind::data;
    rec.line = first_data_line_;
    rec.text = first_data_;
    split(first_data_, rec.fields);
    return true;
  }
  std::string_view line;
  if (!read_line(line)) return false;
  classify_line(line, lines_.line_number(), rec);
  return true;
}

bool RecordReader::pop_held(Record& rec) {
  Held h = std::move(held_.front());
  held_.pop_front();
  if (!h.binary_error.empty()) throw ParseError(name_, h.line, "", h.binary_error);
  held_text_ = std::move(h.text);
  rec.kind = h.kind;
  rec.line = h.line;
  rec.text = held_text_;
  rec.fields.clear();
  return true;
}

void RecordReader::read_leading_lines() {
  // Leading header lines are held back until the first data row fixes the dialect.
  std::string_view line;
  int count = 0;    // header lines (with --header-lines N: every kind)
  int counted = 0;  // header lines other than '#' and blank lines
  while (read_line(line)) {
    const size_t no = lines_.line_number();
    if (!line_is_text(line)) {
      // Reported in its place, after the header lines before it, and the search goes on.
      held_.push_back(Held{Record::Kind::comment, no, std::string(), binary_data_error(line)});
      continue;
    }
    detect_json(line);
    if (is_json()) {
      begin_json(line, no);
      return;
    }
    const std::string_view t = trim(line);
    const bool comment = t.empty() || t.front() == '#';
    bool header;
    if (header_lines_ >= 0)
      header = count < header_lines_;
    else
      header = comment || (!looks_numeric(line) && !passes_data_row_test(line, no));
    if (!header && comment) {
      // After --header-lines N headers, blank and '#' lines are comments, as later on.
      held_.push_back(Held{Record::Kind::comment, no, std::string(line), {}});
      continue;
    }
    if (!header) {
      detect_from(line);
      first_data_.assign(line);
      first_data_line_ = no;
      first_data_pending_ = true;
      break;
    }
    held_.push_back(Held{Record::Kind::header, no, std::string(line), {}});
    ++count;
    if (!comment) ++counted;
    if (held_.size() > 10000)
      throw ParseError(name_, no, "",
                       "no numeric data in the first 10000 lines (use --header-lines N)");
  }
  if (!first_data_pending_ && header_lines_ < 0) check_data_found(counted);
  if (format_ == InputFormat::automatic) format_ = InputFormat::csv;
}

bool RecordReader::passes_data_row_test(std::string_view line, size_t no) {
  if (!data_row_test_) return false;
  const InputFormat format = format_;
  detect_from(line);
  take_field_names(line);
  Record candidate;
  candidate.kind = Record::Kind::data;
  candidate.line = no;
  candidate.text = line;
  split(line, candidate.fields);
  if (data_row_test_(candidate)) return true;
  format_ = format;
  names_.clear();
  titles_above_.clear();
  names_line_ = 0;
  names_prefix_.clear();
  return false;
}

void RecordReader::check_data_found(int header_count) const {
  if (header_count <= kMaxHeaderLinesWithoutData) return;
  for (const Held& h : held_)
    if (!h.binary_error.empty()) return;  // reported in its place, a more precise error
  size_t lines = 0;
  for (const Held& h : held_)
    if (h.kind == Record::Kind::header && !is_blank(h.text)) ++lines;
  throw ParseError(
      name_, 0, "",
      fmt::format("no data rows: {} lines read as headers; use --header-lines", lines));
}

void RecordReader::detect_json(std::string_view line) {
  if (format_ != InputFormat::automatic || header_lines_ >= 0 || is_blank(line)) return;
  if (!std::all_of(held_.begin(), held_.end(), [](const Held& h) { return is_blank(h.text); }))
    return;
  // JSON Lines start with a row; a JSON document with '[' and then a row (or nothing).
  const std::string_view t = trim(line);
  const std::string_view rest = trim(t.substr(1));
  if (t.front() == '{')
    format_ = InputFormat::jsonl;
  else if (t.front() == '[')
    format_ = rest.empty() || rest.front() == '[' || rest.front() == '{' || rest.front() == ']'
                  ? InputFormat::json
                  : InputFormat::jsonl;
}

void RecordReader::begin_json(std::string_view line, size_t no) {
  if (format_ == InputFormat::json) {
    json_.begin_document(line, no);
  } else {
    first_data_.assign(line);
    first_data_line_ = no;
    first_data_pending_ = true;
  }
  for (auto& h : held_)
    h.kind = Record::Kind::comment;  // blank lines before JSON
}

std::vector<std::string> RecordReader::header_fields(std::string_view text,
                                                     std::string* prefix) const {
  std::string_view t = text;
  const size_t lead = t.size() - t.substr(t.find_first_not_of(" \t")).size();
  t.remove_prefix(lead);
  std::string pre(text.substr(0, lead));
  if (!t.empty() && t.front() == '#') {
    t.remove_prefix(1);
    pre += '#';
    while (!t.empty() && t.front() == ' ') {
      pre += ' ';
      t.remove_prefix(1);
    }
  }
  if (prefix) *prefix = std::move(pre);
  std::vector<std::string_view> parts;
  split(t, parts);
  std::vector<std::string> names;
  for (auto p : parts) {
    p = trim(p);
    if (p.size() >= 2 && p.front() == '"' && p.back() == '"') {  // "k""q" is k"q
      std::string name;
      const std::string_view inner = p.substr(1, p.size() - 2);
      for (size_t i = 0; i < inner.size(); ++i) {
        name.push_back(inner[i]);
        if (inner[i] == '"' && i + 1 < inner.size() && inner[i + 1] == '"') ++i;
      }
      names.push_back(std::move(name));
      continue;
    }
    names.emplace_back(p);
  }
  while (!names.empty() && names.back().empty())
    names.pop_back();
  return names;
}

void RecordReader::take_field_names(std::string_view first_data) {
  names_.clear();
  titles_above_.clear();
  names_line_ = 0;
  names_prefix_.clear();
  auto it = held_.rbegin();
  while (it != held_.rend() && is_blank(it->text))
    ++it;
  if (it == held_.rend()) return;
  names_ = header_fields(it->text, &names_prefix_);
  names_line_ = it->line;
  if (format_detected_ && format_ == InputFormat::whitespace && !first_data.empty())
    fit_whitespace_names(it->text, first_data);
  // A grouped header ("Time (s);Vicon Orientation;;;" over ";W;X;Y;Z"): a field the names line
  // leaves empty is titled by the nearest header line above it that names it. Lines starting
  // with '#' above the names are comments ("# ground truth trajectory"), not titles.
  titles_above_.resize(names_.size());
  for (++it; it != held_.rend(); ++it) {
    const std::string_view t = trim(it->text);
    if (it->kind != Record::Kind::header || t.empty() || t.front() == '#') continue;
    const std::vector<std::string> above = header_fields(it->text, nullptr);
    for (size_t i = 0; i < above.size(); ++i) {
      if (i >= titles_above_.size()) titles_above_.resize(i + 1);
      if ((i >= names_.size() || names_[i].empty()) && titles_above_[i].empty())
        titles_above_[i] = above[i];
    }
  }
}

namespace {

// A header token that is only a unit in brackets or parentheses: "[ns]", "(s)", "[]", "[m/s]".
bool is_unit_token(std::string_view t) {
  return t.size() >= 2 &&
         ((t.front() == '[' && t.back() == ']') || (t.front() == '(' && t.back() == ')'));
}

}  // namespace

void RecordReader::fit_whitespace_names(std::string_view names_line, std::string_view first_data) {
  std::vector<std::string_view> data;
  split(first_data, data);
  if (names_.size() <= data.size() || data.empty()) return;
  if (data.size() == 1) {
    // One column: its name is the whole line after the prefix, spaces and all.
    names_.assign(1, std::string(trim(names_line.substr(names_prefix_.size()))));
    return;
  }
  // "# timestamp [ns] tx ty ...": a unit split off at its space belongs to the name before it,
  // when that makes the names as many as the first row's fields.
  std::vector<std::string> merged;
  for (const std::string& name : names_) {
    if (!merged.empty() && is_unit_token(name))
      merged.back() += " " + name;
    else
      merged.push_back(name);
  }
  if (merged.size() == data.size()) names_ = std::move(merged);
}

std::string_view RecordReader::field_title(size_t col) const {
  const std::vector<std::string>& names = field_names();
  if (col < names.size() && !names[col].empty()) return names[col];
  if (!is_json() && col < titles_above_.size()) return titles_above_[col];
  return {};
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
    size_t no;
    if (first_data_pending_) {
      first_data_pending_ = false;
      json_buf_ = first_data_;
      no = first_data_line_;
    } else {
      std::string_view line;
      if (!read_line(line)) return false;
      no = lines_.line_number();
      check_json_text(line, no);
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
  try {
    if (!json_.next_element(lines_, json_buf_, start_line)) return false;
  } catch (const ParseError&) {
    fatal_ = true;  // the document cannot go on
    throw;
  }
  parse_json_row(json_buf_, start_line, rec);
  return true;
}

void RecordReader::parse_json_row(std::string_view text, size_t line, Record& rec) {
  rec.kind = Record::Kind::data;
  rec.line = line;
  rec.text = text;
  rec.fields.clear();
  check_json_text(text, line);
  json_.parse_row(text, line, rec.fields);
}

}  // namespace rotkit::io
