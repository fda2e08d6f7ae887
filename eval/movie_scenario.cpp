// SPDX-License-Identifier: BSD-3-Clause
#include "eval/movie_scenario.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "plume/movie_file.hpp"
#include "plume/world.hpp"

namespace olfsearch::eval {

namespace {

template <class T>
T required(const nlohmann::json& config, const char* key) {
  if (!config.contains(key)) {
    throw std::invalid_argument(std::string("movie scenario config lacks the key '") + key + "'");
  }
  try {
    return config.at(key).get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("movie scenario config: key '") + key + "': " + e.what());
  }
}

}  // namespace

void MovieScenarioConfig::validate() const {
  if (movie.empty()) throw std::invalid_argument("the movie world needs a movie file");
  if (!(threshold > 0.0)) throw std::invalid_argument("the movie's threshold must be positive");
  if (hit_levels < 2 || hit_levels > 1000) throw std::invalid_argument("the movie's hit levels are 2 to 1000");
  if (max_steps < 1) throw std::invalid_argument("the step limit must be at least 1");
}

nlohmann::json to_json(const MovieScenarioConfig& c) {
  c.validate();
  nlohmann::json out = {{"world", "movie"},         {"movie", c.movie},
                        {"threshold", c.threshold}, {"hit_levels", c.hit_levels},
                        {"start", {c.start.x, c.start.y}}, {"max_steps", c.max_steps}};
  c.belief.write(out);
  return out;
}

MovieScenarioConfig movie_scenario_config(const nlohmann::json& config) {
  if (!config.is_object() || config.value("world", std::string()) != "movie") {
    throw std::invalid_argument("not a movie scenario config: " + config.dump());
  }
  MovieScenarioConfig c;
  c.movie = required<std::string>(config, "movie");
  c.threshold = required<double>(config, "threshold");
  c.hit_levels = required<int>(config, "hit_levels");
  const auto start = required<std::vector<int>>(config, "start");
  if (start.size() != 2) throw std::invalid_argument("movie scenario config: start holds 2 numbers");
  c.start = {start[0], start[1], 0};
  c.belief = BeliefChoice::read(config);
  c.max_steps = required<long>(config, "max_steps");
  c.validate();
  return c;
}

std::shared_ptr<const plume::MovieWorld> make_movie_world(const MovieScenarioConfig& config) {
  config.validate();
  auto movie = std::make_shared<const plume::Movie>(plume::read_movie(config.movie));
  return std::make_shared<const plume::MovieWorld>(std::move(movie), config.threshold, config.hit_levels,
                                                   config.start);
}

WindyFrame movie_windy_frame(const plume::MovieWorld& world) {
  if (!world.wind()) {
    throw std::invalid_argument("the windy formula needs a mean wind, and the movie declares none (mean_wind 0)");
  }
  const plume::Movie& m = world.movie();
  return {m.grid_spacing, m.frame_interval, *world.wind()};
}

WindyDefaults movie_windy_defaults(const plume::MovieWorld& world, const WindyFormula& formula) {
  const WindyFrame frame = movie_windy_frame(world);
  const plume::Movie& m = world.movie();
  const double dx = m.grid_spacing;
  const double dt = m.frame_interval;
  WindyFormula f = formula;
  const auto transport = world.transport();
  if ((!f.diffusivity || !f.wind_speed) && !transport) {
    throw std::invalid_argument("the movie's frames give no transport (no row downwind of the source holds odor in two "
                                "cells): give the windy formula's --windy-d and --windy-v");
  }
  if (!f.diffusivity) f.diffusivity = transport->diffusivity * dx * dx / dt;
  if (!f.wind_speed) f.wind_speed = transport->wind_speed * dx / dt;
  const int along = frame.downwind.x != 0 ? m.columns : m.rows;
  if (!f.lifetime) f.lifetime = along * dx / *f.wind_speed;
  if (!f.agent_size) f.agent_size = dx / 2.0;
  const double unit_r_hits = [&] {
    WindyFormula unit = f;
    unit.emission = 1.0;
    unit.factors = {};
    const plume::WindyParams p = unit.params(frame, world.hit_levels());
    const plume::Offset d = world.start() - plume::Site{};  // searcher - source
    const plume::Offset w = frame.downwind;
    return plume::windy_mean_hits(p, {d.x * w.y + d.y * w.x, d.x * w.x + d.y * w.y, 0});
  }();
  int detecting = 0;
  for (int frame_index = 0; frame_index < m.frames; ++frame_index) {
    detecting += world.hits(frame_index, world.start() - plume::Site{}) > 0 ? 1 : 0;
  }
  const double p = (detecting + 0.5) / (m.frames + 1.0);
  if (!f.emission) f.emission = -std::log1p(-p) / unit_r_hits;
  return {{*f.diffusivity, *f.wind_speed, *f.emission, *f.lifetime, *f.agent_size},
          "D and V the movie's transport measured from its frames, tau its grid's crossing time, a half a pixel, R "
          "calibrated to its detection rate at the start (" +
              std::to_string(detecting) + " of " + std::to_string(m.frames) + " frames)"};
}

Scenario make_movie_scenario(const MovieScenarioConfig& given) {
  Scenario scenario;
  auto world = make_movie_world(given);
  MovieScenarioConfig config = given;
  std::optional<WindyFrame> frame;
  if (config.belief.windy) {
    frame = movie_windy_frame(*world);
    config.belief.windy->resolve(movie_windy_defaults(*world, *config.belief.windy));
  }
  const plume::Movie& m = world->movie();
  const inference::SiteBox arena{{-m.source[0], -m.source[1], 0},
                                 {m.columns - 1 - m.source[0], m.rows - 1 - m.source[1], 0}};
  scenario.belief = make_arena_belief(config.belief, arena, config.hit_levels, frame);
  scenario.max_steps = config.max_steps;
  scenario.config = to_json(config);
  scenario.config.erase("max_steps");
  scenario.world = std::move(world);
  return scenario;
}

}  // namespace olfsearch::eval
