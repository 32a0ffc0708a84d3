#include "cli/diagnostics.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>

namespace rotkit::cli {

bool colour_messages(bool stderr_is_terminal) {
  if (!stderr_is_terminal) return false;
  const char* no_colour = std::getenv("NO_COLOR");
  if (no_colour && *no_colour) return false;
  const char* term = std::getenv("TERM");
  return term && *term && std::strcmp(term, "dumb") != 0;
}

std::string message_prefix(bool error, bool colour) {
  if (!colour) return error ? "rotkit: error: " : "rotkit: warning: ";
  return error ? "rotkit: \033[1;31merror:\033[0m " : "rotkit: \033[1;35mwarning:\033[0m ";
}

void Diagnostics::emit(std::string_view line) {
  if (capture_) {
    capture_->append(line);
    capture_->push_back('\n');
  } else {
    std::fwrite(line.data(), 1, line.size(), stderr);
    std::fputc('\n', stderr);
    std::fflush(stderr);
  }
}

void Diagnostics::replay_into(Diagnostics& to) {
  if (!recording_) return;
  recording_ = false;
  forward_ = &to;
  for (const Recorded& r : recorded_) {
    switch (r.call) {
      case Recorded::Call::warn:
        to.warn(r.text, r.kind);
        break;
      case Recorded::Call::note:
        to.note(r.text);
        break;
      case Recorded::Call::error:
        to.error(r.text);
        break;
      case Recorded::Call::line:
        to.line(r.text);
        break;
    }
  }
  recorded_.clear();
  for (const auto& [kind, n] : recorded_counts_)
    if (n > kShown) to.count_repeats(kind, n - kShown);
  recorded_counts_.clear();
}

void Diagnostics::count_repeats(const std::string& kind, size_t n) {
  if (forward_) return forward_->count_repeats(kind, n);
  if (recording_) {
    recorded_counts_[kind] += n;  // past kShown already: nothing more is kept
    return;
  }
  warnings_ += n;
  counts_[kind] += n;
}

void Diagnostics::line(std::string_view text) {
  if (forward_) return forward_->line(text);
  if (recording_) return recorded_.push_back({Recorded::Call::line, std::string(text), {}});
  emit(text);
}

void Diagnostics::warn(std::string_view located_what, std::string_view kind) {
  if (forward_) return forward_->warn(located_what, kind);
  if (recording_) {
    auto it = recorded_counts_.find(kind);
    if (it == recorded_counts_.end()) it = recorded_counts_.emplace(std::string(kind), 0).first;
    if (++it->second <= kShown)
      recorded_.push_back({Recorded::Call::warn, std::string(located_what), std::string(kind)});
    return;
  }
  ++warnings_;
  auto it = counts_.find(kind);
  if (it == counts_.end()) it = counts_.emplace(std::string(kind), 0).first;
  if (++it->second <= kShown && !quiet_)
    emit(message_prefix(false, colour_) + std::string(located_what));
}

void Diagnostics::note(std::string_view what) {
  if (forward_) return forward_->note(what);
  if (recording_) return recorded_.push_back({Recorded::Call::note, std::string(what), {}});
  ++warnings_;
  if (!quiet_) emit(message_prefix(false, colour_) + std::string(what));
}

void Diagnostics::error(std::string_view located_what) {
  if (forward_) return forward_->error(located_what);
  if (recording_)
    return recorded_.push_back({Recorded::Call::error, std::string(located_what), {}});
  ++errors_;
  emit(message_prefix(true, colour_) + std::string(located_what));
}

void Diagnostics::finish() {
  for (auto& [kind, n] : counts_) {
    if (n > kShown && !quiet_)
      emit(message_prefix(false, colour_) +
           fmt::format("{} more rows: {} ({} in all)", n - kShown, kind, n));
    n = 0;
  }
}

}  // namespace rotkit::cli
