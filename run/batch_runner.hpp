// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The one way to run a command's batches of episodes (in the spirit of OMPL's Benchmark):
// resume from a checkpoint, spread the episodes over the ranks of an MPI job
// (run/distributed.hpp), record the experiment in a results store. evaluate, compare,
// scaling, tune and reproduce all run their episodes through it, and so can a library
// user. Only rank 0 touches the checkpoint and the store, and only rank 0's evaluations
// hold records: the other ranks of a job run chunks of episodes and stream their records
// to it. It prints nothing: what a command shows is the command's.
//
//   BatchRunner runner({.command = "compare", .job = job, .checkpoint = "c.ckpt", .store = "r.db"});
//   for each run: reports.push_back(make_report(runner.evaluate(scenario, policy, episodes, options)));
//   runner.record();                                   // every run, one experiment, one transaction
//
// The runs of a command are its calls of evaluate(), in order. A checkpoint resumes only
// the job that made it (run/checkpoint.hpp): the same job must make the same calls, which
// a deterministic command does (the tuner's next point depends only on the episodes of
// the last, and those are the same whether they were run or read back).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/evaluator.hpp"
#include "eval/run_config.hpp"
#include "eval/scenario.hpp"
#include "policies/policy.hpp"

namespace olfsearch::run {

class Checkpoint;
class ResultsStore;

// The run a command is about to make, as values (what Evaluator::run_config returns).
eval::RunConfig planned_run(const eval::Scenario& scenario, const policies::Policy& policy, std::uint64_t episodes,
                            std::uint64_t seed);

// This process's command line as typed (from /proc/self/cmdline), for the results store.
std::string command_line();

// A checkpoint or store that cannot be used. `source` says which, so that the command
// line can name its option; the message names the file and the reason.
struct BatchError : std::runtime_error {
  enum class Source { checkpoint, store };
  BatchError(Source source, const std::string& message) : std::runtime_error(message), source(source) {}
  Source source;
};

struct BatchRequest {
  std::string command;                   // "evaluate", "tune", ...: recorded in the store
  nlohmann::json job = nlohmann::json::object();  // what identifies the command's work, for the checkpoint
  std::filesystem::path checkpoint{};    // empty: none
  std::filesystem::path store{};         // empty: none
  std::string command_line{};            // recorded in the store; empty: this process's
};

// What the checkpoint held when it was opened.
struct Resumed {
  std::uint64_t episodes = 0;  // finished episodes found
  bool discarded_torn_line = false;
};

class BatchRunner {
 public:
  // Opens the checkpoint and the store (on rank 0). Throws BatchError.
  explicit BatchRunner(BatchRequest request);
  ~BatchRunner();
  BatchRunner(const BatchRunner&) = delete;
  BatchRunner& operator=(const BatchRunner&) = delete;

  // The command's next run: the episodes the checkpoint holds are read back, the others
  // run across the ranks of the job and are appended to it. Its records are on rank 0
  // only (run/distributed.hpp). Throws BatchError for a run the checkpoint did not make,
  // and as evaluate_across_ranks does.
  eval::Evaluation evaluate(const eval::Scenario& scenario, const policies::Policy& policy, std::uint64_t episodes,
                            const eval::EvaluatorOptions& options);

  // What the checkpoint held when opened; nothing without one (or off rank 0).
  std::optional<Resumed> resumed() const { return resumed_; }
  // Episodes of the runs the checkpoint declared, when opened (for a progress line).
  std::uint64_t declared_episodes() const;
  // Runs made so far.
  std::size_t runs() const { return runs_made_; }

  // What record() did.
  struct Recorded {
    std::int64_t experiment = 0;
    // False for a rerun whose every episode came from the checkpoint when the store
    // already held the same experiment: nothing was recorded, and `experiment` is that one.
    bool added = true;
  };
  // Records every run made so far as one experiment in the store, in one transaction;
  // nothing without a store (or off rank 0, or with no run made). Throws BatchError.
  std::optional<Recorded> record();
  const std::filesystem::path& store_path() const { return request_.store; }

 private:
  BatchRequest request_;
  std::unique_ptr<Checkpoint> checkpoint_;
  std::unique_ptr<ResultsStore> store_;
  std::optional<Resumed> resumed_;
  std::vector<eval::Evaluation> kept_;  // for the store, only when there is one
  std::size_t runs_made_ = 0;
  bool all_read_back_ = true;  // every episode of every run came from the checkpoint
};

}  // namespace olfsearch::run
