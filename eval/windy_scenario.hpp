#pragma once
// The windy Poisson-hit benchmark (plume/windy_world.hpp; Loisy & Heinonen 2023) as an
// evaluator scenario: the world, and a belief that starts from the benchmark's prior
// (inference::windy_prior: uniform over the grid but the searcher's cell, times the
// likelihood of the first hit). That prior is the law the world draws the source from,
// so the posterior is the exact Bayesian posterior of the episode's source, as in the
// isotropic benchmark, and the variance-reduced estimator applies.

#include <nlohmann/json.hpp>

#include "eval/scenario.hpp"
#include "plume/windy_model.hpp"

namespace olfsearch::eval {

struct WindyScenarioConfig {
  plume::WindyParams model;  // defaults: the published windy-medium-detections setting
  long max_steps = kDefaultMaxSteps;

  // Throws std::invalid_argument naming what is wrong.
  void validate() const;
};

// {"world": "windy", "v_bar", "tau_bar", "r_bar", "dx_over_a", "kernel", "width", "length",
// "start", "hit_levels", "step_duration", "max_steps"}, with the resolution applied (the
// grid actually simulated; step_duration is its step in units of the given grid's), so
// that a stored config rebuilds the same world.
nlohmann::json to_json(const WindyScenarioConfig& config);
// The inverse of to_json; throws std::invalid_argument for a config of another world or
// missing or mistyped keys.
WindyScenarioConfig windy_scenario_config(const nlohmann::json& config);

// The windy world and its belief; the likelihood tables are built on first use, once, and
// shared by the threads of a run.
Scenario make_windy_scenario(const WindyScenarioConfig& config);

}  // namespace olfsearch::eval
