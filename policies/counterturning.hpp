// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The paper's search in open space (its last section): "i) detect odor ii) start crosswind
// counterturning so that upwind progression per turn is of the order of L and the
// transverse amplitude grows as (D y / V)^(1/2)", y the upwind displacement from the point
// of last encounter.
//
// The rule, in the world's wind frame (policies/wind_frame.hpp): at every hit the
// searcher's site becomes the origin O. The searcher sweeps crosswind to the crosswind
// offset h * A(y) from O, h = +1 or -1 the current heading; at that end it turns: h
// flips and it steps `step` cells upwind, after which the end of the next leg is set from
// the new y. A(y) = round(c sqrt(D y / V)) with D / V from the world
// (plume::World::transport()): the width of the plume a distance y downwind of its source.
// A hit right at O gives A(0) = 0, so the first move after a hit is the turn's upwind
// step. It never moves downwind. A side of the grid ends the leg early (the turn is made
// there); when the upwind step is blocked (the upwind edge of the grid) it gives up: every
// row it could still visit lies downwind of the one it has swept.
//
// The recipe's consequences, fitted in docs/windy.md from its trajectories: a leg at depth
// y lasts ~ 2 A(y) steps, so y ~ t^(2/3) and the upwind velocity ~ t^(-1/3) after the
// last encounter, and the number of turns ~ t^(2/3).
//
// Runs in every world with a wind (the lattice: V = 1 row per step, D = (pL + pR) / 2; the
// windy benchmark: D / V = 1 / V_bar cells); refuses the isotropic world.

#include <string_view>

#include "plume/site.hpp"
#include "policies/policy.hpp"
#include "policies/wind_frame.hpp"
#include "plume/world.hpp"

namespace olfsearch::policies {

class CounterturningPolicy final : public Policy {
 public:
  static constexpr std::string_view kName = "counterturning";
  static constexpr std::string_view kSummary =
      "after a hit, counterturn crosswind with amplitude c sqrt(D y / V), y the upwind distance from the hit, "
      "stepping `step` cells upwind per turn";

  CounterturningPolicy();

  std::string name() const override { return std::string(kName); }
  BeliefNeed needs() const override { return BeliefNeed::contact; }
  WorldNeeds world_needs() const override { return {.wind = true, .transport = true}; }
  // Throws std::invalid_argument for a world without a wind (policies/wind_frame.hpp).
  void reset(const EpisodeStart& start) override;
  // Throws std::logic_error before reset().
  Decision act(const Knowledge& k) override;
  std::unique_ptr<Policy> clone() const override { return std::make_unique<CounterturningPolicy>(*this); }

  // The half-amplitude A(y) in cells at upwind distance y >= 0 (after reset()).
  long amplitude(long y) const;

 private:
  bool started_ = false;
  WindFrame frame_;
  plume::Site origin_;
  int heading_ = 1;
  long upwind_left_ = 0;
  long leg_end_ = 0;  // crosswind offset from the origin where the current leg ends
};

}  // namespace olfsearch::policies
