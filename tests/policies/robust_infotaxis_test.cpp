// SPDX-License-Identifier: BSD-3-Clause
// robust-infotaxis (policies/robust_infotaxis.hpp) is the infotaxis planner with the
// documented defaults: the same decisions, episode by episode, as an infotaxis spec that
// names them, and its own settings still apply on top.
#include "policies/robust_infotaxis.hpp"

#include <gtest/gtest.h>

#include "eval/evaluator.hpp"
#include "eval/scenario.hpp"
#include "policies/registry.hpp"

namespace olfsearch::policies {
namespace {

eval::Scenario deep_prior_scenario() {
  eval::LatticeScenarioConfig c;
  c.start = {2, 15};
  c.prior_depth = 60;  // fixed, not 2 y0
  c.max_steps = 5000;
  return eval::make_lattice_scenario(c);
}

std::vector<eval::EpisodeRecord> records(const std::string& spec) {
  const auto registry = builtin_registry();
  eval::EvaluatorOptions options;
  options.seed = 4;
  options.threads = 2;
  return eval::evaluate(deep_prior_scenario(), *registry.create(spec), 40, options).records;
}

bool same_searches(const std::vector<eval::EpisodeRecord>& a, const std::vector<eval::EpisodeRecord>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].steps != b[i].steps || a[i].status != b[i].status || a[i].hits != b[i].hits) return false;
  }
  return true;
}

TEST(RobustInfotaxis, DecidesAsInfotaxisWithTheDocumentedDefaults) {
  const auto registry = builtin_registry();
  const auto robust = registry.create("robust-infotaxis");
  EXPECT_EQ(robust->get("strand_price"), RobustInfotaxisPolicy::kStrandPrice);
  EXPECT_EQ(robust->get("distance_weight"), RobustInfotaxisPolicy::kDistanceWeight);
  EXPECT_EQ(robust->get("strand_budget"), RobustInfotaxisPolicy::kStrandBudget);
  EXPECT_EQ(robust->get("strand_odds"), RobustInfotaxisPolicy::kStrandOdds);
  EXPECT_EQ(robust->get("entropy_tolerance"), RobustInfotaxisPolicy::kEntropyTolerance);
  const auto mine = records("robust-infotaxis");
  EXPECT_TRUE(same_searches(
      mine, records("infotaxis:strand_price=1.551,distance_weight=0.0261,strand_budget=0.01,strand_odds=0.05,"
                    "entropy_tolerance=1e-6")));
  // A setting on top changes the planner, so the comparison above can fail.
  EXPECT_FALSE(same_searches(mine, records("robust-infotaxis:strand_odds=1")));
}

}  // namespace
}  // namespace olfsearch::policies
