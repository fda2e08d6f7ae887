// SPDX-License-Identifier: BSD-3-Clause
#include "solve/lookahead_bound.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "solve/alpha_set.hpp"
#include "solve/belief_step.hpp"
#include "solve/parallel.hpp"

namespace olfsearch::solve {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One move's children: the step's own cost, then each outcome's probability, belief and
// LB_0.
struct Branch {
  double base = 0.0;
  std::vector<double> weight;
  std::vector<Belief> child;
  std::vector<double> leaf_bound;
  double bound = 0.0;  // base + sum weight * leaf_bound: at most the branch's LB_d

  void clear() {
    weight.clear();
    child.clear();
    leaf_bound.clear();
  }
};

// Expands `b` by move a into `out`, with the stepper of this depth.
void expand(const OffsetPomdp& pomdp, const Eigen::VectorXd& leaf, BeliefStepper& stepper, Mass& mass,
            const Belief& b, int a, Branch& out) {
  out.clear();
  const BeliefStepper::Moved& moved = stepper.move(b, a);
  out.base = 1.0 + (moved.stranded > 0.0 ? moved.stranded * pomdp.stranded_cost() : 0.0);
  out.bound = out.base;
  if (!(out.base < kInfinity)) return;
  for (int k = 0; k < pomdp.outcome_count(); ++k) {
    stepper.observe(k, mass);
    if (mass.empty()) continue;
    out.weight.push_back(mass.total);
    out.child.push_back(normalised(mass));
    out.leaf_bound.push_back(dot(out.child.back(), leaf));
    out.bound += mass.total * out.leaf_bound.back();
  }
}

// The recursion below the root, for one thread: a stepper and the branches of each depth.
class TreeSearch {
 public:
  TreeSearch(const OffsetPomdp& pomdp, const Eigen::VectorXd& leaf, int depth) : pomdp_(pomdp), leaf_(leaf) {
    for (int d = 0; d < depth; ++d) {
      levels_.push_back(std::make_unique<Level>(pomdp));
      levels_.back()->branches.resize(static_cast<std::size_t>(pomdp.action_count()));
    }
  }

  double value(const Belief& b, int depth) {
    if (depth == 0) return dot(b, leaf_);
    ++nodes;
    Level& level = *levels_[static_cast<std::size_t>(depth - 1)];
    const std::size_t actions = level.branches.size();
    for (std::size_t a = 0; a < actions; ++a) {
      expand(pomdp_, leaf_, level.stepper, level.mass, b, static_cast<int>(a), level.branches[a]);
    }
    level.order.resize(actions);
    std::iota(level.order.begin(), level.order.end(), std::size_t{0});
    std::stable_sort(level.order.begin(), level.order.end(), [&level](std::size_t x, std::size_t y) {
      return level.branches[x].bound < level.branches[y].bound;
    });
    if (depth == 1) return level.branches[level.order.front()].bound;  // the children are leaves
    double best = kInfinity;
    for (const std::size_t a : level.order) {
      const Branch& branch = level.branches[a];
      if (!(branch.bound < best)) break;  // sorted: no later branch can do better
      // rest: the LB_0 of the children not yet valued, a lower bound on what they add.
      double v = branch.base;
      double rest = branch.bound - branch.base;
      std::size_t k = 0;
      for (; k < branch.child.size() && v + rest < best; ++k) {
        rest -= branch.weight[k] * branch.leaf_bound[k];
        v += branch.weight[k] * value(branch.child[k], depth - 1);
      }
      if (k == branch.child.size()) best = std::min(best, v);  // else the branch is cut: it cannot win
    }
    return best;
  }

  std::uint64_t nodes = 0;

 private:
  struct Level {
    explicit Level(const OffsetPomdp& pomdp) : stepper(pomdp) {}
    BeliefStepper stepper;
    Mass mass;
    std::vector<Branch> branches;
    std::vector<std::size_t> order;
  };

  const OffsetPomdp& pomdp_;
  const Eigen::VectorXd& leaf_;
  std::vector<std::unique_ptr<Level>> levels_;
};

}  // namespace

LookaheadBound lookahead_lower_bound(const OffsetPomdp& pomdp, const Eigen::VectorXd& leaf, const Belief& b, int depth,
                                     unsigned threads) {
  if (depth < 0) throw std::invalid_argument("the lookahead's depth must be at least 0, got " + std::to_string(depth));
  if (leaf.size() != pomdp.state_count()) {
    throw std::invalid_argument("the lookahead's leaf values are not over the POMDP's states");
  }
  if (depth == 0) return {dot(b, leaf), 0};
  threads = std::max(1u, threads);

  // The root's branches, each child valued to depth - 1 on its own, in parallel.
  BeliefStepper stepper(pomdp);
  Mass mass;
  std::vector<Branch> branches(static_cast<std::size_t>(pomdp.action_count()));
  struct Item {
    std::size_t branch, child;
  };
  std::vector<Item> items;
  for (std::size_t a = 0; a < branches.size(); ++a) {
    expand(pomdp, leaf, stepper, mass, b, static_cast<int>(a), branches[a]);
    for (std::size_t k = 0; k < branches[a].child.size(); ++k) items.push_back({a, k});
  }
  std::vector<double> values(items.size());
  std::vector<std::unique_ptr<TreeSearch>> searches;
  for (unsigned t = 0; t < threads; ++t) searches.push_back(std::make_unique<TreeSearch>(pomdp, leaf, depth - 1));
  parallel_for(items.size(), threads, [&](std::size_t i, unsigned worker) {
    values[i] = searches[worker]->value(branches[items[i].branch].child[items[i].child], depth - 1);
  });

  LookaheadBound result{kInfinity, 1};
  std::vector<double> cost(branches.size());
  for (std::size_t a = 0; a < branches.size(); ++a) cost[a] = branches[a].base;
  for (std::size_t i = 0; i < items.size(); ++i) cost[items[i].branch] += branches[items[i].branch].weight[items[i].child] * values[i];
  for (const double c : cost) result.value = std::min(result.value, c);
  for (const auto& s : searches) result.nodes += s->nodes;
  return result;
}

}  // namespace olfsearch::solve
