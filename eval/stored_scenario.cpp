// SPDX-License-Identifier: BSD-3-Clause
#include "eval/stored_scenario.hpp"

#include <stdexcept>
#include <string>

#include "eval/filament_scenario.hpp"
#include "eval/isotropic_scenario.hpp"
#include "eval/movie_scenario.hpp"
#include "eval/windy_scenario.hpp"

namespace olfsearch::eval {

Scenario rebuild_scenario(const nlohmann::json& stored) {
  if (!stored.is_object() || !stored.contains("world") || !stored["world"].is_string()) {
    throw std::invalid_argument("a stored scenario is an object with a \"world\" name, got " + stored.dump());
  }
  const std::string world = stored["world"].get<std::string>();
  if (world == "lattice") return make_lattice_scenario(lattice_scenario_config(stored));
  if (world == "isotropic") return make_isotropic_scenario(isotropic_scenario_config(stored));
  if (world == "windy") return make_windy_scenario(windy_scenario_config(stored));
  if (world == "filament") return make_filament_scenario(filament_scenario_config(stored));
  if (world == "movie") return make_movie_scenario(movie_scenario_config(stored));
  throw std::invalid_argument("no scenario builder for the world '" + world +
                              "' (known: lattice, isotropic, windy, filament, movie)");
}

}  // namespace olfsearch::eval
