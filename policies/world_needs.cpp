// SPDX-License-Identifier: BSD-3-Clause
#include "policies/world_needs.hpp"

#include "plume/lattice_world.hpp"
#include "plume/world.hpp"

namespace olfsearch::policies {

bool can_run_in(const WorldNeeds& needs, const plume::World& world) {
  const bool lattice = dynamic_cast<const plume::LatticeWorld*>(&world) != nullptr;
  if (needs.lattice_plume && !lattice) return false;
  if (needs.wind && !world.wind().has_value()) return false;
  if (needs.transport && !world.transport().has_value()) return false;
  if (needs.downwind_moves && lattice) return false;
  return true;
}

std::string describe(const WorldNeeds& needs) {
  std::string text;
  const auto add = [&text](const char* what) { text += (text.empty() ? "" : ", ") + std::string(what); };
  if (needs.lattice_plume) add("the lattice plume");
  if (needs.wind) add("a wind");
  if (needs.transport) add("its transport (D, V)");
  if (needs.downwind_moves) add("downwind moves");
  return text.empty() ? "any world" : text;
}

}  // namespace olfsearch::policies
