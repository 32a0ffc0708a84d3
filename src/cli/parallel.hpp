#pragma once
/// Block-parallel processing of the row-independent subcommands (--threads): the input is cut
/// into blocks at line boundaries, blocks are transformed on worker threads, and the results are
/// emitted in input order on the calling thread, so the output is byte-identical to one thread,
/// errors included (the first bad row in input order is the one reported, nothing after it is
/// written). At most 2 blocks per worker are in flight: memory stays bounded.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/errors.hpp"

namespace rotkit::cli {

struct BlockResult {
  std::string out;  ///< output bytes of the block
  struct Event {
    bool is_error;
    std::string text;   ///< located message (without "rotkit: warning: ")
    std::string group;  ///< warning kind, for the repeat summary
  };
  std::vector<Event> events;  ///< warnings and skipped-row errors, in row order
  /// An error that stops the run (no --skip-invalid): out holds the rows before it.
  std::optional<io::ParseError> error;
  size_t gimbal_rows = 0;
};

/// The line of a block (whole lines, each ending in '\n') that starts at `start`, without its
/// '\n' and a '\r' before it; `start` moves on to the next line. Precondition: start <
/// chunk.size().
std::string_view next_block_line(const std::string& chunk, size_t& start);

/// Fills `chunk` with the next block of whole lines; returns false at end of input.
using ChunkSource = std::function<bool(std::string& chunk, size_t& first_line)>;
/// Transforms one block (runs on a worker thread).
using BlockFn = std::function<void(const std::string& chunk, size_t first_line, BlockResult&)>;
/// Receives results in input order on the calling thread; returns false to stop.
using BlockSink = std::function<bool(BlockResult&)>;

/// Runs the pipeline with `threads` workers (>= 2). An input of one block or none is transformed
/// on the calling thread: no thread is started for it.
void run_blocks(int threads, const ChunkSource& source, const BlockFn& fn, const BlockSink& sink);

/// The number of worker threads for --threads N (0: one per core).
int resolve_threads(int requested);

}  // namespace rotkit::cli
