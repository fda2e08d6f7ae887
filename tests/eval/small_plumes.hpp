// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The stateful plumes the eval tests search: a filament scenario in a small arena with a
// near start, so that an episode is short, and a movie of 300 frames of a filament plume
// (seed 2) recorded to `path`, with a movie scenario on it from (0, 20), the rest of its
// settings left to the test.
#include <filesystem>

#include "eval/filament_scenario.hpp"
#include "eval/movie_scenario.hpp"
#include "plume/filament_movie.hpp"
#include "plume/movie_file.hpp"
#include "plume/random.hpp"

namespace olfsearch::eval {

inline FilamentScenarioConfig small_filament() {
  FilamentScenarioConfig c;
  c.arena_half_width = 1.0;
  c.arena_upwind = 0.3;
  c.arena_downwind = 2.0;
  c.start_downwind = 1.0;
  c.max_steps = 150;
  return c;
}

inline MovieScenarioConfig small_movie(const FilamentScenarioConfig& filament, const std::filesystem::path& path) {
  plume::Rng rng(2);
  plume::write_movie(plume::record_filament_movie(filament.plume, filament.arena(), 300, rng), path.string());
  MovieScenarioConfig c;
  c.movie = path.string();
  c.start = {0, 20, 0};
  return c;
}

}  // namespace olfsearch::eval
