// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Expectimax over every action and outcome of an offset POMDP to a fixed depth, its leaves
// valued by a vector over the states: the plain recursion, without cuts, that the solver's
// tests hold their bounds against.
#include <cmath>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "eval/isotropic_scenario.hpp"
#include "solve/alpha_set.hpp"
#include "solve/belief_step.hpp"
#include "solve/offset_pomdp.hpp"

namespace olfsearch::solve {

// The isotropic 1-D world on a 5-cell grid with two hit levels: 9 offsets, 2 moves, 2
// outcomes, small enough for the plain expectimax to depth 14 to pin its optimum.
inline OffsetPomdp tiny_pomdp() {
  eval::IsotropicScenarioConfig c;
  c.model = {1, 1.0, 1.0, 5, 2};
  return make_offset_pomdp(eval::make_isotropic_scenario(c), {});
}

class ExactSearch {
 public:
  ExactSearch(const OffsetPomdp& pomdp, Eigen::VectorXd leaf) : pomdp_(pomdp), leaf_(std::move(leaf)) {}

  double value(const Belief& b, int depth) {
    if (depth == 0) return dot(b, leaf_);
    // Beliefs on the same support from different histories differ in their weights: the
    // memo keys on both.
    const Key key{depth, b.state, b.p};
    const auto found = memo_.find(key);
    if (found != memo_.end()) return found->second;
    double best = INFINITY;
    for (int a = 0; a < pomdp_.action_count(); ++a) {
      BeliefStepper stepper(pomdp_);
      const BeliefStepper::Moved moved = stepper.move(b, a);
      double v = 1.0 + (moved.stranded > 0.0 ? moved.stranded * pomdp_.stranded_cost() : 0.0);
      for (int k = 0; k < pomdp_.outcome_count() && std::isfinite(v); ++k) {
        Mass m;
        stepper.observe(k, m);
        if (!m.empty()) v += m.total * value(normalised(m), depth - 1);
      }
      best = std::min(best, v);
    }
    memo_[key] = best;
    return best;
  }

 private:
  struct Key {
    int depth;
    std::vector<std::int32_t> state;
    std::vector<double> p;
    friend bool operator<(const Key& x, const Key& y) {
      return std::tie(x.depth, x.state, x.p) < std::tie(y.depth, y.state, y.p);
    }
  };
  const OffsetPomdp& pomdp_;
  Eigen::VectorXd leaf_;
  std::map<Key, double> memo_;
};

}  // namespace olfsearch::solve
