#include "writer.hpp"

#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <iterator>
#include <mutex>
#include <set>
#include <thread>

#include <unistd.h>

#include "errors.hpp"
#include "json_scanner.hpp"
#include "number.hpp"

namespace rotkit::io {

namespace {

// Every column of text output is this wide, whatever the data: a 19-digit timestamp and the
// longest shortest number (kShortestMax) fit, and output written in parts (by several
// processes) joins aligned.
constexpr size_t kTextWidth = kShortestMax;

void append(fmt::memory_buffer& b, std::string_view s) {
  b.append(s.data(), s.data() + s.size());
}

void append_json_string(fmt::memory_buffer& b, std::string_view s) {
  b.push_back('"');
  for (char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      b.push_back('\\');
      b.push_back(ch);
    } else if (c < 0x20) {
      fmt::format_to(std::back_inserter(b), "\\u{:04x}", c);
    } else {
      b.push_back(ch);
    }
  }
  b.push_back('"');
}

// End of the field of delimited text starting at line[i]: a quoted field runs to its closing
// quote (a doubled quote inside), then to the delimiter, as RecordReader splits.
size_t field_end(std::string_view line, size_t i, char d) {
  if (i < line.size() && line[i] == '"') {
    for (++i; i < line.size(); ++i) {
      if (line[i] != '"') continue;
      if (i + 1 < line.size() && line[i + 1] == '"') {
        ++i;
        continue;
      }
      ++i;
      break;
    }
  }
  const auto stop = [d](char c) { return d == ' ' ? (c == ' ' || c == '\t') : c == d; };
  while (i < line.size() && !stop(line[i]))
    ++i;
  return i;
}

// The fields of a line of delimited text (whitespace: runs of spaces and tabs separate).
std::vector<std::string_view> split_fields(std::string_view line, char d) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (true) {
    if (d == ' ') {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
        ++i;
      if (i >= line.size()) break;
    }
    const size_t end = field_end(line, i, d);
    out.push_back(line.substr(i, end - i));
    if (end >= line.size()) break;
    i = end + 1;
  }
  return out;
}

bool needs_quotes(std::string_view value, OutputFormat format, char delimiter) {
  const bool spaced = format != OutputFormat::csv;
  if (value.empty()) return spaced;
  if (value.front() == '#') return true;
  for (char c : value) {
    if (c == delimiter || c == '"' || c == ',' || c == ';' || c == '\t') return true;
    if (spaced && c == ' ') return true;
  }
  return false;
}

}  // namespace

std::string delimited_value(std::string_view field) {
  if (field.size() < 2 || field.front() != '"' || field.back() != '"') return std::string(field);
  std::string out;
  const std::string_view inner = field.substr(1, field.size() - 2);
  out.reserve(inner.size());
  for (size_t i = 0; i < inner.size(); ++i) {
    out.push_back(inner[i]);
    if (inner[i] == '"' && i + 1 < inner.size() && inner[i + 1] == '"') ++i;
  }
  return out;
}

void append_text_field(fmt::memory_buffer& out, std::string_view value, OutputFormat format,
                       char delimiter) {
  for (char ch : value) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\t') || c == 0x7f)
      throw UnwritableField(fmt::format(
          "the field holds a {} ('{}'), which a line of text output cannot hold; use --format "
          "json or jsonl",
          c == '\n' || c == '\r' ? "line break" : "control character", printable(value)));
  }
  if (!needs_quotes(value, format, delimiter)) {
    append(out, value);
    return;
  }
  out.push_back('"');
  for (char ch : value) {
    out.push_back(ch);
    if (ch == '"') out.push_back('"');
  }
  out.push_back('"');
}

std::vector<std::string> unique_keys(const std::vector<std::string>& names) {
  std::vector<std::string> keys = names;
  for (size_t i = 0; i < keys.size(); ++i)
    if (keys[i].empty()) keys[i] = fmt::format("field_{}", i + 1);
  std::set<std::string> taken(keys.begin(), keys.end());
  std::set<std::string> seen;
  for (std::string& key : keys) {
    if (seen.insert(key).second) continue;
    for (int k = 2;; ++k) {
      std::string candidate = fmt::format("{}_{}", key, k);
      if (taken.count(candidate) == 0) {
        key = std::move(candidate);
        break;
      }
    }
    taken.insert(key);
    seen.insert(key);
  }
  return keys;
}

/// The writer thread and the one block it may hold: the caller fills the next block meanwhile.
struct OutputSink::Async {
  std::thread thread;
  std::mutex m;
  std::condition_variable cv;
  bool busy = false;  ///< a block is handed over and not yet written
  bool stop = false;
  fmt::memory_buffer text;
  std::vector<Deferred> numbers;
  fmt::memory_buffer out;    ///< write_block's scratch (the caller's until the thread starts)
  std::exception_ptr error;  ///< a write error, kept: every later call rethrows it
};

OutputSink::OutputSink(int fd, bool line_buffered) : fd_(fd), line_buffered_(line_buffered) {}
OutputSink::OutputSink(std::string* target) : target_(target) {}
OutputSink::~OutputSink() {
  try {
    flush();
  } catch (...) {
    // Errors are reported by the explicit flush at the end of a run; a destructor stays quiet.
  }
  if (async_) stop_thread();
}

void OutputSink::stop_thread() {
  {
    std::lock_guard<std::mutex> lock(async_->m);
    async_->stop = true;
  }
  async_->cv.notify_all();
  if (async_->thread.joinable()) async_->thread.join();
}

void OutputSink::append_now(double x, int precision) {
  append_number(buf_, x, precision);
}

void OutputSink::set_async(bool on) {
  if (!on) {
    if (!async_) return;
    hand_over(true);  // everything handed over is written (or its error thrown)
    stop_thread();
    async_.reset();
    return;
  }
  if (async_ || target_) return;
  hand_over(true);
  async_ = std::make_unique<Async>();  // the thread starts with the first full block
}

void OutputSink::write_block(const fmt::memory_buffer& text, const std::vector<Deferred>& numbers,
                             fmt::memory_buffer& scratch) {
  if (numbers.empty()) {  // text only (a block-parallel run formats in its workers)
    write_all(text.data(), text.size());
    return;
  }
  scratch.clear();
  size_t pos = 0;
  for (const Deferred& d : numbers) {
    scratch.append(text.data() + pos, text.data() + d.offset);
    append_number(scratch, d.x, d.precision);
    pos = d.offset;
  }
  scratch.append(text.data() + pos, text.data() + text.size());
  write_all(scratch.data(), scratch.size());
}

void OutputSink::start_thread() {
  Async& a = *async_;
  a.thread = std::thread([this, &a] {
    std::unique_lock<std::mutex> lock(a.m);
    while (true) {
      a.cv.wait(lock, [&] { return a.busy || a.stop; });
      if (!a.busy) return;
      const bool failed = a.error != nullptr;
      lock.unlock();
      std::exception_ptr error;
      try {
        if (!failed) write_block(a.text, a.numbers, a.out);
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      if (error) a.error = error;
      a.busy = false;
      a.cv.notify_all();
    }
  });
}

void OutputSink::hand_over(bool wait) {
  if (async_ && !async_->thread.joinable() && wait) {
    // Everything fitted in one block (a short input, values from arguments): written here, the
    // thread would cost more to start than the block to format.
    Async& a = *async_;
    if (!a.error) {
      try {
        write_block(buf_, numbers_, a.out);
      } catch (...) {
        a.error = std::current_exception();  // kept, as the thread keeps its errors
      }
    }
    buf_.clear();
    numbers_.clear();
    if (a.error) std::rethrow_exception(a.error);
    return;
  }
  if (!async_) {
    if (target_) {
      target_->append(buf_.data(), buf_.size());
    } else {
      try {
        write_all(buf_.data(), buf_.size());
      } catch (...) {
        buf_.clear();  // after a write error nothing is written twice
        throw;
      }
    }
    buf_.clear();
    return;
  }
  Async& a = *async_;
  if (!a.thread.joinable()) start_thread();
  std::unique_lock<std::mutex> lock(a.m);
  a.cv.wait(lock, [&] { return !a.busy; });
  if (a.error) {
    buf_.clear();
    numbers_.clear();
    std::rethrow_exception(a.error);
  }
  if (buf_.size() > 0 || !numbers_.empty()) {
    std::swap(a.text, buf_);
    std::swap(a.numbers, numbers_);
    buf_.clear();
    numbers_.clear();
    a.busy = true;
    a.cv.notify_all();
  }
  if (!wait) return;
  a.cv.wait(lock, [&] { return !a.busy; });
  if (a.error) std::rethrow_exception(a.error);
}

void OutputSink::write_bytes(std::string_view bytes) {
  if (bytes.size() < kFlushAt) {
    buf_.append(bytes.data(), bytes.data() + bytes.size());
    row_done();
    return;
  }
  hand_over(true);
  if (target_)
    target_->append(bytes);
  else
    write_all(bytes.data(), bytes.size());
}

void OutputSink::write_all(const char* p, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd_, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      if (errno == EPIPE) throw BrokenPipe();
      throw WriteError(std::string("write error: ") + std::strerror(errno));
    }
    p += w;
    n -= static_cast<size_t>(w);
  }
}

bool parse_output_format(std::string_view n, OutputFormat& out) {
  if (n == "csv")
    out = OutputFormat::csv;
  else if (n == "tsv")
    out = OutputFormat::tsv;
  else if (n == "ssv")
    out = OutputFormat::ssv;
  else if (n == "json")
    out = OutputFormat::json;
  else if (n == "jsonl" || n == "ndjson")
    out = OutputFormat::jsonl;
  else if (n == "text")
    out = OutputFormat::text;
  else
    return false;
  return true;
}

RecordWriter::RecordWriter(OutputSink& sink, OutputOptions options)
    : sink_(sink), options_(options) {
  if (options_.format == OutputFormat::tsv) options_.delimiter = '\t';
  if (options_.format == OutputFormat::ssv) options_.delimiter = ' ';
  if (options_.format == OutputFormat::text) options_.delimiter = ' ';
}

void RecordWriter::raw_line(std::string_view line) {
  if (is_json()) return;
  auto& b = sink_.buffer();
  append(b, line);
  b.push_back('\n');
  sink_.row_done();
}

void RecordWriter::names_line(std::string_view prefix, const std::vector<std::string>& names) {
  if (is_json()) return;
  auto& b = sink_.buffer();
  // The alignment of whitespace-separated or text input is no part of another dialect's line.
  if (!same_dialect() && options_.format != OutputFormat::text)
    prefix.remove_prefix(std::min(prefix.find_first_not_of(" \t"), prefix.size()));
  append(b, prefix);
  fmt::memory_buffer name;
  for (size_t i = 0; i < names.size(); ++i) {
    name.clear();
    append_text_field(name, names[i], options_.format, options_.delimiter);
    if (options_.format == OutputFormat::text) {
      if (i > 0) b.push_back(' ');
      const size_t w = kTextWidth;
      const size_t pad = w > name.size() ? w - name.size() : 0;
      if (i == 0 && pad > prefix.size()) {
        for (size_t k = prefix.size(); k < pad; ++k)
          b.push_back(' ');
      } else if (i > 0) {
        for (size_t k = 0; k < pad; ++k)
          b.push_back(' ');
      }
    } else if (i > 0) {
      b.push_back(options_.delimiter);
    }
    b.append(name.data(), name.data() + name.size());
  }
  b.push_back('\n');
  sink_.row_done();
}

void RecordWriter::header_line(std::string_view line) {
  if (is_json()) return;
  if (same_dialect() || options_.input_delimiter == 0) {
    raw_line(line);
    return;
  }
  const size_t lead = std::min(line.find_first_not_of(" \t#"), line.size());
  std::vector<std::string> names;
  for (std::string_view f : split_fields(line.substr(lead), options_.input_delimiter))
    names.push_back(delimited_value(f));
  names_line(line.substr(0, lead), names);
}

void RecordWriter::begin_row() {
  auto& b = sink_.buffer();
  field_index_ = 0;
  if (options_.format == OutputFormat::json) append(b, rows_ == 0 ? "[\n" : ",\n");
  if (is_json()) b.push_back(names_.empty() ? '[' : '{');
}

void RecordWriter::separator() {
  auto& b = sink_.buffer();
  if (is_json()) {
    if (field_index_ > 0) b.push_back(',');
    if (!names_.empty()) {
      append_json_string(b, field_index_ < names_.size() ? std::string_view(names_[field_index_])
                                                         : std::string_view("?"));
      b.push_back(':');
    }
  } else if (field_index_ > 0) {
    b.push_back(options_.delimiter);
  }
  field_start_ = b.size();
}

void RecordWriter::pad_to_column(size_t start) {
  if (options_.format != OutputFormat::text) return;
  auto& b = sink_.buffer();
  const size_t len = b.size() - start;
  const size_t w = kTextWidth;
  if (len >= w) return;
  // Right-align: shift the field right by the padding.
  const size_t pad = w - len;
  b.resize(b.size() + pad);
  std::memmove(b.data() + start + pad, b.data() + start, len);
  std::memset(b.data() + start, ' ', pad);
}

void RecordWriter::raw_field(std::string_view text, bool json_text) {
  separator();
  auto& b = sink_.buffer();
  if (json_text) {
    if (is_json())
      append(b, text);
    else if (!text.empty() && text.front() == '"')
      append_text_field(b, json_string_value(text), options_.format, options_.delimiter);
    else  // a number, true, false, an object or an array as its JSON text; null as nothing
      append_text_field(b, text == "null" ? std::string_view() : text, options_.format,
                        options_.delimiter);
  } else if (same_dialect()) {
    append(b, text);
  } else {
    const std::string value = delimited_value(text);
    if (!is_json())
      append_text_field(b, value, options_.format, options_.delimiter);
    else if (is_json_number(value))
      append(b, value);
    else
      append_json_string(b, value);
  }
  pad_to_column(field_start_);
  ++field_index_;
}

void RecordWriter::check_field(std::string_view text, bool json_text) const {
  if (copies_verbatim(json_text)) return;
  fmt::memory_buffer scratch;
  if (json_text && !text.empty() && text.front() == '"')
    append_text_field(scratch, json_string_value(text), options_.format, options_.delimiter);
  else if (!json_text)
    append_text_field(scratch, delimited_value(text), options_.format, options_.delimiter);
}

void RecordWriter::number_field(double x) {
  separator();
  auto& b = sink_.buffer();
  if (is_json() && !std::isfinite(x)) {
    append(b, "null");
  } else if (options_.format == OutputFormat::text) {
    append_number(b, x, options_.precision);  // pad_to_column needs its width now
  } else {
    sink_.number(x, options_.precision);
  }
  pad_to_column(field_start_);
  ++field_index_;
}

void RecordWriter::end_row() {
  auto& b = sink_.buffer();
  if (is_json()) b.push_back(names_.empty() ? ']' : '}');
  if (options_.format != OutputFormat::json) b.push_back('\n');
  ++rows_;
  sink_.row_done();
}

void RecordWriter::finish() {
  if (finished_) return;
  finished_ = true;
  if (options_.format == OutputFormat::json) append(sink_.buffer(), rows_ == 0 ? "[]\n" : "\n]\n");
}

}  // namespace rotkit::io
