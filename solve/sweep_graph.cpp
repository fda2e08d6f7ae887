// SPDX-License-Identifier: BSD-3-Clause
#include "solve/sweep_graph.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "eval/exact_path.hpp"
#include "eval/exact_strategy.hpp"
#include "plume/lattice_world.hpp"
#include "policies/registry.hpp"

namespace olfsearch::solve {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kRestartNodes = 3;  // restart dx = -1, 0, +1: nodes 0, 1, 2
constexpr int kNothing = 0;       // the lattice's outcomes: nothing, then hit dx = -1, 0, +1

int restart_node(int dx) { return dx + 1; }

// The sites of the strategy's no-contact path relative to its vertex (site 0: the vertex),
// through `rows` rows upwind of it, as eval::SweepPathWalker gives them, or up to where
// the strategy gives up.
std::vector<plume::Offset> path_sites(const eval::SweepSpan& span, int rows) {
  const plume::Site vertex{0, rows + 1};  // far enough from the walker's source at (0, 0)
  eval::SweepPathWalker walker(vertex, span);
  std::vector<plume::Offset> sites;
  while (const std::optional<eval::PathLeg> leg = walker.next()) {
    if (leg->y < vertex.y - rows) break;
    if (leg->offset != static_cast<long>(sites.size())) throw std::logic_error("the sweep's legs are not consecutive");
    for (long i = 0; i < leg->length; ++i) sites.push_back(plume::Site{leg->x_at(i), leg->y} - vertex);
  }
  return sites;
}

std::uint32_t action_of(const OffsetPomdp& pomdp, plume::Offset move) {
  const auto& moves = pomdp.moves();
  const auto it = std::find(moves.begin(), moves.end(), move);
  if (it == moves.end()) throw std::logic_error("the sweep's path takes a step that is not a lattice move");
  return static_cast<std::uint32_t>(it - moves.begin());
}

}  // namespace

double PolicyGraph::start_value(const OffsetPomdp& pomdp) const {
  double v = 0.0;
  for (std::size_t i = 0; i < pomdp.starts().size(); ++i) {
    const auto& s = pomdp.starts()[i];
    const auto column = vectors.col(start_nodes[i]);
    double value = 0.0;
    for (std::size_t j = 0; j < s.belief.size(); ++j) value += s.belief.p[j] * column[s.belief.state[j]];
    v += s.weight * value;
  }
  return v;
}

double PolicyGraph::value_at_source(const OffsetPomdp& pomdp, plume::Site start) const {
  const std::int32_t truth = pomdp.state_of(plume::Site{} - start);
  double v = 0.0;
  for (std::size_t i = 0; i < pomdp.starts().size(); ++i) v += pomdp.starts()[i].weight * vectors(truth, start_nodes[i]);
  return v;
}

PolicyGraph sweep_policy_graph(const OffsetPomdp& pomdp, const eval::Scenario& scenario, const std::string& policy_spec) {
  const auto* world = dynamic_cast<const plume::LatticeWorld*>(scenario.world.get());
  if (world == nullptr) throw std::invalid_argument("a sweeping strategy's policy graph needs the lattice world");
  if (pomdp.outcome_count() != 4) throw std::invalid_argument("a sweeping strategy's policy graph needs the lattice's POMDP");
  const std::unique_ptr<policies::Policy> policy = policies::builtin_registry().create(policy_spec);
  const eval::ExactStrategy strategy = eval::exact_strategy(*policy, *world);
  if (strategy.kind != eval::ExactStrategyKind::sweep) {
    throw std::invalid_argument("'" + policy_spec + "' does not sweep: it has no policy graph here");
  }

  const inference::OffsetBox& box = pomdp.box();
  // Every offset is found or stranded once the path has swept as many rows as the box has.
  const std::vector<plume::Offset> sites = path_sites(strategy.span, box.rows());
  const int path_nodes = static_cast<int>(sites.size());
  const int N = kRestartNodes + path_nodes;
  const int S = pomdp.state_count();
  const int O = pomdp.outcome_count();

  PolicyGraph g;
  g.name = strategy.spec;
  g.vectors.resize(S, N);
  g.actions.resize(static_cast<std::size_t>(N));
  g.successors.assign(static_cast<std::size_t>(N), std::vector<std::int32_t>(static_cast<std::size_t>(O)));
  for (int n = 0; n < N; ++n) {
    const bool restart = n < kRestartNodes;
    const int k = n - kRestartNodes;
    auto& next = g.successors[static_cast<std::size_t>(n)];
    // After the last site the strategy's next move is an upwind step, and no node follows.
    next[kNothing] = restart ? kRestartNodes : std::min(n + 1, N - 1);
    for (int dx = -1; dx <= 1; ++dx) next[static_cast<std::size_t>(1 + dx + 1)] = restart_node(dx);
    const plume::Offset move = restart ? plume::Offset{-(n - 1), -1, 0}
                                       : (k + 1 < path_nodes ? sites[static_cast<std::size_t>(k + 1)] - sites[static_cast<std::size_t>(k)]
                                                             : plume::Offset{0, -1, 0});
    g.actions[static_cast<std::size_t>(n)] = action_of(pomdp, move);
  }
  for (const auto& s : pomdp.starts()) {
    if (!s.contact.is_hit()) throw std::invalid_argument("a start belief without a contact has no sweep node");
    g.start_nodes.push_back(restart_node(s.contact.dx));
  }

  // The cost after a move of node n lands on state m (not terminal): the observation at m,
  // then the node it leads to. `beyond`: no node follows the last site.
  const auto after = [&](int n, std::int32_t m) {
    double v = 0.0;
    for (int o = 0; o < O; ++o) {
      const double p = pomdp.outcome_probability(o)[m];
      if (!(p > 0.0)) continue;
      const bool beyond = o == kNothing && n == N - 1;
      v += p * (beyond ? kInf : g.vectors(m, g.successors[static_cast<std::size_t>(n)][static_cast<std::size_t>(o)]));
    }
    return v;
  };
  const auto cost = [&](int n, std::int32_t s) {
    const std::int32_t m = pomdp.next(static_cast<int>(g.actions[static_cast<std::size_t>(n)]), s);
    if (m == OffsetPomdp::kFound) return 1.0;
    if (m == OffsetPomdp::kStranded) return 1.0 + pomdp.stranded_cost();
    return 1.0 + after(n, m);
  };
  // Rows of e.y from the source's (the box's top, e.y = 0) outwards: a restart moves
  // upwind, into a row already done; a path move stays in its row (a crosswind step, to a
  // later node) or moves upwind.
  const int width = box.width();
  if (box.layers() != 1) throw std::invalid_argument("a sweeping strategy's policy graph needs a planar box");
  for (int r = box.rows() - 1; r >= 0; --r) {
    const std::int32_t first = r * width;
    for (int n = 0; n < kRestartNodes; ++n) {
      for (std::int32_t s = first; s < first + width; ++s) g.vectors(s, n) = cost(n, s);
    }
    for (int n = N - 1; n >= kRestartNodes; --n) {
      for (std::int32_t s = first; s < first + width; ++s) g.vectors(s, n) = cost(n, s);
    }
  }
  return g;
}

std::vector<std::size_t> nodes_best_at(const PolicyGraph& graph, const std::vector<Belief>& beliefs) {
  std::vector<bool> used(graph.size(), false);
  Eigen::RowVectorXd scores;
  for (const Belief& b : beliefs) {
    scores.setZero(static_cast<Eigen::Index>(graph.size()));
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (b.p[i] > 0.0) scores.noalias() += b.p[i] * graph.vectors.row(b.state[i]);
    }
    Eigen::Index best = 0;
    for (Eigen::Index k = 1; k < scores.size(); ++k) {
      if (scores[k] < scores[best]) best = k;
    }
    used[static_cast<std::size_t>(best)] = true;
  }
  std::vector<std::size_t> out;
  for (std::size_t n = 0; n < used.size(); ++n) {
    if (used[n]) out.push_back(n);
  }
  return out;
}

}  // namespace olfsearch::solve
