// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a policy needs of the world it runs in, declared once by the policy (as OMPL's
// PlannerSpecs says what a planner can do). The conformance suite, `olfsearch policies`
// and a caller choosing policies for a world read the declaration instead of trying; a
// policy's reset() still refuses a world that lacks what it needs, and the conformance
// suite checks that the two agree.

#include <string>

#include "plume/world.hpp"

namespace olfsearch::policies {

struct WorldNeeds {
  // The paper's lattice plume itself: its hit directions, its statistics, its moves.
  bool lattice_plume = false;
  // A mean wind (plume::World::wind()).
  bool wind = false;
  // The mean flow's transport, D and V (plume::World::transport()), read at run time by
  // the policies that scale their sweeps by the plume's width.
  bool transport = false;
  // A searcher free to move downwind: the distance to a source it has passed means
  // something there, and nothing on the lattice, whose searcher never returns.
  bool downwind_moves = false;
};

// Whether `world` offers what `needs` asks.
bool can_run_in(const WorldNeeds& needs, const plume::World& world);
// What `needs` asks, for people ("the lattice plume", "a wind", "any world").
std::string describe(const WorldNeeds& needs);

}  // namespace olfsearch::policies
