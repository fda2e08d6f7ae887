#include "policies/cone.hpp"

#include "plume/observation.hpp"

namespace olfsearch::policies {

void ConePolicy::reset(const EpisodeStart& start) {
  require_lattice(start.world, kName);
  sweep_ = RowSweep();
}

Decision ConePolicy::act(const Knowledge& k) {
  if (k.observation.is_hit()) sweep_.restart(plume::patch_origin(k.position, k.observation));
  const plume::Site p = sweep_.vertex();
  // The cone never ends, so the sweep always has a next step.
  const plume::Offset step = *sweep_.next(k.position, [p](int row) { return RowSpan{p.x - row, p.x + row}; });
  return Decision::go(steps_.at(step.x, step.y));
}

}  // namespace olfsearch::policies
