// SPDX-License-Identifier: BSD-3-Clause
#include "policies/max_likelihood.hpp"
#include "inference/posterior.hpp"
#include "plume/world.hpp"

#include <limits>
#include <stdexcept>

namespace olfsearch::policies {

plume::Move step_toward(const plume::World& world, plume::Site from, plume::Site target) {
  plume::Move best = plume::Move::stay();
  long long best_distance = std::numeric_limits<long long>::max();
  for (const plume::Move m : world.moves()) {
    const long long d = (target - world.apply(from, m)).squared_norm();
    if (d < best_distance) {
      best = m;
      best_distance = d;
    }
  }
  return best;
}

std::optional<plume::Site> reachable_map_site(const inference::Posterior& posterior, const plume::World& world,
                                              plume::Site from) {
  const plume::Site map = posterior.map_site();
  if (posterior.mass(map) > 0.0 && world.can_reach(map, from)) return map;
  // The rare case: scan the live cells in storage order, so that ties go to the lowest
  // (z, y, x) as in map_site().
  const inference::SiteBox& box = posterior.box();
  const double* weights = posterior.weights();
  const auto& segments = posterior.segments();
  std::optional<plume::Site> best;
  double best_weight = 0.0;
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto row = static_cast<int>(r);
    const int y = box.lo.y + row % box.rows();
    const int z = box.lo.z + row / box.rows();
    const Eigen::Index offset = static_cast<Eigen::Index>(r) * posterior.row_stride();
    for (int i = segments[r].lo; i <= segments[r].hi; ++i) {
      const double w = weights[offset + i];
      if (w <= best_weight) continue;
      const plume::Site s{box.lo.x + i, y, z};
      if (!world.can_reach(s, from)) continue;
      best = s;
      best_weight = w;
    }
  }
  return best;
}

void MaxLikelihoodPolicy::reset(const EpisodeStart& start) {
  if (start.world == nullptr) throw std::invalid_argument("policy 'max-likelihood' was started without a world");
}

Decision MaxLikelihoodPolicy::act(const Knowledge& k) {
  if (k.posterior == nullptr || k.world == nullptr) {
    throw std::logic_error("policy 'max-likelihood' acts on the posterior, but none was given");
  }
  const std::optional<plume::Site> target = reachable_map_site(*k.posterior, *k.world, k.position);
  if (!target) return Decision::go(plume::Move::stay());
  return Decision::go(step_toward(*k.world, k.position, *target));
}

}  // namespace olfsearch::policies
