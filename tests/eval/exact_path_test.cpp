// SPDX-License-Identifier: BSD-3-Clause
// The exact evaluator's no-contact paths against the policies themselves: from every
// vertex of a small region, the sites that cone and pruned visit when nothing is ever
// detected (their own act(), replayed) are the walker's legs, site by site and offset by
// offset, with the same ending.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "eval/exact_path.hpp"
#include "eval/exact_strategy.hpp"
#include "plume/lattice_world.hpp"
#include "plume/observation.hpp"
#include "policies/registry.hpp"

namespace olfsearch::eval {
namespace {

struct Path {
  std::vector<plume::Site> sites;  // sites[k] is reached at offset k
  PathEnd end = PathEnd::open;
};

constexpr long kLongest = 20000;

Path walked(plume::Site vertex, const SweepSpan& span) {
  Path path;
  SweepPathWalker walker(vertex, span);
  while (const auto leg = walker.next()) {
    EXPECT_EQ(leg->offset, static_cast<long>(path.sites.size())) << "legs must follow each other without a gap";
    for (long i = 0; i < leg->length; ++i) path.sites.push_back({leg->x_at(i), leg->y});
    if (static_cast<long>(path.sites.size()) > kLongest) break;
  }
  path.end = walker.end();
  if (path.end == PathEnd::source) {
    EXPECT_EQ(walker.source_offset() + 1, static_cast<long>(path.sites.size()));
  }
  return path;
}

// The policy's own path: a hit at vertex + (dx, 1) whose patch came from the vertex, then
// nothing observed until the episode would end.
Path replayed(const policies::Policy& prototype, const plume::LatticeWorld& world, plume::Site vertex, int dx) {
  auto policy = prototype.clone();
  const plume::Site contact{vertex.x + dx, vertex.y + 1};
  const plume::Observation hit = plume::Observation::lattice_hit(dx);
  policy->reset({&world, contact, hit, 0});
  policies::Knowledge k;
  k.world = &world;
  k.position = contact;
  k.observation = hit;
  Path path;
  while (static_cast<long>(path.sites.size()) <= kLongest) {
    const policies::Decision d = policy->act(k);
    if (d.give_up) {
      path.end = PathEnd::gave_up;
      return path;
    }
    k.position = world.apply(k.position, d.move);
    ++k.step;
    k.observation = plume::Observation::nothing();
    if (k.position.y < 0) {
      path.end = PathEnd::stranded;
      return path;
    }
    path.sites.push_back(k.position);
    if (k.position == plume::Site{0, 0}) {
      path.end = PathEnd::source;
      return path;
    }
  }
  return path;
}

void expect_same_paths(const std::string& spec, const plume::PlumeParams& wind) {
  const plume::LatticeWorld world(wind, {0, 30});
  const auto policy = policies::builtin_registry().create(spec);
  const ExactStrategy strategy = exact_strategy(*policy, world);
  for (int y = 0; y <= 12; ++y) {
    for (int x = -y - 2; x <= y + 2; ++x) {
      const Path mine = walked({x, y}, strategy.span);
      for (int dx = -1; dx <= 1; ++dx) {
        const Path theirs = replayed(*policy, world, {x, y}, dx);
        ASSERT_EQ(mine.end, theirs.end) << spec << " from vertex (" << x << ", " << y << "), dx " << dx;
        ASSERT_EQ(mine.sites, theirs.sites) << spec << " from vertex (" << x << ", " << y << "), dx " << dx;
      }
    }
  }
}

TEST(ExactPath, ConePathIsTheConePolicysOwn) { expect_same_paths("cone", {}); }

TEST(ExactPath, PrunedPathIsThePrunedPolicysOwnForSeveralThresholds) {
  for (const char* spec : {"pruned:p_c=0.01", "pruned:p_c=0.05", "pruned:p_c=0.2", "pruned:p_c=0.45", "pruned:p_c=0"}) {
    expect_same_paths(spec, {});
  }
}

TEST(ExactPath, PrunedPathFollowsADriftingRegion) {
  plume::PlumeParams drift;
  drift.p_left = 0.1;
  drift.p_stay = 0.3;
  drift.p_right = 0.6;
  for (const char* spec : {"pruned:p_c=0.01", "pruned:p_c=0.1", "cone"}) expect_same_paths(spec, drift);
}

// RowSweep itself under spans that jump by several columns from row to row, so that the
// searcher must walk crosswind to the next row's near end before sweeping it (the case
// the policies' regions reach only rarely): the walker's legs are RowSweep's steps.
TEST(ExactPath, WalkerFollowsRowSweepThroughCrosswindWalksToAFarNearEnd) {
  const SweepSpan jumping = [](plume::Site p, int k) {
    // Narrow odd rows and full even ones: a wide row starts with the searcher in its
    // middle, so it walks to the nearer end and sweeps back past where it entered.
    if (k > 9) return policies::RowSpan{};  // ends like pruned: the sweep gives up
    if (k % 2 == 1) return policies::RowSpan{p.x, p.x + 1};
    return policies::RowSpan{p.x - k, p.x + k};
  };
  long walks = 0;
  for (int y = 0; y <= 14; ++y) {
    for (int x = -y; x <= y; ++x) {
      const plume::Site vertex{x, y};
      const Path mine = walked(vertex, jumping);
      policies::RowSweep sweep;
      sweep.restart(vertex);
      plume::Site position{x, y + 1};
      Path theirs;
      while (true) {
        const auto step = sweep.next(position, [&](int k) { return jumping(vertex, k); });
        if (!step) {
          theirs.end = PathEnd::gave_up;
          break;
        }
        position = position + *step;
        if (position.y < 0) {
          theirs.end = PathEnd::stranded;
          break;
        }
        theirs.sites.push_back(position);
        if (position == plume::Site{0, 0}) {
          theirs.end = PathEnd::source;
          break;
        }
      }
      ASSERT_EQ(mine.end, theirs.end) << "vertex (" << x << ", " << y << ")";
      ASSERT_EQ(mine.sites, theirs.sites) << "vertex (" << x << ", " << y << ")";
      // A walk to a near end that lies away from the entry, then the sweep back past the
      // entry: the direction reverses within one row.
      for (std::size_t i = 2; i < mine.sites.size(); ++i) {
        const plume::Site a = mine.sites[i - 2], b = mine.sites[i - 1], c = mine.sites[i];
        if (a.y == b.y && b.y == c.y && (b.x - a.x) * (c.x - b.x) < 0) ++walks;
      }
    }
  }
  EXPECT_GT(walks, 0) << "the spans must force crosswind walks, or this test checks nothing new";
}

TEST(ExactPath, ConePathReachesTheSourceAtTheOffsetOfItsRowSweeps) {
  // From (0, y) the cone sweeps rows k = 1 .. y at 2k + 1 steps each, so it enters row k
  // at offset 1 + sum_{j<k} (2j + 1) = k^2, at an end; the source, in the middle of row
  // y, comes y steps later: offset y^2 + y.
  const auto policy = policies::builtin_registry().create("cone");
  const plume::LatticeWorld world({}, {0, 30});
  const ExactStrategy strategy = exact_strategy(*policy, world);
  for (int y = 1; y <= 20; ++y) {
    SweepPathWalker walker({0, y}, strategy.span);
    while (walker.next()) {
    }
    ASSERT_EQ(walker.end(), PathEnd::source);
    EXPECT_EQ(walker.source_offset(), static_cast<long>(y) * (y + 1)) << "y = " << y;
  }
}

TEST(ExactPath, OtherPoliciesAreRefusedWithTheirName) {
  const plume::LatticeWorld world({}, {0, 10});
  const auto policy = policies::builtin_registry().create("max-likelihood");
  try {
    exact_strategy(*policy, world);
    FAIL() << "max-likelihood has no fixed path";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max-likelihood"), std::string::npos);
  }
}

}  // namespace
}  // namespace olfsearch::eval
