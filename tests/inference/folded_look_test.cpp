// SPDX-License-Identifier: BSD-3-Clause
// The folded look (inference/folded_look.hpp): which laws it folds, its quadrant against the
// likelihood, and its expected entropies against the row walk's, exact and bounded, on
// isotropic searches (a searcher in the middle of the grid, at its walls and corners, and
// destinations just outside it).
#include "inference/folded_look.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "inference/far_field.hpp"
#include "inference/isotropic_likelihood.hpp"
#include "inference/lattice_likelihood.hpp"
#include "inference/move_evaluation.hpp"
#include "inference/posterior.hpp"
#include "plume/isotropic_world.hpp"
#include "plume/lattice_world.hpp"
#include "plume/random.hpp"
#include "tests/inference/isotropic_search.hpp"

namespace olfsearch::inference {
namespace {

using plume::Site;

plume::IsotropicParams params_of(int dims, int grid) {
  plume::IsotropicParams p;
  p.dims = dims;
  p.lambda = 1.0;
  p.intensity = 2.0;
  p.grid_size = grid;
  return p;
}

using testing::isotropic_search;
using testing::Search;

// The four neighbours of `at`, whether or not they lie on the grid.
std::vector<Site> neighbours(Site at) {
  return {{at.x - 1, at.y, at.z}, {at.x + 1, at.y, at.z}, {at.x, at.y - 1, at.z}, {at.x, at.y + 1, at.z}};
}

std::vector<double> walked(const BeliefView& b, std::span<const Site> dest, const FarFieldCut& cut = {}) {
  std::vector<MoveLook> looks(dest.size());
  look_at_expected_entropy(b, totals(b), dest, looks, cut);
  std::vector<double> e;
  for (const MoveLook& l : looks) e.push_back(l.expected_entropy);
  return e;
}

std::vector<double> folded(const BeliefView& b, std::span<const Site> dest, const FoldedLaw& law,
                           FoldedBelief& scratch, const FarFieldCut& cut = {}) {
  std::vector<MoveLook> looks(dest.size());
  look_at_expected_entropy(b, totals(b), dest, looks, cut, {&law, &scratch});
  std::vector<double> e;
  for (const MoveLook& l : looks) e.push_back(l.expected_entropy);
  return e;
}

TEST(FoldedLaw, FoldsThePlanarIsotropicLawOnly) {
  EXPECT_NE(FoldedLaw::of(make_isotropic_likelihood(params_of(2, 19))), nullptr);
  EXPECT_EQ(FoldedLaw::of(make_isotropic_likelihood(params_of(3, 9))), nullptr);  // not planar
  // The lattice's law is neither even in y nor centred.
  EXPECT_EQ(FoldedLaw::of(make_lattice_likelihood("gauss", plume::PlumeParams{}, 20)), nullptr);
  EXPECT_EQ(FoldedLaw::of(nullptr), nullptr);
}

TEST(FoldedLaw, ItsQuadrantIsTheLikelihoodAndBeyondItsBoxTheOutsideLaw) {
  const auto lik = make_isotropic_likelihood(params_of(2, 19));
  const auto law = FoldedLaw::of(lik);
  ASSERT_NE(law, nullptr);
  EXPECT_EQ(law->rows(), lik->box().hi.y + 1);
  EXPECT_EQ(law->stride() % kernels::kLanes, 0);
  EXPECT_GE(law->stride(), lik->box().hi.x + 1);
  for (int k = 0; k < lik->outcome_count(); ++k) {
    for (int e = 0; e < law->rows(); ++e) {
      for (int i = 0; i < law->stride(); ++i) {
        const double q = law->table(k)[e * law->stride() + i];
        for (const plume::Offset o : {plume::Offset{i, e, 0}, plume::Offset{-i, e, 0}, plume::Offset{i, -e, 0},
                                      plume::Offset{-i, -e, 0}}) {
          EXPECT_EQ(q, lik->probability(k, o)) << "outcome " << k << " at " << plume::to_string(o);
        }
      }
    }
  }
  const Reach exact = law->reach();
  EXPECT_EQ(exact.x, reach_of(*lik).x);
  EXPECT_GE(exact.x, 0);
  EXPECT_GE(exact.y, 0);
}

// Folding changes only the order of the sums: every expected entropy agrees with the row
// walk's to rounding, wherever the searcher stands.
TEST(FoldedLook, GivesTheRowWalksExpectedEntropiesToRounding) {
  for (const int grid : {19, 37, 101}) {
    FoldedBelief scratch;  // one scratch for every look: its reuse is tested too
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const Search s = isotropic_search(grid, seed, static_cast<int>(seed) * 7);
      const auto law = FoldedLaw::of(s.posterior.shared_likelihood());
      ASSERT_NE(law, nullptr);
      const BeliefView b = BeliefView::of(s.posterior);
      const SiteBox& box = s.posterior.box();
      // The searcher's own neighbours, and those of the grid's corners and walls (some
      // destinations then lie one cell outside it).
      const Site corner{box.lo.x, box.hi.y, 0};
      const Site wall{box.hi.x, (box.lo.y + box.hi.y) / 2, 0};
      for (const Site at : {s.position, box.lo, box.hi, corner, wall}) {
        const std::vector<Site> dest = neighbours(at);
        ASSERT_TRUE(FoldedBelief::serves(*law, b, dest));
        const std::vector<double> want = walked(b, dest);
        const std::vector<double> got = folded(b, dest, *law, scratch);
        for (std::size_t j = 0; j < dest.size(); ++j) {
          // Sums of up to 4 x 10^4 terms in another order: 1e-12 nats is thousands of
          // roundings of entropies of order 1, and far below any cell left out or counted
          // twice (a cell's share is at least its weight times a likelihood of order 0.1).
          EXPECT_NEAR(got[j], want[j], 1e-12) << "grid " << grid << " seed " << seed << " destination "
                                              << plume::to_string(dest[j]);
        }
      }
    }
  }
}

// A bounded look folded stays within the cut's bound of the exact one.
TEST(FoldedLook, ABoundedFoldedLookStaysWithinTheBound) {
  for (const int grid : {101, 201}) {
    FoldedBelief scratch;
    for (const double tolerance : {1e-9, 1e-4}) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const Search s = isotropic_search(grid, seed, 10);
        const auto lik = s.posterior.shared_likelihood();
        const auto law = FoldedLaw::of(lik);
        ASSERT_NE(law, nullptr);
        const FarFieldBudget budget = far_field_budget(lik->outcome_count(), tolerance);
        const FarField far(lik, budget.theta);
        EXPECT_LT(far.reach().x, reach_of(*lik).x);  // the cut reads less than the whole grid
        const BeliefView b = BeliefView::of(s.posterior);
        std::vector<unsigned char> skipped;
        std::vector<std::size_t> order;
        const double skipped_mass = choose_negligible_rows(b, budget.row_mass, skipped, order);
        const double bound = far_field_error_bound(lik->outcome_count(), budget.theta, skipped_mass);
        const std::vector<Site> dest = neighbours(s.position);
        const std::vector<double> exact = walked(b, dest);
        // With and without the reach given: derived from the supports when not.
        for (const bool given : {true, false}) {
          FarFieldCut cut;
          cut.supports = far.supports();
          cut.skipped_rows = skipped.data();
          if (given) cut.reach = far.reach();
          const std::vector<double> got = folded(b, dest, *law, scratch, cut);
          for (std::size_t j = 0; j < dest.size(); ++j) {
            EXPECT_LE(std::abs(got[j] - exact[j]), bound + 1e-12)
                << "grid " << grid << " tolerance " << tolerance << " seed " << seed;
          }
        }
      }
    }
  }
}

// The same belief as `b`, promising nothing beyond its box: no zero margins, and possibly
// stale cells outside its segments (as a lookahead's hypothetical belief).
BeliefView promising_nothing(BeliefView b) {
  b.margin = 0;
  b.zero_outside_segments = false;
  return b;
}

// A look reads the belief in place when every read lies in its storage: inside the box and
// in live, unskipped rows, or in the zero margins of a posterior's rows. Otherwise it reads
// a copy of the window. Each destination reads the same cells either way, so its sums are
// the same bit for bit.
TEST(FoldedLook, ReadingInPlaceAndFromTheCopyGiveTheSameSums) {
  {  // A bounded look away from the walls, in place without margins; an edge destination copies.
    const Search s = isotropic_search(201, 5, 6);
    const auto lik = s.posterior.shared_likelihood();
    const auto law = FoldedLaw::of(lik);
    ASSERT_NE(law, nullptr);
    const FarField far(lik, far_field_budget(lik->outcome_count(), 1e-9).theta);
    const BeliefView b = promising_nothing(BeliefView::of(s.posterior));
    const SiteBox& box = s.posterior.box();
    const int reach = std::max(far.reach().x, far.reach().y) + kernels::kLanes;
    ASSERT_GT(s.position.x - reach, box.lo.x);
    ASSERT_LT(s.position.x + reach, box.hi.x);
    ASSERT_GT(s.position.y - reach, box.lo.y);
    ASSERT_LT(s.position.y + reach, box.hi.y);
    FarFieldCut cut;
    cut.supports = far.supports();
    cut.reach = far.reach();
    std::vector<Site> dest = neighbours(s.position);
    FoldedBelief scratch;
    const std::vector<double> in_place = folded(b, dest, *law, scratch, cut);
    EXPECT_FALSE(scratch.copied());
    dest.push_back({box.hi.x, s.position.y, 0});
    const std::vector<double> copied = folded(b, dest, *law, scratch, cut);
    EXPECT_TRUE(scratch.copied());
    for (std::size_t j = 0; j + 1 < dest.size(); ++j) EXPECT_EQ(in_place[j], copied[j]) << plume::to_string(dest[j]);
  }
  // Exact looks on the standard grid read far past the walls: in place only within the
  // posterior's margins (folded_row_margin), from every destination within a cell of the
  // box, corners outside it included.
  for (const std::uint64_t seed : {3u, 8u}) {
    const Search s = isotropic_search(19, seed, 5);
    const auto law = FoldedLaw::of(s.posterior.shared_likelihood());
    ASSERT_NE(law, nullptr);
    const SiteBox& box = s.posterior.box();
    EXPECT_EQ(s.posterior.row_margin(), folded_row_margin(s.posterior.likelihood(), box));
    EXPECT_GT(s.posterior.row_margin(), 0);
    const BeliefView b = BeliefView::of(s.posterior);
    for (const std::vector<Site>& dest :
         {neighbours(s.position), std::vector<Site>{{box.lo.x - 1, box.lo.y - 1, 0}, {box.hi.x + 1, box.hi.y + 1, 0},
                                                    {box.lo.x - 1, box.hi.y + 1, 0}, {box.hi.x + 1, box.lo.y, 0}}}) {
      FoldedBelief scratch;
      const std::vector<double> in_place = folded(b, dest, *law, scratch);
      EXPECT_FALSE(scratch.copied());
      const std::vector<double> copied = folded(promising_nothing(b), dest, *law, scratch);
      EXPECT_TRUE(scratch.copied());
      for (std::size_t j = 0; j < dest.size(); ++j) EXPECT_EQ(in_place[j], copied[j]) << plume::to_string(dest[j]);
    }
  }
}

TEST(FoldedBelief, ServesOnlyItsLawsPlanarBeliefsWithNearDestinations) {
  const Search s = isotropic_search(19, 3, 4);
  const BeliefView b = BeliefView::of(s.posterior);
  const auto law = FoldedLaw::of(s.posterior.shared_likelihood());
  ASSERT_NE(law, nullptr);
  const SiteBox& box = s.posterior.box();
  std::vector<Site> dest = neighbours(box.lo);
  EXPECT_TRUE(FoldedBelief::serves(*law, b, dest));
  dest.push_back({box.lo.x - 2, box.lo.y, 0});  // two cells outside the grid
  EXPECT_FALSE(FoldedBelief::serves(*law, b, dest));
  // Another likelihood's law, even of the same world: the tables are not the belief's.
  const auto other = FoldedLaw::of(make_isotropic_likelihood(params_of(2, 19)));
  EXPECT_FALSE(FoldedBelief::serves(*other, b, neighbours(s.position)));
  // A look the folded sums cannot serve takes the row walk, with the same result.
  FoldedBelief scratch;
  dest = neighbours(s.position);
  EXPECT_EQ(folded(b, dest, *other, scratch), walked(b, dest));
}

}  // namespace
}  // namespace olfsearch::inference
