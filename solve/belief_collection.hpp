// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The beliefs Perseus backs up: those met by searches in the POMDP itself, from the start
// beliefs, under heuristic policies (Spaan & Vlassis collect theirs by random walks;
// beliefs met by good policies make the solution good where it matters):
//
//   random     a uniformly random move every step
//   infotaxis  the move of least expected entropy after it (Vergassola et al. 2007), found
//              counting as zero entropy, computed on the offset belief
//   qmdp       the QMDP move (solve/mdp_bounds.hpp), a random move with probability 0.2
//
//   guide      a policy graph's own moves (solve/sweep_graph.hpp), when one is given: the
//              beliefs where its vectors, Perseus's first, are to be improved
//
// Search i uses policy i mod 3 (mod 4 with a guide) and the random stream (seed, i); the
// true offset is drawn from the start belief, the outcomes from the model. The start
// beliefs come first.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "solve/offset_pomdp.hpp"
#include "solve/sweep_graph.hpp"

namespace olfsearch::solve {

struct CollectionOptions {
  std::size_t beliefs = 2000;  // how many to collect (the starts included)
  std::size_t max_steps = 200;  // per search
  std::uint64_t seed = 1;

  void validate() const;
};

// `qmdp`: S x A, qmdp_vectors().
// `guide`: null, or a graph whose start_nodes match the POMDP's start beliefs.
std::vector<Belief> collect_beliefs(const OffsetPomdp& pomdp, const Eigen::MatrixXd& qmdp, const CollectionOptions& options,
                                    const PolicyGraph* guide = nullptr);

}  // namespace olfsearch::solve
