// SPDX-License-Identifier: BSD-3-Clause
// The bounded expected entropy (inference/far_field.hpp) against the exact one on random
// posteriors of both worlds, the budget a tolerance allows, and the row sums a posterior
// keeps for the decision (its totals, stranded mass and distances without a pass over the
// cells) against the same sums over the cells.
#include "inference/far_field.hpp"

#include <cmath>
#include <memory>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "inference/isotropic_likelihood.hpp"
#include "inference/lattice_likelihood.hpp"
#include "inference/move_evaluation.hpp"
#include "inference/posterior.hpp"
#include "tests/inference/isotropic_search.hpp"
#include "plume/isotropic_world.hpp"
#include "plume/lattice_world.hpp"
#include "plume/random.hpp"
#include "plume/world.hpp"

namespace olfsearch::inference {
namespace {

using plume::Observation;
using plume::Site;

using testing::isotropic_search;
using testing::Search;

// A lattice search `depth` rows deep from (0, depth / 2 + 1), then `steps` moves upwind or
// across (random) with observations drawn from a source drawn from the prior's rows.
Search lattice_search(int depth, std::uint64_t seed, int steps) {
  const plume::PlumeParams params;
  const Site start{0, depth / 2 + 1};
  auto world = std::make_shared<const plume::LatticeWorld>(params, start);
  auto likelihood = make_lattice_likelihood("gauss", params, depth + 2);
  plume::Rng rng(seed);
  Posterior posterior = lattice_prior(likelihood, start, Observation::lattice_hit(0), depth);
  const Site source{0, start.y - 1 - static_cast<int>(rng.uniform() * depth / 2)};
  Site r = start;
  for (int i = 0; i < steps && r.y - 1 > source.y; ++i) {
    const int dx = static_cast<int>(rng.uniform() * 3) - 1;
    const Site next{r.x + dx, r.y - (rng.uniform() < 0.5 ? 1 : 0)};
    try {
      Posterior copy = posterior;
      copy.update(next, world->observe(source, next, rng));
      posterior = std::move(copy);
      r = next;
    } catch (const std::domain_error&) {
      // an observation the model calls impossible: keep the belief, try another move
    }
  }
  return {world, std::move(posterior), r};
}

std::vector<Site> destinations_of(const Search& s) {
  std::vector<Site> out;
  for (const plume::Move m : s.world->moves()) out.push_back(s.world->apply(s.position, m));
  return out;
}

// The exact and the bounded looks of every move, and the bound the cut claims.
struct Compared {
  std::vector<double> exact;
  std::vector<double> bounded;
  double bound = 0.0;
  double skipped_mass = 0.0;
};

Compared compare(const Search& s, double tolerance) {
  const BeliefView b = BeliefView::of(s.posterior);
  const BeliefTotals t = totals(b);
  const std::vector<Site> dest = destinations_of(s);
  std::vector<MoveLook> exact(dest.size());
  std::vector<MoveLook> bounded(dest.size());
  look_at_expected_entropy(b, t, dest, exact);
  const int outcomes = s.posterior.likelihood().outcome_count();
  const FarFieldBudget budget = far_field_budget(outcomes, tolerance);
  const FarField far(s.posterior.shared_likelihood(), budget.theta);
  std::vector<unsigned char> skipped;
  Compared c;
  std::vector<std::size_t> order;
  c.skipped_mass = choose_negligible_rows(b, budget.row_mass, skipped, order);
  look_at_expected_entropy(b, t, dest, bounded, {far.supports(), skipped.data(), far.reach()});
  c.bound = far_field_error_bound(outcomes, budget.theta, c.skipped_mass);
  for (std::size_t j = 0; j < dest.size(); ++j) {
    c.exact.push_back(exact[j].expected_entropy);
    c.bounded.push_back(bounded[j].expected_entropy);
  }
  return c;
}

TEST(FarFieldBudget, ItsBoundStaysWithinTheTolerance) {
  for (const int outcomes : {2, 4, 7}) {
    for (const double tol : {1e-12, 1e-9, 1e-6, 1e-3}) {
      const FarFieldBudget b = far_field_budget(outcomes, tol);
      EXPECT_GT(b.theta, 0.0);
      EXPECT_GT(b.row_mass, 0.0);
      EXPECT_LE(far_field_error_bound(outcomes, b.theta, 0.0), tol / 2.0);
      EXPECT_LE(far_field_error_bound(outcomes, b.theta, b.row_mass), tol);
      // Not needlessly small: twice the row mass breaks the tolerance.
      EXPECT_GT(far_field_error_bound(outcomes, b.theta, 2.0 * b.row_mass), tol);
    }
  }
  EXPECT_THROW(far_field_budget(4, 0.0), std::invalid_argument);
  EXPECT_THROW(far_field_budget(4, 0.5), std::invalid_argument);
}

TEST(FarField, IsNarrowerThanTheTablesSupportOnALargeIsotropicGrid) {
  const Search s = isotropic_search(101, 1, 0);
  const Likelihood& lik = s.posterior.likelihood();
  const FarField far(s.posterior.shared_likelihood(), 1e-12);
  const int width = lik.box().width();
  long full = 0;
  long kept = 0;
  for (int ey = lik.box().lo.y; ey <= lik.box().hi.y; ++ey) {
    const Likelihood::TableRow row = lik.table_row(ey, 0);
    const Likelihood::Columns c = far.supports()[row.offset / static_cast<std::size_t>(width)];
    full += row.support.hi - row.support.lo + 1;
    kept += c.hi >= c.lo ? c.hi - c.lo + 1 : 0;
    if (c.hi >= c.lo) {
      EXPECT_GE(c.lo, row.support.lo);
      EXPECT_LE(c.hi, row.support.hi);
    }
  }
  // Every offset of the 201 x 201 table deviates from the far field by a positive amount
  // (K0 never vanishes), but only a disc of radius about 25 cells by more than 1e-12.
  EXPECT_EQ(full, 201L * 201L);
  EXPECT_LT(kept, full / 10);
}

// The bound holds for every move of random posteriors, on large isotropic grids (where the
// far field does the work) and on deep lattice priors (where the negligible rows do).
TEST(FarField, TheBoundHoldsOnRandomIsotropicPosteriors) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Search s = isotropic_search(seed % 2 == 0 ? 101 : 61, seed, static_cast<int>(seed * 3));
    for (const double tol : {1e-9, 1e-6, 1e-3}) {
      const Compared c = compare(s, tol);
      EXPECT_LE(c.bound, tol);
      for (std::size_t j = 0; j < c.exact.size(); ++j) {
        EXPECT_LE(std::abs(c.bounded[j] - c.exact[j]), c.bound) << "seed " << seed << " tol " << tol << " move " << j;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 12 * 3 * 4);
}

TEST(FarField, TheBoundHoldsOnRandomLatticePosteriors) {
  int skipped_some = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Search s = lattice_search(120, seed, 10 + static_cast<int>(seed * 4));
    for (const double tol : {1e-9, 1e-6, 1e-3}) {
      const Compared c = compare(s, tol);
      if (c.skipped_mass > 0.0) ++skipped_some;
      for (std::size_t j = 0; j < c.exact.size(); ++j) {
        EXPECT_LE(std::abs(c.bounded[j] - c.exact[j]), c.bound) << "seed " << seed << " tol " << tol << " move " << j;
      }
    }
  }
  // The lattice's savings come from rows of negligible mass: some must have been left out.
  EXPECT_GT(skipped_some, 0);
}

TEST(FarField, ALooseToleranceChangesTheSumsAndATightOneBarely) {
  // A check that the comparison above can fail: at 1e-3 the cut leaves out enough to move
  // some expected entropy by more than 1e-9 (so a wrong bound would be caught), while every
  // move stays within its bound.
  const Search s = isotropic_search(101, 3, 6);
  const Compared loose = compare(s, 1e-3);
  double largest = 0.0;
  for (std::size_t j = 0; j < loose.exact.size(); ++j) largest = std::max(largest, std::abs(loose.bounded[j] - loose.exact[j]));
  EXPECT_GT(largest, 1e-9);
  EXPECT_LE(largest, loose.bound);
}

// The sums a posterior keeps per row are the sums of its cells.
TEST(PosteriorRowSums, MatchTheCellsAfterManyUpdates) {
  for (const bool lattice : {false, true}) {
    const Search s = lattice ? lattice_search(80, 7, 40) : isotropic_search(61, 7, 30);
    const Posterior& p = s.posterior;
    (void)p.log_weights();
    const auto& seg = p.segments();
    ASSERT_EQ(p.row_w_log_w().size(), seg.size());
    for (std::size_t r = 0; r < seg.size(); ++r) {
      double w = 0.0;
      double wlw = 0.0;
      const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(r) * p.row_stride();
      for (int i = seg[r].lo; i <= seg[r].hi; ++i) {
        w += p.weights()[row + i];
        wlw += p.weights()[row + i] * p.log_weights()[row + i];
      }
      EXPECT_NEAR(p.row_sums()[r], w, 1e-12 * std::abs(w));
      EXPECT_NEAR(p.row_w_log_w()[r], wlw, 1e-11 * std::max(1.0, std::abs(wlw)));
    }
  }
}

TEST(PosteriorRowSums, KeepTheTotalsStrandedMassAndDistancesOfTheCells) {
  for (const bool lattice : {false, true}) {
    const Search s = lattice ? lattice_search(100, 11, 30) : isotropic_search(61, 11, 20);
    const BeliefView kept = BeliefView::of(s.posterior);
    BeliefView cells = kept;
    cells.row_sums = nullptr;
    cells.row_w_log_w = nullptr;
    const BeliefTotals a = totals(kept);
    const BeliefTotals b = totals(cells);
    EXPECT_NEAR(a.weight, b.weight, 1e-12 * b.weight);
    EXPECT_NEAR(a.weight_log_weight, b.weight_log_weight, 1e-11 * std::max(1.0, std::abs(b.weight_log_weight)));
    for (const Site d : destinations_of(s)) {
      EXPECT_NEAR(stranded_mass(kept, *s.world, d), stranded_mass(cells, *s.world, d), 1e-12);
      const DistanceLook x = expected_steps(kept, *s.world, d);
      const DistanceLook y = expected_steps(cells, *s.world, d);
      EXPECT_NEAR(x.mean_steps, y.mean_steps, 1e-10 * y.mean_steps);
      EXPECT_NEAR(x.reachable_mass, y.reachable_mass, 1e-12);
    }
  }
}

}  // namespace
}  // namespace olfsearch::inference
