// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The filament plume (plume/filament_world.hpp) as an evaluator scenario: the world and
// the arena belief (eval/arena_belief.hpp). Lengths are in metres here and turned into
// cells of plume.cell_size; the searcher starts `start_downwind` metres downwind of the
// source (and `start_crosswind` across), in an arena from `arena_upwind` metres upwind of
// the source to `arena_downwind` downwind and `arena_half_width` to either side.

#include <nlohmann/json.hpp>

#include "eval/arena_belief.hpp"
#include "eval/scenario.hpp"
#include "plume/filament_params.hpp"
#include "plume/filament_world.hpp"

namespace olfsearch::eval {

// Far above the few hundred steps of a search from the default starts, so that
// censoring marks a searcher lost in the arena.
inline constexpr long kDefaultFilamentMaxSteps = 10000;

struct FilamentScenarioConfig {
  plume::FilamentParams plume;
  double start_downwind = 2.0;  // m
  double start_crosswind = 0.0;
  double arena_half_width = 3.0;
  double arena_upwind = 1.0;
  double arena_downwind = 5.0;
  BeliefChoice belief;
  long max_steps = kDefaultFilamentMaxSteps;

  // Throws std::invalid_argument naming what is wrong.
  void validate() const;
  plume::Arena arena() const;
  plume::Site start() const;
};

// {"world": "filament", the plume's parameters, "start" [x, y] in cells, "start_m",
// "arena_m", the likelihood's keys, "max_steps"}.
nlohmann::json to_json(const FilamentScenarioConfig& config);
// The inverse of to_json; throws std::invalid_argument for another world or bad keys.
FilamentScenarioConfig filament_scenario_config(const nlohmann::json& config);

// Throws std::invalid_argument as validate(), plume::FilamentWorld and the belief do.
Scenario make_filament_scenario(const FilamentScenarioConfig& config);

// The windy formula's defaults on this plume (eval/windy_formula.hpp): D and V the
// transport the world declares (plume::FilamentParams::crosswind_diffusivity() and the
// mean wind), R the puffs' release rate, tau their lifetime, a half a cell (the windy
// benchmark's dx / a = 2; the searcher is a point here).
WindyDefaults filament_windy_defaults(const plume::FilamentParams& plume);
// The grid and clock of the plume: the cell, the step cell / ground speed, the wind +y.
WindyFrame filament_windy_frame(const plume::FilamentParams& plume);

// The world alone (no belief: what a likelihood is measured from).
std::shared_ptr<const plume::FilamentWorld> make_filament_world(const FilamentScenarioConfig& config);

}  // namespace olfsearch::eval
