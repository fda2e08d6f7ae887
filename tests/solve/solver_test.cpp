// SPDX-License-Identifier: BSD-3-Clause
// Perseus on a POMDP small enough to solve exactly by searching every policy: the
// isotropic 1-D world on a 5-cell grid with two hit levels (9 offsets, 2 moves, 2
// outcomes). The exact optimum comes from a depth-limited expectimax over the whole
// belief tree, its leaves bounded below by the fully observed cost and above by the blind
// plan's; at the depth used the two meet, so the optimum is known to 1e-9.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "eval/isotropic_scenario.hpp"
#include "solve/alpha_set.hpp"
#include "solve/belief_step.hpp"
#include "solve/mdp_bounds.hpp"
#include "solve/offset_pomdp.hpp"
#include "solve/solve_checkpoint.hpp"
#include "solve/solver.hpp"
#include "tests/solve/exact_search.hpp"

namespace olfsearch::solve {
namespace {

struct Exact {
  double lower = 0.0;
  double upper = 0.0;
};

Exact exact_optimum(const OffsetPomdp& pomdp, int depth) {
  const Eigen::VectorXd corners = mdp_values(pomdp);
  ExactSearch low(pomdp, corners);
  ExactSearch high(pomdp, blind_plan_vector(pomdp, corners).cost);
  Exact e;
  for (const auto& s : pomdp.starts()) {
    e.lower += s.weight * low.value(s.belief, depth);
    e.upper += s.weight * high.value(s.belief, depth);
  }
  return e;
}

SolveOptions tiny_options() {
  SolveOptions o;
  o.collection.beliefs = 300;
  o.collection.seed = 7;
  o.max_iterations = 60;
  o.threads = 2;
  o.lower_bound_points = 300;
  o.target_gap = 0.0;
  return o;
}

TEST(Perseus, MatchesTheExactOptimumOfATinyPomdpWithinItsStatedBounds) {
  const OffsetPomdp pomdp = tiny_pomdp();
  const Exact exact = exact_optimum(pomdp, 14);
  ASSERT_NEAR(exact.lower, exact.upper, 1e-9) << "the exhaustive search did not pin the optimum";
  const double optimum = exact.upper;

  const SolveResult r = solve_pomdp(pomdp, tiny_options());
  const double hi = r.solution.upper_bound;
  const double lo = r.solution.lower_bound;
  // Both bounds are proofs, so they must hold to rounding; and the upper one must be the
  // value of a near-optimal policy: its distance to the optimum is at most the stated gap.
  EXPECT_LE(lo, optimum + 1e-9);
  EXPECT_GE(hi, optimum - 1e-9);
  EXPECT_LE(hi - optimum, hi - lo + 1e-12);
  EXPECT_LT(hi - optimum, 1e-3 * optimum) << "Perseus's value " << hi << " vs the optimum " << optimum;
}

TEST(Perseus, IsDeterministicGivenItsSeedWhateverTheThreadCount) {
  const OffsetPomdp pomdp = tiny_pomdp();
  SolveOptions one = tiny_options();
  one.max_iterations = 8;
  one.threads = 1;
  SolveOptions two = one;
  two.threads = 2;
  const SolveResult a = solve_pomdp(pomdp, one);
  const SolveResult b = solve_pomdp(pomdp, two);
  ASSERT_EQ(a.solution.sets[0].vectors.cols(), b.solution.sets[0].vectors.cols());
  EXPECT_TRUE(a.solution.sets[0].vectors == b.solution.sets[0].vectors);
  EXPECT_EQ(a.solution.sets[0].actions, b.solution.sets[0].actions);
  EXPECT_EQ(a.solution.upper_bound, b.solution.upper_bound);
  EXPECT_EQ(a.solution.lower_bound, b.solution.lower_bound);
}

TEST(Perseus, UpperBoundNeverRisesFromOneIterationToTheNext) {
  const SolveResult r = solve_pomdp(tiny_pomdp(), tiny_options());
  ASSERT_GE(r.history.size(), 2u);
  for (std::size_t i = 1; i < r.history.size(); ++i) {
    EXPECT_LE(r.history[i].upper, r.history[i - 1].upper + 1e-12) << "iteration " << r.history[i].iteration;
    EXPECT_GE(r.history[i].lower, r.history[i - 1].lower - 1e-12) << "iteration " << r.history[i].iteration;
    EXPECT_LE(r.history[i].lower, r.history[i].upper + 1e-9);
  }
}

TEST(Perseus, AResumedRunEndsExactlyAsAnUninterruptedOne) {
  const OffsetPomdp pomdp = tiny_pomdp();
  const std::string path = (std::filesystem::temp_directory_path() / "olfsearch-perseus-resume.ckpt").string();
  std::filesystem::remove(path);
  SolveOptions straight = tiny_options();
  straight.max_iterations = 6;
  straight.stall_iterations = 100;
  const SolveResult whole = solve_pomdp(pomdp, straight);

  SolveOptions first = straight;
  first.checkpoint = path;
  first.max_iterations = 3;
  solve_pomdp(pomdp, first);
  ASSERT_EQ(read_checkpoint(path).iteration, 3u);
  SolveOptions rest = first;
  rest.max_iterations = 6;
  // The iteration limit is not part of the settings that decide the result's path.
  const SolveResult resumed = solve_pomdp(pomdp, rest);
  std::filesystem::remove(path);
  EXPECT_EQ(resumed.resumed_at, 3u);
  EXPECT_TRUE(resumed.solution.sets[0].vectors == whole.solution.sets[0].vectors);
  EXPECT_EQ(resumed.solution.upper_bound, whole.solution.upper_bound);
  EXPECT_EQ(resumed.solution.lower_bound, whole.solution.lower_bound);
}

TEST(Perseus, QmdpVectorsBoundTheOptimumFromBelow) {
  const OffsetPomdp pomdp = tiny_pomdp();
  const Exact exact = exact_optimum(pomdp, 14);
  const Eigen::MatrixXd q = qmdp_vectors(pomdp, mdp_values(pomdp));
  double qmdp = 0.0;
  for (const auto& s : pomdp.starts()) {
    double best = INFINITY;
    for (int a = 0; a < q.cols(); ++a) best = std::min(best, dot(s.belief, q.col(a)));
    qmdp += s.weight * best;
  }
  EXPECT_LE(qmdp, exact.lower + 1e-9);
}

}  // namespace
}  // namespace olfsearch::solve
