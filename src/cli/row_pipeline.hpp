#pragma once
/// The row loop of the subcommands whose rows are written in place (convert, compose, apply,
/// inverse) or summarized in one row (mean): a RowSource, a per-row step and a RowSink, with
/// --skip-invalid, and block-parallel (--threads, cli/parallel.hpp) when the step keeps no
/// state across rows. Subcommands whose output rows are not the input's (slerp, integrate,
/// diff) drive a RowSource and a RowSink themselves; slerp's query rows, independent of each
/// other, use the block-parallel pieces below.
#include <cstddef>
#include <functional>
#include <string>

#include "cli/parallel.hpp"
#include "cli/row_sink.hpp"
#include "cli/row_source.hpp"
#include "core/types.hpp"
#include "io/errors.hpp"
#include "io/writer.hpp"

namespace rotkit::cli {

/// Why a step rejects its row.
struct RowError {
  std::string what;
  /// The extra number (Row::number) whose field the error is about; npos: the whole row.
  size_t number = RowLayout::npos;
};

/// A subcommand's step on one decoded data row: may change row.pose and the row's numbers;
/// returns false with `error` set to reject the row.
using RowStep = std::function<bool(Row& row, RowError& error)>;

/// What run_rows writes.
struct RowRun {
  bool write_rotation = true;  ///< false: the rotation's fields pass through as read
  bool write_numbers = false;  ///< the extra numbers are written back to their fields
  /// false: no output per row (nor headers or comments); `summary` gives the one output row.
  bool write_rows = true;
  /// The step keeps no state across rows and may run on several threads at once: the rows are
  /// transformed block-parallel with --threads (an empty step always is).
  bool parallel = false;
  /// Called once at the end of the input when set: its pose is written as the only data row,
  /// just --to's fields (after a names line of them when the input's names fit its rows).
  /// Returns false with `error` set for an error about the whole input (exit status 1).
  std::function<bool(Pose& pose, std::string& error)> summary;
  /// --time-unit-out for the time field (RowSpec::time) of rows written in place.
  TimeOutput time_out;
};

/// Reads every row of `source`, applies `step` (may be empty) and writes the rows in place
/// (in_place_layout) or the summary. Returns the exit status: 0, or 1 after --skip-invalid
/// errors. Throws io::ParseError for the first bad row without --skip-invalid (the rows before
/// it are written; a result that is not finite is kOverflow), UsageError for options that do
/// not fit the input.
int run_rows(RowSource& source, RowSink& sink, const RowStep& step, const RowRun& run);

/// run_rows on `input` read as `from` with `spec`, written as `to`: the source and sink of the
/// in-place subcommands.
int run_rows(RowInput input, const CommonOptions& o, const Representation& from,
             const Representation& to, RowSpec spec, Context& ctx, const RowStep& step,
             const RowRun& run);

/// The RowRun of a subcommand that rewrites each row in place (the defaults), block-parallel
/// when `parallel`.
inline RowRun in_place_rows(bool parallel) {
  RowRun run;
  run.parallel = parallel;
  return run;
}

/// run_rows on --input (o.input) with `spec`, its rotation's fields --columns (o.columns).
int run_input_rows(const CommonOptions& o, const Representation& from, const Representation& to,
                   Context& ctx, const RowStep& step, const RowRun& run, RowSpec spec = {});

/// Whether the rows of `source` after its first data row may be read block-parallel
/// (run_block_parallel), for rows independent of each other: --threads above 1, text input
/// (not JSON), output whose rows keep no state across rows (not a JSON document) and not
/// line-buffered (which wants each row now).
bool block_parallel_ok(const RowSource& source, const RowSink& sink);

/// Reads the rest of `source` in blocks of whole lines, runs `fn` on each block on worker
/// threads and emits the results in input order on the calling thread (cli/parallel.hpp): the
/// block's bytes to the output, its warnings and --skip-invalid errors to stderr, its gimbal-lock
/// rows to `sink`. Returns the exit status (1 after --skip-invalid errors); throws the first
/// block's io::ParseError (without --skip-invalid) after the rows before it. `block_bytes`: the
/// input bytes of a block (RowSource::read_block), smaller where a block's output is much larger
/// than its input (slerp's rows of one time field).
int run_block_parallel(RowSource& source, RowSink& sink, const BlockFn& fn,
                       size_t block_bytes = size_t{1} << 18);

/// A block's own writer on a worker thread: `sink`'s output options and names, into the block's
/// bytes (flushed when it goes).
struct BlockOutput {
  BlockOutput(const RowSink& sink, BlockResult& block);
  BlockOutput(const BlockOutput&) = delete;
  BlockOutput& operator=(const BlockOutput&) = delete;

  io::OutputSink bytes;  ///< into BlockResult::out
  io::RecordWriter writer;
};

/// The line loop of a block on a worker thread: each line of `chunk` (line `first_line` first)
/// classified by `source` into a row and given to `on_row(row)`; an io::ParseError thrown for a
/// line stops the block there (block.error) or, with --skip-invalid, is kept for its place in
/// the output (block.events) and the loop goes on.
template <class OnRow>
void for_each_block_row(const RowSource& source, const std::string& chunk, size_t first_line,
                        BlockResult& block, OnRow&& on_row) {
  Row row;
  size_t line_no = first_line;
  size_t start = 0;
  while (start < chunk.size()) {
    const std::string_view line = next_block_line(chunk, start);
    try {
      source.classify(line, line_no, row);
      on_row(row);
    } catch (const io::ParseError& e) {
      if (!source.options().skip_invalid) {
        block.error = e;
        break;
      }
      block.events.push_back({true, e.located(), {}});
    }
    ++line_no;
  }
}

/// Gives computed row i (from 0) of write_argument_rows: sets `leading` to the text of a field
/// before the pose (slerp's t) or leaves it empty (no such field), and returns the pose.
using ArgumentRow = std::function<Pose(size_t i, std::string& leading)>;

/// Writes `count` rows computed from command-line arguments (compose A B, inverse ROT, slerp's
/// two rotations) with `sink`, opened with open_arguments ("<args>", row i is line i + 1 in
/// messages): each row's pose as_decoded, so that it is written as a row of its text would be.
/// Errors as run_rows: the first bad row is thrown after the rows before it (o.skip_invalid:
/// reported, left out, exit status 1). Returns the exit status.
int write_argument_rows(RowSink& sink, const CommonOptions& o, Context& ctx, size_t count,
                        const ArgumentRow& row);

/// write_argument_rows of one computed pose (compose A B, inverse ROT): its only row, in `to`.
int write_argument_pose(const CommonOptions& o, const Representation& to, Context& ctx,
                        const Pose& pose);

}  // namespace rotkit::cli
