#include "writer.hpp"

#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <iterator>
#include <mutex>
#include <thread>

#include <unistd.h>

#include "errors.hpp"
#include "number.hpp"

namespace rotkit::io {

namespace {

constexpr size_t kTextWidth = 12;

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

}  // namespace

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
  if (async_) {
    {
      std::lock_guard<std::mutex> lock(async_->m);
      async_->stop = true;
    }
    async_->cv.notify_all();
    if (async_->thread.joinable()) async_->thread.join();
  }
}

void OutputSink::append_now(double x, int precision) {
  append_number(buf_, x, precision);
}

void OutputSink::set_async(bool on) {
  if (!on || async_ || target_) return;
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
  if (options_.format == OutputFormat::text) {
    options_.delimiter = ' ';
    if (options_.precision < 0) options_.precision = 6;
  }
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
  append(b, prefix);
  for (size_t i = 0; i < names.size(); ++i) {
    const size_t start = b.size();
    if (options_.format == OutputFormat::text) {
      if (i > 0) b.push_back(' ');
      const size_t w = std::max(kTextWidth, names[i].size());
      const size_t pad = w > names[i].size() ? w - names[i].size() : 0;
      if (i == 0 && pad > prefix.size()) {
        for (size_t k = prefix.size(); k < pad; ++k)
          b.push_back(' ');
      } else if (i > 0) {
        for (size_t k = 0; k < pad; ++k)
          b.push_back(' ');
      }
      (void)start;
    } else if (i > 0) {
      b.push_back(options_.delimiter);
    }
    append(b, names[i]);
  }
  b.push_back('\n');
  sink_.row_done();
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
  const size_t w =
      std::max(kTextWidth, field_index_ < names_.size() ? names_[field_index_].size() : size_t{0});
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
  if (is_json()) {
    if (json_text || is_json_number(text))
      append(b, text);
    else
      append_json_string(b, text);
  } else {
    if (json_text && text.size() >= 2 && text.front() == '"')
      text = text.substr(1, text.size() - 2);
    append(b, text);
  }
  pad_to_column(field_start_);
  ++field_index_;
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
