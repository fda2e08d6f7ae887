// SPDX-License-Identifier: BSD-3-Clause
#include "eval/filament_scenario.hpp"
#include "plume/world.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace olfsearch::eval {

namespace {

int cells(double metres, double cell_size) { return static_cast<int>(std::lround(metres / cell_size)); }

template <class T>
T required(const nlohmann::json& config, const char* key) {
  if (!config.contains(key)) {
    throw std::invalid_argument(std::string("filament scenario config lacks the key '") + key + "'");
  }
  try {
    return config.at(key).get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("filament scenario config: key '") + key + "': " + e.what());
  }
}

}  // namespace

void FilamentScenarioConfig::validate() const {
  plume.validate();
  for (double v : {arena_half_width, arena_upwind, arena_downwind}) {
    if (!(v >= 0.0) || !std::isfinite(v)) throw std::invalid_argument("the arena's extents must be >= 0 m");
  }
  if (!std::isfinite(start_downwind) || !std::isfinite(start_crosswind)) {
    throw std::invalid_argument("the start must be finite");
  }
  const plume::Arena a = arena();
  const long area = static_cast<long>(a.hi.x - a.lo.x + 1) * static_cast<long>(a.hi.y - a.lo.y + 1);
  if (area > 4'000'000) throw std::invalid_argument("the arena holds more than 4 million cells; use larger cells");
  const plume::Site s = start();
  if (!a.contains(s) || s == plume::Site{}) {
    throw std::invalid_argument("the start (" + std::to_string(start_crosswind) + ", " +
                                std::to_string(start_downwind) + ") m must lie inside the arena, off the source");
  }
  if (max_steps < 1) throw std::invalid_argument("the step limit must be at least 1");
}

plume::Arena FilamentScenarioConfig::arena() const {
  const double h = plume.cell_size;
  return {{-cells(arena_half_width, h), -cells(arena_upwind, h), 0},
          {cells(arena_half_width, h), cells(arena_downwind, h), 0}};
}

plume::Site FilamentScenarioConfig::start() const {
  return {cells(start_crosswind, plume.cell_size), cells(start_downwind, plume.cell_size), 0};
}

nlohmann::json to_json(const FilamentScenarioConfig& c) {
  c.validate();
  const plume::FilamentParams& p = c.plume;
  const plume::Site s = c.start();
  nlohmann::json out = {{"world", "filament"},
                        {"wind_speed", p.wind_speed},
                        {"meander_amplitude", p.meander_amplitude},
                        {"meander_time", p.meander_time},
                        {"release_rate", p.release_rate},
                        {"puff_radius", p.puff_radius},
                        {"spread_rate", p.spread_rate},
                        {"puff_amount", p.puff_amount},
                        {"puff_lifetime", p.puff_lifetime},
                        {"threshold", p.threshold},
                        {"hit_levels", p.hit_levels},
                        {"cell_size", p.cell_size},
                        {"ground_speed", p.ground_speed},
                        {"start", {s.x, s.y}},
                        {"start_m", {c.start_crosswind, c.start_downwind}},
                        {"arena_m", {c.arena_half_width, c.arena_upwind, c.arena_downwind}},
                        {"max_steps", c.max_steps}};
  c.belief.write(out);
  return out;
}

FilamentScenarioConfig filament_scenario_config(const nlohmann::json& config) {
  if (!config.is_object() || config.value("world", std::string()) != "filament") {
    throw std::invalid_argument("not a filament scenario config: " + config.dump());
  }
  FilamentScenarioConfig c;
  plume::FilamentParams& p = c.plume;
  p.wind_speed = required<double>(config, "wind_speed");
  p.meander_amplitude = required<double>(config, "meander_amplitude");
  p.meander_time = required<double>(config, "meander_time");
  p.release_rate = required<double>(config, "release_rate");
  p.puff_radius = required<double>(config, "puff_radius");
  p.spread_rate = required<double>(config, "spread_rate");
  p.puff_amount = required<double>(config, "puff_amount");
  p.puff_lifetime = required<double>(config, "puff_lifetime");
  p.threshold = required<double>(config, "threshold");
  p.hit_levels = required<int>(config, "hit_levels");
  p.cell_size = required<double>(config, "cell_size");
  p.ground_speed = required<double>(config, "ground_speed");
  const auto start = required<std::vector<double>>(config, "start_m");
  const auto arena = required<std::vector<double>>(config, "arena_m");
  if (start.size() != 2 || arena.size() != 3) {
    throw std::invalid_argument("filament scenario config: start_m holds 2 numbers, arena_m 3");
  }
  c.start_crosswind = start[0];
  c.start_downwind = start[1];
  c.arena_half_width = arena[0];
  c.arena_upwind = arena[1];
  c.arena_downwind = arena[2];
  c.belief = BeliefChoice::read(config);
  c.max_steps = required<long>(config, "max_steps");
  c.validate();
  return c;
}

std::shared_ptr<const plume::FilamentWorld> make_filament_world(const FilamentScenarioConfig& config) {
  config.validate();
  return std::make_shared<const plume::FilamentWorld>(config.plume, config.arena(), config.start());
}

WindyDefaults filament_windy_defaults(const plume::FilamentParams& p) {
  return {{.diffusivity = p.crosswind_diffusivity(),
           .wind_speed = p.wind_speed,
           .emission = p.release_rate,
           .lifetime = p.puff_lifetime,
           .agent_size = p.cell_size / 2.0},
          "D and V the filament world's declared transport, R its release rate, tau its puffs' lifetime, a half "
          "a cell"};
}

WindyFrame filament_windy_frame(const plume::FilamentParams& p) { return {p.cell_size, p.time_step(), {0, 1, 0}}; }

Scenario make_filament_scenario(const FilamentScenarioConfig& given) {
  Scenario scenario;
  auto world = make_filament_world(given);
  FilamentScenarioConfig config = given;
  if (config.belief.windy) config.belief.windy->resolve(filament_windy_defaults(config.plume));
  const plume::Arena a = world->arena();
  scenario.belief =
      make_arena_belief(config.belief, {a.lo, a.hi}, config.plume.hit_levels, filament_windy_frame(config.plume));
  scenario.max_steps = config.max_steps;
  scenario.config = to_json(config);
  scenario.config.erase("max_steps");  // Scenario::to_json() adds the scenario's own
  scenario.world = std::move(world);
  return scenario;
}

}  // namespace olfsearch::eval
