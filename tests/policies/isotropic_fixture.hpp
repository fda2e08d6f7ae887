#pragma once
// Posteriors of the isotropic benchmark a few steps into a search, and brute-force sums
// over their cells, shared by the tests of the posterior-driven policies.

#include <cstdint>
#include <memory>
#include <utility>

#include "inference/isotropic_likelihood.hpp"
#include "inference/posterior.hpp"
#include "plume/isotropic_world.hpp"
#include "plume/random.hpp"

namespace olfsearch::policies::testing {

struct IsotropicSearch {
  std::shared_ptr<const plume::IsotropicWorld> world;
  inference::Posterior posterior;
  plume::Site position;
  plume::Site source;
};

inline plume::IsotropicParams isotropic_params(int dims, double lambda, int grid = 0) {
  plume::IsotropicParams p;
  p.dims = dims;
  p.lambda = lambda;
  p.intensity = 2.0;
  p.grid_size = grid;
  return p;
}

// The benchmark's prior after a first contact drawn from `seed`, then `steps` moves that
// alternate between the world's moves 0 and 2 (-x and -y; -x only in 1-D), so that the
// searcher drifts off the centre, each followed by an observation drawn from the world.
// Stops early rather than step on the source.
inline IsotropicSearch isotropic_search(const plume::IsotropicParams& params, std::uint64_t seed, int steps) {
  auto world = std::make_shared<const plume::IsotropicWorld>(params);
  auto likelihood = inference::make_isotropic_likelihood(world->params());
  plume::Rng rng(seed);
  const plume::Start start = world->first_contact(rng);
  inference::Posterior posterior =
      inference::isotropic_prior(likelihood, world->params(), start.searcher, start.contact);
  plume::Site r = start.searcher;
  const auto moves = world->moves();
  for (int i = 0; i < steps; ++i) {
    const std::size_t pick = i % 2 == 0 ? 0 : 2 % moves.size();
    const plume::Site next = world->apply(r, moves[pick]);
    if (next == start.source) break;
    r = next;
    posterior.update(r, world->observe(start.source, r, rng));
  }
  return {world, std::move(posterior), r, start.source};
}

// sum over the cells of the posterior's box of mass(s) * f(s).
template <class F>
double posterior_sum(const inference::Posterior& p, F&& f) {
  const inference::SiteBox& box = p.box();
  double total = 0.0;
  for (int z = box.lo.z; z <= box.hi.z; ++z) {
    for (int y = box.lo.y; y <= box.hi.y; ++y) {
      for (int x = box.lo.x; x <= box.hi.x; ++x) {
        const plume::Site s{x, y, z};
        const double m = p.mass(s);
        if (m > 0.0) total += m * f(s);
      }
    }
  }
  return total;
}

}  // namespace olfsearch::policies::testing
