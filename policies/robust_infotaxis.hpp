// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// `robust-infotaxis`: overshoot-aware infotaxis (policies/infotaxis.hpp) with the defaults
// chosen for a prior that does not know the distance to the source (a fixed depth of 800
// rows, the same from every start; docs/infotaxis.md#a-bound-at-every-distance-the-odds-rule):
// the strand budget near the start, the odds rule once the budget cannot pay, and the
// bounded decision. It declares infotaxis' own parameters, with those defaults, and hands
// their values to an infotaxis planner at every reset, so `robust-infotaxis:strand_budget=0.02`
// and `infotaxis:<every default>,strand_budget=0.02` decide alike.

#include <memory>
#include <string>
#include <string_view>

#include "policies/infotaxis.hpp"
#include "policies/policy.hpp"

namespace olfsearch::policies {

class RobustInfotaxisPolicy final : public Policy {
 public:
  static constexpr std::string_view kName = "robust-infotaxis";
  static constexpr std::string_view kSummary =
      "overshoot-aware infotaxis with the strand budget, the odds rule and prices chosen on a prior 800 rows deep "
      "from every start (docs/infotaxis.md)";
  // The defaults (docs/infotaxis.md gives how they were found and what they buy).
  static constexpr double kStrandPrice = 1.551;
  static constexpr double kDistanceWeight = 0.0261;
  static constexpr double kStrandBudget = 0.01;
  static constexpr double kStrandOdds = 0.05;
  static constexpr double kEntropyTolerance = 1e-6;

  RobustInfotaxisPolicy();

  std::string name() const override { return std::string(kName); }
  BeliefNeed needs() const override { return planner_.needs(); }
  WorldNeeds world_needs() const override { return InfotaxisPolicy::world_needs_of(parameters_); }
  void reset(const EpisodeStart& start) override;
  Decision act(const Knowledge& k) override { return planner_.act(k); }
  std::unique_ptr<Policy> clone() const override { return std::make_unique<RobustInfotaxisPolicy>(*this); }

 private:
  InfotaxisPolicy planner_;
};

}  // namespace olfsearch::policies
