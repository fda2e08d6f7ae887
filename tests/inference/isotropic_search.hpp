// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A search a few random steps in, shared by the tests of the looks: its world, posterior
// and position.

#include <cstdint>
#include <memory>
#include <utility>

#include "inference/isotropic_likelihood.hpp"
#include "inference/posterior.hpp"
#include "plume/isotropic_world.hpp"
#include "plume/random.hpp"
#include "plume/world.hpp"

namespace olfsearch::inference::testing {

struct Search {
  std::shared_ptr<const plume::World> world;
  Posterior posterior;
  plume::Site position;
};

// An isotropic 2-D search (L = 1, I = 2) on an N x N grid: the prior of a first contact,
// then `steps` random moves with observations drawn from the world.
inline Search isotropic_search(int grid, std::uint64_t seed, int steps) {
  plume::IsotropicParams p;
  p.dims = 2;
  p.lambda = 1.0;
  p.intensity = 2.0;
  p.grid_size = grid;
  auto world = std::make_shared<const plume::IsotropicWorld>(p);
  auto likelihood = make_isotropic_likelihood(world->params());
  plume::Rng rng(seed);
  const plume::Start start = world->first_contact(rng);
  Posterior posterior = isotropic_prior(likelihood, world->params(), start.searcher, start.contact);
  plume::Site r = start.searcher;
  const auto moves = world->moves();
  for (int i = 0; i < steps; ++i) {
    const auto pick = static_cast<std::size_t>(rng.uniform() * static_cast<double>(moves.size())) % moves.size();
    const plume::Site next = world->apply(r, moves[pick]);
    if (next == start.source) break;
    r = next;
    posterior.update(r, world->observe(start.source, r, rng));
  }
  return {world, std::move(posterior), r};
}

}  // namespace olfsearch::inference::testing
