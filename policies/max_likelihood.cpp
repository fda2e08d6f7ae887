#include "policies/max_likelihood.hpp"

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

void MaxLikelihoodPolicy::reset(const EpisodeStart& start) {
  if (start.world == nullptr) throw std::invalid_argument("policy 'max-likelihood' was started without a world");
}

Decision MaxLikelihoodPolicy::act(const Knowledge& k) {
  if (k.posterior == nullptr || k.world == nullptr) {
    throw std::logic_error("policy 'max-likelihood' acts on the posterior, but none was given");
  }
  return Decision::go(step_toward(*k.world, k.position, k.posterior->map_site()));
}

}  // namespace olfsearch::policies
