// SPDX-License-Identifier: BSD-3-Clause
// The sweep bound's compact state (a cone in two numbers and the row's sites left on
// either side) against the relaxation written out with explicit sets of possible sites,
// updated from the likelihood tables themselves; and the bound's place between the
// rule-free cost and the cone's exact cost in the same, unclamped, model.
#include "solve/sweep_relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "eval/isotropic_scenario.hpp"
#include "eval/scenario.hpp"
#include "inference/likelihood.hpp"
#include "inference/posterior.hpp"
#include "solve/offset_pomdp.hpp"
#include "solve/sweep_graph.hpp"

namespace olfsearch::solve {
namespace {

eval::Scenario lattice(int x0, int y0, const char* likelihood = "gauss") {
  eval::LatticeScenarioConfig c;
  c.start = {x0, y0};
  c.likelihood = likelihood;
  return eval::make_lattice_scenario(c);
}

// The relaxation of solve/sweep_relaxation.hpp with the possible sites held as an explicit
// set in the source's frame (rows 0 .. y, the searcher's row and those upwind of it to the
// source's), each outcome keeping the sites where the likelihood gives it a positive
// probability, and an upwind move allowed when the set holds no site of the row. The cone
// (U, V) is kept only for the crosswind cut, which it shares with the compact search.
class ExplicitRelaxation {
 public:
  struct State {
    int x, y, U, V;
    std::vector<std::pair<int, int>> sites;  // (x, y), sorted
    auto tie() const { return std::tie(x, y, U, V, sites); }
    bool operator<(const State& o) const { return tie() < o.tie(); }
  };

  ExplicitRelaxation(const inference::Likelihood& lk, int margin) : lk_(lk), margin_(margin) {}

  // W at `start`, by value iteration over every state reachable from it.
  double value(const State& start) {
    std::map<State, std::size_t> index{{start, 0}};
    std::vector<State> states{start};
    std::vector<std::vector<Move>> moves;
    for (std::size_t i = 0; i < states.size(); ++i) {
      moves.push_back(moves_from(states[i]));
      for (const Move& m : moves.back()) {
        for (const Outcome& o : m) {
          if (o.next && index.emplace(*o.next, states.size()).second) states.push_back(*o.next);
        }
      }
    }
    size_ = states.size();
    std::vector<double> w(states.size());
    for (std::size_t i = 0; i < states.size(); ++i) w[i] = rule_free(states[i].x, states[i].y);
    for (int sweep = 0; sweep < 100000; ++sweep) {
      double moved = 0.0;
      for (std::size_t i = 0; i < states.size(); ++i) {
        double best = INFINITY;
        for (const Move& m : moves[i]) {
          double v = 1.0;
          for (const Outcome& o : m) v += o.p * (o.next ? w[index.at(*o.next)] : o.value);
          best = std::min(best, v);
        }
        moved = std::max(moved, std::abs(best - w[i]));
        w[i] = best;
      }
      if (moved < 1e-14) break;
    }
    return w[0];
  }

  std::size_t size() const { return size_; }

 private:
  // An outcome of a move: its probability and the next state, or, when the search ends
  // (found) or the move passes the crosswind cut, no state and the value from there.
  struct Outcome {
    double p = 0.0;
    std::optional<State> next;
    double value = 0.0;
  };
  using Move = std::vector<Outcome>;

  static double rule_free(int x, int y) { return std::max(std::abs(x), y); }

  std::vector<Move> moves_from(const State& s) const {
    bool row_clear = true;
    for (const auto& site : s.sites) row_clear = row_clear && site.second != s.y;
    std::vector<Move> out;
    for (int dy : {-1, 0}) {
      if (dy == -1 && !(row_clear && s.y >= 1)) continue;
      for (int dx : {-1, 0, 1}) {
        const int x2 = s.x + dx;
        const int y2 = s.y + dy;
        Move move;
        if (x2 == 0 && y2 == 0) {
          move.push_back({1.0, std::nullopt, 0.0});
          out.push_back(std::move(move));
          continue;
        }
        for (int k = 0; k < lk_.outcome_count(); ++k) {
          const double p = lk_.probability(k, plume::Offset{-x2, -y2, 0});
          if (!(p > 0.0)) continue;
          State next{x2, y2, s.U, s.V, {}};
          const plume::Observation o = lk_.outcome(k);
          if (o.is_hit()) {
            next.U = std::min(s.U, x2 - o.dx + y2 - 1);
            next.V = std::max(s.V, x2 - o.dx - y2 + 1);
          }
          for (const auto& [cx, cy] : s.sites) {
            if (cy > y2 || (cx == x2 && cy == y2)) continue;
            if (lk_.probability(k, plume::Offset{cx - x2, cy - y2, 0}) > 0.0) next.sites.emplace_back(cx, cy);
          }
          if (x2 < next.V - margin_ || x2 > next.U + margin_) {
            move.push_back({p, std::nullopt, rule_free(x2, y2)});
          } else {
            move.push_back({p, std::move(next), 0.0});
          }
        }
        out.push_back(std::move(move));
      }
    }
    return out;
  }

  const inference::Likelihood& lk_;
  int margin_;
  std::size_t size_ = 0;
};

// The explicit relaxation's start state with the source at offset e from the searcher, after
// `start`'s first contact: the searcher at -e in the source's frame, the sites the belief
// holds in rows 0 .. y.
ExplicitRelaxation::State explicit_start(const OffsetPomdp& pomdp, const OffsetPomdp::StartBelief& start,
                                         plume::Offset e) {
  const int px = -e.x - start.contact.dx;
  const int py = -e.y - 1;
  ExplicitRelaxation::State s{-e.x, -e.y, px + py, px - py, {}};
  for (const std::int32_t other : start.belief.state) {
    const plume::Offset c = pomdp.offset_of(other) - e;
    if (c.y >= 0 && c.y <= -e.y) s.sites.emplace_back(c.x, c.y);
  }
  std::sort(s.sites.begin(), s.sites.end());
  return s;
}

struct ExplicitBound {
  std::vector<double> per_start;  // sum_e b(e) W(e) for each start belief
  double at_source = 0.0;         // W at the scenario's source, over the first contact's law
  std::size_t largest = 0;        // the most states one value iteration tracked
};

ExplicitBound explicit_bound(const eval::Scenario& scenario, int margin) {
  const OffsetPomdp pomdp = make_offset_pomdp(scenario, {});
  const eval::LatticeScenarioConfig config = eval::lattice_scenario_config(scenario.to_json());
  ExplicitBound out;
  for (const auto& start : pomdp.starts()) {
    const inference::Posterior prior = scenario.belief->prior(plume::Start{plume::Site{}, config.start, start.contact});
    ExplicitRelaxation relaxation(prior.likelihood(), margin);
    double total = 0.0;
    for (std::size_t i = 0; i < start.belief.size(); ++i) {
      total += start.belief.p[i] * relaxation.value(explicit_start(pomdp, start, pomdp.offset_of(start.belief.state[i])));
      out.largest = std::max(out.largest, relaxation.size());
    }
    out.per_start.push_back(total);
    out.at_source += start.weight * relaxation.value(explicit_start(pomdp, start, plume::Site{} - config.start));
  }
  return out;
}

double rule_free_mean(const eval::Scenario& scenario) {
  const OffsetPomdp pomdp = make_offset_pomdp(scenario, {});
  double total = 0.0;
  for (const auto& start : pomdp.starts()) {
    for (std::size_t i = 0; i < start.belief.size(); ++i) {
      const plume::Offset e = pomdp.offset_of(start.belief.state[i]);
      total += start.weight * start.belief.p[i] * std::max(std::abs(e.x), -e.y);
    }
  }
  return total;
}

double cone_cost_unclamped(const eval::Scenario& scenario, int margin) {
  PomdpOptions wide;
  wide.crosswind_margin = margin;
  const OffsetPomdp pomdp = make_offset_pomdp(scenario, wide);
  return sweep_policy_graph(pomdp, scenario, "cone").start_value(pomdp);
}

TEST(SweepRelaxation, CompactStateGivesTheExplicitSetsValueUnderBothLikelihoods) {
  // The same minimum over the same decision process, written two ways: the values agree
  // to the value iterations' tolerances (1e-12 per block, 1e-14 per sweep here) summed
  // over a few hundred states.
  for (const char* law : {"gauss", "exact"}) {
    for (const auto& [x0, y0, margin] : {std::tuple{0, 2, 1}, std::tuple{1, 2, 3}}) {
      const eval::Scenario scenario = lattice(x0, y0, law);
      SweepRelaxationOptions options;
      options.margin = margin;
      const SweepRelaxationBound compact = sweep_relaxation_bound(scenario, options);
      const ExplicitBound spelled_out = explicit_bound(scenario, margin);
      ASSERT_EQ(compact.per_start.size(), spelled_out.per_start.size());
      for (std::size_t i = 0; i < spelled_out.per_start.size(); ++i) {
        EXPECT_NEAR(compact.per_start[i], spelled_out.per_start[i], 1e-9 * spelled_out.per_start[i])
            << law << " (" << x0 << ", " << y0 << "), margin " << margin << ", start " << i;
      }
      EXPECT_NEAR(compact.at_source, spelled_out.at_source, 1e-9 * spelled_out.at_source)
          << law << " (" << x0 << ", " << y0 << "), margin " << margin << ", at the source";
      EXPECT_GT(spelled_out.largest, 20u) << "the explicit search must have had sets to track";
    }
  }
}

TEST(SweepRelaxation, LiesAboveTheDistanceToTheSourceAndBelowTheConesCost) {
  for (const auto& [x0, y0] : {std::pair{0, 3}, std::pair{1, 4}, std::pair{0, 5}}) {
    const eval::Scenario scenario = lattice(x0, y0);
    const double bound = sweep_relaxation_bound(scenario).value;
    const double rule_free = rule_free_mean(scenario);
    // The cone obeys the rule, so its cost in the same model is at least the bound; its
    // policy graph in two boxes of different widths gives that model's cost only if no
    // move of it clamps, which the equality checks.
    const double cone = cone_cost_unclamped(scenario, 2 * 2 * y0 + 2);
    EXPECT_NEAR(cone, cone_cost_unclamped(scenario, 3 * 2 * y0 + 2), 1e-9 * cone);
    EXPECT_LE(bound, cone * (1.0 + 1e-12)) << "(" << x0 << ", " << y0 << ")";
    // The rule must bind: without it the searcher that knows the source walks straight to
    // it, and the bound would be that distance (the bound's own lowest value).
    EXPECT_GT(bound, rule_free + 1e-6) << "(" << x0 << ", " << y0 << ")";
    SweepRelaxationOptions no_margin;
    no_margin.margin = 0;
    EXPECT_GE(sweep_relaxation_bound(scenario, no_margin).value, rule_free * (1.0 - 1e-12));
  }
}

TEST(SweepRelaxation, AtTheSourceLiesAboveItsDistanceAndBelowTheConesCostThere) {
  for (const auto& [x0, y0] : {std::pair{0, 3}, std::pair{2, 4}, std::pair{0, 5}}) {
    const eval::Scenario scenario = lattice(x0, y0);
    const double bound = sweep_relaxation_bound(scenario).at_source;
    PomdpOptions wide;
    wide.crosswind_margin = 2 * 2 * y0 + 2;
    const OffsetPomdp pomdp = make_offset_pomdp(scenario, wide);
    const double cone = sweep_policy_graph(pomdp, scenario, "cone").value_at_source(pomdp, {x0, y0});
    EXPECT_LE(bound, cone * (1.0 + 1e-12)) << "(" << x0 << ", " << y0 << ")";
    // The searcher that knows the source and is bound by no rule walks straight to it.
    EXPECT_GT(bound, std::max(std::abs(x0), y0) + 1e-6) << "(" << x0 << ", " << y0 << ")";
  }
}

TEST(SweepRelaxation, AtTheSourceAloneGivesTheSameBoundFromFewerBlocks) {
  // The blocks reachable from the source's first contacts are solved the same way whether
  // or not the other sources' are solved too, so the bound is the same to the bit.
  for (const auto& [x0, y0] : {std::pair{0, 4}, std::pair{2, 5}}) {
    const eval::Scenario scenario = lattice(x0, y0);
    const SweepRelaxationBound whole = sweep_relaxation_bound(scenario);
    SweepRelaxationOptions options;
    options.at_source_only = true;
    const SweepRelaxationBound alone = sweep_relaxation_bound(scenario, options);
    EXPECT_EQ(alone.at_source, whole.at_source) << "(" << x0 << ", " << y0 << ")";
    EXPECT_TRUE(std::isnan(alone.value));
    EXPECT_TRUE(alone.per_start.empty());
    EXPECT_LT(alone.blocks, whole.blocks);
    EXPECT_LT(alone.states, whole.states);
  }
}

TEST(SweepRelaxation, AtTheSourceDoesNotDependOnThePriorsDepthBeyondTheSourcesRow) {
  // W reads the rows from the searcher's down to the source's, which every prior at least
  // as deep holds alike; with the same crosswind cut the blocks it reaches are the same
  // keys solved the same way, so the values agree to the bit (compared to 1e-12 to leave
  // room for nothing but rounding).
  for (const auto& [x0, y0] : {std::pair{0, 3}, std::pair{1, 4}}) {
    SweepRelaxationOptions options;
    options.margin = 5;
    double first = 0.0;
    for (int depth : {y0, 2 * y0, 3 * y0}) {
      eval::LatticeScenarioConfig c;
      c.start = {x0, y0};
      c.prior_depth = depth;
      const double v = sweep_relaxation_bound(eval::make_lattice_scenario(c), options).at_source;
      if (depth == y0) first = v;
      EXPECT_NEAR(v, first, 1e-12 * first) << "(" << x0 << ", " << y0 << "), depth " << depth;
    }
    // While the prior-averaged bound moves with the depth: deeper sources cost more.
    eval::LatticeScenarioConfig shallow;
    shallow.start = {x0, y0};
    shallow.prior_depth = y0;
    eval::LatticeScenarioConfig deep = shallow;
    deep.prior_depth = 3 * y0;
    EXPECT_GT(sweep_relaxation_bound(eval::make_lattice_scenario(deep), options).value,
              sweep_relaxation_bound(eval::make_lattice_scenario(shallow), options).value);
  }
}

TEST(SweepRelaxation, AWiderCutNeverLowersTheBound) {
  // Past the cut a state is valued by the rule-free cost, below its value, so moving the
  // cut outwards can only raise the bound (or leave it).
  const eval::Scenario scenario = lattice(0, 4);
  double previous = 0.0;
  for (int margin : {0, 1, 2, 4, 8, 12}) {
    SweepRelaxationOptions options;
    options.margin = margin;
    const double v = sweep_relaxation_bound(scenario, options).value;
    EXPECT_GE(v, previous * (1.0 - 1e-12)) << "margin " << margin;
    previous = v;
  }
}

TEST(SweepRelaxation, ReportsItsProgressAndEndsWithTheWholeCount) {
  std::vector<SweepRelaxationProgress> seen;
  SweepRelaxationOptions options;
  options.progress = [&](const SweepRelaxationProgress& p) { seen.push_back(p); };
  const SweepRelaxationBound bound = sweep_relaxation_bound(lattice(0, 4), options);
  ASSERT_FALSE(seen.empty());
  for (std::size_t i = 1; i < seen.size(); ++i) {
    EXPECT_GE(seen[i].blocks, seen[i - 1].blocks);
    EXPECT_GE(seen[i].sources_done, seen[i - 1].sources_done);
  }
  EXPECT_EQ(seen.back().blocks, bound.blocks);
  EXPECT_EQ(seen.back().states, bound.states);
  EXPECT_EQ(seen.back().sources_done, seen.back().sources);
  // The sources are the start beliefs' states.
  std::size_t sources = 0;
  const OffsetPomdp pomdp = make_offset_pomdp(lattice(0, 4), {});
  for (const auto& start : pomdp.starts()) sources += start.belief.size();
  EXPECT_EQ(seen.back().sources, sources);
  // Without a callback the same bound, to the bit.
  EXPECT_EQ(sweep_relaxation_bound(lattice(0, 4)).value, bound.value);
  // At the source alone, the sources are the first contacts.
  seen.clear();
  options.at_source_only = true;
  const SweepRelaxationBound alone = sweep_relaxation_bound(lattice(0, 4), options);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back().blocks, alone.blocks);
  EXPECT_EQ(seen.back().sources, pomdp.starts().size());
  EXPECT_EQ(seen.back().sources_done, seen.back().sources);
}

TEST(SweepRelaxation, RefusesWhatItCannotBound) {
  EXPECT_THROW(sweep_relaxation_bound(eval::make_isotropic_scenario(eval::IsotropicScenarioConfig{})), std::invalid_argument);
  SweepRelaxationOptions bad;
  bad.margin = -2;
  EXPECT_THROW(sweep_relaxation_bound(lattice(0, 3), bad), std::invalid_argument);
  bad.margin = 2;
  bad.tolerance = 0.0;
  EXPECT_THROW(sweep_relaxation_bound(lattice(0, 3), bad), std::invalid_argument);
}

}  // namespace
}  // namespace olfsearch::solve
