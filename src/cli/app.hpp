#pragma once
/// The rotkit application: builds the CLI11 app from the command table, runs the chosen
/// subcommand and maps failures to exit codes (0 ok, 1 bad data or I/O error, 2 usage error).
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "io/line_reader.hpp"
#include "io/writer.hpp"

namespace rotkit::cli {

/// Where a run of rotkit reads and writes: the process's own streams and files (main), or
/// strings (tests, which so run the real command line in-process).
struct Environment {
  /// stdout, line-buffered when it is a terminal. Help, --version and every row go here.
  io::OutputSink& out;
  /// The text written to stderr, or nullptr for the process's stderr.
  std::string* err = nullptr;
  /// Whether stderr is a terminal: messages are then coloured (see colour_messages).
  bool stderr_is_terminal = false;
  /// Opens an input by path; "-" is stdin.
  std::function<std::unique_ptr<io::ByteSource>(const std::string&)> open = io::open_input;
};

/// Runs `rotkit ARGS` (args without the program name) in `env` and returns its exit status.
/// Every failure of the run is mapped to its message on stderr and its status here, and only
/// here; nothing but a bug (bad_alloc, a logic error) escapes.
int run(std::span<const std::string> args, Environment& env);

/// The process: ignores SIGPIPE (a closed stdout is EPIPE, exit status 0) and runs argv on the
/// process's stdin, stdout, stderr and files. A standard stream closed at start is an error
/// (exit 1): stdout or stderr at once, stdin when it is read; its number is held by /dev/null
/// so that no file opened later aliases it.
int main(int argc, char** argv);

}  // namespace rotkit::cli
