#pragma once
// Runs one subcommand in memory the way rotkit's main does, with its inputs given as strings:
// ctx.open returns an io::string_source for each named input ("-" is stdin), and an
// io::ParseError becomes exit status 1 with main's one-line message appended to err.
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "io/errors.hpp"

namespace rotkit::cli::testing {

struct InputRun {
  int status = 0;
  std::string out;
  std::string err;
};

/// args without the program name, e.g. {"integrate", "-i", "gyro.csv"}; inputs maps each path
/// to its content. Parse errors and UsageError propagate.
inline InputRun run_with_inputs(Runner (*setup)(CLI::App&), std::vector<std::string> args,
                                std::map<std::string, std::string> inputs) {
  CLI::App app{"test", "rotkit"};
  CLI::App* sub = app.add_subcommand(args.at(0), "");
  Runner runner = setup(*sub);
  std::vector<const char*> argv = {"rotkit"};
  for (const auto& a : args)
    argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
  InputRun r;
  io::OutputSink sink(&r.out);
  Diagnostics diag(&r.err);
  Context ctx{sink, diag};
  ctx.open = [&inputs](const std::string& path) -> std::unique_ptr<io::ByteSource> {
    const auto it = inputs.find(path);
    if (it == inputs.end()) throw io::InputError(path + ": no such file");
    return io::string_source(it->second);
  };
  try {
    r.status = runner(ctx);
  } catch (const io::ParseError& e) {
    sink.flush();
    diag.finish();
    r.err += "rotkit: error: " + e.located() + "\n";
    r.status = 1;
    return r;
  }
  sink.flush();
  diag.finish();
  return r;
}

}  // namespace rotkit::cli::testing
