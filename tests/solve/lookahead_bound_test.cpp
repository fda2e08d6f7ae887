// SPDX-License-Identifier: BSD-3-Clause
// The lookahead's lower bound is LB_d exactly (its cuts change nothing, against the plain
// expectimax), never above the optimum, never falling with the depth, and the same on any
// thread count; on the lattice, where a move may strand the source, it stays below the
// cone's exact cost.
#include "solve/lookahead_bound.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "eval/isotropic_scenario.hpp"
#include "eval/scenario.hpp"
#include "solve/mdp_bounds.hpp"
#include "solve/offset_pomdp.hpp"
#include "solve/sweep_graph.hpp"
#include "tests/solve/exact_search.hpp"

namespace olfsearch::solve {
namespace {

OffsetPomdp small_lattice(int x0, int y0) {
  eval::LatticeScenarioConfig c;
  c.start = {x0, y0};
  return make_offset_pomdp(eval::make_lattice_scenario(c), {});
}

double weighted(const OffsetPomdp& pomdp, int depth, unsigned threads = 1) {
  const Eigen::VectorXd leaf = mdp_values(pomdp);
  double total = 0.0;
  for (const auto& s : pomdp.starts()) total += s.weight * lookahead_lower_bound(pomdp, leaf, s.belief, depth, threads).value;
  return total;
}

TEST(LookaheadBound, IsThePlainExpectimaxOverTheTreeAtEveryDepth) {
  const OffsetPomdp pomdp = tiny_pomdp();
  const Eigen::VectorXd leaf = mdp_values(pomdp);
  ExactSearch plain(pomdp, leaf);
  for (const auto& s : pomdp.starts()) {
    for (int depth = 0; depth <= 8; ++depth) {
      // The same finite sums in another order (the cuts only skip branches): rounding only.
      const double expected = plain.value(s.belief, depth);
      EXPECT_NEAR(lookahead_lower_bound(pomdp, leaf, s.belief, depth).value, expected, 1e-12 * expected)
          << "depth " << depth;
    }
  }
}

TEST(LookaheadBound, RisesWithTheDepthToTheOptimumAndNeverAboveIt) {
  const OffsetPomdp pomdp = tiny_pomdp();
  // The optimum: the expectimax to depth 14 with the fully observed leaves (below) and the
  // blind plan's (above) meet there.
  const Eigen::VectorXd corners = mdp_values(pomdp);
  ExactSearch low(pomdp, corners);
  ExactSearch high(pomdp, blind_plan_vector(pomdp, corners).cost);
  double lower = 0.0;
  double upper = 0.0;
  for (const auto& s : pomdp.starts()) {
    lower += s.weight * low.value(s.belief, 14);
    upper += s.weight * high.value(s.belief, 14);
  }
  ASSERT_NEAR(lower, upper, 1e-9);
  const double optimum = upper;
  double previous = weighted(pomdp, 0);
  EXPECT_LT(previous, optimum - 0.1) << "the fully observed bound alone is already tight: no test of the tree";
  for (int depth = 1; depth <= 10; ++depth) {
    const double bound = weighted(pomdp, depth);
    EXPECT_GE(bound, previous - 1e-12) << "depth " << depth;
    EXPECT_LE(bound, optimum + 1e-9) << "depth " << depth;
    previous = bound;
  }
  EXPECT_NEAR(previous, optimum, 1e-9);
}

TEST(LookaheadBound, IsTheSameOnAnyThreadCount) {
  const OffsetPomdp pomdp = small_lattice(1, 3);
  const Eigen::VectorXd leaf = mdp_values(pomdp);
  for (const auto& s : pomdp.starts()) {
    const LookaheadBound one = lookahead_lower_bound(pomdp, leaf, s.belief, 5, 1);
    const LookaheadBound three = lookahead_lower_bound(pomdp, leaf, s.belief, 5, 3);
    EXPECT_EQ(one.value, three.value);
    EXPECT_EQ(one.nodes, three.nodes);
    EXPECT_GT(one.nodes, 1U);
  }
}

// Stranding forbidden (infinite cost): a move that strands any mass is never the minimum,
// and the bound is the plain expectimax's and below the cone's exact cost, a policy's.
TEST(LookaheadBound, OnTheLatticeHoldsBelowTheConesCostWithStrandingForbidden) {
  for (const plume::Site r0 : {plume::Site{0, 3}, plume::Site{1, 4}}) {
    eval::LatticeScenarioConfig c;
    c.start = r0;
    const eval::Scenario scenario = eval::make_lattice_scenario(c);
    const OffsetPomdp pomdp = make_offset_pomdp(scenario, {});
    ASSERT_TRUE(std::isinf(pomdp.stranded_cost()));
    const double cone = sweep_policy_graph(pomdp, scenario).start_value(pomdp);
    const Eigen::VectorXd leaf = mdp_values(pomdp);
    ExactSearch plain(pomdp, leaf);
    double previous = weighted(pomdp, 0);
    for (int depth = 1; depth <= 4; ++depth) {
      double expected = 0.0;
      for (const auto& s : pomdp.starts()) expected += s.weight * plain.value(s.belief, depth);
      const double bound = weighted(pomdp, depth, 2);
      EXPECT_NEAR(bound, expected, 1e-12 * expected) << plume::to_string(r0) << " depth " << depth;
      EXPECT_GE(bound, previous - 1e-12);
      EXPECT_LE(bound, cone + 1e-9);
      previous = bound;
    }
    EXPECT_GT(previous, weighted(pomdp, 0)) << "six steps of the tree taught the bound nothing";
  }
}

TEST(LookaheadBound, RefusesANegativeDepthOrLeavesOfAnotherSize) {
  const OffsetPomdp pomdp = tiny_pomdp();
  const Eigen::VectorXd leaf = mdp_values(pomdp);
  const Belief& b = pomdp.starts().front().belief;
  EXPECT_THROW(lookahead_lower_bound(pomdp, leaf, b, -1), std::invalid_argument);
  EXPECT_THROW(lookahead_lower_bound(pomdp, Eigen::VectorXd::Zero(3), b, 2), std::invalid_argument);
  EXPECT_EQ(lookahead_lower_bound(pomdp, leaf, b, 0).value, dot(b, leaf));
}

}  // namespace
}  // namespace olfsearch::solve
