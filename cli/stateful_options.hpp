// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The options of the worlds whose plume has a state: `--model filament` (the puff plume
// of plume/filament_params.hpp) and `--model movie --movie FILE` (a recorded movie), and
// the likelihood their posterior uses: `--table FILE` (a table measured with `olfsearch
// likelihood`) or, without it, a formula wrong on purpose: `--formula isotropic` (the
// default) with --iso-lambda and --iso-intensity, or `--formula windy` with --windy-d,
// --windy-v, --windy-r, --windy-lifetime and --windy-size (eval/windy_formula.hpp; unset
// ones take the world's values) and the model factors --model-d-factor, --model-v-factor
// and --model-r-factor (registered with the windy model's options, handed over by
// ScenarioOptions). Numbers are parsed strictly, as in cli/options.hpp.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "eval/filament_scenario.hpp"
#include "eval/movie_scenario.hpp"
#include "eval/scenario.hpp"

namespace olfsearch::cli {

struct StatefulPlumeOptions {
  // Both worlds'.
  std::string threshold;  // empty: 1
  std::string table;
  std::string iso_lambda;
  std::string iso_intensity;
  std::string formula;  // isotropic | windy; empty: isotropic (without --table)
  std::string windy_d;
  std::string windy_v;
  std::string windy_r;
  std::string windy_lifetime;
  std::string windy_size;
  // From ScenarioOptions (--model-*-factor); empty: 1.
  std::string model_d_factor;
  std::string model_v_factor;
  std::string model_r_factor;
  // The filament plume's; empty: eval/filament_scenario.hpp's and plume/filament_params.hpp's defaults.
  std::string downwind;
  std::string crosswind;
  std::string meander;
  std::string meander_time;
  std::string release_rate;
  std::string spread_rate;
  std::string wind_speed;
  std::string cell;
  std::string speed;
  std::string lifetime;
  std::string arena;  // "HALF_WIDTH,UPWIND,DOWNWIND" in m
  // The movie's.
  std::string movie;
  std::string movie_start;  // "X,Y" cells from the source
  std::string max_steps = std::to_string(eval::kDefaultFilamentMaxSteps);

  std::vector<const CLI::Option*> flags;           // every option above
  std::vector<const CLI::Option*> filament_flags;  // those of the filament plume only
  std::vector<const CLI::Option*> movie_flags;     // those of the movie only
  std::vector<const CLI::Option*> posterior_flags;  // those that set the likelihood

  // Validated values; throw UsageError or std::invalid_argument with the reason.
  eval::FilamentScenarioConfig filament_config() const;
  eval::MovieScenarioConfig movie_config() const;
  // The scenario of `model` (filament or movie); refuses the other model's options.
  eval::Scenario scenario(const std::string& model) const;
  // Throws UsageError naming the first of these options given on the command line.
  void refuse_all(const std::string& model) const;
};

// Registers the options above on `command`. With `with_max_steps` false the caller has
// its own --max-steps (the episode commands: cli/options.cpp passes it through).
void add_stateful_plume_options(CLI::App& command, StatefulPlumeOptions& options, bool with_max_steps);

}  // namespace olfsearch::cli
