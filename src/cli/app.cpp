#include "cli/app.hpp"

#include <csignal>
#include <cstdio>
#include <map>

#include <unistd.h>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/introspect.hpp"
#include "io/errors.hpp"

namespace rotkit::cli {

namespace {

const Command kCommands[] = {
    {"convert", "Convert rotations between representations", setup_convert},
    {"compose", "Multiply rotations and poses (A B C: C acts first), or every row", setup_compose},
    {"slerp", "Interpolate two rotations, or keyframes at query times", setup_slerp},
    {"inverse", "Invert rotations and poses", setup_inverse},
    {"apply", "Rotate (and translate) 3-vectors by one rotation or each row's", setup_apply},
    {"mean", "Average rotations (chordal L2 mean), optionally weighted", setup_mean},
    {"integrate", "Integrate gyroscope rates (time, wx, wy, wz rows) to orientations",
     setup_integrate},
    {"diff", "Angle between two orientation streams, row by row or by time", setup_diff},
    {"show", "Print one rotation in every representation at once", setup_show},
    {"random", "Draw uniformly distributed random rotations, reproducibly", setup_random},
    {"__commands", "List subcommands and options (for completions)", setup_commands_dump},
};

void print_error(std::string_view what) {
  const std::string line = fmt::format("{}{}\n", message_prefix(true, stderr_in_colour()), what);
  std::fwrite(line.data(), 1, line.size(), stderr);
}

}  // namespace

std::span<const Command> commands() {
  return kCommands;
}

int main(int argc, char** argv) {
  std::signal(SIGPIPE, SIG_IGN);  // a closed stdout shows up as EPIPE from write(2)
  CLI::App app{
      "rotkit: 3D rotations from the command line: convert, compose, interpolate and "
      "integrate rotations in any representation.",
      "rotkit"};
  app.set_version_flag("-V,--version", fmt::format("rotkit {}", ROTKIT_VERSION));
  app.require_subcommand(0, 1);
  // Only the subcommand named first has its options built (the others are listed by name and
  // summary): building every option of every subcommand was a third of a one-row run. Anything
  // else first (help, --version, an option, a typo) builds all of them, for help and errors.
  const std::string_view first = argc > 1 ? argv[1] : "";
  bool only_first = false;
  for (const Command& c : commands())
    only_first = only_first || (first == c.name && first != "__commands");
  std::map<const CLI::App*, Runner> runners;
  for (const Command& c : commands()) {
    CLI::App* sub = app.add_subcommand(c.name, c.summary);
    if (!only_first || first == c.name) runners[sub] = c.setup(*sub);
  }
  std::string help_topic;
  CLI::App* help = app.add_subcommand("help", "Show help for a subcommand");
  help->add_option("command", help_topic, "Subcommand")->type_name("CMD");
  app.footer("Run 'rotkit help CMD' or 'rotkit CMD --help' for a subcommand's options.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string explained = explain_usage_error(app, e, argc, argv);
    print_error(explained.empty() ? e.what() : explained);
    std::fputs("Run 'rotkit --help' for usage.\n", stderr);
    return 2;
  }
  if (help->parsed() || app.get_subcommands().empty()) {
    if (help_topic.empty()) {
      std::fputs(app.help().c_str(), stdout);
      return 0;
    }
    for (const auto& [sub, runner] : runners) {
      if (sub->get_name() == help_topic) {
        std::fputs(sub->help().c_str(), stdout);
        return 0;
      }
    }
    print_error(fmt::format("help: unknown subcommand '{}'{}", help_topic,
                            did_you_mean(help_topic, subcommand_names(app))));
    return 2;
  }
  CLI::App* chosen = app.get_subcommands().front();
  io::OutputSink out(1, isatty(1) == 1);
  Diagnostics diag;
  Context ctx{out, diag};
  int status = 0;
  try {
    status = runners.at(chosen)(ctx);
    out.flush();
    diag.finish();
  } catch (const io::BrokenPipe&) {
    return 0;
  } catch (const io::WriteError& e) {
    print_error(e.what());
    return 1;
  } catch (const io::ParseError& e) {
    try {
      out.flush();
    } catch (const io::BrokenPipe&) {
    } catch (const io::WriteError&) {
    }
    diag.finish();
    print_error(e.located());
    return 1;
  } catch (const io::InputError& e) {
    out.flush();
    diag.finish();
    print_error(e.what());
    return 1;
  } catch (const UsageError& e) {
    print_error(e.what());
    return 2;
  }
  return status;
}

}  // namespace rotkit::cli
