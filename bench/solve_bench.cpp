// SPDX-License-Identifier: BSD-3-Clause
// The sweep lower bound (solve/sweep_relaxation.hpp): the whole bound of a lattice start, its
// table of values built from nothing in every iteration. Items are the relaxation's states
// valued, so items per second compare starts of different sizes; the counters give the
// states and blocks. Arguments: y0 and the prior's depth (0: the default 2 y0; y0: deep
// enough for the bound at the world's own source, which runs with it).
#include <benchmark/benchmark.h>

#include <cstdint>

#include "eval/scenario.hpp"
#include "solve/sweep_relaxation.hpp"

namespace {

using namespace olfsearch;

void BM_SweepRelaxationBound(benchmark::State& state) {
  eval::LatticeScenarioConfig config;
  config.start = {0, static_cast<int>(state.range(0))};
  config.prior_depth = static_cast<int>(state.range(1));
  config.likelihood = "exact";
  const eval::Scenario scenario = eval::make_lattice_scenario(config);
  solve::SweepRelaxationBound bound;
  for (auto _ : state) {
    bound = solve::sweep_relaxation_bound(scenario);
    benchmark::DoNotOptimize(bound.at_source);
  }
  state.counters["states"] = static_cast<double>(bound.states);
  state.counters["blocks"] = static_cast<double>(bound.blocks);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(bound.states));
}

BENCHMARK(BM_SweepRelaxationBound)->Args({5, 0})->Args({10, 10})->Unit(benchmark::kMillisecond);

}  // namespace
