// The infotaxis planner: its expected entropies (both looks, both worlds) against explicit
// posterior copies updated per outcome, and the lookahead's consistency with the one-step planner.
#include "policies/infotaxis.hpp"

#include <cmath>
#include <memory>
#include <span>

#include <gtest/gtest.h>

#include "inference/isotropic_likelihood.hpp"
#include "inference/lattice_likelihood.hpp"
#include "inference/posterior.hpp"
#include "plume/exact_sampler.hpp"
#include "plume/isotropic_world.hpp"
#include "plume/lattice_world.hpp"
#include "policies/move_evaluation.hpp"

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
    const BeliefView view = BeliefView::of(e.posterior);
    const BeliefTotals t = totals(view);
    for (const plume::Move m : e.world->moves()) {
      const Site dest = e.world->apply(e.position, m);
      MoveLook look;
      look_at(view, t, dest, look);
      const inference::Predictive pred = e.posterior.predictive(dest);
      EXPECT_NEAR(look.p_found, pred.found, 1e-12);
      for (std::size_t k = 0; k < look.p_outcome.size(); ++k) {
        EXPECT_NEAR(look.p_outcome[k], pred.outcome[k], 1e-12) << "outcome " << k;
      }
      const double brute = brute_force_expected_entropy(e.posterior, dest);
      EXPECT_NEAR(look.expected_entropy, brute, 1e-9) << "seed " << seed << " move " << plume::to_string(m);

      // The planner's shortcut (no entropy per outcome, one outcome by complement).
      MoveLook quick;
      look_at_expected_entropy(view, t, std::span<const Site>(&dest, 1), std::span<MoveLook>(&quick, 1));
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
    const BeliefView view = BeliefView::of(posterior);
    const BeliefTotals t = totals(view);
    for (const plume::Move m : world->moves()) {
      const Site dest = world->apply(r, m);
      const double brute = brute_force_expected_entropy(posterior, dest);
      MoveLook full;
      look_at(view, t, dest, full);
      MoveLook quick;
      look_at_expected_entropy(view, t, std::span<const Site>(&dest, 1), std::span<MoveLook>(&quick, 1));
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

TEST(Infotaxis, TwoStepLookaheadValuesEqualAnExplicitTree) {
  // horizon 2, discount 1: value(m1) = sum_k1 P(k1) min_m2 E[H after m2] computed here with
  // explicit posterior copies.
  const Episode e = small_episode("exact", 3, 2);
  InfotaxisPolicy two;
  two.set("horizon", 2);
  two.reset({e.world.get(), e.position, Observation::nothing(), 3});
  Knowledge k;
  k.world = e.world.get();
  k.position = e.position;
  k.posterior = &e.posterior;
  two.act(k);
  const auto& scores = two.last_scores();
  ASSERT_EQ(scores.size(), e.world->moves().size());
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
        best = std::min(best, brute_force_expected_entropy(after, e.world->apply(scored.destination, m2)));
      }
      value += p1 * best;
    }
    EXPECT_NEAR(scored.value, value, 1e-9) << plume::to_string(scored.move);
  }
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

TEST(Infotaxis, RefusesToActWithoutAPosterior) {
  InfotaxisPolicy p;
  Knowledge k;
  EXPECT_THROW(p.act(k), std::logic_error);
}

}  // namespace
}  // namespace olfsearch::policies
