#pragma once
/// Runs `rotkit ARGS` in-process through the real main path (cli::run): CLI11's parse, help and
/// usage errors, the subcommand, and the mapping of failures to stderr lines and exit statuses,
/// with stdin, the input files, stdout and stderr in strings.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "io/line_reader.hpp"

namespace rotkit::testing {

/// What one run wrote and returned.
struct Run {
  int status = 0;
  std::string out;
  std::string err;
};

/// The inputs of a run by path; "-" is stdin (empty input when it is not given).
using Files = std::map<std::string, std::string>;

/// Whether the run's stdout and stderr are terminals (stdout line-buffered, stderr coloured
/// unless TERM is dumb or NO_COLOR is set).
struct Terminals {
  bool out = false;
  bool err = false;
};

/// Runs `rotkit ARGS` (args without the program name) with `files` as its inputs. An input
/// that is not in `files` cannot be opened, with the message a missing file gets.
Run run_rotkit(const std::vector<std::string>& args, const Files& files = {},
               Terminals terminals = {});

/// Opens the inputs of a run; `out` is the stdout written so far (for sources that watch what
/// the run wrote before each read).
using Opener =
    std::function<std::unique_ptr<io::ByteSource>(const std::string& path, const std::string& out)>;

/// Runs `rotkit ARGS` with the inputs that `open` gives.
Run run_rotkit(const std::vector<std::string>& args, const Opener& open, Terminals terminals = {});

/// Writes `text` to the file `name` of a temporary folder of the test process (made on the first
/// call); returns its path.
std::string temp_file(const std::string& name, const std::string& text);

/// Opens the inputs as rotkit does (files on disk, which can be read twice), "-" as `stdin_text`.
Opener from_disk(std::string stdin_text = "");

/// The message of the last "rotkit: error: " line on stderr, without that prefix; "" if none.
std::string error_message(const Run& run);

}  // namespace rotkit::testing
