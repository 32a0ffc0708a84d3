#pragma once
/// The row engine shared by the stream subcommands (convert, compose, inverse, ...): reads rows,
/// picks the rotation fields (--columns), decodes them with --from, applies a per-row operation,
/// encodes with --to and writes the row with every other field passed through in place. Headers
/// and comments pass through; the header line's rotation names are replaced by the output's.
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "cli/common.hpp"
#include "core/types.hpp"
#include "io/line_reader.hpp"

namespace rotkit::cli {

/// The message for a result that overflows the range of a double (a product, a mean or an
/// inverse translation near 1e308): reported as an error at its row, never written as inf.
inline constexpr const char* kOverflow =
    "the result is not finite (it overflows the range of a double)";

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
/// `parallel`: fn keeps no state across rows and may run on several threads (see
/// StreamSpec::parallel).
int run_pose_stream(const CommonOptions& o, const Representation& from, const Representation& to,
                    StreamInput input, Context& ctx, const PoseFn& fn, bool parallel = false);

/// What a RowFn sees of its row besides the pose.
struct RowData {
  size_t line = 0;  ///< 1-based input line
  /// The numbers of the StreamSpec::extra_columns fields, in spec order; written back to those
  /// fields when StreamSpec::write_extra.
  std::span<double> extra;
  bool emit = true;  ///< set to false: this input row gives no output row
  /// With an error: the index in `extra` of the field it is about (-1: the whole row).
  int error_extra = -1;
};

/// Per-row operation with access to the row; returns false with `error` set to reject the row.
using RowFn = std::function<bool(Pose& pose, RowData& row, std::string& error)>;

/// The layout of run_row_stream's rows; the defaults are run_pose_stream's (one rotation per row,
/// written with --to in place of its fields).
struct StreamSpec {
  bool read_rotation = true;   ///< false: rows hold no rotation; the pose is the identity
  bool write_rotation = true;  ///< false: the rotation fields pass through unchanged
  int extra_count = 0;         ///< numbers read from extra_columns besides the rotation (0: none)
  /// A --columns style spec of the extra fields; empty: the last extra_count fields (only
  /// without read_rotation). With extra fields and no --columns, the rotation's default is the
  /// last fields that are not extra fields.
  std::string extra_columns;
  std::string extra_option = "--columns";  ///< the option named in messages
  bool write_extra = false;  ///< write RowData::extra back in place of the extra fields
  /// No output per row (nor headers or comments): fn sees every row and `summary` gives the one
  /// output row.
  bool write_rows = true;
  /// Called once at the end of the input when set: its pose is written as the only data row,
  /// just the rotation fields encoded with --to (after a header line of their names when the
  /// input had one). Returns false with `error` set for an error about the whole input (exit 1).
  std::function<bool(Pose& pose, std::string& error)> summary;
  /// fn keeps no state across rows and may run on several threads at once: the rows are
  /// transformed block-parallel with --threads (run_pose_stream with no fn always is).
  bool parallel = false;
};

/// run_pose_stream generalized by `spec` (extra fields, pass-through rotation, one summary row).
/// Throws as run_pose_stream, and UsageError for extra columns that do not fit the input.
int run_row_stream(const CommonOptions& o, const Representation& from, const Representation& to,
                   StreamInput input, Context& ctx, const StreamSpec& spec, const RowFn& fn);

/// A source of computed rows, produced on demand: `next` sets `line` (without the newline) and
/// returns false at the end. It may throw io::ParseError, which the engine treats as a bad row.
std::unique_ptr<io::ByteSource> generated_source(std::function<bool(std::string& line)> next);

/// Appends "tx,ty,tz,qw,qx,qy,qz" of `pose`, each number the shortest text that reads back to
/// the same double: a row that the `pose` representation decodes to exactly this pose.
void append_pose_fields(std::string& line, const Pose& pose);

/// Writes computed rows with the engine: each line from `next` is leading fields that pass
/// through (e.g. a time) then append_pose_fields; the poses are written with `to` (format:
/// --format, else CSV). `name` names the rows in messages.
/// `fn`, when given, sees each row (RowData::line counts the generated lines from 1); it may throw
/// io::ParseError to reject a row in order, after the rows before it were written.
int run_generated(const CommonOptions& o, const Representation& to, std::string name, Context& ctx,
                  std::function<bool(std::string& line)> next, const RowFn& fn = nullptr);

}  // namespace rotkit::cli
