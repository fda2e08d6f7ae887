// SPDX-License-Identifier: BSD-3-Clause
// The Bayes-consistent lattice protocol (--source prior, eval/prior_source_world.hpp): the
// source drawn from the belief's own prior given the first contact. Its draws follow the
// prior; it is deterministic given the episode's stream; and under it the strand budget's
// bound on the miss rate holds by construction (docs/infotaxis.md#the-strand-budget).
#include "eval/prior_source_world.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

#include <boost/math/distributions/binomial.hpp>

#include "eval/evaluator.hpp"
#include "eval/scenario.hpp"
#include "policies/registry.hpp"
#include "stats/statistics.hpp"
#include "inference/posterior.hpp"
#include "plume/world.hpp"

namespace olfsearch::eval {
namespace {

LatticeScenarioConfig prior_source_config(plume::Site start, int depth) {
  LatticeScenarioConfig c;
  c.start = start;
  c.likelihood = "exact";
  c.prior_depth = depth;
  c.source = SourceProtocol::prior;
  c.max_steps = 3000;
  return c;
}

TEST(PriorSourceWorld, DrawsItsSourcesFromTheBeliefsPriorRowByRow) {
  LatticeScenarioConfig c = prior_source_config({2, 6}, 8);
  c.prior_rows = {inference::RowPriorShape::scale_free, 1.0};
  const Scenario s = make_lattice_scenario(c);
  constexpr int kDraws = 20000;
  std::map<int, int> rows;
  std::map<int, double> expected;
  for (std::uint64_t i = 0; i < kDraws; ++i) {
    plume::Rng rng = plume::stream_for(5, i);
    const plume::Start start = s.world->first_contact(rng);
    ++rows[start.source.y];
    // The prior of this very contact, its row masses accumulated over the draws.
    const inference::Posterior prior = s.belief->prior(start);
    for (int y = prior.box().lo.y; y <= prior.box().hi.y; ++y) {
      for (int x = prior.box().lo.x; x <= prior.box().hi.x; ++x) expected[y] += prior.mass({x, y}) / kDraws;
    }
    EXPECT_GT(prior.mass(start.source), 0.0);
  }
  // Each row's count is a sum of independent Bernoulli draws with mean kDraws * expected
  // and variance at most that mean: 4.5 standard deviations over the 9 rows fail by
  // chance with probability below 1e-4.
  for (const auto& [y, p] : expected) {
    const double mean = kDraws * p;
    EXPECT_NEAR(rows[y], mean, 4.5 * std::sqrt(mean) + 1.0) << "row " << y;
  }
}

TEST(PriorSourceWorld, IsTheSameEpisodeForTheSameStreamAndKeepsThePapersContact) {
  const Scenario drawn = make_lattice_scenario(prior_source_config({0, 10}, 20));
  LatticeScenarioConfig paper = prior_source_config({0, 10}, 20);
  paper.source = SourceProtocol::fixed;
  const Scenario fixed = make_lattice_scenario(paper);
  for (std::uint64_t i = 0; i < 50; ++i) {
    plume::Rng a = plume::stream_for(9, i);
    plume::Rng b = plume::stream_for(9, i);
    plume::Rng c = plume::stream_for(9, i);
    const plume::Start first = drawn.world->first_contact(a);
    const plume::Start again = drawn.world->first_contact(b);
    const plume::Start paper_start = fixed.world->first_contact(c);
    EXPECT_EQ(first.source, again.source);
    EXPECT_EQ(first.contact, paper_start.contact);
    EXPECT_EQ(first.searcher, paper_start.searcher);
    EXPECT_LE(first.source.y, 9);
    EXPECT_GE(first.source.y, 9 - 20);
  }
}

TEST(PriorSourceScenario, NamesItsProtocolAndPriorInItsConfigAndReadsThemBack) {
  LatticeScenarioConfig c = prior_source_config({0, 10}, 30);
  c.prior_rows = {inference::RowPriorShape::scale_free, 1.5};
  const nlohmann::json j = to_json(c);
  EXPECT_EQ(j.at("source"), "prior");
  EXPECT_EQ(j.at("prior"), "scale-free");
  EXPECT_EQ(j.at("prior_exponent"), 1.5);
  const LatticeScenarioConfig back = lattice_scenario_config(j);
  EXPECT_EQ(back.source, SourceProtocol::prior);
  EXPECT_EQ(back.prior_rows.shape, inference::RowPriorShape::scale_free);
  EXPECT_EQ(back.prior_rows.exponent, 1.5);
  EXPECT_NE(make_lattice_scenario(c).describe().find("scale-free"), std::string::npos);
  // The paper's scenario keeps the keys it always had.
  const nlohmann::json paper = to_json(LatticeScenarioConfig{});
  EXPECT_FALSE(paper.contains("source"));
  EXPECT_FALSE(paper.contains("prior"));
  EXPECT_THROW(parse_source_protocol("drawn"), std::invalid_argument);
  nlohmann::json bad = j;
  bad["prior_exponent"] = -1.0;
  EXPECT_THROW(lattice_scenario_config(bad), std::invalid_argument);
}

// The budget's bound: a move newly strands a_t, the posterior mass of the rows it leaves,
// and P(stranded) = E[sum a_t] <= b when the source follows the posterior's own law,
// which --source prior makes true. So the miss count k of N episodes is Binomial(N, p)
// with p <= b (the stall guard keeps searches from the step limit; any that reached it
// would count as misses too, against the bound). The check fails by chance with
// probability at most 1e-3: it asks that P(Binomial(N, b) >= k) >= 1e-3. Plain infotaxis,
// with no budget, must break the same check, so that the test can fail.
TEST(PriorSourceScenario, HoldsTheStrandBudgetsBoundOnTheMissRate) {
  constexpr std::uint64_t kEpisodes = 1000;
  constexpr double kBudget = 0.05;
  const Scenario s = make_lattice_scenario(prior_source_config({0, 10}, 20));
  const auto registry = policies::builtin_registry();
  EvaluatorOptions options;
  options.seed = 11;
  options.threads = 2;
  const auto misses = [&](const std::string& spec) {
    const Evaluation e = evaluate(s, *registry.create(spec), kEpisodes, options);
    std::uint64_t k = 0;
    for (const EpisodeRecord& r : e.records) k += r.found() ? 0 : 1;
    return k;
  };
  const boost::math::binomial_distribution<double> bound(static_cast<double>(kEpisodes), kBudget);
  const auto plausible = [&](std::uint64_t k) {
    return k == 0 || boost::math::cdf(boost::math::complement(bound, static_cast<double>(k - 1))) >= 1e-3;
  };
  const std::uint64_t budgeted = misses("infotaxis:strand_budget=0.05,distance_weight=0.03");
  EXPECT_TRUE(plausible(budgeted)) << budgeted << " misses of " << kEpisodes;
  const std::uint64_t plain = misses("infotaxis");
  EXPECT_FALSE(plausible(plain)) << plain << " misses of " << kEpisodes;
}

// The odds rule's bound holds for the sources of each distance, not only on average: a
// source of row rho is stranded with probability at most beta whatever rho
// (inference/stranding_odds.hpp, Ville's inequality). Episodes are grouped by the row
// of their drawn source (the episode's stream gives it: its first draw is the contact),
// near (at most kNear rows upwind of the searcher) and far, and each group's miss count
// must pass the budget test's Binomial check at 1e-3 (two groups: 2e-3 in all). The strand
// budget of the same size, which bounds only the average over the rows, strands the near
// sources more often than that: it must break the check on the near group, so that the
// test can fail.
TEST(PriorSourceScenario, HoldsTheStrandOddsBoundForTheSourcesOfEachDistance) {
  constexpr std::uint64_t kEpisodes = 1500;
  constexpr std::uint64_t kSeed = 13;
  constexpr double kBeta = 0.05;
  constexpr int kNear = 5;
  const plume::Site start{0, 10};
  const Scenario s = make_lattice_scenario(prior_source_config(start, 30));
  const auto registry = policies::builtin_registry();
  EvaluatorOptions options;
  options.seed = kSeed;
  options.threads = 2;
  struct Counts {
    std::uint64_t episodes = 0;
    std::uint64_t misses = 0;
  };
  const auto by_distance = [&](const std::string& spec) {
    const Evaluation e = evaluate(s, *registry.create(spec), kEpisodes, options);
    std::array<Counts, 2> groups{};  // near, far
    for (const EpisodeRecord& r : e.records) {
      plume::Rng rng = plume::stream_for(kSeed, r.index);
      const plume::Start first = s.world->first_contact(rng);
      const bool near = first.searcher.y - first.source.y <= kNear;
      Counts& g = groups[near ? 0 : 1];
      ++g.episodes;
      g.misses += r.found() ? 0 : 1;
      // The source drawn here is the episode's: no search is shorter than its rows.
      if (r.found()) {
        EXPECT_GE(r.steps, first.searcher.y - first.source.y);
      }
    }
    return groups;
  };
  const auto plausible = [&](const Counts& g) {
    if (g.misses == 0) return true;
    const boost::math::binomial_distribution<double> bound(static_cast<double>(g.episodes), kBeta);
    return boost::math::cdf(boost::math::complement(bound, static_cast<double>(g.misses - 1))) >= 1e-3;
  };
  const auto odds = by_distance("infotaxis:strand_odds=0.05,distance_weight=0.03");
  for (const Counts& g : odds) {
    ASSERT_GT(g.episodes, 100u);
    EXPECT_TRUE(plausible(g)) << g.misses << " misses of " << g.episodes;
  }
  const auto budget = by_distance("infotaxis:strand_budget=0.05,distance_weight=0.03");
  EXPECT_FALSE(plausible(budget[0])) << budget[0].misses << " misses of " << budget[0].episodes << " near sources";
}

}  // namespace
}  // namespace olfsearch::eval
