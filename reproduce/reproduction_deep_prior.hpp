// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Fig. 4 on a prior that does not know the distance (docs/infotaxis.md#fig-4-on-a-deep-prior):
// search-time histograms (log-spaced bins, as the paper's Fig. 4) of `cone`, `pruned` and
// `robust-infotaxis` from (0, 50) and (10, 50), every policy on the same episodes (the run
// seed's episodes 0 .. episodes - 1, hence the same first contacts), with the lattice
// prior first fixed at one depth for every start (800 rows: the searcher is not told how
// far the source is), then at the scenario's default 2 y0 (what a known distance buys).
// The policies run with their registry defaults; the report names every parameter value.
// `cone` and `pruned` read only the last contact, so their records are the same under
// every prior; the posterior planner's are not.
//
// Writes deep_prior_histograms.csv, deep_prior_summary.csv and deep_prior.json.

#include <cstdint>
#include <string>
#include <vector>

#include "eval/scenario.hpp"
#include "plume/site.hpp"
#include "reproduce/reproduction_support.hpp"

namespace olfsearch::reproduce {

struct DeepPriorFigureOptions {
  std::vector<plume::Site> starts = {{0, 50}, {10, 50}};
  std::vector<std::string> policies = {"cone", "pruned", "robust-infotaxis"};  // specs
  // The prior depths compared, each the same for every start; 0 is the scenario's default,
  // twice the start's distance (2 y0), which tells the searcher how far the source is.
  std::vector<int> prior_depths = {800, 0};
  std::uint64_t episodes = 1000;  // per policy, start and prior
  long max_steps = eval::kDefaultMaxSteps;

  // Throws std::invalid_argument naming what is wrong: no start, policy or depth, a depth
  // below 0 or given twice, no episode (a start or spec is checked by its scenario or the
  // registry).
  void validate() const;
};

ExperimentResult deep_prior_figure(const DeepPriorFigureOptions& options, const ExperimentContext& context);

}  // namespace olfsearch::reproduce
