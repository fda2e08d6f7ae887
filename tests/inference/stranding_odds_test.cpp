// SPDX-License-Identifier: BSD-3-Clause
// The Bayes factors of the rows a move strands (inference/stranding_odds.hpp): the factor
// from a row's two masses, a belief's row masses kept by coordinates, and the worst factor
// of a move against the same quantities summed from the cells.
#include "inference/stranding_odds.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include <gtest/gtest.h>

#include "inference/lattice_likelihood.hpp"
#include "inference/move_evaluation.hpp"
#include "inference/posterior.hpp"
#include "plume/lattice_world.hpp"
#include "plume/random.hpp"

namespace olfsearch::inference {
namespace {

using plume::Observation;
using plume::Site;

TEST(RowBayesFactor, IsThePosteriorOddsOverThePriorOdds) {
  EXPECT_DOUBLE_EQ(row_bayes_factor(0.5, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(row_bayes_factor(0.1, 0.01), (0.01 / 0.99) / (0.1 / 0.9));
  EXPECT_DOUBLE_EQ(row_bayes_factor(0.01, 0.1), (0.1 / 0.9) / (0.01 / 0.99));
  EXPECT_EQ(row_bayes_factor(0.2, 0.0), 0.0);
  EXPECT_EQ(row_bayes_factor(0.0, 0.3), std::numeric_limits<double>::infinity());
  EXPECT_EQ(row_bayes_factor(0.3, 1.0), std::numeric_limits<double>::infinity());
}

// The sum of the probabilities of row y's sites.
double row_mass(const Posterior& p, int y) {
  double m = 0.0;
  for (int x = p.box().lo.x; x <= p.box().hi.x; ++x) m += p.mass({x, y});
  return m;
}

struct LatticeSearch {
  std::shared_ptr<const plume::LatticeWorld> world;
  Posterior prior;
  Posterior now;
  Site position;
};

// A prior 30 rows deep from (0, 20), then 12 steps of the path (0, 1) upwind with the
// world's observations of a source at (0, 0), none a hit by the choice of seed.
LatticeSearch search_without_hits() {
  const plume::PlumeParams params;
  const Site start{0, 20};
  auto world = std::make_shared<const plume::LatticeWorld>(params, start);
  auto likelihood = make_lattice_likelihood("exact", params, 32);
  Posterior prior = lattice_prior(likelihood, start, Observation::lattice_hit(0), 30);
  Posterior now = prior;
  Site r = start;
  for (int i = 0; i < 12; ++i) {
    r = {r.x + (i % 2 == 0 ? 1 : -1), i % 3 == 2 ? r.y - 1 : r.y};
    now.update(r, Observation::nothing());
  }
  return {world, std::move(prior), std::move(now), r};
}

TEST(RowMasses, AreTheRowsProbabilitiesByTheirCoordinates) {
  const LatticeSearch s = search_without_hits();
  const RowMasses m = RowMasses::of(BeliefView::of(s.prior));
  double total = 0.0;
  for (int y = s.prior.box().lo.y; y <= s.prior.box().hi.y; ++y) {
    EXPECT_NEAR(m.at(y, 0), row_mass(s.prior, y), 1e-12) << "row " << y;
    total += m.at(y, 0);
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_EQ(m.at(s.prior.box().hi.y + 1, 0), 0.0);
  EXPECT_EQ(m.at(s.prior.box().lo.y - 1, 0), 0.0);
  EXPECT_EQ(m.at(s.prior.box().lo.y, 1), 0.0);
}

TEST(WorstStrandingFactor, IsTheFactorOfTheRowAnUpwindMoveLeavesAndZeroAlongTheRow) {
  const LatticeSearch s = search_without_hits();
  const BeliefView b = BeliefView::of(s.now);
  const RowMasses prior = RowMasses::of(BeliefView::of(s.prior));
  const int y = s.position.y;
  const double expected = row_bayes_factor(row_mass(s.prior, y), row_mass(s.now, y));
  ASSERT_GT(expected, 0.0);
  for (const plume::Move m : s.world->moves()) {
    const Site to = s.world->apply(s.position, m);
    const double factor = worst_stranding_factor(b, prior, *s.world, s.position, to);
    if (to.y < y) {
      EXPECT_NEAR(factor, expected, 1e-12 * expected);
    } else {
      EXPECT_EQ(factor, 0.0);
    }
  }
}

}  // namespace
}  // namespace olfsearch::inference
