#pragma once
// What every command that runs episodes does around them, written once: resume from
// --checkpoint, spread the episodes over the ranks of an MPI job (eval/distributed.hpp),
// record the experiment in --db. Only rank 0 touches the checkpoint and the store; the
// other ranks of a job compute the same results and stay silent.
//
//   BatchRecorder recorder(batch, "compare", runs);         // opens files: fails at once
//   for k: reports.push_back(make_report(recorder.evaluate(k, scenario, policy, options)));
//   recorder.record(reports);                                // one transaction
//
// One checkpoint file serves all the runs of a command; it resumes only the command line
// that made it (eval/checkpoint.hpp).

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "cli/options.hpp"
#include "eval/checkpoint.hpp"
#include "eval/evaluator.hpp"
#include "eval/report.hpp"
#include "eval/results_store.hpp"
#include "eval/run_config.hpp"
#include "eval/scenario.hpp"
#include "policies/policy.hpp"

namespace olfsearch::cli {

// The run a command is about to make, as values (what Evaluator::run_config returns).
eval::RunConfig planned_run(const eval::Scenario& scenario, const policies::Policy& policy, std::uint64_t episodes,
                            std::uint64_t seed);

// This process's command line as typed (from /proc/self/cmdline), for the results store.
std::string command_line();

class BatchRecorder {
 public:
  // Opens --checkpoint and --db of `options` for the command's `runs`, in the order it
  // will run them. Throws UsageError (naming the option) for a file that cannot be used.
  BatchRecorder(const BatchOptions& options, std::string command, std::vector<eval::RunConfig> runs);

  // Runs run `run` (its configuration must be runs[run]) across the ranks of the job,
  // skipping the episodes the checkpoint holds and appending the others to it.
  eval::Evaluation evaluate(std::size_t run, const eval::Scenario& scenario, const policies::Policy& policy,
                            const eval::EvaluatorOptions& options);

  // Records the finished runs as one experiment in --db; returns its id, or 0 when there
  // is no store (or on ranks other than 0). A rerun whose every episode came from the
  // checkpoint records nothing when the store holds the same experiment: it says so and
  // returns that experiment's id.
  std::int64_t record(std::span<const eval::Report> reports);

 private:
  std::string command_;
  std::vector<eval::RunConfig> runs_;
  std::unique_ptr<eval::Checkpoint> checkpoint_;
  std::unique_ptr<eval::ResultsStore> store_;
  // Whether the checkpoint held every episode when opened: a rerun of a finished command,
  // which records nothing when the store already holds its experiment.
  bool resumed_finished_run_ = false;
};

}  // namespace olfsearch::cli
