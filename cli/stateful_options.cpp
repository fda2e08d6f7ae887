// SPDX-License-Identifier: BSD-3-Clause
#include "cli/stateful_options.hpp"

#include <limits>
#include <optional>
#include <sstream>

#include "cli/command.hpp"
#include "cli/options.hpp"

namespace olfsearch::cli {

namespace {

double positive(const std::string& text, const std::string& option) {
  const double v = parse_real(text, option);
  if (!(v > 0.0)) throw UsageError(option + " must be positive, got " + text);
  return v;
}

std::vector<double> reals(const std::string& text, const std::string& option, std::size_t count) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(parse_real(item, option));
  if (out.size() != count) {
    throw UsageError(option + " expects " + std::to_string(count) + " comma-separated numbers, got '" + text + "'");
  }
  return out;
}

double factor(const std::string& text, const char* option) {
  if (text.empty()) return 1.0;
  const double f = parse_real(text, option);
  if (!(f >= eval::ModelFactors::kLowest && f <= eval::ModelFactors::kHighest)) {
    throw UsageError(std::string(option) + " must lie in [0.001, 1000], got " + text);
  }
  return f;
}

eval::WindyFormula windy_formula_from(const StatefulPlumeOptions& o) {
  eval::WindyFormula f;
  const auto set = [](const std::string& text, const char* option, std::optional<double>& value) {
    if (!text.empty()) value = positive(text, option);
  };
  set(o.windy_d, "--windy-d", f.diffusivity);
  set(o.windy_v, "--windy-v", f.wind_speed);
  set(o.windy_r, "--windy-r", f.emission);
  set(o.windy_lifetime, "--windy-lifetime", f.lifetime);
  set(o.windy_size, "--windy-size", f.agent_size);
  f.factors.diffusivity = factor(o.model_d_factor, "--model-d-factor");
  f.factors.wind_speed = factor(o.model_v_factor, "--model-v-factor");
  f.factors.emission = factor(o.model_r_factor, "--model-r-factor");
  return f;
}

void belief_from(const StatefulPlumeOptions& o, eval::BeliefChoice& b) {
  const bool windy = o.formula == "windy";
  if (!o.formula.empty() && !windy && o.formula != "isotropic") {
    throw UsageError("--formula expects isotropic or windy, got '" + o.formula + "'");
  }
  const bool iso_set = !o.iso_lambda.empty() || !o.iso_intensity.empty();
  const bool windy_set = !o.windy_d.empty() || !o.windy_v.empty() || !o.windy_r.empty() ||
                         !o.windy_lifetime.empty() || !o.windy_size.empty();
  const bool factors_set = !o.model_d_factor.empty() || !o.model_v_factor.empty() || !o.model_r_factor.empty();
  if (!o.table.empty()) {
    if (iso_set || windy_set || factors_set || !o.formula.empty()) {
      throw UsageError("--formula, --iso-*, --windy-* and --model-*-factor set a formula; with --table the posterior "
                       "uses the measured table instead");
    }
    b.table = o.table;
    return;
  }
  if (windy && iso_set) {
    throw UsageError("--iso-lambda and --iso-intensity set the isotropic formula, not --formula windy");
  }
  if (!windy && (windy_set || factors_set)) {
    throw UsageError("--windy-* and --model-*-factor set the windy formula: add --formula windy");
  }
  if (windy) {
    b.windy = windy_formula_from(o);
    return;
  }
  if (!o.iso_lambda.empty()) b.isotropic_lambda = positive(o.iso_lambda, "--iso-lambda");
  if (!o.iso_intensity.empty()) b.isotropic_intensity = positive(o.iso_intensity, "--iso-intensity");
}

}  // namespace

eval::FilamentScenarioConfig StatefulPlumeOptions::filament_config() const {
  eval::FilamentScenarioConfig c;
  plume::FilamentParams& p = c.plume;
  if (!threshold.empty()) p.threshold = positive(threshold, "--threshold");
  if (!meander.empty()) p.meander_amplitude = parse_real(meander, "--meander");
  if (!meander_time.empty()) p.meander_time = positive(meander_time, "--meander-time");
  if (!release_rate.empty()) p.release_rate = positive(release_rate, "--release-rate");
  if (!spread_rate.empty()) p.spread_rate = parse_real(spread_rate, "--spread-rate");
  if (!wind_speed.empty()) p.wind_speed = positive(wind_speed, "--wind-speed");
  if (!cell.empty()) p.cell_size = positive(cell, "--cell");
  if (!speed.empty()) p.ground_speed = positive(speed, "--speed");
  if (!lifetime.empty()) p.puff_lifetime = positive(lifetime, "--lifetime");
  if (!downwind.empty()) c.start_downwind = parse_real(downwind, "--downwind");
  if (!crosswind.empty()) c.start_crosswind = parse_real(crosswind, "--crosswind");
  if (!arena.empty()) {
    const std::vector<double> a = reals(arena, "--arena", 3);
    c.arena_half_width = a[0];
    c.arena_upwind = a[1];
    c.arena_downwind = a[2];
  }
  belief_from(*this, c.belief);
  c.max_steps = static_cast<long>(parse_integer(max_steps, "--max-steps", 1, std::numeric_limits<long>::max()));
  c.validate();
  return c;
}

eval::MovieScenarioConfig StatefulPlumeOptions::movie_config() const {
  if (movie.empty()) throw UsageError("--model movie needs --movie FILE");
  eval::MovieScenarioConfig c;
  c.movie = movie;
  if (!threshold.empty()) c.threshold = positive(threshold, "--threshold");
  if (!movie_start.empty()) c.start = parse_site(movie_start, "--movie-start");
  belief_from(*this, c.belief);
  c.max_steps = static_cast<long>(parse_integer(max_steps, "--max-steps", 1, std::numeric_limits<long>::max()));
  c.validate();
  return c;
}

void StatefulPlumeOptions::refuse_all(const std::string& model) const {
  for (const CLI::Option* f : flags) {
    if (f != nullptr && f->count() > 0) {
      throw UsageError(f->get_name() + " does not apply to --model " + model +
                       " (it belongs to --model filament or movie)");
    }
  }
}

eval::Scenario StatefulPlumeOptions::scenario(const std::string& model) const {
  const auto refuse = [&](const std::vector<const CLI::Option*>& other, const std::string& owner) {
    for (const CLI::Option* f : other) {
      if (f != nullptr && f->count() > 0) {
        throw UsageError(f->get_name() + " does not apply to --model " + model + " (it belongs to --model " +
                         owner + ")");
      }
    }
  };
  if (model == "filament") {
    refuse(movie_flags, "movie");
    return eval::make_filament_scenario(filament_config());
  }
  if (model == "movie") {
    refuse(filament_flags, "filament");
    return eval::make_movie_scenario(movie_config());
  }
  throw UsageError("--model expects filament or movie here, got '" + model + "'");
}

void add_stateful_plume_options(CLI::App& command, StatefulPlumeOptions& o, bool with_max_steps) {
  const CLI::Option* threshold =
      command.add_option("--threshold", o.threshold, "Filament/movie: concentration of a detection (default 1)");
  const CLI::Option* table = command.add_option(
      "--table", o.table, "Filament/movie: the posterior's likelihood, a table measured by `olfsearch likelihood`");
  const CLI::Option* lambda = command.add_option(
      "--iso-lambda", o.iso_lambda,
      "Filament/movie without --table: L in cells of the isotropic formula, a wrong model (default 20)");
  const CLI::Option* intensity = command.add_option(
      "--iso-intensity", o.iso_intensity, "Filament/movie without --table: I of the isotropic formula (default 1)");
  o.posterior_flags = {
      table,
      lambda,
      intensity,
      command.add_option("--formula", o.formula,
                         "Filament/movie without --table: the posterior's formula, isotropic (default) or windy")
          ->check(CLI::IsMember({"isotropic", "windy"})),
      command.add_option("--windy-d", o.windy_d,
                         "Filament/movie, --formula windy: diffusivity D, m^2/s (default: the world's transport)"),
      command.add_option("--windy-v", o.windy_v,
                         "Filament/movie, --formula windy: wind speed V, m/s (default: the world's mean wind)"),
      command.add_option("--windy-r", o.windy_r,
                         "Filament/movie, --formula windy: emission rate R, per s (default: the filament's release "
                         "rate; a movie's calibrated at the start)"),
      command.add_option("--windy-lifetime", o.windy_lifetime,
                         "Filament/movie, --formula windy: particle lifetime tau, s (default: the puffs' lifetime; "
                         "a movie's grid crossing time)"),
      command.add_option("--windy-size", o.windy_size,
                         "Filament/movie, --formula windy: searcher size a, m (default: half a cell)"),
  };
  o.filament_flags = {
      command.add_option("--downwind", o.downwind, "Filament: start, m downwind of the source (default 2)"),
      command.add_option("--crosswind", o.crosswind, "Filament: start, m across the wind (default 0)"),
      command.add_option("--meander", o.meander, "Filament: wind direction's standard deviation, rad (default 0.3)"),
      command.add_option("--meander-time", o.meander_time, "Filament: its correlation time, s (default 2)"),
      command.add_option("--release-rate", o.release_rate, "Filament: puffs per second (default 10)"),
      command.add_option("--spread-rate", o.spread_rate, "Filament: growth of a puff's squared radius, m^2/s (default 0.01)"),
      command.add_option("--wind-speed", o.wind_speed, "Filament: mean wind, m/s (default 1)"),
      command.add_option("--cell", o.cell, "Filament: grid cell, m (default 0.05)"),
      command.add_option("--speed", o.speed, "Filament: searcher ground speed, m/s (default 0.5)"),
      command.add_option("--lifetime", o.lifetime, "Filament: puff lifetime, s (default 20)"),
      command.add_option("--arena", o.arena,
                         "Filament: arena HALF_WIDTH,UPWIND,DOWNWIND in m around the source (default 3,1,5)"),
  };
  o.movie_flags = {
      command.add_option("--movie-start", o.movie_start, "Movie: start X,Y in cells from the source (default 0,40)"),
  };
  // --movie is the movie world's input, and the filament's output in `olfsearch plume`.
  const CLI::Option* movie = command.add_option("--movie", o.movie, "Movie: the HDF5 file (plume/movie_file.hpp)");
  o.flags = {threshold, movie};
  o.flags.insert(o.flags.end(), o.posterior_flags.begin(), o.posterior_flags.end());
  o.flags.insert(o.flags.end(), o.filament_flags.begin(), o.filament_flags.end());
  o.flags.insert(o.flags.end(), o.movie_flags.begin(), o.movie_flags.end());
  if (with_max_steps) {
    command.add_option("--max-steps", o.max_steps, "Step limit per episode")->capture_default_str();
  }
}

}  // namespace olfsearch::cli
