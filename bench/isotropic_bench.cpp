// SPDX-License-Identifier: BSD-3-Clause
// The isotropic Poisson-hit benchmark of Loisy & Eloy (2022) in 2-D, I = 2: one infotaxis
// decision and one whole infotaxis episode, on the standard settings L = 1, 2, 3 (their
// default grids) and on L = 1 grids of 101 and 201 cells per side. A decision is timed
// from the posterior a few steps into a search (the log-posterior already current, as in
// an episode); an episode is timed end to end (first contact, prior, every decision,
// observation and update), episode index advancing with each iteration so that the figure
// is a mean over episodes. Items are cells x moves for a decision, episodes for an
// episode; the counters give the grid size and the mean steps per episode. The look alone
// (every move's expected entropy, exact) is timed both ways, the row walk and the folded
// sums (inference/folded_look.hpp), on the same belief.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "eval/episode.hpp"
#include "eval/isotropic_scenario.hpp"
#include "inference/folded_look.hpp"
#include "inference/isotropic_likelihood.hpp"
#include "inference/move_evaluation.hpp"
#include "plume/isotropic_world.hpp"
#include "policies/infotaxis.hpp"
#include "policies/space_aware_infotaxis.hpp"

namespace {

using namespace olfsearch;

// Benchmark arguments: lambda x 10 and the grid size (0: the model's default).
plume::IsotropicParams params_of(const benchmark::State& state) {
  plume::IsotropicParams p;
  p.dims = 2;
  p.lambda = static_cast<double>(state.range(0)) / 10.0;
  p.intensity = 2.0;
  p.grid_size = static_cast<int>(state.range(1));
  return p;
}

struct Search {
  std::shared_ptr<const plume::IsotropicWorld> world;
  inference::Posterior posterior;
  plume::Site position;
};

// The prior after a first contact, then five steps -x with observations from the world.
Search search_of(const plume::IsotropicParams& params) {
  auto world = std::make_shared<const plume::IsotropicWorld>(params);
  auto likelihood = inference::make_isotropic_likelihood(world->params());
  plume::Rng rng(12345);
  const plume::Start start = world->first_contact(rng);
  inference::Posterior posterior =
      inference::isotropic_prior(likelihood, world->params(), start.searcher, start.contact);
  plume::Site r = start.searcher;
  for (int i = 0; i < 5; ++i) {
    const plume::Site next = world->apply(r, world->moves()[0]);
    if (next == start.source) break;
    r = next;
    posterior.update(r, world->observe(start.source, r, rng));
  }
  (void)posterior.log_weights();  // kept current by the updates of an episode
  return {world, std::move(posterior), r};
}

template <class P>
void decision(benchmark::State& state, double entropy_tolerance = 0.0) {
  const Search s = search_of(params_of(state));
  P policy;
  if (entropy_tolerance > 0.0) policy.set("entropy_tolerance", entropy_tolerance);
  policy.reset({s.world.get(), s.position, plume::Observation::hit_count(1), 1});
  policies::Knowledge k;
  k.world = s.world.get();
  k.position = s.position;
  k.posterior = &s.posterior;
  for (auto _ : state) benchmark::DoNotOptimize(policy.act(k));
  const auto cells = static_cast<std::int64_t>(s.posterior.box().volume());
  state.counters["grid"] = s.world->grid_size();
  state.counters["hit_levels"] = s.world->hit_levels();
  state.SetItemsProcessed(state.iterations() * cells * static_cast<std::int64_t>(s.world->moves().size()));
}

// Every move's look from the searcher's position, folded or by the row walk.
void look(benchmark::State& state, bool folded) {
  const Search s = search_of(params_of(state));
  const inference::BeliefView b = inference::BeliefView::of(s.posterior);
  std::vector<plume::Site> destinations;
  for (const plume::Move m : s.world->moves()) destinations.push_back(s.world->apply(s.position, m));
  std::vector<inference::MoveLook> looks(destinations.size());
  const auto law = inference::FoldedLaw::of(s.posterior.shared_likelihood());
  if (law == nullptr) state.SkipWithError("the isotropic law does not fold");
  inference::FoldedBelief scratch;
  const inference::FoldedSums sums = folded ? inference::FoldedSums{law.get(), &scratch} : inference::FoldedSums{};
  for (auto _ : state) {
    inference::look_at_expected_entropy(b, inference::totals(b), destinations, looks, {}, sums);
    benchmark::DoNotOptimize(looks.data());
  }
  state.counters["grid"] = s.world->grid_size();
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.posterior.box().volume()) *
                          static_cast<std::int64_t>(destinations.size()));
}
void BM_IsotropicLookRowWalk(benchmark::State& state) { look(state, false); }
void BM_IsotropicLookFolded(benchmark::State& state) { look(state, true); }

void BM_IsotropicInfotaxisDecision(benchmark::State& state) { decision<policies::InfotaxisPolicy>(state); }
// The bounded far field (inference/far_field.hpp): every move's expected entropy within
// 1e-9 nats of the exact one.
void BM_IsotropicInfotaxisDecisionBounded(benchmark::State& state) {
  decision<policies::InfotaxisPolicy>(state, 1e-9);
}
void BM_IsotropicSpaceAwareDecision(benchmark::State& state) { decision<policies::SpaceAwareInfotaxisPolicy>(state); }

void BM_IsotropicInfotaxisEpisode(benchmark::State& state) {
  eval::IsotropicScenarioConfig config;
  config.model = params_of(state);
  const eval::Scenario scenario = eval::make_isotropic_scenario(config);
  policies::InfotaxisPolicy policy;
  std::uint64_t index = 0;
  long steps = 0;
  for (auto _ : state) {
    const eval::EpisodeRecord r = eval::run_episode(scenario, policy, 1, index++);
    if (r.status == eval::EpisodeStatus::error) state.SkipWithError(r.error.c_str());
    steps += r.steps;
  }
  state.counters["grid"] = dynamic_cast<const plume::IsotropicWorld&>(*scenario.world).grid_size();
  state.counters["steps_per_episode"] = static_cast<double>(steps) / static_cast<double>(index);
  state.SetItemsProcessed(state.iterations());
}

// {lambda x 10, grid}: the three standard settings, then L = 1 on larger grids.
void settings(benchmark::internal::Benchmark* b) {
  b->Args({10, 0})->Args({20, 0})->Args({30, 0})->Args({10, 101})->Args({10, 201});
}

BENCHMARK(BM_IsotropicLookRowWalk)->Apply(settings)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IsotropicLookFolded)->Apply(settings)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IsotropicInfotaxisDecision)->Apply(settings)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IsotropicInfotaxisDecisionBounded)->Apply(settings)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IsotropicSpaceAwareDecision)->Apply(settings)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IsotropicInfotaxisEpisode)->Apply(settings)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
