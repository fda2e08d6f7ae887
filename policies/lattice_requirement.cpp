#include "policies/lattice_requirement.hpp"

#include <stdexcept>
#include <string>

namespace olfsearch::policies {

const plume::LatticeWorld& require_lattice(const plume::World* world, std::string_view policy) {
  if (world == nullptr) {
    throw std::invalid_argument("policy '" + std::string(policy) + "' was started without a world");
  }
  const auto* lattice = dynamic_cast<const plume::LatticeWorld*>(world);
  if (lattice == nullptr) {
    throw std::invalid_argument("policy '" + std::string(policy) +
                                "' reads the wind direction of the lattice plume, which world '" +
                                world->name() + "' does not have");
  }
  return *lattice;
}

LatticeStep::LatticeStep() {
  for (const plume::Move m : plume::lattice_moves()) {
    moves_[static_cast<unsigned>(3 * (m.dy() + 1) + m.dx() + 1)] = m;
  }
}

}  // namespace olfsearch::policies
