// SPDX-License-Identifier: BSD-3-Clause
#include "policies/robust_infotaxis.hpp"

namespace olfsearch::policies {

RobustInfotaxisPolicy::RobustInfotaxisPolicy() {
  for (ParameterSpec spec : planner_.parameters().specs()) {
    if (spec.name == "strand_price") spec.default_value = kStrandPrice;
    if (spec.name == "distance_weight") spec.default_value = kDistanceWeight;
    if (spec.name == "strand_budget") spec.default_value = kStrandBudget;
    if (spec.name == "strand_odds") spec.default_value = kStrandOdds;
    if (spec.name == "entropy_tolerance") spec.default_value = kEntropyTolerance;
    parameters_.declare(spec);
  }
}

void RobustInfotaxisPolicy::reset(const EpisodeStart& start) {
  for (const ParameterSpec& spec : parameters_.specs()) planner_.set(spec.name, get(spec.name));
  planner_.reset(start);
}

}  // namespace olfsearch::policies
