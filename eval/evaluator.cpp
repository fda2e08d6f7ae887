#include "eval/evaluator.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>

#include "eval/episode.hpp"
#include "eval/progress.hpp"
#include "policies/registry.hpp"

namespace olfsearch::eval {

namespace {

// How often the progress line is rewritten.
constexpr std::chrono::milliseconds kProgressInterval{250};

}  // namespace

Evaluator::Evaluator(Scenario scenario, const policies::Policy& policy, EvaluatorOptions options)
    : scenario_(std::move(scenario)), policy_(policy.clone()), options_(std::move(options)) {
  scenario_.validate();
  const bool needs_posterior = policy_->needs() == policies::BeliefNeed::posterior;
  if (needs_posterior && !scenario_.belief) {
    throw std::invalid_argument("policy '" + policy_->name() + "' needs a posterior, which world '" +
                                scenario_.world->name() + "' does not offer");
  }
  // One throwaway start, so that a policy that cannot run in this world, or a belief that
  // cannot be built, fails here with its message instead of in every episode.
  plume::Rng rng(0);
  const plume::Start start = scenario_.world->first_contact(rng);
  if (needs_posterior) scenario_.belief->prior(start);
  policy_->clone()->reset({scenario_.world.get(), start.searcher, start.contact, 0});
}

unsigned Evaluator::threads_for(std::uint64_t episodes) const {
  unsigned threads = options_.threads != 0 ? options_.threads : std::thread::hardware_concurrency();
  threads = std::max(threads, 1U);
  if (episodes < threads) threads = static_cast<unsigned>(std::max<std::uint64_t>(episodes, 1));
  return threads;
}

RunConfig Evaluator::run_config(std::uint64_t episodes) const {
  return {policies::to_spec(*policy_), scenario_.to_json(), options_.seed, episodes};
}

std::vector<EpisodeRecord> Evaluator::run(std::uint64_t begin, std::uint64_t end, const RecordSink& sink) const {
  if (begin > end) {
    throw std::invalid_argument("an episode range needs begin <= end, got [" + std::to_string(begin) + ", " +
                                std::to_string(end) + ")");
  }
  std::vector<std::uint64_t> indices(end - begin);
  std::iota(indices.begin(), indices.end(), begin);
  return run(indices, sink);
}

std::vector<EpisodeRecord> Evaluator::run(std::span<const std::uint64_t> indices, const RecordSink& sink) const {
  std::vector<std::uint64_t> order(indices.begin(), indices.end());
  std::sort(order.begin(), order.end());
  if (const auto twice = std::adjacent_find(order.begin(), order.end()); twice != order.end()) {
    throw std::invalid_argument("episode " + std::to_string(*twice) + " is asked for twice");
  }
  std::vector<EpisodeRecord> records(order.size());
  if (order.empty()) return records;

  const unsigned thread_count = threads_for(order.size());
  std::vector<std::unique_ptr<policies::Policy>> clones;
  for (unsigned t = 0; t < thread_count; ++t) clones.push_back(policy_->clone());

  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards the sink, `failure` and the wake-up of the progress line
  std::condition_variable finished;
  std::exception_ptr failure;

  const auto work = [&](policies::Policy& policy) {
    try {
      while (!stop.load(std::memory_order_relaxed)) {
        const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
        if (i >= order.size()) break;
        records[i] = run_episode(scenario_, policy, options_.seed, order[i]);
        if (sink) {
          const std::lock_guard lock(mutex);
          sink(records[i]);
        }
        if (done.fetch_add(1, std::memory_order_acq_rel) + 1 == order.size()) {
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

  if (thread_count == 1 && options_.progress == nullptr) {
    work(*clones.front());
  } else {
    // The progress line's clock starts before the first worker does, so that its rate
    // counts all the work (started after them, it could show millions per second).
    std::optional<ProgressLine> line;
    if (options_.progress != nullptr) line.emplace(*options_.progress, order.size(), options_.progress_label);
    std::vector<std::jthread> pool;
    for (unsigned t = 0; t < thread_count; ++t) pool.emplace_back(work, std::ref(*clones[t]));
    if (line) {
      std::unique_lock lock(mutex);
      while (!finished.wait_for(lock, kProgressInterval, [&] { return stop || done == order.size(); })) {
        lock.unlock();
        line->update(done);
        lock.lock();
      }
      lock.unlock();
      if (options_.progress_end == ProgressEnd::erase) {
        line->erase();
      } else {
        line->finish(done);
      }
    }
    pool.clear();  // joins
  }
  if (failure) std::rethrow_exception(failure);
  return records;
}

Evaluation evaluate(const Scenario& scenario, const policies::Policy& policy, std::uint64_t episodes,
                    const EvaluatorOptions& options) {
  if (episodes == 0) throw std::invalid_argument("an evaluation needs at least one episode");
  const Evaluator evaluator(scenario, policy, options);
  Evaluation evaluation;
  evaluation.config = evaluator.run_config(episodes);
  evaluation.threads = evaluator.threads_for(episodes);
  const auto started = std::chrono::steady_clock::now();
  evaluation.records = evaluator.run(0, episodes);
  evaluation.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return evaluation;
}

}  // namespace olfsearch::eval
