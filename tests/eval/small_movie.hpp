// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The movie the eval tests search: 300 frames of a filament plume (seed 2) recorded to
// `path`, and a movie scenario on it from (0, 20), the rest of its settings left to the test.
#include <filesystem>

#include "eval/filament_scenario.hpp"
#include "eval/movie_scenario.hpp"
#include "plume/filament_movie.hpp"
#include "plume/movie_file.hpp"
#include "plume/random.hpp"

namespace olfsearch::eval {

inline MovieScenarioConfig small_movie(const FilamentScenarioConfig& filament, const std::filesystem::path& path) {
  plume::Rng rng(2);
  plume::write_movie(plume::record_filament_movie(filament.plume, filament.arena(), 300, rng), path.string());
  MovieScenarioConfig c;
  c.movie = path.string();
  c.start = {0, 20, 0};
  return c;
}

}  // namespace olfsearch::eval
