// `olfsearch compare`: several policies on the same scenario and seed (so episode i of
// every policy starts from the same first contact); one table, one JSON list.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/batch_recorder.hpp"
#include "cli/command.hpp"
#include "cli/options.hpp"
#include "cli/provenance.hpp"
#include "eval/records_csv.hpp"
#include "eval/report.hpp"
#include "policies/registry.hpp"

namespace olfsearch::cli {

namespace {

struct CompareOptions {
  std::vector<std::string> policies;  // each a list (policies::split_policy_list)
  ScenarioOptions scenario;
  BatchOptions batch;
};

void run_compare(const CompareOptions& o, const CommandContext& context) {
  // Every spec is checked before the first episode runs.
  std::vector<std::unique_ptr<policies::Policy>> contenders;
  for (const std::string& list : o.policies) {
    for (const std::string& spec : policies::split_policy_list(list)) contenders.push_back(context.registry.create(spec));
  }
  const unsigned threads = o.batch.evaluator_options("").threads;
  for (const auto& policy : contenders) o.scenario.check_posterior_memory(*policy, threads);
  const eval::Scenario scenario = o.scenario.scenario();
  const std::uint64_t episodes = o.batch.episode_count();
  o.batch.rollout_count(scenario);  // refuses --rollouts for a world without a posterior now, not after the run
  const auto json = open_output(o.batch.json, "--json");
  const auto csv = open_output(o.batch.csv, "--csv");
  std::vector<eval::RunConfig> runs;
  for (const auto& policy : contenders) {
    runs.push_back(planned_run(scenario, *policy, episodes, o.batch.evaluator_options("").seed));
  }
  BatchRecorder recorder(o.batch, "compare", std::move(runs));

  std::cout << "comparing on " << scenario.describe() << "\n";
  std::vector<eval::Report> reports;
  for (std::size_t k = 0; k < contenders.size(); ++k) {
    const eval::EvaluatorOptions options = o.batch.evaluator_options(contenders[k]->name());
    reports.push_back(eval::make_report(recorder.evaluate(k, scenario, *contenders[k], options)));
    add_rollouts(reports.back(), scenario, *contenders[k], o.batch);
  }
  eval::print_table(std::cout, reports);
  if (json) {
    *json << json_document(context, "compare", eval::to_json(std::span<const eval::Report>(reports))).dump(2) << "\n";
    close_output(*json, o.batch.json);
  }
  if (csv) {
    eval::write_records_csv_header(*csv);
    for (const eval::Report& r : reports) {
      eval::write_records_csv(*csv, r.evaluation.config.policy, r.evaluation.records);
    }
    close_output(*csv, o.batch.csv);
  }
  recorder.record(reports);
}

}  // namespace

void add_compare_command(CLI::App& app, const CommandContext& context) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand("compare", "Compare several policies on the same episodes");
  command
      ->add_option("--policies", options->policies,
                   "Policy specs NAME or NAME:k=v,k=v, separated by ';' or ',' (a k=v after ',' belongs to the "
                   "spec before it), or --policies repeated; e.g. 'passive;cone;infotaxis:horizon=2,strand_price=1'")
      ->required()
      ->allow_extra_args(false);
  add_scenario_options(*command, options->scenario);
  add_batch_options(*command, options->batch);
  add_rollout_options(*command, options->batch);
  add_recording_options(*command, options->batch);
  command->callback([options, &context] { run_compare(*options, context); });
}

}  // namespace olfsearch::cli
