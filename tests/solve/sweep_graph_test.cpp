// SPDX-License-Identifier: BSD-3-Clause
// The cone's policy graph in the lattice's offset POMDP: its vectors are the cone's exact
// cost (against the exact evaluator in the world, and against a forward propagation of
// the start beliefs in the model), and Perseus seeded with them starts at the cone's
// value and never rises above it.
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>

#include "eval/exact_evaluator.hpp"
#include "eval/isotropic_scenario.hpp"
#include "eval/scenario.hpp"
#include "plume/lattice_world.hpp"
#include "policies/cone.hpp"
#include "solve/offset_pomdp.hpp"
#include "solve/solver.hpp"
#include "solve/sweep_graph.hpp"

namespace olfsearch::solve {
namespace {

eval::Scenario lattice(int x0, int y0, const std::string& likelihood = "gauss") {
  eval::LatticeScenarioConfig c;
  c.start = {x0, y0};
  c.likelihood = likelihood;
  return eval::make_lattice_scenario(c);
}

// The graph's expected cost from each start belief by pushing the belief's mass forward
// through (node, state) one step at a time: a computation independent of the backward
// recursion that made the vectors. Every restart brings the source one row nearer and
// every path is finite, so the mass runs out after finitely many steps.
double forward_start_value(const OffsetPomdp& pomdp, const PolicyGraph& g) {
  const int S = pomdp.state_count();
  const auto N = static_cast<int>(g.size());
  double total = 0.0;
  for (std::size_t i = 0; i < pomdp.starts().size(); ++i) {
    const auto& start = pomdp.starts()[i];
    Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(S, N);
    for (std::size_t j = 0; j < start.belief.size(); ++j) mass(start.belief.state[j], g.start_nodes[i]) = start.belief.p[j];
    double cost = 0.0;
    for (int step = 0; mass.sum() > 0.0; ++step) {
      if (step > 100000) throw std::logic_error("the forward propagation does not end");
      cost += mass.sum();
      Eigen::MatrixXd moved = Eigen::MatrixXd::Zero(S, N);
      for (int n = 0; n < N; ++n) {
        for (int s = 0; s < S; ++s) {
          const double m = mass(s, n);
          if (m == 0.0) continue;
          const std::int32_t to = pomdp.next(static_cast<int>(g.actions[static_cast<std::size_t>(n)]), s);
          if (to == OffsetPomdp::kFound) continue;
          if (to == OffsetPomdp::kStranded) {
            cost += m * pomdp.stranded_cost();
            continue;
          }
          for (int k = 0; k < pomdp.outcome_count(); ++k) {
            const double p = pomdp.outcome_probability(k)[to];
            if (p > 0.0) moved(to, g.successors[static_cast<std::size_t>(n)][static_cast<std::size_t>(k)]) += m * p;
          }
        }
      }
      mass = std::move(moved);
    }
    total += start.weight * cost;
  }
  return total;
}

TEST(SweepGraph, ConesCostAtTheTrueSourceIsTheExactEvaluatorsMeanUnderTheLatticeLaw) {
  // With the exact likelihood the model's observation law is the world's, and with the
  // source at the origin the box never clamps the cone's offsets, so the vectors at the
  // true offset, averaged over the first contact's direction, are the cone's E[T].
  for (const plume::Site r0 : {plume::Site{0, 4}, plume::Site{2, 5}, plume::Site{-1, 6}}) {
    const eval::Scenario scenario = lattice(r0.x, r0.y, "exact");
    const OffsetPomdp pomdp = make_offset_pomdp(scenario, {});
    const PolicyGraph g = sweep_policy_graph(pomdp, scenario);
    const std::int32_t truth = pomdp.state_of(plume::Site{} - r0);
    double hit = 0.0;
    double cost = 0.0;
    for (int dx = -1; dx <= 1; ++dx) {
      const double p = pomdp.outcome_probability(dx + 2)[truth];
      hit += p;
      if (p > 0.0) cost += p * g.vectors(truth, dx + 1);
    }
    cost /= hit;
    // The first contact's law at the true source is the start beliefs' weights.
    EXPECT_NEAR(g.value_at_source(pomdp, r0), cost, 1e-12 * cost) << plume::to_string(r0);
    const eval::ExactLaw law =
        eval::exact_law(policies::ConePolicy{}, dynamic_cast<const plume::LatticeWorld&>(*scenario.world));
    // The exact evaluator's cut and hit floor bound its mean within [mean_lower, mean_upper]
    // (a few 1e-10 here); the rest is rounding of sums of ~10^3 terms.
    EXPECT_GE(cost, law.mean_lower() - 1e-9) << plume::to_string(r0);
    EXPECT_LE(cost, law.mean_upper() + 1e-9) << plume::to_string(r0);
  }
}

TEST(SweepGraph, StartValueIsTheConesCostFromTheModelsStartBeliefsByForwardPropagation) {
  for (const plume::Site r0 : {plume::Site{0, 3}, plume::Site{1, 4}}) {
    const eval::Scenario scenario = lattice(r0.x, r0.y);
    const OffsetPomdp pomdp = make_offset_pomdp(scenario, {});
    const PolicyGraph g = sweep_policy_graph(pomdp, scenario);
    const double backward = g.start_value(pomdp);
    ASSERT_TRUE(std::isfinite(backward)) << plume::to_string(r0);
    // Two orders of summation of the same finite sums: rounding only.
    EXPECT_NEAR(backward, forward_start_value(pomdp, g), 1e-9 * backward) << plume::to_string(r0);
  }
}

TEST(SweepGraph, ConesCostWithAFiniteStrandingCostIsTheSameWhenTheConeNeverStrands) {
  // The cone sweeps only rows that hold the source's cone, so the stranding cost must not
  // enter its value from the start beliefs, whatever it is.
  const eval::Scenario scenario = lattice(1, 4);
  PomdpOptions cheap;
  cheap.stranded_cost = 3.0;
  const OffsetPomdp forbid = make_offset_pomdp(scenario, {});
  const OffsetPomdp priced = make_offset_pomdp(scenario, cheap);
  EXPECT_NEAR(sweep_policy_graph(forbid, scenario).start_value(forbid),
              sweep_policy_graph(priced, scenario).start_value(priced), 1e-12);
}

TEST(SweepGraph, SeededPerseusStartsAtTheConesValueAndNeverRisesAboveIt) {
  const eval::Scenario scenario = lattice(1, 4);
  const OffsetPomdp pomdp = make_offset_pomdp(scenario, {});
  const PolicyGraph g = sweep_policy_graph(pomdp, scenario);
  const double cone = g.start_value(pomdp);
  SolveOptions options;
  options.collection.beliefs = 300;
  options.max_iterations = 6;
  options.lower_bound_points = 50;
  options.threads = 2;
  const SolveResult r = solve_pomdp(pomdp, options, {}, &g);
  // The set holds the restart node's vector, the cone's own choice at the start beliefs;
  // no other vector of the graph is below it there (the cone is its own best node).
  EXPECT_NEAR(r.first_upper, cone, 1e-12 * cone);
  ASSERT_FALSE(r.history.empty());
  for (const IterationReport& it : r.history) {
    EXPECT_LE(it.upper, cone * (1 + 1e-12)) << "iteration " << it.iteration;
    EXPECT_LE(it.lower, it.upper) << "iteration " << it.iteration;
  }
  EXPECT_LE(r.solution.upper_bound, cone * (1 + 1e-12));
}

TEST(SweepGraph, SeededRunsAreDeterministicWhateverTheThreadCount) {
  const eval::Scenario scenario = lattice(0, 3);
  const OffsetPomdp pomdp = make_offset_pomdp(scenario, {});
  const PolicyGraph g = sweep_policy_graph(pomdp, scenario);
  SolveOptions options;
  options.collection.beliefs = 200;
  options.max_iterations = 3;
  options.lower_bound_points = 20;
  options.threads = 1;
  const SolveResult one = solve_pomdp(pomdp, options, {}, &g);
  options.threads = 2;
  const SolveResult two = solve_pomdp(pomdp, options, {}, &g);
  EXPECT_EQ(one.solution.sets.front().vectors, two.solution.sets.front().vectors);
  EXPECT_EQ(one.solution.upper_bound, two.solution.upper_bound);
}

TEST(SweepGraph, ASeededRunResumesExactlyAndRefusesAnUnseededCheckpoint) {
  const eval::Scenario scenario = lattice(0, 3);
  const OffsetPomdp pomdp = make_offset_pomdp(scenario, {});
  const PolicyGraph g = sweep_policy_graph(pomdp, scenario);
  const std::string path = (std::filesystem::temp_directory_path() / "olfsearch-seeded-resume.ckpt").string();
  std::filesystem::remove(path);
  SolveOptions straight;
  straight.collection.beliefs = 150;
  straight.lower_bound_points = 20;
  straight.max_iterations = 4;
  straight.stall_iterations = 100;
  straight.target_gap = 0.0;
  const SolveResult whole = solve_pomdp(pomdp, straight, {}, &g);
  SolveOptions first = straight;
  first.checkpoint = path;
  first.max_iterations = 2;
  solve_pomdp(pomdp, first, {}, &g);
  SolveOptions rest = first;
  rest.max_iterations = 4;
  // The seed is part of the settings: an unseeded run cannot resume a seeded checkpoint.
  EXPECT_THROW(solve_pomdp(pomdp, rest), std::invalid_argument);
  const SolveResult resumed = solve_pomdp(pomdp, rest, {}, &g);
  std::filesystem::remove(path);
  EXPECT_EQ(resumed.resumed_at, 2u);
  EXPECT_TRUE(resumed.solution.sets[0].vectors == whole.solution.sets[0].vectors);
  EXPECT_EQ(resumed.solution.upper_bound, whole.solution.upper_bound);
}

TEST(SweepGraph, IsRefusedForAnotherWorldOrAStrategyThatDoesNotSweep) {
  eval::IsotropicScenarioConfig c;
  c.model = {1, 2.0, 2.0, 0, 0};
  const eval::Scenario iso = eval::make_isotropic_scenario(c);
  const OffsetPomdp iso_pomdp = make_offset_pomdp(iso, {});
  EXPECT_THROW(sweep_policy_graph(iso_pomdp, iso), std::invalid_argument);
  const eval::Scenario lat = lattice(0, 3);
  const OffsetPomdp pomdp = make_offset_pomdp(lat, {});
  EXPECT_THROW(sweep_policy_graph(pomdp, lat, "passive"), std::invalid_argument);
  EXPECT_THROW(sweep_policy_graph(pomdp, lat, "infotaxis"), std::invalid_argument);
}

}  // namespace
}  // namespace olfsearch::solve
