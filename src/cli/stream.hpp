#pragma once
/// The row engine shared by the stream subcommands (convert, compose, inverse, ...): reads rows,
/// picks the rotation fields (--columns), decodes them with --from, applies a per-row operation,
/// encodes with --to and writes the row with every other field passed through in place. Headers
/// and comments pass through; the header line's rotation names are replaced by the output's.
#include <functional>
#include <memory>
#include <string>

#include "cli/common.hpp"
#include "core/types.hpp"
#include "io/line_reader.hpp"

namespace rotkit::cli {

/// Per-row operation on the decoded pose; returns false with `error` set to reject the row.
using PoseFn = std::function<bool(Pose& pose, std::string& error)>;

struct StreamInput {
  std::unique_ptr<io::ByteSource> source;
  std::string name;             ///< for messages: a path, "<stdin>" or "<args>"
  bool from_arguments = false;  ///< values from the command line: CSV, no header
};

/// Opens the input named by o.input through ctx.
StreamInput open_stream_input(const CommonOptions& o, Context& ctx);

/// Runs the engine. Returns the exit status (0, or 1 after --skip-invalid errors). Throws
/// io::ParseError on the first bad row (rows before it are written), UsageError for --columns
/// that do not fit the input.
int run_pose_stream(const CommonOptions& o, const Representation& from, const Representation& to,
                    StreamInput input, Context& ctx, const PoseFn& fn);

}  // namespace rotkit::cli
