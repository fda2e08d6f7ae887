// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The moth's baseline, as robotics uses it (e.g. Kowadlo & Russell's review, 2008): at a
// hit, surge straight upwind for `surge` steps; when the surge ends without a new hit, cast
// crosswind about the site where it ended, in legs of growing half-amplitude: the first
// leg goes `cast` cells to one side, and each later leg reverses and reaches `growth`
// cells farther out than the one before (cast, cast + growth, cast + 2 growth, ...), with
// no upwind progress while casting. Every hit restarts the surge. A side of the grid ends
// a leg early; a blocked surge step ends the surge.
//
// It never moves downwind. Runs in every world with a wind (policies/wind_frame.hpp);
// refuses the isotropic world.

#include <string_view>

#include "plume/site.hpp"
#include "policies/policy.hpp"
#include "policies/wind_frame.hpp"

namespace olfsearch::policies {

class CastAndSurgePolicy final : public Policy {
 public:
  static constexpr std::string_view kName = "cast-and-surge";
  static constexpr std::string_view kSummary =
      "at a hit surge upwind for `surge` steps, then cast crosswind with a half-amplitude growing by `growth` "
      "cells per leg";

  CastAndSurgePolicy();

  std::string name() const override { return std::string(kName); }
  BeliefNeed needs() const override { return BeliefNeed::contact; }
  WorldNeeds world_needs() const override { return {.wind = true, .transport = true}; }
  void reset(const EpisodeStart& start) override;
  Decision act(const Knowledge& k) override;
  std::unique_ptr<Policy> clone() const override { return std::make_unique<CastAndSurgePolicy>(*this); }

 private:
  void start_casting(plume::Site at);

  bool started_ = false;
  WindFrame frame_;
  long surge_left_ = 0;
  plume::Site centre_;
  long half_amplitude_ = 0;
  int heading_ = 1;
};

}  // namespace olfsearch::policies
