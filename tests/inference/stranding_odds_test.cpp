// SPDX-License-Identifier: BSD-3-Clause
// The Bayes factors of the rows a move strands (inference/stranding_odds.hpp): the factor
// from a row's two masses, a belief's row masses kept by coordinates, and the worst factor
// of a move against the same quantities summed from the cells.
#include "inference/stranding_odds.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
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

TEST(RowMasses, SplitEachRowIntoBlocksOfEqualMassThatCoverIt) {
  const LatticeSearch s = search_without_hits();
  constexpr int kBlocks = 4;
  const RowMasses m = RowMasses::of(BeliefView::of(s.prior), kBlocks);
  EXPECT_THROW(RowMasses::of(BeliefView::of(s.prior), 0), std::invalid_argument);
  const auto& box = s.prior.box();
  int split_rows = 0;
  for (int y = box.lo.y; y <= box.hi.y; ++y) {
    const RowMasses::Blocks& b = m.blocks_of(y, 0);
    if (b.mass.empty()) continue;
    ASSERT_EQ(b.first_x.size(), b.mass.size());
    ASSERT_LE(b.mass.size(), static_cast<std::size_t>(kBlocks));
    double total = 0.0;
    double largest_cell = 0.0;
    for (int x = box.lo.x; x <= box.hi.x; ++x) largest_cell = std::max(largest_cell, s.prior.mass({x, y}));
    for (std::size_t j = 0; j < b.mass.size(); ++j) {
      const int hi = j + 1 < b.mass.size() ? b.first_x[j + 1] - 1 : box.hi.x;
      double cells = 0.0;
      for (int x = b.first_x[j]; x <= hi; ++x) cells += s.prior.mass({x, y});
      EXPECT_NEAR(b.mass[j], cells, 1e-12) << "row " << y << " block " << j;
      total += b.mass[j];
      // Each block but the last closes on the first cell that reaches its share, so it
      // exceeds the share by less than one cell.
      if (j + 1 < b.mass.size()) {
        EXPECT_LT(b.mass[j], m.at(y, 0) / kBlocks + largest_cell + 1e-15);
      }
    }
    EXPECT_NEAR(total, m.at(y, 0), 1e-12);
    split_rows += b.mass.size() == static_cast<std::size_t>(kBlocks) ? 1 : 0;
  }
  EXPECT_GT(split_rows, 10) << "rows wide enough for four blocks are split into four";
}

TEST(WorstStrandingFactor, WithBlocksIsTheLargestFactorOfTheBlocksOfTheRowLeft) {
  const LatticeSearch s = search_without_hits();
  constexpr int kBlocks = 3;
  const BeliefView b = BeliefView::of(s.now);
  const RowMasses prior = RowMasses::of(BeliefView::of(s.prior), kBlocks);
  const int y = s.position.y;
  const RowMasses::Blocks& blocks = prior.blocks_of(y, 0);
  ASSERT_EQ(blocks.mass.size(), static_cast<std::size_t>(kBlocks));
  double expected = 0.0;
  for (std::size_t j = 0; j < blocks.mass.size(); ++j) {
    const int hi = j + 1 < blocks.mass.size() ? blocks.first_x[j + 1] - 1 : s.now.box().hi.x;
    double now = 0.0;
    for (int x = blocks.first_x[j]; x <= hi; ++x) now += s.now.mass({x, y});
    expected = std::max(expected, row_bayes_factor(blocks.mass[j], now));
  }
  ASSERT_GT(expected, 0.0);
  const Site up = s.world->apply(s.position, s.world->moves()[0]);
  ASSERT_LT(up.y, y);
  EXPECT_NEAR(worst_stranding_factor(b, prior, *s.world, s.position, up), expected, 1e-12 * expected);
  // The searcher's path has taken mass from some columns and not others: the blocks see
  // it, the whole row's factor averages it away.
  const RowMasses whole = RowMasses::of(BeliefView::of(s.prior));
  EXPECT_GT(expected, worst_stranding_factor(b, whole, *s.world, s.position, up));
}

}  // namespace
}  // namespace olfsearch::inference
