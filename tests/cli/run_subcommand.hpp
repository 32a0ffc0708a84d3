#pragma once
// Runs one subcommand the way rotkit's main does, but in memory: parses the arguments with CLI11
// and calls the runner on string sinks.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"

namespace rotkit::cli::testing {

struct RunResult {
  int status = 0;
  std::string out;
  std::string err;
};

/// args without the program name, e.g. {"show", "quat=1,0,0,0"}; `setup` registers the
/// subcommand args[0]. Parse errors and UsageError propagate.
inline RunResult run_subcommand(Runner (*setup)(CLI::App&), std::vector<std::string> args) {
  CLI::App app{"test", "rotkit"};
  CLI::App* sub = app.add_subcommand(args.at(0), "");
  Runner runner = setup(*sub);
  std::vector<const char*> argv = {"rotkit"};
  for (const auto& a : args)
    argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
  RunResult r;
  io::OutputSink sink(&r.out);
  Diagnostics diag(&r.err);
  Context ctx{sink, diag};
  r.status = runner(ctx);
  sink.flush();
  diag.finish();
  return r;
}

}  // namespace rotkit::cli::testing
