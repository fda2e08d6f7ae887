#pragma once
// Policies that read the wind (passive, cone, pruned) act on a hit's direction dx, which
// only the lattice plume reports; pruned also needs the plume's statistics. They check
// at reset() that the episode runs in a lattice world.

#include <string_view>

#include "plume/lattice_world.hpp"
#include "plume/world.hpp"

namespace olfsearch::policies {

// The world as a lattice plume. Throws std::invalid_argument naming the policy and the
// world when `world` is null or not a lattice plume.
const plume::LatticeWorld& require_lattice(const plume::World* world, std::string_view policy);

// The lattice moves indexed by their step, for policies that compute a step rather than
// rank moves: at(dx, dy) with dx in {-1, 0, 1}, dy in {-1, 0}; no check, no allocation.
class LatticeStep {
 public:
  LatticeStep();
  plume::Move at(int dx, int dy) const { return moves_[static_cast<unsigned>(3 * (dy + 1) + dx + 1)]; }

 private:
  plume::Move moves_[6];
};

}  // namespace olfsearch::policies
