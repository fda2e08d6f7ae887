// SPDX-License-Identifier: BSD-3-Clause
#include "run/announced_runs.hpp"

#include <stdexcept>

#include "eval/stored_scenario.hpp"
#include "run/distributed.hpp"

namespace olfsearch::run {

namespace {

// The announcement that ends the service; a run's announcement is a JSON object, never this.
const char* const kEnd = "end";

std::string announce(const std::string& text) { return from_output_process(text); }

}  // namespace

nlohmann::json to_json(const AnnouncedRun& run) {
  return {{"scenario", run.scenario}, {"policy", run.policy}, {"episodes", run.episodes}, {"seed", run.seed}};
}

AnnouncedRun announced_run(const nlohmann::json& json) {
  try {
    AnnouncedRun run;
    run.scenario = json.at("scenario");
    run.policy = json.at("policy").get<std::string>();
    run.episodes = json.at("episodes").get<std::uint64_t>();
    run.seed = json.at("seed").get<std::uint64_t>();
    return run;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("not an announced run (" + std::string(e.what()) + "): " + json.dump());
  }
}

eval::Evaluation evaluate_announced(BatchRunner& runner, const eval::Scenario& scenario, const policies::Policy& policy,
                                    std::uint64_t episodes, const eval::EvaluatorOptions& options) {
  if (process_count() > 1) {
    announce(to_json(AnnouncedRun{scenario.to_json(), policies::to_spec(policy), episodes, options.seed}).dump());
  }
  return runner.evaluate(scenario, policy, episodes, options);
}

void announce_end_of_runs() {
  if (process_count() > 1) announce(kEnd);
}

std::uint64_t serve_announced_runs(BatchRunner& runner, const policies::Registry& registry, unsigned threads) {
  if (is_output_process()) return 0;
  std::uint64_t served = 0;
  for (std::string text = announce({}); text != kEnd; text = announce({})) {
    const AnnouncedRun run = announced_run(nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false));
    // What cannot be rebuilt here ends the job: rank 0 is already waiting in the run.
    const eval::Scenario scenario = eval::rebuild_scenario(run.scenario);
    const auto policy = registry.create(run.policy);
    eval::EvaluatorOptions options;
    options.seed = run.seed;
    options.threads = threads;
    try {
      runner.evaluate(scenario, *policy, run.episodes, options);
    } catch (const std::exception&) {
      // Rank 0 meets the same error in the same run (the run's checks come before its
      // first message) and goes on to its next one.
    }
    ++served;
  }
  return served;
}

}  // namespace olfsearch::run
