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

}  // namespace

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  static const int cores = [] {  // glibc reads /sys for each call: once per process
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1 : static_cast<int>(n);
  }();
  return cores;
}

void run_blocks(int threads, const ChunkSource& source, const BlockFn& fn, const BlockSink& sink) {
  // Jobs are recycled with the capacity of their strings: a fresh 256 KiB chunk and output per
  // block cost glibc an mmap, page faults and an munmap each (a third of the run in system time).
  std::vector<std::shared_ptr<Job>> spare;
  const auto next_job = [&]() -> std::shared_ptr<Job> {
    std::shared_ptr<Job> job;
    if (spare.empty()) {
      job = std::make_shared<Job>();
    } else {
      job = std::move(spare.back());
      spare.pop_back();
    }
    job->chunk.clear();
    if (!source(job->chunk, job->first_line)) {
      spare.push_back(std::move(job));
      return nullptr;
    }
    return job;
  };
  const auto recycle = [&](std::shared_ptr<Job> job) {
    job->result.out.clear();
    job->result.events.clear();
    job->result.error.reset();
    job->result.gimbal_rows = 0;
    job->done = false;
    job->failure = nullptr;
    spare.push_back(std::move(job));
  };

  // No thread for an input of one block or less (a file of a few thousand rows, arguments): it
  // would cost more to start than the block to transform.
  std::shared_ptr<Job> first = next_job();
  if (!first) return;
  std::shared_ptr<Job> second = next_job();
  if (!second) {
    fn(first->chunk, first->first_line, first->result);
    sink(first->result);
    return;
  }

  std::mutex m;
  std::condition_variable work_cv, done_cv;
  std::deque<std::shared_ptr<Job>> todo{first, second};      // waiting for a worker
  std::deque<std::shared_ptr<Job>> inflight{first, second};  // in input order, until emitted
  bool closing = false;

  std::vector<std::thread> workers;
  for (int i = 0; i < threads; ++i) {
    workers.emplace_back([&] {
      while (true) {
        std::shared_ptr<Job> job;
        {
          std::unique_lock lock(m);
          work_cv.wait(lock, [&] { return closing || !todo.empty(); });
          if (todo.empty()) return;
          job = todo.front();
          todo.pop_front();
        }
        try {
          fn(job->chunk, job->first_line, job->result);
        } catch (...) {
          job->failure = std::current_exception();
        }
        {
          std::lock_guard lock(m);
          job->done = true;
        }
        done_cv.notify_all();
      }
    });
  }
  const auto stop_workers = [&] {
    {
      std::lock_guard lock(m);
      closing = true;
      todo.clear();
    }
    work_cv.notify_all();
    for (auto& w : workers)
      w.join();
  };

  const size_t max_inflight = 2 * static_cast<size_t>(threads);
  bool input_done = false;
  try {
    while (true) {
      // Keep the workers fed.
      while (!input_done && inflight.size() < max_inflight) {
        std::shared_ptr<Job> job = next_job();
        if (!job) {
          input_done = true;
          break;
        }
        {
          std::lock_guard lock(m);
          todo.push_back(job);
          inflight.push_back(job);
        }
        work_cv.notify_one();
      }
      if (inflight.empty()) break;
      // Emit the oldest block when it is done.
      std::shared_ptr<Job> head = inflight.front();
      {
        std::unique_lock lock(m);
        done_cv.wait(lock, [&] { return head->done; });
      }
      inflight.pop_front();
      if (head->failure) std::rethrow_exception(head->failure);
      if (!sink(head->result)) break;
      recycle(std::move(head));
    }
  } catch (...) {
    stop_workers();
    throw;
  }
  stop_workers();
}

}  // namespace rotkit::cli
