// SPDX-License-Identifier: BSD-3-Clause
#include "eval/worker_pool.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "eval/progress.hpp"

namespace olfsearch::eval {

namespace {

// How often the progress line is rewritten.
constexpr std::chrono::milliseconds kProgressInterval{250};

}  // namespace

unsigned worker_threads(unsigned requested, std::uint64_t items) {
  unsigned threads = requested != 0 ? requested : std::thread::hardware_concurrency();
  threads = std::max(threads, 1U);
  if (items < threads) threads = static_cast<unsigned>(std::max<std::uint64_t>(items, 1));
  return threads;
}

void run_on_threads(std::size_t count, const std::function<void(std::size_t, unsigned)>& work,
                    const PoolOptions& options) {
  if (count == 0) return;
  const unsigned thread_count = worker_threads(options.threads, count);

  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards `failure` and the wake-up of the progress line
  std::condition_variable finished;
  std::exception_ptr failure;

  const auto worker = [&](unsigned self) {
    try {
      while (!stop.load(std::memory_order_relaxed)) {
        const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
        if (i >= count) break;
        work(i, self);
        if (done.fetch_add(1, std::memory_order_acq_rel) + 1 == count) {
          const std::lock_guard lock(mutex);
          finished.notify_all();
        }
      }
    } catch (...) {
      const std::lock_guard lock(mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
      finished.notify_all();
    }
  };

  if (thread_count == 1 && options.progress == nullptr) {
    worker(0);
  } else {
    // The progress line's clock starts before the first worker does, so that its rate
    // counts all the work (started after them, it could show millions per second).
    std::optional<ProgressLine> line;
    if (options.progress != nullptr) line.emplace(*options.progress, count, options.progress_label);
    std::vector<std::jthread> pool;
    for (unsigned t = 0; t < thread_count; ++t) pool.emplace_back(worker, t);
    if (line) {
      std::unique_lock lock(mutex);
      while (!finished.wait_for(lock, kProgressInterval, [&] { return stop || done == count; })) {
        lock.unlock();
        line->update(done);
        lock.lock();
      }
      lock.unlock();
      if (options.progress_end == ProgressEnd::erase) {
        line->erase();
      } else {
        line->finish(done);
      }
    }
    pool.clear();  // joins
  }
  if (failure) std::rethrow_exception(failure);
}

void run_on_workers(std::size_t count, const policies::Policy& policy,
                    const std::function<void(std::size_t, policies::Policy&)>& work, const PoolOptions& options) {
  if (count == 0) return;
  // Each thread makes its own clone, so that it lives in that thread's memory: clones made
  // one after the other by one thread lie side by side, and a policy's state, written at
  // every step, would then share cache lines between threads (measured: twice the CPU
  // time per episode in some runs, depending on where the allocator put them).
  std::vector<std::unique_ptr<policies::Policy>> clones(worker_threads(options.threads, count));
  run_on_threads(
      count,
      [&](std::size_t item, unsigned worker) {
        std::unique_ptr<policies::Policy>& clone = clones[worker];
        if (!clone) clone = policy.clone();
        work(item, *clone);
      },
      options);
}

}  // namespace olfsearch::eval
