#pragma once
// Drives the runners of compose, slerp, apply, inverse and mean in memory: CLI11 parses the
// arguments, the output goes to a string sink, diagnostics to a string, and inputs are opened
// from a map of in-memory files ("-" is stdin).
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/literal.hpp"
#include "core/types.hpp"
#include "io/errors.hpp"

namespace rotkit::cli::ops_testing {

struct Run {
  int status = 0;
  std::string out;
  std::string err;
};

/// Runs `args` (args[0] is the subcommand) with `files` as the inputs. Usage errors
/// (CLI::ParseError, UsageError) and io::ParseError propagate, as they reach main.
inline Run run(Runner (*setup)(CLI::App&), const std::vector<std::string>& args,
               const std::map<std::string, std::string>& files = {}) {
  CLI::App app{"test", "rotkit"};
  CLI::App* sub = app.add_subcommand(args.at(0), "");
  Runner runner = setup(*sub);
  std::vector<const char*> argv = {"rotkit"};
  for (const auto& a : args)
    argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
  Run r;
  io::OutputSink sink(&r.out);
  Diagnostics diag(&r.err);
  Context ctx{sink, diag};
  ctx.open = [&files](const std::string& path) {
    const auto it = files.find(path);
    if (it == files.end()) throw io::InputError("no such test file: " + path);
    return io::string_source(it->second);
  };
  r.status = runner(ctx);
  sink.flush();
  diag.finish();
  return r;
}

/// The numbers of each output line (comma-separated).
inline std::vector<std::vector<double>> rows_of(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> v;
    std::string bad;
    if (!parse_number_list(line, v, bad)) throw std::runtime_error("not numbers: " + line);
    rows.push_back(v);
  }
  return rows;
}

/// Hamilton quaternion from w x y z numbers starting at `at`.
inline Quat quat_at(const std::vector<double>& v, size_t at = 0) {
  return Quat(v.at(at), v.at(at + 1), v.at(at + 2), v.at(at + 3));
}

/// "quat=w,x,y,z" with every digit.
inline std::string literal(const Quat& q) {
  return fmt::format("quat={},{},{},{}", q.w(), q.x(), q.y(), q.z());
}

/// "pose=tx,ty,tz,w,x,y,z" with every digit.
inline std::string literal(const Pose& p) {
  return fmt::format("pose={},{},{},{},{},{},{}", p.translation.x(), p.translation.y(),
                     p.translation.z(), p.rotation.w(), p.rotation.x(), p.rotation.y(),
                     p.rotation.z());
}

}  // namespace rotkit::cli::ops_testing
