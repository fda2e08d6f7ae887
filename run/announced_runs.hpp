// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Runs of a command whose course only rank 0 can follow (the reproduction: which of its
// records Fig. 3 draws, which runs a failed experiment skips, what every finding says):
// rank 0 alone runs the command and announces each of its runs before it starts; the other
// ranks run nothing of the command and only serve, rebuilding each announced run from its
// values (the scenario's, eval/stored_scenario.hpp; the policy's spec; the episode count;
// the seed) and joining it, until rank 0 announces the end.
//
// So no rank but 0 holds more than the chunk it runs (run/distributed.hpp), and no record
// or result needs to reach the others, whatever the command computes from them. Where the
// other ranks can follow a command in step from a few numbers (the tuner), they run it
// beside rank 0 instead, sharing those numbers (from_output_process).
//
//   rank 0:   ... evaluate_announced(runner, scenario, policy, n, options) ...;  announce_end_of_runs();
//   others:   serve_announced_runs(runner, registry, threads);
//
// An error that rank 0 alone meets between runs leaves the others waiting for the next
// announcement, so such an error must end the job (MpiSession::abort), as main() does; an
// error of a run itself (a mismatch, a scenario a policy refuses) is met on every rank
// alike, and the serving ranks wait for the next run as rank 0 goes on.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "eval/evaluator.hpp"
#include "eval/scenario.hpp"
#include "policies/policy.hpp"
#include "policies/registry.hpp"
#include "run/batch_runner.hpp"

namespace olfsearch::run {

// What rank 0 announces: everything another rank needs to make the same run.
struct AnnouncedRun {
  nlohmann::json scenario;  // Scenario::to_json()
  std::string policy;       // policies::to_spec()
  std::uint64_t episodes = 0;
  std::uint64_t seed = 0;
};
nlohmann::json to_json(const AnnouncedRun& run);
// Throws std::invalid_argument for a value that is not an announced run.
AnnouncedRun announced_run(const nlohmann::json& json);

// Rank 0's side: announces the run to the other ranks, then makes it with them
// (BatchRunner::evaluate, whose records are all here). In a job of one: the run only.
eval::Evaluation evaluate_announced(BatchRunner& runner, const eval::Scenario& scenario, const policies::Policy& policy,
                                    std::uint64_t episodes, const eval::EvaluatorOptions& options);
// Rank 0's side: tells the other ranks that no run follows. Nothing in a job of one.
void announce_end_of_runs();

// The other ranks' side: makes each run rank 0 announces, with `threads` worker threads
// (0: one per hardware thread), until rank 0 announces the end; returns the runs served.
// A run that throws is skipped (rank 0 meets the same error); an announcement this rank
// cannot rebuild throws std::invalid_argument (the job must then end). Returns 0 at once
// on rank 0 and in a job of one.
std::uint64_t serve_announced_runs(BatchRunner& runner, const policies::Registry& registry, unsigned threads);

}  // namespace olfsearch::run
