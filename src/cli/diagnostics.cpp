#include "cli/diagnostics.hpp"

#include <cstdio>

#include <fmt/format.h>

namespace rotkit::cli {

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

void Diagnostics::warn(std::string_view located_what, std::string_view kind) {
  ++warnings_;
  auto it = counts_.find(kind);
  if (it == counts_.end()) it = counts_.emplace(std::string(kind), 0).first;
  if (++it->second <= kShown && !quiet_) emit(fmt::format("rotkit: warning: {}", located_what));
}

void Diagnostics::note(std::string_view what) {
  ++warnings_;
  if (!quiet_) emit(fmt::format("rotkit: warning: {}", what));
}

void Diagnostics::error(std::string_view located_what) {
  ++errors_;
  emit(fmt::format("rotkit: error: {}", located_what));
}

void Diagnostics::finish() {
  for (auto& [kind, n] : counts_) {
    if (n > kShown && !quiet_)
      emit(fmt::format("rotkit: warning: {} more rows: {} ({} in all)", n - kShown, kind, n));
    n = 0;
  }
}

}  // namespace rotkit::cli
