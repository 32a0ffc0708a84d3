#pragma once
/// Reading ahead on a second thread, for the subcommands whose rows depend on the rows before
/// them and that write computed rows (integrate, fuse): after the first data row, a worker reads
/// the input in blocks of whole lines and classifies and decodes each line (RowSource::classify,
/// time, decode), while the calling thread steps and writes the rows it hands out in input
/// order. A row read ahead carries what the worker found: RowSource::time and decode give it
/// back on the calling thread (its errors thrown and its warnings given then, where one thread
/// would have), so a run is the same as one thread's, output and messages byte for byte. At
/// most kBlocksAhead blocks wait: memory stays bounded.
///
/// What crosses from one core to the other is kept small, as it costs both threads time on
/// every row (the fields' views alone would be a third of the run): a data row handed out has
/// its line's text, its numbers, time and pose, and as many fields as it has, of which only the
/// time field (RowLayout::time_col) holds its text; the others are empty. For a subcommand that
/// passes fields through, this is not the reader.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string_view>
#include <thread>
#include <vector>

#include "cli/row_source.hpp"
#include "cli/timestamp.hpp"

namespace rotkit::cli {

struct PrefetchBlock;

/// RowSource::time of entry `entry` of `block`: the time the worker read, or its error thrown.
Timestamp prefetched_time(const PrefetchBlock& block, std::uint32_t entry);
/// RowSource::decode of entry `entry` of `block` besides the row's numbers (set by
/// RowPrefetch::next): the worker's warnings given to `diag`, then its error thrown.
void replay_decode(const PrefetchBlock& block, std::uint32_t entry, Diagnostics& diag);

/// Reading ahead pays when the input is text (JSON is read record by record), --threads allows
/// a second thread, and no read can wait (a regular file or values in memory: a pipe fed row
/// by row, e.g. from a live sensor, must get each row through as it comes).
bool prefetch_ok(const RowSource& source);

class RowPrefetch {
 public:
  static constexpr std::size_t kBlocksAhead = 3;
  /// A block's lines: a block and what the worker found of it (about 2.5 times its size) stay
  /// in the cores' caches, where the calling thread reads them (blocks of 256 KiB, as the
  /// row-independent subcommands use, cost the two threads half as much time again).
  static constexpr std::size_t kBlockBytes = 64 << 10;

  /// Starts the worker on `source` (after its first data row: the layout is known; the calling
  /// thread no longer reads from `source` but through next()).
  explicit RowPrefetch(RowSource& source);
  /// Stops the worker (also while it waits or reads).
  ~RowPrefetch();
  RowPrefetch(const RowPrefetch&) = delete;
  RowPrefetch& operator=(const RowPrefetch&) = delete;

  /// The next data row or comment, as RowSource::next (its fields but the time field empty);
  /// its views are valid until the next call.
  /// Throws what reading or classifying its line threw (io::ParseError for binary data, the
  /// reader's io::InputError), in input order.
  bool next(Row& row);

 private:
  void work();
  /// Fills `b` with the next block, read and decoded; false at the end of the input.
  bool fill(PrefetchBlock& b);
  void stop();

  RowSource& source_;
  const std::size_t time_col_;  ///< the layout's time field (npos: none)
  std::mutex m_;
  std::condition_variable ready_cv_, space_cv_;
  std::deque<std::unique_ptr<PrefetchBlock>> ready_;  ///< filled, in input order
  std::vector<std::unique_ptr<PrefetchBlock>> spare_;
  bool stopping_ = false;
  std::unique_ptr<PrefetchBlock> current_;  ///< the block next() hands rows out of
  std::uint32_t next_entry_ = 0;
  std::vector<std::string_view> fields_;  ///< the fields of the row next() handed out
  std::thread worker_;
};

}  // namespace rotkit::cli
