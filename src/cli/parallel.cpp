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
  std::mutex m;
  std::condition_variable work_cv, done_cv;
  std::deque<std::shared_ptr<Job>> todo;      // waiting for a worker
  std::deque<std::shared_ptr<Job>> inflight;  // in input order, until emitted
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
          job->chunk = std::string();  // release the input early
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
        auto job = std::make_shared<Job>();
        if (!source(job->chunk, job->first_line)) {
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
    }
  } catch (...) {
    stop_workers();
    throw;
  }
  stop_workers();
}

}  // namespace rotkit::cli
