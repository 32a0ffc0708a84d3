#include "line_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "errors.hpp"

namespace rotkit::io {

namespace {

class FdSource : public ByteSource {
 public:
  FdSource(int fd, std::string name, bool owned) : fd_(fd), name_(std::move(name)), owned_(owned) {
    struct stat st;
    may_wait_ = !(::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode));
  }
  ~FdSource() override {
    if (owned_) ::close(fd_);
  }
  size_t read(char* buf, size_t n) override {
    while (true) {
      const ssize_t r = ::read(fd_, buf, n);
      if (r >= 0) return static_cast<size_t>(r);
      if (errno == EINTR) continue;
      throw InputError(name_ + ": read error: " + std::strerror(errno));
    }
  }
  bool may_wait() const override { return may_wait_; }

 private:
  int fd_;
  std::string name_;
  bool owned_;
  bool may_wait_;
};

class StringSource : public ByteSource {
 public:
  explicit StringSource(std::string text) : text_(std::move(text)) {}
  size_t read(char* buf, size_t n) override {
    const size_t k = std::min(n, text_.size() - pos_);
    std::memcpy(buf, text_.data() + pos_, k);
    pos_ += k;
    return k;
  }
  bool may_wait() const override { return false; }

 private:
  std::string text_;
  size_t pos_ = 0;
};

}  // namespace

std::unique_ptr<ByteSource> open_input(const std::string& path) {
  if (path == "-") return std::make_unique<FdSource>(0, "<stdin>", false);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": cannot open: " + std::strerror(errno));
  struct stat st;
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw InputError(path + ": is a directory");
  }
  return std::make_unique<FdSource>(fd, path, true);
}

std::unique_ptr<ByteSource> string_source(std::string text) {
  return std::make_unique<StringSource>(std::move(text));
}

LineReader::LineReader(std::unique_ptr<ByteSource> source, size_t block_size)
    : source_(std::move(source)), buf_(block_size * 2), block_size_(block_size) {}

bool LineReader::fill() {
  if (eof_) return false;
  if (begin_ > 0 && (end_ - begin_) < begin_) {
    std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (buf_.size() - end_ < block_size_)
    buf_.grow(std::max(buf_.size() * 2, end_ + block_size_), end_);
  const size_t n = source_->read(buf_.data() + end_, buf_.size() - end_);
  if (n == 0) {
    eof_ = true;
    return false;
  }
  end_ += n;
  return true;
}

bool LineReader::next(std::string_view& line) {
  while (true) {
    const char* start = buf_.data() + begin_;
    const void* nl = std::memchr(start + scanned_, '\n', end_ - begin_ - scanned_);
    if (nl != nullptr || (eof_ && end_ > begin_)) {
      size_t len = nl ? static_cast<const char*>(nl) - start : end_ - begin_;
      const size_t consumed = nl ? len + 1 : len;
      if (len > 0 && start[len - 1] == '\r') --len;
      line = std::string_view(start, len);
      if (at_start_) {
        at_start_ = false;
        if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
      }
      begin_ += consumed;
      scanned_ = 0;
      ++line_number_;
      return true;
    }
    if (eof_) return false;
    scanned_ = end_ - begin_;  // offsets from begin_ survive the compaction in fill()
    fill();  // at end of input, the loop runs once more to return a last unterminated line
  }
}

size_t LineReader::read_chunk(std::string& out, size_t target_bytes) {
  size_t lines = 0, appended = 0;
  while (appended < target_bytes) {
    const char* start = buf_.data() + begin_;
    const size_t avail = end_ - begin_;
    // The last newline within the bytes still wanted: everything up to it is whole lines. None
    // there: the line that crosses target_bytes, whole, when its newline is buffered.
    const size_t window = std::min(avail, target_bytes - appended);
    const char* last = nullptr;
    for (const char* p = start + window; p > start;) {
      --p;
      if (*p == '\n') {
        last = p;
        break;
      }
    }
    if (last == nullptr && avail > window)
      last = static_cast<const char*>(std::memchr(start + window, '\n', avail - window));
    if (last != nullptr) {
      const size_t n = static_cast<size_t>(last - start) + 1;
      out.append(start, n);
      for (const char* p = start; p < start + n;) {
        const void* nl = std::memchr(p, '\n', start + n - p);
        ++lines;
        p = static_cast<const char*>(nl) + 1;
      }
      begin_ += n;
      scanned_ = 0;
      appended += n;
      continue;
    }
    if (eof_) {
      if (avail > 0) {
        out.append(start, avail);
        out.push_back('\n');
        ++lines;
        begin_ = end_;
      }
      break;
    }
    fill();
  }
  line_number_ += lines;
  return lines;
}

std::string_view LineReader::peek() {
  if (begin_ == end_) {
    begin_ = end_ = 0;
    scanned_ = 0;
    fill();
  }
  if (at_start_) {  // the BOM, as in next(), even when the first bytes come one at a time
    while (end_ - begin_ < 3 && fill()) {
    }
    at_start_ = false;
    if (std::string_view(buf_.data() + begin_, end_ - begin_).substr(0, 3) == "\xEF\xBB\xBF")
      begin_ += 3;
    if (begin_ == end_) return peek();
  }
  return std::string_view(buf_.data() + begin_, end_ - begin_);
}

void LineReader::consume(size_t n) {
  begin_ += n;
  scanned_ = 0;
}

}  // namespace rotkit::io
