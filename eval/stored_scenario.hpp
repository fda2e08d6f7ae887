// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A scenario rebuilt from its stored values (Scenario::to_json), whatever its world: what a
// process needs to run the very scenario another process describes to it (an MPI rank
// serving rank 0's runs, run/announced_runs.hpp), or to rerun a stored experiment.

#include <nlohmann/json.hpp>

#include "eval/scenario.hpp"

namespace olfsearch::eval {

// The scenario whose to_json() is `stored`, built by its world's builder ("world": lattice,
// isotropic, windy, filament or movie); rebuild_scenario(s.to_json()).to_json() equals
// s.to_json(). Throws std::invalid_argument for another value than an object, a world
// without a builder, and as the world's config reader and builder do.
Scenario rebuild_scenario(const nlohmann::json& stored);

}  // namespace olfsearch::eval
