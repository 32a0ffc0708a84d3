#include "cli/app.hpp"

#include <algorithm>
#include <cctype>
#include <csignal>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

#include <cerrno>

#include <fcntl.h>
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
    {"ape", "Absolute pose error of an estimated trajectory against a reference (evo's APE)",
     setup_ape},
    {"rpe", "Relative pose error of an estimated trajectory against a reference (evo's RPE)",
     setup_rpe},
    {"align", "Align a trajectory onto a reference (Umeyama), or vectors b onto a (--vectors)",
     setup_align},
    {"fuse", "Orientation from gyroscope + accelerometer (+ magnetometer) rows: attitude filters",
     setup_fuse},
    {"plot", "Draw rows (or trajectories seen from above) as an SVG picture", setup_plot},
    {"__commands", "List subcommands and options (for completions)", setup_commands_dump},
};

/// `rotkit help [TOPIC]`: the app's help, or the named subcommand's. Throws UsageError for an
/// unknown topic.
std::string help_text(const CLI::App& app, const std::map<const CLI::App*, Runner>& runners,
                      const std::string& topic) {
  if (topic.empty()) return app.help();
  for (const auto& [sub, runner] : runners)
    if (sub->get_name() == topic) return sub->help(app.get_name());  // "Usage: rotkit CMD ..."
  throw UsageError(fmt::format("help: unknown subcommand '{}'{}", topic,
                               did_you_mean(topic, subcommand_names(app))));
}

/// Writes what is left in `out` after a data or input error; a write error now adds nothing to
/// the message about the data.
void flush_quietly(io::OutputSink& out) {
  try {
    out.flush();
  } catch (const io::BrokenPipe&) {
  } catch (const io::WriteError&) {
  }
}

/// Which of the standard file descriptors 0, 1, 2 were closed when the process started.
struct ClosedStreams {
  bool in = false, out = false, err = false;
};

/// Checks fds 0-2 (fcntl F_GETFD) and opens /dev/null on each closed one, so that no file
/// opened later gets its number and is read as stdin or written as stdout (`diff FILE -` with
/// stdin closed would otherwise read FILE twice). Returns which were closed.
ClosedStreams guard_standard_streams() {
  ClosedStreams closed;
  bool* const flags[3] = {&closed.in, &closed.out, &closed.err};
  for (int fd = 0; fd < 3; ++fd) {
    if (fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    *flags[fd] = true;
    // The lowest free number: fd itself, since the lower ones are open by now.
    const int got = ::open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
    if (got >= 0 && got != fd) {
      ::dup2(got, fd);
      ::close(got);
    }
  }
  return closed;
}

/// CLI11 ends a vector positional at `--`, so `rotkit compose A -- -0.5,0.5,0.5,0.5` would find
/// its second rotation unexpected. A `--` after the subcommand's name that only precedes words
/// CLI11 reads as positionals anyway (a word without a leading dash, `-`, or a negative number)
/// means nothing else and is dropped; before a word that starts like an option it is kept.
void drop_redundant_separator(std::vector<const char*>& argv) {
  const auto positional_anyway = [](std::string_view a) {
    return a == "-" || !a.starts_with('-') ||
           (a.size() > 1 && std::isdigit(static_cast<unsigned char>(a[1])));
  };
  // argv[0] is the program, argv[1] the subcommand.
  for (std::size_t i = 2; i < argv.size(); ++i) {
    if (std::string_view(argv[i]) != "--") continue;
    if (std::all_of(argv.begin() + static_cast<std::ptrdiff_t>(i) + 1, argv.end(),
                    positional_anyway))
      argv.erase(argv.begin() + static_cast<std::ptrdiff_t>(i));
    return;
  }
}

}  // namespace

std::span<const Command> commands() {
  return kCommands;
}

int run(std::span<const std::string> args, Environment& env) {
  CLI::App app{
      "rotkit: 3D rotations from the command line: convert, compose, interpolate and "
      "integrate rotations in any representation.",
      "rotkit"};
  app.set_version_flag("-V,--version", fmt::format("rotkit {}", ROTKIT_VERSION));
  app.formatter(usage_formatter());  // before the subcommands, which take their parent's
  app.require_subcommand(0, 1);
  // Only the subcommand named first has its options built (the others are listed by name and
  // summary), so that a one-row run does not pay for every subcommand's options. Anything else
  // first (help, --version, an option, a typo) builds all of them, for help and errors.
  const std::string_view first = args.empty() ? "" : std::string_view(args.front());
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

  std::vector<const char*> argv{"rotkit"};
  for (const std::string& a : args)
    argv.push_back(a.c_str());
  drop_redundant_separator(argv);
  const int argc = static_cast<int>(argv.size());
  Diagnostics diag(env.err, colour_messages(env.stderr_is_terminal));
  try {
    std::string text;  // help or the version, for stdout
    try {
      app.parse(argc, argv.data());
    } catch (const CLI::Success& e) {  // --help, --help-all, --version
      std::ostringstream printed;
      app.exit(e, printed, printed);
      text = printed.str();
    }
    int status = 0;
    if (text.empty() && (help->parsed() || app.get_subcommands().empty())) {
      text = help_text(app, runners, help_topic);
    } else if (text.empty()) {
      Context ctx{env.out, diag};
      ctx.open = env.open;
      status = runners.at(app.get_subcommands().front())(ctx);
    }
    env.out.buffer().append(text.data(), text.data() + text.size());
    env.out.flush();
    diag.finish();
    return status;
  } catch (const CLI::ParseError& e) {
    // Said of the subcommand it was parsing, with that subcommand's help.
    const std::vector<CLI::App*> subs = app.get_subcommands();
    const std::string sub = subs.empty() || subs.front() == help ? "" : subs.front()->get_name();
    diag.error(explain_usage_error(app, e, argc, argv.data(), sub));
    diag.line(sub.empty() ? "Run 'rotkit --help' for usage."
                          : fmt::format("Run 'rotkit {} --help' for usage.", sub));
    return 2;
  } catch (const UsageError& e) {
    diag.error(e.what());
    return 2;
  } catch (const io::BrokenPipe&) {
    return 0;
  } catch (const io::WriteError& e) {
    diag.error(e.what());
    return 1;
  } catch (const io::ParseError& e) {
    flush_quietly(env.out);
    diag.finish();
    diag.error(e.located());
    return 1;
  } catch (const io::InputError& e) {
    flush_quietly(env.out);
    diag.finish();
    diag.error(e.what());
    return 1;
  }
}

int main(int argc, char** argv) {
  // A closed stdout or stderr fails at once: every run writes to stdout, and the messages of
  // stderr would be lost (exit 1, nothing said). A closed stdin fails when it is read.
  const ClosedStreams closed = guard_standard_streams();
  if (closed.err) return 1;
  if (closed.out) {
    Diagnostics(nullptr, colour_messages(isatty(2) == 1)).error("standard output is closed");
    return 1;
  }
  std::signal(SIGPIPE, SIG_IGN);  // a closed stdout shows up as EPIPE from write(2)
  const std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + argc);
  io::OutputSink out(1, isatty(1) == 1);
  Environment env{out};
  env.stderr_is_terminal = isatty(2) == 1;
  if (closed.in)
    env.open = [](const std::string& path) {
      if (path == "-") throw io::InputError("<stdin>: cannot read: standard input is closed");
      return io::open_input(path);
    };
  return run(args, env);
}

}  // namespace rotkit::cli
