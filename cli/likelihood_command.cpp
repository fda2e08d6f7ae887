// SPDX-License-Identifier: BSD-3-Clause
// `olfsearch likelihood`: measures a translation-invariant likelihood table from a world
// by sampling (inference/measured_likelihood.hpp) and writes it for `--table FILE`.
#include <iostream>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "eval/filament_scenario.hpp"
#include "eval/movie_scenario.hpp"
#include "inference/measured_likelihood.hpp"
#include "plume/isotropic_world.hpp"
#include "plume/world.hpp"

namespace olfsearch::cli {

namespace {

struct LikelihoodOptions {
  ScenarioOptions scenario;
  std::string out;
  std::string episodes = "100";
  std::string looks = "20";
  std::string gap = "10";
  std::string seed = std::to_string(kDefaultSeed);
  std::string threads = "1";
};

// Offsets e = source - searcher for every searcher site of a grid [lo, hi] around a source at 0.
inference::OffsetBox reachable(plume::Site lo, plume::Site hi) { return {plume::Site{} - hi, plume::Site{} - lo}; }

void run_likelihood(const LikelihoodOptions& o) {
  if (o.out.empty()) throw UsageError("likelihood needs --out FILE");
  for (const CLI::Option* f : o.scenario.stateful.posterior_flags) {
    if (f != nullptr && f->count() > 0) {
      throw UsageError(f->get_name() + " sets a posterior's likelihood; the likelihood command measures one");
    }
  }
  inference::MeasureOptions m;
  m.episodes = parse_unsigned(o.episodes, "--episodes", 1);
  m.looks = static_cast<int>(parse_integer(o.looks, "--looks", 1, 1'000'000));
  m.gap = static_cast<int>(parse_integer(o.gap, "--gap", 0, 1'000'000));
  m.seed = parse_unsigned(o.seed, "--seed", 0);
  m.threads = static_cast<unsigned>(parse_integer(o.threads, "--threads", 1, 1024));

  const std::string& model = o.scenario.model;
  std::shared_ptr<const plume::World> world;
  nlohmann::json described;
  if (model == "filament") {
    const eval::FilamentScenarioConfig c = o.scenario.stateful.filament_config();
    auto w = eval::make_filament_world(c);
    m.box = reachable(w->arena().lo, w->arena().hi);
    m.hit_levels = c.plume.hit_levels;
    described = eval::to_json(c);
    world = std::move(w);
  } else if (model == "movie") {
    const eval::MovieScenarioConfig c = o.scenario.stateful.movie_config();
    auto w = eval::make_movie_world(c);
    const plume::Movie& mv = w->movie();
    m.box = reachable({-mv.source[0], -mv.source[1], 0}, {mv.columns - 1 - mv.source[0], mv.rows - 1 - mv.source[1], 0});
    m.hit_levels = c.hit_levels;
    described = eval::to_json(c);
    world = std::move(w);
  } else if (model == "isotropic") {
    const eval::IsotropicScenarioConfig c = o.scenario.isotropic_config();
    auto w = std::make_shared<const plume::IsotropicWorld>(c.model);
    const int r = w->grid_size() - 1;
    const int dims = w->dimensions();
    const plume::Offset hi{r, dims >= 2 ? r : 0, dims >= 3 ? r : 0};
    m.box = {-hi, hi};
    m.hit_levels = w->hit_levels();
    described = eval::to_json(c);
    world = std::move(w);
  } else {
    throw UsageError("likelihood measures --model filament, movie or isotropic, got '" + model + "'");
  }
  described.erase("max_steps");
  for (const char* key : {"likelihood", "table", "isotropic_lambda", "isotropic_intensity", "windy"}) described.erase(key);

  inference::LikelihoodTable table = inference::measure_likelihood(*world, m);
  table.scenario = described.dump();
  inference::write_likelihood_table(table, o.out);
  std::uint64_t looks = 0;
  for (std::uint64_t n : table.samples) looks += n;
  std::cout << "measured " << world->name() << " likelihood over " << table.box.volume() << " offsets, "
            << m.hit_levels << " hit levels, " << looks << " looks from " << m.episodes << " episodes of seed "
            << m.seed << "; written to " << o.out << '\n';
}

}  // namespace

void add_likelihood_command(CLI::App& app) {
  auto options = std::make_shared<LikelihoodOptions>();
  CLI::App* command = app.add_subcommand(
      "likelihood", "Measure the probability of each observation against the offset from a world, by sampling");
  add_scenario_options(*command, options->scenario);
  command->add_option("--out", options->out, "Write the table to FILE (for --table FILE)")->required();
  command->add_option("--episodes", options->episodes, "Episodes of the world sampled")->capture_default_str();
  command->add_option("--looks", options->looks, "Looks at every offset per episode")->capture_default_str();
  command->add_option("--gap", options->gap, "Time steps between two looks")->capture_default_str();
  command->add_option("--seed", options->seed, "Seed (episode i draws from stream (seed, i))")->capture_default_str();
  command->add_option("--threads", options->threads, "Worker threads (the table is the same for any count)")
      ->capture_default_str();
  command->callback([options] { run_likelihood(*options); });
}

}  // namespace olfsearch::cli
