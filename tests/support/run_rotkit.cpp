#include "support/run_rotkit.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "cli/app.hpp"
#include "io/errors.hpp"
#include "io/writer.hpp"

namespace rotkit::testing {

Run run_rotkit(const std::vector<std::string>& args, const Opener& open, Terminals terminals) {
  Run r;
  {  // the sink's destructor flushes what a usage error left unwritten, as at the process's exit
    io::OutputSink out(&r.out);
    out.set_line_buffered(terminals.out);
    cli::Environment env{out};
    env.err = &r.err;
    env.stderr_is_terminal = terminals.err;
    env.open = [&](const std::string& path) { return open(path, r.out); };
    r.status = cli::run(args, env);
  }
  return r;
}

Run run_rotkit(const std::vector<std::string>& args, const Files& files, Terminals terminals) {
  const Opener open = [&files](const std::string& path, const std::string&) {
    const auto it = files.find(path);
    if (it != files.end()) return io::string_source(it->second);
    if (path == "-") return io::string_source("");
    throw io::InputError(path + ": cannot open: " + std::strerror(ENOENT));
  };
  return run_rotkit(args, open, terminals);
}

namespace {

/// The test process's own temporary folder, removed with its files when the process ends.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "rotkit_test_XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace

std::string temp_file(const std::string& name, const std::string& text) {
  static const ScratchFolder folder;
  const std::filesystem::path path = folder.path() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

Opener from_disk(std::string stdin_text) {
  return [stdin_text = std::move(stdin_text)](const std::string& path, const std::string&) {
    return path == "-" ? io::string_source(stdin_text) : io::open_input(path);
  };
}

std::string error_message(const Run& run) {
  static const std::string prefix = "rotkit: error: ";
  const size_t at = run.err.rfind(prefix);
  if (at == std::string::npos || (at > 0 && run.err[at - 1] != '\n')) return "";
  const size_t end = run.err.find('\n', at);
  return run.err.substr(at + prefix.size(),
                        end == std::string::npos ? end : end - at - prefix.size());
}

}  // namespace rotkit::testing
