// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The near-optimal solver of an offset POMDP (solve/offset_pomdp.hpp): Perseus
// (solve/perseus.hpp) for the policy and an upper bound on the optimal cost, the sawtooth
// bound (solve/sawtooth.hpp) for a lower one, both reported at the start beliefs after
// every iteration, weighted by the first contact's law. A run can be resumed from its
// checkpoint (solve/solve_checkpoint.hpp) and gives the same result as one that was not
// interrupted.

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "policies/alpha_vector_solution.hpp"
#include "solve/belief_collection.hpp"
#include "solve/offset_pomdp.hpp"
#include "solve/sweep_graph.hpp"

namespace olfsearch::solve {

struct SolveOptions {
  CollectionOptions collection;
  std::size_t max_iterations = 200;
  // Stop once no belief's value has improved by more than this for `stall_iterations`.
  double stall_change = 1e-6;
  std::size_t stall_iterations = 5;
  // Stop once (upper - lower) / upper is below this.
  double target_gap = 1e-4;
  double time_limit_seconds = 600.0;  // wall time for the iterations (checked after each)
  unsigned threads = 2;
  std::size_t batch = 8;  // Perseus backups drawn at once (fixed: results do not depend on threads)
  std::size_t lower_bound_points = 400;
  // After the iterations: the depth of the lookahead over each start belief's tree that
  // bounds the optimal cost from below (solve/lookahead_bound.hpp), 0 for none. It costs
  // up to (moves x outcomes)^depth belief steps per start and changes no iteration.
  int lookahead_depth = 0;
  std::string checkpoint;  // empty: none

  // Throws std::invalid_argument naming the wrong field.
  void validate() const;
  // The settings that decide each iteration's result (not when to stop, the threads or the
  // checkpoint path): a checkpoint resumes only under the same ones.
  nlohmann::json to_json() const;
};

struct IterationReport {
  std::size_t iteration = 0;
  std::size_t vectors = 0;
  std::size_t backups = 0;
  double upper = 0.0;  // Perseus: sum_starts w min_k alpha_k . b0
  double lower = 0.0;  // sawtooth at the starts
  double seconds = 0.0;  // since the solve began (this process)
};

nlohmann::json to_json(const IterationReport& r);
IterationReport iteration_report(const nlohmann::json& j);

struct SolveResult {
  policies::AlphaVectorSolution solution;
  std::vector<IterationReport> history;
  std::size_t beliefs = 0;
  std::size_t resumed_at = 0;  // the iteration the checkpoint held (0: a fresh start)
  std::string stop_reason;
  // The first vectors' bound at the start beliefs (before any iteration), and how many
  // vectors they were: the blind plan, and the seed graph's vectors best at some belief.
  double first_upper = 0.0;
  std::size_t first_vectors = 0;
  // The lookahead's bound at the starts (NaN without one), the beliefs it expanded and its
  // time. solution.lower_bound is, start by start, the better of it and the sawtooth's.
  double lookahead_lower = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t lookahead_nodes = 0;
  double lookahead_seconds = 0.0;
};

using ProgressSink = std::function<void(const IterationReport&)>;

// `seed`: null (the first vector is the blind plan, solve/mdp_bounds.hpp), or a policy
// graph of the POMDP (solve/sweep_graph.hpp) whose vectors join the blind plan's, those
// best at some belief of the set, and whose moves guide a quarter of the belief
// collection. Its vectors are policy trees' costs, so the upper bound starts at the
// graph's value at the starts (or below) and only falls from there. It changes the
// settings (a checkpoint of an unseeded run is refused, and the other way round).
SolveResult solve_pomdp(const OffsetPomdp& pomdp, const SolveOptions& options, const ProgressSink& progress = {},
                        const PolicyGraph* seed = nullptr);

}  // namespace olfsearch::solve
