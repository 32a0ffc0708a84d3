#include "cli/parallel.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

namespace rotkit::cli {

namespace {

struct Job {
  std::string chunk;
  size_t first_line = 0;
  BlockResult result;
  bool done = false;
  std::exception_ptr failure;  // an unexpected exception in the worker, rethrown in order
};

// One run of run_blocks: the calling thread reads blocks and emits results in input order, the
// workers transform them.
class Pipeline {
 public:
  Pipeline(int threads, const ChunkSource& source, const BlockFn& fn, const BlockSink& sink)
      : threads_(threads),
        max_inflight_(2 * static_cast<size_t>(threads)),
        source_(source),
        fn_(fn),
        sink_(sink) {}

  void run();

 private:
  /// A job holding the next block (a recycled one if any); null at end of input.
  std::shared_ptr<Job> next_job();
  void recycle(std::shared_ptr<Job> job);
  /// Hands out blocks until inflight_ is full; false once the input has ended.
  bool feed();
  /// Emits the results in input order until the input is done or the sink stops.
  void emit_in_order();
  /// A worker thread's loop.
  void work();
  /// The next job for a worker; null when closing.
  std::shared_ptr<Job> take();
  void stop_workers();

  const int threads_;
  const size_t max_inflight_;
  const ChunkSource& source_;
  const BlockFn& fn_;
  const BlockSink& sink_;
  // Jobs are recycled with the capacity of their strings: a fresh 256 KiB chunk and output per
  // block would cost glibc an mmap, page faults and an munmap each.
  std::vector<std::shared_ptr<Job>> spare_;
  std::mutex m_;
  std::condition_variable work_cv_, done_cv_;
  std::deque<std::shared_ptr<Job>> todo_;      // waiting for a worker
  std::deque<std::shared_ptr<Job>> inflight_;  // in input order, until emitted
  bool closing_ = false;
  std::vector<std::thread> workers_;
};

std::shared_ptr<Job> Pipeline::next_job() {
  std::shared_ptr<Job> job;
  if (spare_.empty()) {
    job = std::make_shared<Job>();
  } else {
    job = std::move(spare_.back());
    spare_.pop_back();
  }
  job->chunk.clear();
  if (!source_(job->chunk, job->first_line)) {
    spare_.push_back(std::move(job));
    return nullptr;
  }
  return job;
}

void Pipeline::recycle(std::shared_ptr<Job> job) {
  job->result.out.clear();
  job->result.events.clear();
  job->result.error.reset();
  job->result.gimbal_rows = 0;
  job->done = false;
  job->failure = nullptr;
  spare_.push_back(std::move(job));
}

void Pipeline::run() {
  // No thread for an input of one block or less (a file of a few thousand rows, arguments): it
  // would cost more to start than the block to transform.
  std::shared_ptr<Job> first = next_job();
  if (!first) return;
  std::shared_ptr<Job> second = next_job();
  if (!second) {
    fn_(first->chunk, first->first_line, first->result);
    sink_(first->result);
    return;
  }
  todo_ = {first, second};
  inflight_ = {first, second};
  for (int i = 0; i < threads_; ++i)
    workers_.emplace_back([this] { work(); });
  try {
    emit_in_order();
  } catch (...) {
    stop_workers();
    throw;
  }
  stop_workers();
}

bool Pipeline::feed() {
  while (inflight_.size() < max_inflight_) {
    std::shared_ptr<Job> job = next_job();
    if (!job) return false;
    {
      std::lock_guard lock(m_);
      todo_.push_back(job);
      inflight_.push_back(job);
    }
    work_cv_.notify_one();
  }
  return true;
}

void Pipeline::emit_in_order() {
  bool input_done = false;
  while (true) {
    if (!input_done) input_done = !feed();  // keep the workers fed
    if (inflight_.empty()) return;
    // Emit the oldest block when it is done.
    std::shared_ptr<Job> head = inflight_.front();
    {
      std::unique_lock lock(m_);
      done_cv_.wait(lock, [&] { return head->done; });
    }
    inflight_.pop_front();
    if (head->failure) std::rethrow_exception(head->failure);
    if (!sink_(head->result)) return;
    recycle(std::move(head));
  }
}

void Pipeline::work() {
  while (std::shared_ptr<Job> job = take()) {
    try {
      fn_(job->chunk, job->first_line, job->result);
    } catch (...) {
      job->failure = std::current_exception();
    }
    {
      std::lock_guard lock(m_);
      job->done = true;
    }
    done_cv_.notify_all();
  }
}

std::shared_ptr<Job> Pipeline::take() {
  std::unique_lock lock(m_);
  work_cv_.wait(lock, [&] { return closing_ || !todo_.empty(); });
  if (todo_.empty()) return nullptr;
  std::shared_ptr<Job> job = std::move(todo_.front());
  todo_.pop_front();
  return job;
}

void Pipeline::stop_workers() {
  {
    std::lock_guard lock(m_);
    closing_ = true;
    todo_.clear();
  }
  work_cv_.notify_all();
  for (auto& w : workers_)
    w.join();
}

}  // namespace

std::string_view next_block_line(const std::string& chunk, size_t& start) {
  const size_t nl = chunk.find('\n', start);
  std::string_view line(chunk.data() + start, nl - start);
  start = nl + 1;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  static const int cores = [] {  // glibc reads /sys for each call: once per process
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1 : static_cast<int>(n);
  }();
  return cores;
}

void run_blocks(int threads, const ChunkSource& source, const BlockFn& fn, const BlockSink& sink) {
  Pipeline(threads, source, fn, sink).run();
}

}  // namespace rotkit::cli
