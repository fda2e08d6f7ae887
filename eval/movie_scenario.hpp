// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A recorded plume movie (plume/movie_world.hpp) as an evaluator scenario: the world
// replaying the file and the arena belief (eval/arena_belief.hpp) over the movie's grid.
// The searcher starts at `start`, in cells from the source's pixel.

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "eval/arena_belief.hpp"
#include "eval/filament_scenario.hpp"
#include "eval/scenario.hpp"
#include "plume/movie_world.hpp"

namespace olfsearch::eval {

struct MovieScenarioConfig {
  std::string movie;  // the HDF5 file
  double threshold = 1.0;
  int hit_levels = 2;
  plume::Site start{0, 40, 0};
  BeliefChoice belief;
  long max_steps = kDefaultFilamentMaxSteps;

  // Throws std::invalid_argument for an empty file name, a threshold <= 0, hit levels
  // outside 2 .. 1000 or max_steps < 1 (the file itself is checked when read).
  void validate() const;
};

// {"world": "movie", "movie", "threshold", "hit_levels", "start", the likelihood's keys,
// "max_steps"}.
nlohmann::json to_json(const MovieScenarioConfig& config);
MovieScenarioConfig movie_scenario_config(const nlohmann::json& config);

// The windy formula's defaults on a movie (eval/windy_formula.hpp), for the values
// `formula` leaves unset: D and V the transport measured from its frames
// (plume/movie_transport.hpp) in m^2/s and m/s, tau the time the mean wind takes to cross
// the grid along the wind (the odor the movie shows lived at least that long), a half a
// pixel, and R calibrated at the start: the R at which the formula (with the other values
// as resolved, before the model factors) detects at the start with the movie's
// probability there, (n + 1/2) / (N + 1) for n of its N frames detecting. Throws
// std::invalid_argument when the movie has no wind, or no transport and `formula` does
// not set D and V.
WindyDefaults movie_windy_defaults(const plume::MovieWorld& world, const WindyFormula& formula);
// One pixel, one frame, the dominant axis of the mean wind; throws std::invalid_argument
// for a movie without wind.
WindyFrame movie_windy_frame(const plume::MovieWorld& world);

// Reads the movie; throws std::invalid_argument for a missing or malformed file and as
// plume::MovieWorld and the belief do.
std::shared_ptr<const plume::MovieWorld> make_movie_world(const MovieScenarioConfig& config);
Scenario make_movie_scenario(const MovieScenarioConfig& config);

}  // namespace olfsearch::eval
