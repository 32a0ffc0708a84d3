#pragma once
/// Computed rows written through their text: slerp's two-rotation mode formats each row as text
/// and reads it back as a row of "<args>". The other subcommands hand computed poses to the sink
/// directly (write_argument_rows, cli/row_pipeline.hpp); slerp moves there when it is ported
/// onto the row source and sink, and this file goes.
#include <functional>
#include <memory>
#include <string>

#include "cli/common.hpp"
#include "cli/row_sink.hpp"
#include "core/types.hpp"
#include "io/line_reader.hpp"

namespace rotkit::cli {

/// A source of computed rows, produced on demand: `next` sets `line` (without the newline) and
/// returns false at the end. It may throw io::ParseError, which the row loop treats as a bad row.
std::unique_ptr<io::ByteSource> generated_source(std::function<bool(std::string& line)> next);

/// Appends "tx,ty,tz,qw,qx,qy,qz" of `pose`, each number the shortest text that reads back to
/// the same double: a row that the `pose` representation decodes to exactly this pose.
void append_pose_fields(std::string& line, const Pose& pose);

/// Writes computed rows: each line from `next` is leading fields that pass through (e.g. a time)
/// then append_pose_fields; the poses are written with `to` (format: --format, else CSV).
/// `name` names the rows in messages.
int run_generated(const CommonOptions& o, const Representation& to, std::string name, Context& ctx,
                  std::function<bool(std::string& line)> next);

}  // namespace rotkit::cli
