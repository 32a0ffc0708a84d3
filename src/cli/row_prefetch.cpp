#include "cli/row_prefetch.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <utility>

#include "cli/parallel.hpp"
#include "io/errors.hpp"

namespace rotkit::cli {

namespace {
/// The rows next() asks the cache for ahead of the one it hands out.
constexpr std::uint32_t kLookAhead = 8;
}  // namespace

/// One block of whole lines and what the worker found of each, compact (the calling thread
/// reads it from the other core's cache): a line's text and its time field are offsets into the
/// chunk, its other fields are not kept, errors and warnings are kept apart, for the few lines
/// that have them.
struct PrefetchBlock {
  struct Span {
    std::uint32_t offset = 0, size = 0;  ///< into chunk
  };
  enum Flags : std::uint8_t {
    data = 1,           ///< a data row (else a comment)
    unreadable = 2,     ///< classify threw: the row is that error
    time_failed = 4,    ///< time() threw
    decode_failed = 8,  ///< decode() threw
    has_warnings = 16,  ///< decode() warned
  };
  struct Entry {  ///< one line; its number is first_line + its index
    Span text;
    Span time_field;               ///< the time field as read (quotes included)
    Span time_text;                ///< ...without them (Row::time_text)
    std::uint32_t data_index = 0;  ///< into times, numbers (number_count each) and poses
    std::uint32_t field_count = 0;
    std::uint8_t flags = 0;
  };
  /// What threw, or warned, on a line: in entry order.
  struct Problem {
    std::uint32_t entry;
    std::uint8_t flag;  ///< unreadable, time_failed, decode_failed or has_warnings
    std::optional<io::ParseError> error;
    std::uint32_t first_event = 0, end_event = 0;  ///< has_warnings: events [first, end)
  };

  std::string chunk;  ///< the lines
  std::size_t first_line = 0;
  std::vector<Entry> entries;
  std::vector<Timestamp> times;  ///< one per data row (when the layout has a time)
  std::vector<double> numbers;   ///< number_count per data row
  std::vector<Pose> poses;       ///< one per data row (when the layout has a rotation)
  std::size_t number_count = 0;
  std::vector<Problem> problems;
  BlockResult result;          ///< decode's warnings (result.events)
  std::exception_ptr failure;  ///< reading the block threw (a read error): after its entries
  bool end = false;            ///< the input ended (after its entries)

  void clear() {
    chunk.clear();
    entries.clear();
    times.clear();
    numbers.clear();
    poses.clear();
    problems.clear();
    result.events.clear();
    failure = nullptr;
    end = false;
  }
  std::string_view view(Span s) const { return {chunk.data() + s.offset, s.size}; }
  Span span(std::string_view v) const {
    return {static_cast<std::uint32_t>(v.data() - chunk.data()),
            static_cast<std::uint32_t>(v.size())};
  }
  /// The problem `flag` of entry `entry`.
  const Problem& problem(std::uint32_t entry, std::uint8_t flag) const {
    return *std::lower_bound(problems.begin(), problems.end(), std::pair(entry, flag),
                             [](const Problem& p, const std::pair<std::uint32_t, std::uint8_t>& k) {
                               return p.entry < k.first ||
                                      (p.entry == k.first && p.flag < k.second);
                             });
  }
};

Timestamp prefetched_time(const PrefetchBlock& b, std::uint32_t entry) {
  const PrefetchBlock::Entry& e = b.entries[entry];
  if (e.flags & PrefetchBlock::time_failed)
    throw *b.problem(entry, PrefetchBlock::time_failed).error;
  return b.times[e.data_index];
}

void replay_decode(const PrefetchBlock& b, std::uint32_t entry, Diagnostics& diag) {
  const PrefetchBlock::Entry& e = b.entries[entry];
  if (e.flags & PrefetchBlock::has_warnings) {
    const PrefetchBlock::Problem& p = b.problem(entry, PrefetchBlock::has_warnings);
    for (std::uint32_t i = p.first_event; i < p.end_event; ++i)
      diag.warn(b.result.events[i].text, b.result.events[i].group);
  }
  if (e.flags & PrefetchBlock::decode_failed)
    throw *b.problem(entry, PrefetchBlock::decode_failed).error;
}

bool prefetch_ok(const RowSource& source) {
  return resolve_threads(source.options().threads) > 1 && !source.is_json() &&
         !source.input_may_wait() && !source.from_arguments();
}

RowPrefetch::RowPrefetch(RowSource& source) : source_(source), time_col_(source.layout().time_col) {
  worker_ = std::thread([this] { work(); });
}

RowPrefetch::~RowPrefetch() {
  stop();
}

void RowPrefetch::stop() {
  {
    std::lock_guard lock(m_);
    stopping_ = true;
  }
  space_cv_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void RowPrefetch::work() {
  while (true) {
    std::unique_ptr<PrefetchBlock> b;
    {
      std::unique_lock lock(m_);
      space_cv_.wait(lock, [&] { return stopping_ || ready_.size() < kBlocksAhead; });
      if (stopping_) return;
      if (spare_.empty()) {
        b = std::make_unique<PrefetchBlock>();
      } else {
        b = std::move(spare_.back());
        spare_.pop_back();
      }
    }
    b->clear();
    try {
      b->end = !fill(*b);
    } catch (...) {
      b->failure = std::current_exception();
    }
    const bool last = b->end || b->failure != nullptr;
    {
      std::lock_guard lock(m_);
      ready_.push_back(std::move(b));
    }
    ready_cv_.notify_one();
    if (last) return;
  }
}

bool RowPrefetch::fill(PrefetchBlock& b) {
  if (!source_.read_block(b.chunk, b.first_line, kBlockBytes)) return false;
  const RowLayout& layout = source_.layout();
  const bool timed = layout.time_col != RowLayout::npos;
  const bool rotation = !layout.rotation_cols.empty();
  b.number_count = layout.number_cols.size();
  Row row;
  std::uint32_t data_rows = 0;
  std::size_t line_no = b.first_line;
  std::size_t start = 0;
  while (start < b.chunk.size()) {
    const std::string_view line = next_block_line(b.chunk, start);
    const auto index = static_cast<std::uint32_t>(b.entries.size());
    PrefetchBlock::Entry& e = b.entries.emplace_back();
    try {
      source_.classify(line, line_no++, row);
    } catch (const io::ParseError& err) {
      e.flags = PrefetchBlock::unreadable;
      b.problems.push_back({index, PrefetchBlock::unreadable, err});
      continue;
    }
    e.text = b.span(row.text);
    if (row.kind != Row::Kind::data) continue;
    e.flags = PrefetchBlock::data;
    e.field_count = static_cast<std::uint32_t>(row.fields.size());
    if (timed && layout.time_col < row.fields.size())
      e.time_field = b.span(row.fields[layout.time_col]);
    e.data_index = data_rows++;
    if (timed) {
      Timestamp& t = b.times.emplace_back();
      try {
        t = source_.time(row);
      } catch (const io::ParseError& err) {
        e.flags |= PrefetchBlock::time_failed;
        b.problems.push_back({index, PrefetchBlock::time_failed, err});
      }
    }
    const auto first_event = static_cast<std::uint32_t>(b.result.events.size());
    try {
      source_.decode(row, &b.result);
      b.numbers.insert(b.numbers.end(), row.numbers().begin(), row.numbers().end());
      if (timed) e.time_text = b.span(row.time_text);
    } catch (const io::ParseError& err) {
      e.flags |= PrefetchBlock::decode_failed;
      b.numbers.resize(b.numbers.size() + b.number_count);
      b.problems.push_back({index, PrefetchBlock::decode_failed, err});
    }
    if (rotation) b.poses.push_back(row.pose);
    const auto end_event = static_cast<std::uint32_t>(b.result.events.size());
    if (end_event > first_event) {
      e.flags |= PrefetchBlock::has_warnings;
      b.problems.push_back(
          {index, PrefetchBlock::has_warnings, std::nullopt, first_event, end_event});
    }
  }
  return true;
}

bool RowPrefetch::next(Row& row) {
  while (!current_ || next_entry_ == current_->entries.size()) {
    if (current_) {
      if (current_->failure) std::rethrow_exception(current_->failure);
      if (current_->end) return false;
    }
    std::unique_ptr<PrefetchBlock> done = std::move(current_);
    {
      std::unique_lock lock(m_);
      if (done) spare_.push_back(std::move(done));
      ready_cv_.wait(lock, [&] { return !ready_.empty(); });
      current_ = std::move(ready_.front());
      ready_.pop_front();
    }
    space_cv_.notify_one();
    next_entry_ = 0;
  }
  const PrefetchBlock& b = *current_;
  const std::uint32_t index = next_entry_++;
  const PrefetchBlock::Entry& e = b.entries[index];
  // The line a few rows on is in the other core's cache: asked for now, it is here when needed.
  if (index + kLookAhead < b.entries.size())
    __builtin_prefetch(b.chunk.data() + b.entries[index + kLookAhead].text.offset);
  if (e.flags & PrefetchBlock::unreadable) throw *b.problem(index, PrefetchBlock::unreadable).error;
  row.line = b.first_line + index;
  row.text = b.view(e.text);
  row.prefetched_ = nullptr;
  if (!(e.flags & PrefetchBlock::data)) {
    row.kind = Row::Kind::comment;
    row.fields = {};
    return true;
  }
  row.kind = Row::Kind::data;
  fields_.assign(e.field_count, {});
  if (time_col_ < e.field_count) fields_[time_col_] = b.view(e.time_field);
  row.fields = fields_;
  row.number_count_ = b.number_count;
  const double* numbers = b.numbers.data() + e.data_index * b.number_count;
  std::copy(numbers, numbers + b.number_count, row.numbers_.begin());
  row.time_text = b.view(e.time_text);
  row.pose = b.poses.empty() ? Pose{} : b.poses[e.data_index];
  row.prefetched_ = &b;
  row.prefetched_entry_ = index;
  return true;
}

}  // namespace rotkit::cli
