// SPDX-License-Identifier: BSD-3-Clause
// `olfsearch scaling`: one policy at every y0 of a list, and power-law fits of its typical
// search time against y0 (reproduce/reproduction_scaling.hpp); a table on stdout, JSON and the
// plotting script's scaling.csv on request.
#include <algorithm>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli/exact_options.hpp"
#include "cli/recording.hpp"
#include "cli/command.hpp"
#include "cli/options.hpp"
#include "cli/provenance.hpp"
#include "cli/validators.hpp"
#include "eval/exact_scaling.hpp"
#include "reproduce/reproduction_scaling.hpp"
#include "inference/lattice_likelihood.hpp"
#include "policies/registry.hpp"
#include "inference/posterior.hpp"

namespace olfsearch::cli {

namespace {

struct ScalingCommandOptions {
  std::string policy;
  std::string y0;
  int x0 = 0;
  // The world, as `evaluate` takes it; the axis's values replace one of its settings.
  ScenarioOptions scenario;
  std::string axis = "y0";
  BatchOptions batch;
  // --exact: the exact laws (eval/exact_scaling.hpp) instead of episodes.
  bool exact = false;
  ExactLatticeOptions exact_options;
};

// A setting of one world that a study can vary: its name (--vary NAME), the worlds that
// have it, and where its value goes.
struct Axis {
  const char* name;
  std::vector<std::string> models;
  std::function<void(ScenarioOptions&, int x0, int value)> set;
};

const std::vector<Axis>& axes() {
  static const std::vector<Axis> all = {
      {"y0", {"lattice"}, [](ScenarioOptions& o, int x0, int v) { o.start = std::to_string(x0) + "," + std::to_string(v); }},
      {"prior-depth", {"lattice"}, [](ScenarioOptions& o, int, int v) { o.prior_depth = v; }},
      {"lambda", {"isotropic"}, [](ScenarioOptions& o, int, int v) { o.lambda = std::to_string(v); }},
      {"intensity", {"isotropic"}, [](ScenarioOptions& o, int, int v) { o.intensity = std::to_string(v); }},
      {"grid", {"isotropic"}, [](ScenarioOptions& o, int, int v) { o.grid = std::to_string(v); }},
      {"v-bar", {"windy"}, [](ScenarioOptions& o, int, int v) { o.v_bar = std::to_string(v); }},
      {"tau-bar", {"windy"}, [](ScenarioOptions& o, int, int v) { o.tau_bar = std::to_string(v); }},
      {"r-bar", {"windy"}, [](ScenarioOptions& o, int, int v) { o.r_bar = std::to_string(v); }},
      {"cells-per-lambda", {"windy"}, [](ScenarioOptions& o, int, int v) { o.cells_per_lambda = std::to_string(v); }},
      {"downwind", {"filament"}, [](ScenarioOptions& o, int, int v) { o.stateful.downwind = std::to_string(v); }},
      {"release-rate", {"filament"}, [](ScenarioOptions& o, int, int v) { o.stateful.release_rate = std::to_string(v); }},
      {"lifetime", {"filament"}, [](ScenarioOptions& o, int, int v) { o.stateful.lifetime = std::to_string(v); }},
      {"movie-y", {"movie"},
       [](ScenarioOptions& o, int x0, int v) { o.stateful.movie_start = std::to_string(x0) + "," + std::to_string(v); }},
  };
  return all;
}

std::vector<std::string> axis_names() {
  std::vector<std::string> names;
  for (const Axis& a : axes()) names.emplace_back(a.name);
  return names;
}

// The axis `name` of the chosen world; refuses one the world does not have, naming those it has.
const Axis& axis_of(const std::string& name, const std::string& model) {
  std::string theirs;
  const Axis* found = nullptr;
  for (const Axis& a : axes()) {
    if (std::find(a.models.begin(), a.models.end(), model) == a.models.end()) continue;
    theirs += (theirs.empty() ? "" : ", ") + std::string(a.name);
    if (a.name == name) found = &a;
  }
  if (found == nullptr) {
    throw UsageError("--vary " + name + " is not a setting of --model " + model + " (it takes " + theirs + ")");
  }
  return *found;
}

std::vector<int> parse_y0_list(const std::string& text) {
  std::vector<int> values;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::string field = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    if (field.empty()) throw UsageError("--y0 expects comma-separated whole numbers, e.g. 25,50,100, got '" + text + "'");
    values.push_back(static_cast<int>(parse_integer(field, "--y0", 1, 10'000'000)));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return values;
}

reproduce::ScalingOptions scaling_options(const ScalingCommandOptions& o) {
  const ScenarioOptions& world = o.scenario;
  const Axis& axis = axis_of(o.axis, world.model);
  if (!world.start.empty() && std::string(axis.name) == "y0") {
    throw UsageError("--start does not apply to scaling over y0 (the starts are --x0 with each of --y0)");
  }
  reproduce::ScalingOptions s;
  s.y0 = parse_y0_list(o.y0);
  s.x0 = o.x0;
  s.episodes = o.batch.episode_count();
  s.max_steps = world.max_steps;
  s.axis = axis.name;
  const int x0 = o.x0;
  s.scenario_at = [world, &axis, x0](int value) {
    ScenarioOptions at = world;
    axis.set(at, x0, value);
    return at.scenario();
  };
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return s;
}

void run_exact_scaling(const ScalingCommandOptions& o, const CommandContext& context) {
  const auto policy = context.registry.create(o.policy);
  ExactLatticeOptions lattice = o.exact_options;
  if (o.scenario.model != "lattice") throw UsageError("--exact applies to --model lattice only");
  lattice.wind = o.scenario.wind;
  const ExactRun run = lattice.resolve();
  eval::ExactScalingOptions options;
  options.y0 = parse_y0_list(o.y0);
  options.x0 = o.x0;
  options.wind = run.wind;
  options.exact = run.options;
  options.auto_tmax = run.auto_tmax;
  try {
    options.validate();
    (void)eval::exact_strategy(*policy, plume::LatticeWorld(options.wind, {options.x0, options.y0.front()}));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const auto json = open_output(o.batch.json, "--json");
  const auto csv = open_output(o.batch.csv, "--csv");
  std::cout << policies::to_spec(*policy) << " at y0 = " << o.y0 << " (x0 = " << options.x0 << "), exact\n";
  const eval::ExactScalingResult result = eval::exact_scaling_study(options, *policy);
  eval::print_exact_scaling_table(std::cout, result);
  if (json) {
    *json << json_document(context, "scaling", nlohmann::json::array({eval::to_json(result)})).dump(2) << "\n";
  }
  if (csv) {
    eval::write_exact_scaling_csv(*csv, result);
  }
  close_outputs({json.get(), csv.get()});
}

void run_scaling(const ScalingCommandOptions& o, const CommandContext& context) {
  if (o.exact) return run_exact_scaling(o, context);
  const auto policy = context.registry.create(o.policy);
  const reproduce::ScalingOptions options = scaling_options(o);
  const eval::EvaluatorOptions evaluator = o.batch.evaluator_options(policy->name());
  if (policy->needs() == policies::BeliefNeed::posterior) {
    ScenarioOptions farthest = o.scenario;  // the largest value holds the largest posterior here
    axis_of(options.axis, o.scenario.model).set(farthest, o.x0, *std::max_element(options.y0.begin(), options.y0.end()));
    farthest.check_posterior_memory(*policy, evaluator.threads);
  }
  // Every scenario is built (and so checked) before any file is opened or episode run.
  std::vector<eval::RunConfig> runs;
  for (std::size_t i = 0; i < options.y0.size(); ++i) {
    runs.push_back(run::planned_run(reproduce::scaling_scenario(options, options.y0[i]), *policy, options.episodes_at(i),
                               evaluator.seed));
  }
  refuse_shared_paths(o.batch);
  const auto json = open_output(o.batch.json, "--json");
  const auto csv = open_output(o.batch.csv, "--csv");
  const auto runner = open_runner("scaling", {{"runs", runs}}, o.batch.checkpoint, o.batch.db);

  std::cout << policies::to_spec(*policy) << " at " << options.axis << " = " << o.y0
            << (options.axis == "y0" ? " (x0 = " + std::to_string(options.x0) + ")" : " (--model " + o.scenario.model + ")")
            << ", " << options.episodes << " episodes each\n";
  const reproduce::ScalingResult result = reproduce::scaling_study(
      options, *policy, evaluator, {},
      [&](const eval::Scenario& scenario, const policies::Policy& p, std::uint64_t episodes,
          const eval::EvaluatorOptions& e) { return runner->evaluate(scenario, p, episodes, e); });
  reproduce::print_scaling_table(std::cout, result);
  if (json) {
    *json << json_document(context, "scaling", nlohmann::json::array({reproduce::to_json(result)})).dump(2) << "\n";
  }
  if (csv) {
    reproduce::write_scaling_csv_header(*csv);
    reproduce::write_scaling_csv_rows(*csv, result);
  }
  close_outputs({json.get(), csv.get()});
  record_runs(*runner);
}

}  // namespace

void add_scaling_command(CLI::App& app, const CommandContext& context) {
  auto options = std::make_shared<ScalingCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "scaling", "Evaluate one policy at several distances y0 and fit its typical search time as A y0^k");
  command->add_option("--policy", options->policy, "Policy spec NAME or NAME:k=v,k=v (see `olfsearch policies`)")
      ->required();
  command
      ->add_option("--y0,--values", options->y0,
                   "Comma-separated values of the axis (--vary), e.g. 25,50,100,200: by default the distances "
                   "downwind of the source on the lattice")
      ->required()
      ->check(CLI::Validator(
          [](std::string& text) {
            try {
              parse_y0_list(text);
            } catch (const std::exception& e) {
              const std::string reason = e.what();
              return reason.rfind("--y0 ", 0) == 0 ? reason.substr(5) : reason;
            }
            return std::string();
          },
          "Y,Y,..."));
  command->add_option("--x0", options->x0, "Lattice: crosswind offset of every start (movie: the start's X)")
      ->capture_default_str()
      ->transform(whole_in(-10'000'000, 10'000'000));
  command
      ->add_option("--vary", options->axis,
                   "The world's setting the values replace: y0 or prior-depth (lattice), lambda, intensity or grid "
                   "(isotropic), v-bar, tau-bar, r-bar or cells-per-lambda (windy), downwind (m), release-rate or "
                   "lifetime (filament), movie-y (movie: the start's Y in cells)")
      ->capture_default_str()
      ->check(CLI::IsMember(axis_names()));
  add_scenario_options(*command, options->scenario);
  add_batch_options(*command, options->batch);
  add_recording_options(*command, options->batch);
  // --json and --csv say what they hold here (add_batch_options describes evaluate's).
  command->get_option("--json")->description(
      "Write the study, {policy, x0, runs: [one evaluate-style object per y0], fit (the median's), fits: {median, "
      "mean, t_s}}, as the one element of the results list (cli/provenance.hpp) to FILE");
  command->get_option("--csv")->description(
      "Write one row per y0 (docs/plots/README.md's scaling.csv: median with its interval, mean, fitted t_s) to FILE");
  command->add_flag("--exact", options->exact,
                    "Exact laws by dynamic programming instead of episodes (cone, pruned, passive): local exponents "
                    "between successive y0 without sampling error; --episodes, --seed and --likelihood do not apply");
  add_exact_lattice_options(*command, options->exact_options, false);
  command->callback([options, &context] { run_scaling(*options, context); });
}

}  // namespace olfsearch::cli
