// SPDX-License-Identifier: BSD-3-Clause
// One contract, checked for every policy of the built-in registry (value-parameterised by
// name, so that a newly registered policy is checked without a line here): it makes legal
// moves only, reset() restores a fresh episode, the same seed gives the same trajectory,
// and from a start three rows downwind of the source it finds the source, in every
// episode for the policies that never miss, and otherwise at the rate the policy's own
// allowance states. The same contract holds in the isotropic benchmark's world, in 1, 2
// and 3 dimensions, for every policy that runs there; a policy refuses a world (its
// reset() throws) exactly when its declared WorldNeeds say it cannot run there.

#include <cstdlib>
#include <map>
#include <set>
#include <memory>
#include <string>
#include <vector>

#include <boost/math/distributions/binomial.hpp>
#include <gtest/gtest.h>

#include "eval/episode.hpp"
#include "eval/evaluator.hpp"
#include "eval/filament_scenario.hpp"
#include "eval/isotropic_scenario.hpp"
#include "eval/windy_scenario.hpp"
#include "eval/scenario.hpp"
#include "plume/isotropic_world.hpp"
#include "plume/windy_world.hpp"
#include "policies/registry.hpp"
#include "testing/gtest.hpp"

namespace olfsearch::policies {
namespace {

eval::Scenario lattice(plume::Site start, long max_steps) {
  eval::LatticeScenarioConfig config;
  config.start = start;
  config.max_steps = max_steps;
  return eval::make_lattice_scenario(config);
}

eval::Scenario isotropic(int dims, double lambda, int grid, long max_steps) {
  eval::IsotropicScenarioConfig config;
  config.model.dims = dims;
  config.model.lambda = lambda;
  config.model.grid_size = grid;
  config.max_steps = max_steps;
  return eval::make_isotropic_scenario(config);
}

// The windy benchmark on a small grid (21 x 41 cells, the published wind).
eval::Scenario windy(long max_steps) {
  eval::WindyScenarioConfig config;
  config.model.width = 21;
  config.model.length = 41;
  config.model.start = {10, 33, 0};
  config.max_steps = max_steps;
  return eval::make_windy_scenario(config);
}

// The filament plume on a small arena, its posterior on the windy formula at the world's
// own D, V and R (eval/windy_formula.hpp).
eval::Scenario filament(long max_steps) {
  eval::FilamentScenarioConfig config;
  config.arena_half_width = 1.0;
  config.arena_upwind = 0.3;
  config.arena_downwind = 2.0;
  config.start_downwind = 1.0;
  config.belief.windy = eval::WindyFormula{};
  config.max_steps = max_steps;
  return eval::make_filament_scenario(config);
}

// The windy world with its wind but without its transport: what a world that declares a
// mean wind and no D, V looks like to the policies (the transport need of policies/world_needs.hpp).
class WithoutTransport final : public plume::World {
 public:
  explicit WithoutTransport(std::shared_ptr<const plume::World> world) : world_(std::move(world)) {}
  std::string name() const override { return "windy-without-transport"; }
  int dimensions() const override { return world_->dimensions(); }
  std::optional<plume::Offset> wind() const override { return world_->wind(); }
  std::span<const plume::Move> moves() const override { return world_->moves(); }
  plume::Site apply(plume::Site from, plume::Move m) const override { return world_->apply(from, m); }
  plume::Start first_contact(plume::Rng& rng) const override { return world_->first_contact(rng); }
  plume::Observation observe(plume::Site source, plume::Site searcher, plume::Rng& rng) const override {
    return world_->observe(source, searcher, rng);
  }
  bool contains(plume::Site s) const override { return world_->contains(s); }

 private:
  std::shared_ptr<const plume::World> world_;
};

void expect_same(const eval::Trajectory& a, const eval::Trajectory& b) {
  EXPECT_EQ(a.source, b.source);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].step, b.points[i].step);
    EXPECT_EQ(a.points[i].position, b.points[i].position) << "at point " << i;
    EXPECT_EQ(a.points[i].observation, b.points[i].observation) << "at point " << i;
  }
}

class PolicyConformance : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Policy> make() const { return builtin_registry().create(GetParam()); }
  // What the policy declares (policies/world_needs.hpp), read rather than listed here.
  bool runs_on_lattice() const { return can_run_in(make()->world_needs(), *lattice({0, 8}, 100).world); }
  bool runs_on_isotropic() const { return can_run_in(make()->world_needs(), *isotropic(2, 1.0, 0, 100).world); }
  bool runs_on_windy() const { return can_run_in(make()->world_needs(), *windy(100).world); }
};

#define SKIP_UNLESS(runs, world) \
  if (!(runs)) GTEST_SKIP() << GetParam() << " refuses the " world " world (see RefusesExactlyTheWorldsItDeclares)"

TEST_P(PolicyConformance, RefusesExactlyTheWorldsItDeclares) {
  const auto check = [&](const eval::Scenario& scenario, bool runs) {
    if (runs) {
      EXPECT_NO_THROW(eval::Evaluator(scenario, *make())) << scenario.describe();
      return;
    }
    try {
      eval::Evaluator(scenario, *make());
      ADD_FAILURE() << GetParam() << " accepted " << scenario.describe();
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(GetParam()), std::string::npos) << e.what();
    }
  };
  check(lattice({0, 8}, 100), runs_on_lattice());
  check(isotropic(2, 1.0, 0, 100), runs_on_isotropic());
  check(windy(100), runs_on_windy());
}

// The same contract as an outside project runs it (testing/conformance.hpp), on every kind
// of world: a wind and a transport (the filament plume with the windy formula), a wind
// without a transport, and the worlds above.
TEST_P(PolicyConformance, RefusesExactlyTheWorldsItsDeclaredNeedsExclude) {
  eval::Scenario bare = windy(60);
  bare.world = std::make_shared<const WithoutTransport>(bare.world);
  for (const eval::Scenario& scenario : {lattice({0, 8}, 60), isotropic(2, 1.0, 0, 60), windy(60), filament(40), bare}) {
    EXPECT_TRUE(conformance::holds(
        conformance::check_refuses_exactly_the_worlds_it_declares(builtin_registry(), GetParam(), scenario)))
        << scenario.world->name();
  }
}

TEST(WorldNeeds, TheSweepingPoliciesDeclareTheTransportAndAWorldWithoutItRefusesThem) {
  eval::Scenario bare = windy(60);
  bare.world = std::make_shared<const WithoutTransport>(bare.world);
  for (const std::string name : {"pruned", "counterturning", "cast-and-surge"}) {
    const auto policy = builtin_registry().create(name);
    EXPECT_TRUE(policy->world_needs().transport) << name;
    EXPECT_TRUE(can_run_in(policy->world_needs(), *windy(60).world)) << name;
    EXPECT_FALSE(can_run_in(policy->world_needs(), *bare.world)) << name;
    EXPECT_NE(describe(policy->world_needs()).find("transport"), std::string::npos);
    try {
      eval::Evaluator(bare, *policy);
      ADD_FAILURE() << name << " accepted a world without a transport";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("transport"), std::string::npos) << e.what();
    }
  }
  // The cone steers by the wind alone.
  EXPECT_FALSE(builtin_registry().create("cone")->world_needs().transport);
  EXPECT_TRUE(can_run_in(builtin_registry().create("cone")->world_needs(), *bare.world));
}

TEST_P(PolicyConformance, MakesOnlyLegalWindyMovesAndNeverFails) {
  SKIP_UNLESS(runs_on_windy(), "windy");
  const eval::Scenario scenario = windy(300);
  const auto& world = dynamic_cast<const plume::WindyWorld&>(*scenario.world);
  auto policy = make();
  for (std::uint64_t i = 0; i < 6; ++i) {
    eval::Trajectory t;
    const eval::EpisodeRecord r = eval::run_episode(scenario, *policy, 7, i, &t);
    ASSERT_NE(r.status, eval::EpisodeStatus::error) << r.error;
    ASSERT_EQ(static_cast<long>(t.points.size()), r.steps + 1);
    for (std::size_t k = 1; k < t.points.size(); ++k) {
      EXPECT_TRUE(world.contains(t.points[k].position)) << plume::to_string(t.points[k].position);
      EXPECT_LE((t.points[k].position - t.points[k - 1].position).manhattan(), 1) << "at " << k;
    }
  }
}

TEST_P(PolicyConformance, ResetRestoresAFreshWindyEpisode) {
  SKIP_UNLESS(runs_on_windy(), "windy");
  const eval::Scenario scenario = windy(1000);
  eval::Trajectory expected;
  const eval::EpisodeRecord first = eval::run_episode(scenario, *make(), 11, 5, &expected);
  auto used = make();
  for (std::uint64_t i = 0; i < 5; ++i) eval::run_episode(scenario, *used, 11, i);
  eval::Trajectory again;
  EXPECT_EQ(eval::run_episode(scenario, *used, 11, 5, &again), first);
  expect_same(again, expected);
}

// The contract's lattice clauses, as an outside project runs them (olfsearch::testing).
TEST_P(PolicyConformance, MakesOnlyLegalLatticeMovesAndNeverFails) {
  SKIP_UNLESS(runs_on_lattice(), "lattice");
  EXPECT_TRUE(conformance::holds(conformance::check_legal_lattice_moves(builtin_registry(), GetParam())));
}

TEST_P(PolicyConformance, ResetRestoresAFreshEpisode) {
  SKIP_UNLESS(runs_on_lattice(), "lattice");
  EXPECT_TRUE(conformance::holds(conformance::check_reset_gives_a_fresh_episode(builtin_registry(), GetParam())));
}

TEST_P(PolicyConformance, TheSameSeedGivesTheSameTrajectory) {
  SKIP_UNLESS(runs_on_lattice(), "lattice");
  EXPECT_TRUE(conformance::holds(conformance::check_same_seed_same_trajectory(builtin_registry(), GetParam())));
}

TEST_P(PolicyConformance, GivesTheSameRecordsWhateverTheThreadCount) {
  SKIP_UNLESS(runs_on_lattice(), "lattice");
  EXPECT_TRUE(
      conformance::holds(conformance::check_same_records_whatever_the_threads(builtin_registry(), GetParam())));
}

// The largest miss rate each policy that may miss is allowed from (0, 3), and why.
// Policies absent here must never miss from there.
//
// The posterior policies miss by being stranded: the prior spans 2 y0 = 6 rows upwind of
// the contact's origin, 4 of them beyond the source's row, and a searcher that follows
// the posterior's mass there passes the source. Their allowances are the rates measured
// over 1000 episodes (seed 3: max-likelihood and most-likely 0.118, infotaxis and greedy
// 0.187, thompson 0.453, voting 0.570) plus five of their standard errors, so the check
// catches a policy that stops finding the source, not the modelling choice.
const std::map<std::string, double>& miss_allowances() {
  static const std::map<std::string, double> allowances{
      // A random walk strands itself upwind of the source's row about as often as not.
      {"random-walk", 0.9},
      // The posterior heuristics know nothing of the lattice's one-way rule and sometimes
      // step upwind past the source's row (rates measured as stated above).
      {"max-likelihood", 0.17},
      {"most-likely", 0.17},
      {"infotaxis", 0.25},
      {"greedy", 0.25},
      {"thompson", 0.53},
      {"voting", 0.65},
      // Its amplitude c sqrt(D y / V) is narrower than the lattice's cone |x| <= y, so it
      // passes the source's row off to the side: 0.230 over 1000 episodes (seed 3), plus
      // five standard errors.
      {"counterturning", 0.30},
  };
  return allowances;
}

TEST_P(PolicyConformance, FindsTheSourceFromThreeRowsDownwind) {
  SKIP_UNLESS(runs_on_lattice(), "lattice");
  constexpr std::uint64_t kEpisodes = 200;
  const eval::Scenario scenario = lattice({0, 3}, 10000);
  auto policy = make();
  std::uint64_t misses = 0;
  for (std::uint64_t i = 0; i < kEpisodes; ++i) {
    const eval::EpisodeRecord r = eval::run_episode(scenario, *policy, 3, i);
    ASSERT_NE(r.status, eval::EpisodeStatus::error) << r.error;
    misses += r.found() ? 0 : 1;
  }
  const auto allowance = miss_allowances().find(GetParam());
  if (allowance == miss_allowances().end()) {
    EXPECT_EQ(misses, 0U) << GetParam() << " missed from (0,3)";
    return;
  }
  // Misses ~ Binomial(n, q) with q <= the allowance; the bound is the binomial quantile
  // that a correct policy exceeds with probability below 1e-4.
  const boost::math::binomial_distribution<> law(kEpisodes, allowance->second);
  const double bound = boost::math::quantile(boost::math::complement(law, 1e-4));
  EXPECT_LE(static_cast<double>(misses), bound) << GetParam();
}

TEST_P(PolicyConformance, MakesOnlyLegalIsotropicMovesAndNeverFails) {
  SKIP_UNLESS(runs_on_isotropic(), "isotropic");
  for (const int dims : {1, 2, 3}) {
    const eval::Scenario scenario = isotropic(dims, 1.0, dims == 3 ? 9 : 0, 300);
    const auto& world = dynamic_cast<const plume::IsotropicWorld&>(*scenario.world);
    auto policy = make();
    for (std::uint64_t i = 0; i < 6; ++i) {
      eval::Trajectory t;
      const eval::EpisodeRecord r = eval::run_episode(scenario, *policy, 7, i, &t);
      ASSERT_NE(r.status, eval::EpisodeStatus::error) << r.error;
      ASSERT_EQ(static_cast<long>(t.points.size()), r.steps + 1);
      for (std::size_t k = 1; k < t.points.size(); ++k) {
        EXPECT_TRUE(world.contains(t.points[k].position)) << plume::to_string(t.points[k].position);
        // One cell along one axis, or none when the move ran into the grid's boundary.
        EXPECT_LE((t.points[k].position - t.points[k - 1].position).manhattan(), 1) << "at " << k << " in " << dims << "-D";
      }
    }
  }
}

TEST_P(PolicyConformance, ResetRestoresAFreshIsotropicEpisode) {
  SKIP_UNLESS(runs_on_isotropic(), "isotropic");
  const eval::Scenario scenario = isotropic(2, 1.0, 0, 2000);
  auto fresh = make();
  eval::Trajectory expected;
  const eval::EpisodeRecord first = eval::run_episode(scenario, *fresh, 11, 5, &expected);
  auto used = make();
  for (std::uint64_t i = 0; i < 5; ++i) eval::run_episode(scenario, *used, 11, i);
  eval::Trajectory again;
  EXPECT_EQ(eval::run_episode(scenario, *used, 11, 5, &again), first);
  expect_same(again, expected);
  auto cloned = used->clone();
  eval::Trajectory from_clone;
  EXPECT_EQ(eval::run_episode(scenario, *cloned, 11, 5, &from_clone), first);
  expect_same(from_clone, expected);
}

TEST_P(PolicyConformance, TheSameSeedGivesTheSameIsotropicTrajectory) {
  SKIP_UNLESS(runs_on_isotropic(), "isotropic");
  const eval::Scenario scenario = isotropic(3, 1.0, 9, 2000);
  for (std::uint64_t i = 0; i < 3; ++i) {
    eval::Trajectory a;
    eval::Trajectory b;
    const auto ra = eval::run_episode(scenario, *make(), 2024, i, &a);
    const auto rb = eval::run_episode(scenario, *make(), 2024, i, &b);
    EXPECT_EQ(ra, rb);
    expect_same(a, b);
  }
}

// The largest rate at which each policy that may miss is allowed not to find the source
// within 1000 steps in the 1-D benchmark (L = 2, I = 2, 33 cells), and why. Policies
// absent here must always find it.
const std::map<std::string, double>& isotropic_miss_allowances() {
  static const std::map<std::string, double> allowances{
      // It steps to the likeliest neighbour; once both neighbours have been visited (mass
      // 0) the tie-break sends it to and fro for good (measured: 0.54).
      {"greedy", 0.7},
      // 1000 steps is about the time a random walk takes to cover 33 cells (measured: 0.005).
      {"random-walk", 0.05},
  };
  return allowances;
}

TEST_P(PolicyConformance, FindsTheSourceInTheOneDimensionalBenchmark) {
  SKIP_UNLESS(runs_on_isotropic(), "isotropic");
  constexpr std::uint64_t kEpisodes = 200;
  const eval::Scenario scenario = isotropic(1, 2.0, 0, 1000);
  auto policy = make();
  std::uint64_t misses = 0;
  for (std::uint64_t i = 0; i < kEpisodes; ++i) {
    const eval::EpisodeRecord r = eval::run_episode(scenario, *policy, 3, i);
    ASSERT_NE(r.status, eval::EpisodeStatus::error) << r.error;
    misses += r.found() ? 0 : 1;
  }
  const auto allowance = isotropic_miss_allowances().find(GetParam());
  if (allowance == isotropic_miss_allowances().end()) {
    EXPECT_EQ(misses, 0U) << GetParam() << " missed in the 1-D benchmark";
    return;
  }
  // As above: the binomial quantile a correct policy exceeds with probability below 1e-4.
  const boost::math::binomial_distribution<> law(kEpisodes, allowance->second);
  const double bound = boost::math::quantile(boost::math::complement(law, 1e-4));
  EXPECT_LE(static_cast<double>(misses), bound) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(EveryRegisteredPolicy, PolicyConformance,
                         ::testing::ValuesIn(builtin_registry().names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name;
                           for (const char c : info.param) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

}  // namespace
}  // namespace olfsearch::policies
