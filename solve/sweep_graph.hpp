// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A sweeping strategy of the lattice (cone; eval/exact_strategy.hpp) as a policy graph of
// the offset POMDP (solve/offset_pomdp.hpp), and the exact cost of every node of it as an
// alpha vector: the first vectors of Perseus that start it from that strategy's value
// instead of a blind plan's (docs/optimality.md).
//
// The nodes. The strategy's path between contacts is fixed relative to the vertex P it
// restarts from (eval/exact_path.hpp), so what it does next depends only on where it is
// on that path:
//   restart dx   (dx = -1, 0, +1) a contact with direction dx has just been observed:
//                step to where the patch came from, (-dx, -1); then the next node is
//                path 0 after nothing, restart dx' after a hit dx'
//   path k       the searcher stands on site k of the path from its vertex (0: the vertex)
//                and has observed nothing there: take the path's next move; then path
//                k + 1 after nothing, restart dx' after a hit dx'
// The path is followed for as many rows as the box has (every offset is found or
// stranded by then); beyond, a node's cost is +infinity (a valid, useless bound).
//
// The vectors. alpha_n(e) is the expected cost of following the graph from node n with the
// source at offset e, in the POMDP itself (its clamped transitions, its likelihood, its
// stranding cost), so every vector is the exact cost of a policy tree and so an upper
// bound on the optimal cost at every belief (Perseus keeps only such vectors). They are
// computed backwards, by rows of e.y from the source's row out, the restart
// nodes first (an upwind move: they read the row already done), then the path nodes from
// the last to the first (a move of the path stays in its row or moves upwind). With the
// true source at the origin the box never clamps the cone's offsets (|e.x| <= 2 (y0 - 1)
// < D + 1), so there the vectors are the cone's exact cost in the lattice world too, as
// the exact evaluator gives it when the likelihood is the lattice law
// (tests/solve/sweep_graph_test.cpp).
//
// Memory: (path length + 3) x states doubles, the path length ~ (D + 2)^2 for the cone of
// depth D (y0 = 20: ~1850 nodes x 3486 states, 52 MB).

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "eval/scenario.hpp"
#include "solve/offset_pomdp.hpp"

namespace olfsearch::solve {

struct PolicyGraph {
  std::string name;
  Eigen::MatrixXd vectors;                            // states x nodes: alpha_n in column n
  std::vector<std::uint32_t> actions;                 // node n's move (an index of the POMDP's moves)
  std::vector<std::vector<std::int32_t>> successors;  // [n][k]: the node after outcome k
  std::vector<std::int32_t> start_nodes;              // the node of each start belief

  std::size_t size() const { return actions.size(); }
  // sum over the POMDP's start beliefs of weight x alpha_{start node} . belief: the
  // strategy's expected cost from the first contact, in the model.
  double start_value(const OffsetPomdp& pomdp) const;
  // The strategy's expected cost with the source where the world puts it, the origin, and
  // the first contact at `start` (the scenario's): the start nodes' vectors at that one
  // offset, weighted by the law of the first contact there (the start beliefs' weights).
  // The fixed-source protocol's cost, where start_value() averages over the prior.
  double value_at_source(const OffsetPomdp& pomdp, plume::Site start) const;
};

// The graph of `policy_spec` (a sweeping strategy: cone or pruned) in a lattice scenario
// and its POMDP. Throws std::invalid_argument for another world, a strategy the exact
// evaluator does not know as a sweep, or a POMDP that is not the lattice's (its four
// outcomes: nothing, hit dx = -1, 0, +1, inference/lattice_likelihood.hpp).
PolicyGraph sweep_policy_graph(const OffsetPomdp& pomdp, const eval::Scenario& scenario,
                               const std::string& policy_spec = "cone");

// The indices of the graph's nodes whose vector is the least at one of `beliefs` at least
// (ties: the lowest node), increasing: the vectors a point-based solver can use there.
std::vector<std::size_t> nodes_best_at(const PolicyGraph& graph, const std::vector<Belief>& beliefs);

}  // namespace olfsearch::solve
