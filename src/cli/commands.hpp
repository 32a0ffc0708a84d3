#pragma once
/// The command table: one entry per subcommand, the single source of the subcommand list for
/// the CLI, `rotkit help`, the man-page check and the shell completions.
#include <functional>
#include <memory>
#include <span>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/options.hpp"

namespace rotkit::cli {

/// Runs a parsed subcommand; returns the exit status.
using Runner = std::function<int(Context&)>;

/// The end of a subcommand's setup: --help's `footer`, and the runner of `run` on the options
/// `o` the setup registered (the runner owns them).
template <class Options>
Runner finish_setup(CLI::App& app, const std::string& footer, std::shared_ptr<Options> o,
                    int (*run)(const Options&, Context&)) {
  app.footer(footer);
  return [o, run](Context& ctx) { return run(*o, ctx); };
}

/// The footer of a subcommand that reads and writes rotations: kRepresentationHelp, then
/// `examples`.
inline std::string stream_footer(const char* examples) {
  return std::string(kRepresentationHelp) + "\n" + examples;
}

struct Command {
  const char* name;
  const char* summary;
  /// Registers the subcommand's options on `app` and returns its runner (which owns them).
  Runner (*setup)(CLI::App& app);
};

std::span<const Command> commands();

// One function per subcommand file.
Runner setup_convert(CLI::App& app);
Runner setup_compose(CLI::App& app);
Runner setup_slerp(CLI::App& app);
Runner setup_inverse(CLI::App& app);
Runner setup_apply(CLI::App& app);
Runner setup_mean(CLI::App& app);
Runner setup_integrate(CLI::App& app);
Runner setup_diff(CLI::App& app);
Runner setup_show(CLI::App& app);
Runner setup_random(CLI::App& app);
Runner setup_ape(CLI::App& app);
Runner setup_rpe(CLI::App& app);
Runner setup_align(CLI::App& app);
Runner setup_fuse(CLI::App& app);
Runner setup_plot(CLI::App& app);
/// The hidden `__commands` listing (cli/introspect.hpp).
Runner setup_commands_dump(CLI::App& app);

}  // namespace rotkit::cli
