// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The windy Poisson-hit model (plume/windy_model.hpp) as Likelihood tables, and the prior
// of its search.
//
// Outcomes, in this order: h = 0 .. H - 1 hits (Observation::hit_count(h)), the last
// meaning "H - 1 or more". Tables cover every offset e = source - searcher between two
// cells of the grid, e.x in [-(W - 1), W - 1], e.y in [-(L - 1), L - 1]; outside that box
// (never reached from inside the grid) the searcher would sense nothing. The law is even in
// x but not in y (hits are likelier downwind of the source, e.y < 0). The entries at e = 0
// hold the top level and are never used.

#include <memory>
#include <string>

#include "inference/likelihood.hpp"
#include "inference/posterior.hpp"
#include "plume/observation.hpp"
#include "plume/site.hpp"
#include "plume/windy_model.hpp"

namespace olfsearch::inference {

// Resolves the params; throws std::invalid_argument for invalid ones.
std::shared_ptr<const Likelihood> make_windy_likelihood(const plume::WindyParams& params);

// The same law over another box of offsets and with the wind along `downwind` (a unit
// step along x or y) instead of +y, named `name`: what a world that is not the windy
// model uses as a knowingly wrong likelihood (eval/windy_formula.hpp). The params' grid
// and start are not read. Throws std::invalid_argument for invalid params or a downwind
// that is not a unit axis step.
std::shared_ptr<const Likelihood> make_windy_likelihood(const plume::WindyParams& params, OffsetBox box,
                                                        plume::Offset downwind, std::string name);

// The grid's cells as a box of candidate sources: x 0 .. W - 1, y 0 .. L - 1, z = 0.
SiteBox windy_grid_box(const plume::WindyParams& params);

// The prior after the first contact (the isotropic benchmark's protocol): uniform over the
// grid minus the searcher's cell, times the likelihood of the contact's hit count. Throws
// std::invalid_argument when the searcher lies outside the grid, the contact is not a hit
// count the likelihood knows, or the likelihood does not match the grid. Pass resolved
// params (WindyWorld::params()).
Posterior windy_prior(std::shared_ptr<const Likelihood> likelihood, const plume::WindyParams& params,
                      plume::Site searcher, plume::Observation contact);

}  // namespace olfsearch::inference
