// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A lower bound on the optimal cost at one belief, by the exact Bellman recursion over its
// tree of moves and outcomes to a fixed depth, each leaf bounded by the fully observed
// cost (solve/mdp_bounds.hpp):
//
//   LB_0(b) = sum_e b(e) V(e),   LB_d(b) = min_a [1 + P(strand) C + sum_k P(k | b, a) LB_{d-1}(b^{a,k})].
//
// Why it holds: the Bellman operator T is monotone and V* = T V*, so LB_0 <= V* gives
// LB_d = T^d LB_0 <= V*. Why it grows with d: V(e) <= 1 + V(e - a) for every move, so
// T LB_0 >= LB_0, hence LB_{d+1} >= LB_d. The sawtooth interpolation (solve/sawtooth.hpp)
// hardly lifts beliefs whose support the moves have shifted, which every belief here is;
// the tree carries the cost of not knowing where the source is through d whole steps.
//
// It costs up to (moves x outcomes)^d belief steps. A branch is cut once its cost so far
// plus its remaining children's LB_0 (a lower bound on their LB_{d-1}, by the growth
// above) reaches the best branch already valued, which is exact: the result is LB_d.

#include <cstdint>

#include <Eigen/Core>

#include "solve/offset_pomdp.hpp"

namespace olfsearch::solve {

struct LookaheadBound {
  double value = 0.0;       // LB_depth at the belief
  std::uint64_t nodes = 0;  // beliefs expanded (the root's children counted, not the leaves)
};

// LB_depth(b) with `leaf` the fully observed costs V (mdp_values). The root's children are
// valued on `threads` threads (at least one); the result does not depend on their number.
// Throws std::invalid_argument for depth < 0 or a leaf of another size than the state count.
LookaheadBound lookahead_lower_bound(const OffsetPomdp& pomdp, const Eigen::VectorXd& leaf, const Belief& b, int depth,
                                     unsigned threads = 1);

}  // namespace olfsearch::solve
