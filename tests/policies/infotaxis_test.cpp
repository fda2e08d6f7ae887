// SPDX-License-Identifier: BSD-3-Clause
// The infotaxis planner: its expected entropies (both looks, both worlds) against explicit
// posterior copies updated per outcome, and the lookahead's consistency with the one-step planner.
#include "policies/infotaxis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "inference/isotropic_likelihood.hpp"
#include "inference/lattice_likelihood.hpp"
#include "inference/posterior.hpp"
#include "plume/exact_sampler.hpp"
#include "plume/isotropic_world.hpp"
#include "plume/lattice_world.hpp"
#include "inference/move_evaluation.hpp"
#include "plume/world.hpp"
#include "policies/world_needs.hpp"

namespace olfsearch::policies {
namespace {

using plume::Observation;
using plume::Site;

struct Episode {
  std::shared_ptr<const plume::LatticeWorld> world;
  inference::Posterior posterior;
  Site position;
};

// A small lattice search a few steps in: the prior of a contact at (1, 6), then a fixed
// path upwind with observations drawn from the exact sampler (seeded).
Episode small_episode(const std::string& law, std::uint64_t seed, int steps) {
  const plume::PlumeParams params;
  auto world = std::make_shared<const plume::LatticeWorld>(params, Site{1, 6});
  auto likelihood = inference::make_lattice_likelihood(law, params, 16);
  plume::Rng rng(seed);
  const Observation contact = world->sampler().first_contact(Site{1, 6} - Site{0, 0}, rng);
  inference::Posterior posterior = inference::lattice_prior(likelihood, {1, 6}, contact, 12);
  Site r{1, 6};
  for (int i = 0; i < steps; ++i) {
    r = r + plume::Move(i % 2 == 0 ? -1 : 0, -1);
    if (r == Site{0, 0}) break;
    const Observation o = world->observe({0, 0}, r, rng);
    posterior.update(r, o);
  }
  return {world, posterior, r};
}

// The expected entropy after a move, by brute force: a copy of the posterior updated with
// every outcome, its entropy weighted by that outcome's predictive probability.
double brute_force_expected_entropy(const inference::Posterior& p, Site dest) {
  const inference::Predictive pred = p.predictive(dest);
  double expected = 0.0;
  for (int k = 0; k < p.likelihood().outcome_count(); ++k) {
    const double pk = pred.outcome[static_cast<std::size_t>(k)];
    if (pk <= 0.0) continue;
    inference::Posterior copy = p;
    copy.update(dest, p.likelihood().outcome(k));
    expected += pk * copy.entropy_nats();
  }
  return expected;
}

class ExpectedEntropy : public ::testing::TestWithParam<std::string> {};

TEST_P(ExpectedEntropy, EqualsExplicitPosteriorCopiesUpdatedPerOutcome) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Episode e = small_episode(GetParam(), seed, 3);
    const inference::BeliefView view = inference::BeliefView::of(e.posterior);
    const inference::BeliefTotals t = inference::totals(view);
    for (const plume::Move m : e.world->moves()) {
      const Site dest = e.world->apply(e.position, m);
      inference::MoveLook look;
      inference::look_at(view, t, dest, look);
      const inference::Predictive pred = e.posterior.predictive(dest);
      EXPECT_NEAR(look.p_found, pred.found, 1e-12);
      for (std::size_t k = 0; k < look.p_outcome.size(); ++k) {
        EXPECT_NEAR(look.p_outcome[k], pred.outcome[k], 1e-12) << "outcome " << k;
      }
      const double brute = brute_force_expected_entropy(e.posterior, dest);
      EXPECT_NEAR(look.expected_entropy, brute, 1e-9) << "seed " << seed << " move " << plume::to_string(m);

      // The planner's shortcut (no entropy per outcome, one outcome by complement).
      inference::MoveLook quick;
      inference::look_at_expected_entropy(view, t, std::span<const Site>(&dest, 1), std::span<inference::MoveLook>(&quick, 1));
      EXPECT_NEAR(quick.p_found, pred.found, 1e-12);
      for (std::size_t k = 0; k < quick.p_outcome.size(); ++k) {
        EXPECT_NEAR(quick.p_outcome[k], pred.outcome[k], 1e-12) << "outcome " << k;
      }
      EXPECT_NEAR(quick.expected_entropy, brute, 1e-9) << "seed " << seed << " move " << plume::to_string(m);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothLaws, ExpectedEntropy, ::testing::Values("gauss", "exact"));

// The same on the isotropic world, whose tables cover every offset of the grid and
// whose hit levels are Poisson: a 2-D search a few steps in, and every move's expected
// entropy from both looks against explicit copies.
TEST(ExpectedEntropyIsotropic, BothLooksEqualExplicitPosteriorCopies) {
  plume::IsotropicParams params;
  params.dims = 2;
  params.lambda = 2.0;
  params.intensity = 2.0;
  params.grid_size = 15;
  const auto world = std::make_shared<const plume::IsotropicWorld>(params);
  const auto likelihood = inference::make_isotropic_likelihood(world->params());
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    plume::Rng rng(seed);
    const plume::Start start = world->first_contact(rng);
    inference::Posterior posterior =
        inference::isotropic_prior(likelihood, world->params(), start.searcher, start.contact);
    Site r = start.searcher;
    for (int i = 0; i < 3; ++i) {
      const Site next = world->apply(r, world->moves()[static_cast<std::size_t>(i % 2)]);
      if (next == start.source) break;
      r = next;
      posterior.update(r, world->observe(start.source, r, rng));
    }
    const inference::BeliefView view = inference::BeliefView::of(posterior);
    const inference::BeliefTotals t = inference::totals(view);
    for (const plume::Move m : world->moves()) {
      const Site dest = world->apply(r, m);
      const double brute = brute_force_expected_entropy(posterior, dest);
      inference::MoveLook full;
      inference::look_at(view, t, dest, full);
      inference::MoveLook quick;
      inference::look_at_expected_entropy(view, t, std::span<const Site>(&dest, 1), std::span<inference::MoveLook>(&quick, 1));
      EXPECT_NEAR(full.expected_entropy, brute, 1e-9) << "seed " << seed;
      EXPECT_NEAR(quick.expected_entropy, brute, 1e-9) << "seed " << seed;
      const inference::Predictive pred = posterior.predictive(dest);
      for (std::size_t k = 0; k < quick.p_outcome.size(); ++k) {
        EXPECT_NEAR(quick.p_outcome[k], pred.outcome[k], 1e-12) << "outcome " << k;
      }
    }
  }
}

TEST(Infotaxis, TwoStepLookaheadWithZeroDiscountChoosesAsTheOneStepPlanner) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Episode e = small_episode("gauss", seed, 2);
    InfotaxisPolicy one;
    InfotaxisPolicy two;
    two.set("horizon", 2);
    two.set("discount", 0.0);
    const EpisodeStart start{e.world.get(), e.position, Observation::nothing(), seed};
    one.reset(start);
    two.reset(start);
    Knowledge k;
    k.world = e.world.get();
    k.position = e.position;
    k.posterior = &e.posterior;
    EXPECT_EQ(one.act(k).move, two.act(k).move) << "seed " << seed;
  }
}

// Checks a horizon-2 planner (discount 1) against the explicit tree: value(m1) =
// sum_k1 P(k1) min_m2 E[H after m2], with explicit posterior copies, m2 among the moves that
// `second` keeps.
// The root's scores of a horizon-2 planner at the fixture of the explicit-tree tests.
std::vector<InfotaxisPolicy::Scored> two_step_scores(const Episode& e, bool upwind_only) {
  InfotaxisPolicy two;
  two.set("horizon", 2);
  two.set("lookahead_upwind", upwind_only ? 1 : 0);
  two.reset({e.world.get(), e.position, Observation::nothing(), 3});
  Knowledge k;
  k.world = e.world.get();
  k.position = e.position;
  k.posterior = &e.posterior;
  two.act(k);
  return two.last_scores();
}

template <class Second>
void expect_two_step_values_of_an_explicit_tree(bool upwind_only, Second second) {
  const Episode e = small_episode("exact", 3, 2);
  const std::vector<InfotaxisPolicy::Scored> scores = two_step_scores(e, upwind_only);
  ASSERT_EQ(scores.size(), e.world->moves().size());  // the root weighs every move
  for (const auto& scored : scores) {
    const inference::Predictive pred = e.posterior.predictive(scored.destination);
    double value = 0.0;
    for (int k1 = 0; k1 < e.posterior.likelihood().outcome_count(); ++k1) {
      const double p1 = pred.outcome[static_cast<std::size_t>(k1)];
      if (p1 <= 0.0) continue;
      inference::Posterior after = e.posterior;
      after.update(scored.destination, e.posterior.likelihood().outcome(k1));
      double best = INFINITY;
      for (const plume::Move m2 : e.world->moves()) {
        if (!second(m2)) continue;
        best = std::min(best, brute_force_expected_entropy(after, e.world->apply(scored.destination, m2)));
      }
      value += p1 * best;
    }
    EXPECT_NEAR(scored.value, value, 1e-9) << plume::to_string(scored.move);
  }
}

TEST(Infotaxis, TwoStepLookaheadValuesEqualAnExplicitTree) {
  expect_two_step_values_of_an_explicit_tree(false, [](plume::Move) { return true; });
}

TEST(Infotaxis, UpwindLookaheadValuesEqualAnExplicitTreeOverTheUpwindMoves) {
  // The lattice's wind blows toward +y: its upwind moves have dy = -1.
  expect_two_step_values_of_an_explicit_tree(true, [](plume::Move m) { return m.dy() == -1; });

  // The fixture tells the trees apart: some move's best continuation stays in its row.
  const Episode e = small_episode("exact", 3, 2);
  const std::vector<InfotaxisPolicy::Scored> all = two_step_scores(e, false);
  const std::vector<InfotaxisPolicy::Scored> upwind = two_step_scores(e, true);
  ASSERT_EQ(all.size(), upwind.size());
  bool differs = false;
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_GE(upwind[i].value, all[i].value - 1e-12);  // a minimum over fewer moves
    differs = differs || upwind[i].value > all[i].value + 1e-9;
  }
  EXPECT_TRUE(differs);
}

TEST(Infotaxis, UpwindLookaheadNeedsAWindAndOnlyWithALookahead) {
  InfotaxisPolicy p;
  p.set("lookahead_upwind", 1);
  EXPECT_FALSE(p.world_needs().wind);  // horizon 1: no tree to restrict
  p.set("horizon", 2);
  EXPECT_TRUE(p.world_needs().wind);
  plume::IsotropicParams params;
  params.dims = 2;
  params.grid_size = 15;
  const plume::IsotropicWorld isotropic(params);
  EXPECT_FALSE(can_run_in(p.world_needs(), isotropic));
  // And the episode is refused at its start, with the world named, not run as a whole tree.
  try {
    p.reset({&isotropic, isotropic.centre(), Observation::hit_count(1), 1});
    ADD_FAILURE() << "reset ran an upwind lookahead in a world without a wind";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'isotropic'"), std::string::npos) << e.what();
  }
  p.set("horizon", 1);
  EXPECT_NO_THROW(p.reset({&isotropic, isotropic.centre(), Observation::hit_count(1), 1}));
}

TEST(Infotaxis, TieMarginChoosesTheMoveNearestTheMassAmongThoseWithinIt) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Episode e = small_episode("gauss", seed, 2);
    Knowledge k;
    k.world = e.world.get();
    k.position = e.position;
    k.posterior = &e.posterior;
    const EpisodeStart start{e.world.get(), e.position, Observation::nothing(), seed};
    InfotaxisPolicy plain;
    plain.reset(start);
    const plume::Move plain_move = plain.act(k).move;
    for (const double margin : {1e-3, 0.05, 10.0}) {
      InfotaxisPolicy tied;
      tied.set("tie_margin", margin);
      tied.reset(start);
      tied.act(k);
      const auto& scores = tied.last_scores();
      const std::size_t chosen = tied.last_choice();
      double best = INFINITY;
      for (const auto& x : scores) best = std::min(best, x.value);
      ASSERT_LE(scores[chosen].value, best + margin) << "seed " << seed << " margin " << margin;
      const inference::BeliefView view = inference::BeliefView::of(e.posterior);
      const double steps = inference::expected_steps(view, *e.world, scores[chosen].destination).mean_steps;
      for (const auto& x : scores) {
        if (x.value > best + margin) continue;
        EXPECT_GE(inference::expected_steps(view, *e.world, x.destination).mean_steps, steps - 1e-9)
            << "seed " << seed << " margin " << margin << " " << plume::to_string(x.move);
      }
      // With the values of the other moves far beyond the margin the choice is the plain one.
      bool alone = true;
      for (const auto& x : scores) {
        if (x.move != plain_move && x.value <= best + margin) alone = false;
      }
      if (alone) {
        EXPECT_EQ(scores[chosen].move, plain_move) << "seed " << seed;
      }
    }
  }
}

TEST(Infotaxis, AParameterSetBetweenDecisionsRulesTheNextOne) {
  // The planner keeps its parameters read between decisions: a value set after a decision
  // must still rule the next one. A cap of 0 rules out every move that strands mass.
  const Episode e = small_episode("gauss", 2, 1);
  InfotaxisPolicy p;
  p.reset({e.world.get(), e.position, Observation::nothing(), 2});
  Knowledge k;
  k.world = e.world.get();
  k.position = e.position;
  k.posterior = &e.posterior;
  p.act(k);
  const bool any_ruled_out = std::any_of(p.last_scores().begin(), p.last_scores().end(),
                                         [](const InfotaxisPolicy::Scored& x) { return !x.allowed; });
  ASSERT_FALSE(any_ruled_out);
  p.set("strand_cap", 0.0);
  p.act(k);
  bool ruled_out = false;
  for (const auto& x : p.last_scores()) {
    if (x.stranded > 0.0) {
      EXPECT_FALSE(x.allowed) << plume::to_string(x.move);
      ruled_out = true;
    }
  }
  EXPECT_TRUE(ruled_out) << "the test needs a move that strands mass";
}

TEST(Infotaxis, StrandCapRulesOutMovesThatAbandonTooMuchMass) {
  const Episode e = small_episode("gauss", 2, 1);
  InfotaxisPolicy capped;
  capped.set("strand_cap", 0.0);
  capped.reset({e.world.get(), e.position, Observation::nothing(), 2});
  Knowledge k;
  k.world = e.world.get();
  k.position = e.position;
  k.posterior = &e.posterior;
  const plume::Move chosen = capped.act(k).move;
  // Every upwind move strands the searcher's own row and the mass below it; with a cap of
  // 0 the chosen move strands no more than staying does.
  double stay_stranded = 0.0;
  double chosen_stranded = 0.0;
  for (const auto& s : capped.last_scores()) {
    if (s.move.is_stay()) stay_stranded = s.stranded;
    if (s.move == chosen) chosen_stranded = s.stranded;
  }
  EXPECT_LE(chosen_stranded, stay_stranded + 1e-15);
}

// The model of a lattice search as the planner believes it: the source drawn from the
// prior of a contact at (1, 6) (exact likelihood, 12 rows deep), observations drawn from
// the exact sampler given that source. Under it the posterior mass a move newly strands
// is the probability that this move strands the source, so over whole searches the mean
// of their sum is the stranding rate. The searcher goes on after stranding (it cannot
// know), until it finds the source or reaches the step limit.
struct BayesianSearches {
  std::shared_ptr<const plume::LatticeWorld> world;
  std::shared_ptr<const inference::Likelihood> likelihood;
  Observation contact;
  static constexpr Site kContactSite{1, 6};
  static constexpr int kDepth = 12;
  static constexpr long kStepLimit = 150;

  BayesianSearches() {
    const plume::PlumeParams params;
    world = std::make_shared<const plume::LatticeWorld>(params, kContactSite, 2 * kDepth);
    likelihood = inference::make_lattice_likelihood("exact", params, 2 * kDepth);
    plume::Rng rng(11);
    contact = world->sampler().first_contact(kContactSite - Site{0, 0}, rng);
  }

  struct Outcome {
    bool stranded = false;
    double newly_stranded_sum = 0.0;  // sum over the moves made of the mass each newly stranded
  };

  // One search; `check` sees the policy after every decision, with the budget spent before it.
  template <class Check>
  Outcome run(InfotaxisPolicy& policy, std::uint64_t seed, Check&& check) const {
    inference::Posterior posterior = inference::lattice_prior(likelihood, kContactSite, contact, kDepth);
    plume::Rng rng(seed);
    const Site source = draw_source(posterior, rng);
    policy.reset({world.get(), kContactSite, contact, seed});
    Knowledge k;
    k.world = world.get();
    k.position = kContactSite;
    k.posterior = &posterior;
    Outcome out;
    for (long step = 0; step < kStepLimit; ++step) {
      const inference::BeliefView view = inference::BeliefView::of(posterior);
      const double spent_before = policy.budget_spent();
      const plume::Move m = policy.act(k).move;
      check(policy, spent_before);
      const Site dest = world->apply(k.position, m);
      out.newly_stranded_sum +=
          inference::stranded_mass(view, *world, dest) - inference::stranded_mass(view, *world, k.position);
      k.position = dest;
      if (dest == source) break;
      out.stranded = out.stranded || !world->can_reach(source, dest);
      k.observation = world->observe(source, dest, rng);
      posterior.update(dest, k.observation);
    }
    return out;
  }

  static Site draw_source(const inference::Posterior& p, plume::Rng& rng) {
    const auto& box = p.box();
    double u = rng.uniform();
    for (int y = box.lo.y; y <= box.hi.y; ++y) {
      for (int x = box.lo.x; x <= box.hi.x; ++x) {
        u -= p.mass({x, y, 0});
        if (u < 0.0) return {x, y, 0};
      }
    }
    return p.map_site();  // u left over by rounding: any live site will do
  }
};

// Plain infotaxis strands the source often, which gives the identity power.
TEST(Infotaxis, NewlyStrandedMassSumsToTheStrandingRateUnderTheModel) {
  const BayesianSearches model;
  InfotaxisPolicy plain;
  constexpr int kSearches = 1500;
  double strand_rate = 0.0;
  double mean_sum = 0.0;
  std::vector<double> gaps;  // 1{stranded} - sum, whose mean is 0
  for (int i = 0; i < kSearches; ++i) {
    const auto o = model.run(plain, 100 + static_cast<std::uint64_t>(i), [](const auto&, double) {});
    strand_rate += o.stranded ? 1.0 : 0.0;
    mean_sum += o.newly_stranded_sum;
    gaps.push_back((o.stranded ? 1.0 : 0.0) - o.newly_stranded_sum);
  }
  strand_rate /= kSearches;
  mean_sum /= kSearches;
  double var = 0.0;
  for (const double g : gaps) var += (g - (strand_rate - mean_sum)) * (g - (strand_rate - mean_sum));
  var /= kSearches - 1;
  // The gaps are independent across searches: their mean is within 4 standard errors
  // (sample standard deviation / sqrt(n)) of 0 but for a chance of 6e-5.
  EXPECT_GT(strand_rate, 0.05) << "too few strandings for the check to mean anything";
  EXPECT_NEAR(strand_rate, mean_sum, 4.0 * std::sqrt(var / kSearches));
}

TEST(Infotaxis, StrandBudgetBoundsWhatTheSearchStrandsAndSoItsStrandingRate) {
  const BayesianSearches model;
  constexpr double kBudget = 0.05;
  InfotaxisPolicy budgeted;
  budgeted.set("strand_budget", kBudget);
  constexpr int kSearches = 1500;
  int stranded = 0;
  int ruled_out = 0;
  for (int i = 0; i < kSearches; ++i) {
    const auto check = [&](const InfotaxisPolicy& p, double spent_before) {
      const auto& scores = p.last_scores();
      const auto& chosen = scores[p.last_choice()];
      for (const auto& s : scores) {
        if (s.move.dy() == 0) {
          EXPECT_EQ(s.newly_stranded, 0.0) << "a move along the row strands nothing new";
        }
        EXPECT_EQ(s.allowed, spent_before + s.newly_stranded <= kBudget + 1e-12);
        ruled_out += s.allowed ? 0 : 1;
      }
      EXPECT_TRUE(chosen.allowed);
      EXPECT_DOUBLE_EQ(p.budget_spent(), spent_before + chosen.newly_stranded);
    };
    const auto o = model.run(budgeted, 100 + static_cast<std::uint64_t>(i), check);
    EXPECT_LE(budgeted.budget_spent(), kBudget + 1e-12);
    EXPECT_NEAR(o.newly_stranded_sum, budgeted.budget_spent(), 1e-12);
    stranded += o.stranded ? 1 : 0;
  }
  EXPECT_GT(ruled_out, 0) << "the budget never bound";
  // The stranding rate's expectation is at most the budget; a binomial count of n = 1500
  // at p = 0.05 exceeds its mean by 4 standard deviations with probability below 1e-4.
  const double sd = std::sqrt(kBudget * (1.0 - kBudget) / kSearches);
  EXPECT_LE(static_cast<double>(stranded) / kSearches, kBudget + 4.0 * sd);
}

// strand_odds rules out a move while a row it strands keeps a Bayes factor above the
// setting (inference/stranding_odds.hpp gives the factor); with a budget beside it a move
// passes either rule, and every move made spends the budget.
TEST(Infotaxis, StrandOddsRulesOutMovesByTheirRowsFactorBesideTheBudget) {
  const BayesianSearches model;
  constexpr double kOdds = 0.05;
  constexpr double kBudget = 0.01;
  int ruled_out = 0;
  int passed_by_odds = 0;  // moves upwind that strand mass the budget could not pay for
  for (const int blocks : {1, 4}) {
  InfotaxisPolicy p;
  p.set("strand_odds", kOdds);
  p.set("strand_budget", kBudget);
  p.set("strand_odds_blocks", blocks);
  for (int i = 0; i < 200; ++i) {
    const auto check = [&](const InfotaxisPolicy& q, double spent_before) {
      const auto& scores = q.last_scores();
      const auto& chosen = scores[q.last_choice()];
      for (const auto& x : scores) {
        if (x.move.dy() == 0) {
          EXPECT_EQ(x.stranding_factor, 0.0) << "a move along the row strands no row";
        }
        const bool by_odds = x.stranding_factor <= kOdds;
        const bool by_budget = spent_before + x.newly_stranded <= kBudget + 1e-12;
        EXPECT_EQ(x.allowed, by_odds || by_budget);
        ruled_out += x.allowed ? 0 : 1;
        passed_by_odds += x.move.dy() != 0 && by_odds && !by_budget ? 1 : 0;
      }
      EXPECT_TRUE(chosen.allowed);
      EXPECT_DOUBLE_EQ(q.budget_spent(), spent_before + chosen.newly_stranded);
    };
    model.run(p, 300 + static_cast<std::uint64_t>(i), check);
  }
  }
  EXPECT_GT(ruled_out, 0) << "the rules never bound";
  EXPECT_GT(passed_by_odds, 0) << "the odds rule never let a move through that the budget refused";
}

// With nothing left to spend, a move upwind out of a row that holds mass is ruled out;
// when the move chosen then teaches less than stall_gain, the planner steps along its row
// toward the row's nearest live cell instead (the only way to resolve that mass). Whether
// that ends real stalls is tested on whole searches (tests/eval/episode_test.cpp).
TEST(Infotaxis, AStalledBudgetSweepsTheRowTowardItsNearestLiveCell) {
  int stalls = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    // One step upwind: without a hit, the searcher's row may still hold the source. Its
    // neighbours in the row visited too, so that no single step finds anything there.
    const Episode e = small_episode("gauss", seed, 1);
    inference::Posterior p = e.posterior;
    p.exclude(e.position + plume::Move(-1, 0));
    p.exclude(e.position + plume::Move(1, 0));
    double row_mass = 0.0;
    for (int x = p.box().lo.x; x <= p.box().hi.x; ++x) row_mass += p.mass({x, e.position.y, 0});
    if (row_mass == 0.0) continue;
    ++stalls;
    // The nearest live cell of the row, the lower x on a tie.
    int nearest = 0;
    for (int d = 1; nearest == 0 && d < 100; ++d) {
      if (p.mass({e.position.x - d, e.position.y, 0}) > 0.0) {
        nearest = -1;
      } else if (p.mass({e.position.x + d, e.position.y, 0}) > 0.0) {
        nearest = 1;
      }
    }
    ASSERT_NE(nearest, 0);
    Knowledge k;
    k.world = e.world.get();
    k.position = e.position;
    k.posterior = &p;

    InfotaxisPolicy guarded;
    guarded.set("strand_budget", 0.0);
    guarded.set("stall_gain", 10.0);  // more than any one lattice observation can teach
    guarded.reset({e.world.get(), e.position, Observation::nothing(), 2});
    const plume::Move sweep = guarded.act(k).move;
    for (const auto& s : guarded.last_scores()) {
      if (s.move.dy() != 0) {
        EXPECT_FALSE(s.allowed) << plume::to_string(s.move) << " seed " << seed;
      }
    }
    EXPECT_EQ(sweep, plume::Move(nearest, 0)) << "seed " << seed;

    // Without the guard the planner takes its best allowed move.
    InfotaxisPolicy unguarded;
    unguarded.set("strand_budget", 0.0);
    unguarded.set("stall_gain", 0.0);
    unguarded.reset({e.world.get(), e.position, Observation::nothing(), 2});
    const plume::Move chosen = unguarded.act(k).move;
    const auto& scores = unguarded.last_scores();
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : scores) {
      if (s.allowed) best = std::min(best, s.value);
    }
    EXPECT_EQ(scores[unguarded.last_choice()].value, best) << "seed " << seed;
    EXPECT_EQ(scores[unguarded.last_choice()].move, chosen);
  }
  EXPECT_GT(stalls, 5) << "too few stalled starts for the check to mean anything";
}

TEST(Infotaxis, RefusesToActWithoutAPosterior) {
  InfotaxisPolicy p;
  Knowledge k;
  EXPECT_THROW(p.act(k), std::logic_error);
}

}  // namespace
}  // namespace olfsearch::policies
