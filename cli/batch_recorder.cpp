#include "cli/batch_recorder.hpp"

#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <utility>

#include "cli/command.hpp"
#include "eval/distributed.hpp"
#include "policies/registry.hpp"

namespace olfsearch::cli {

eval::RunConfig planned_run(const eval::Scenario& scenario, const policies::Policy& policy, std::uint64_t episodes,
                            std::uint64_t seed) {
  return {policies::to_spec(policy), scenario.to_json(), seed, episodes};
}

std::string command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string line;
  std::size_t at = 0;
  while (at < raw.size()) {
    const std::size_t end = std::min(raw.find('\0', at), raw.size());
    std::string arg = raw.substr(at, end - at);
    if (arg.empty() || arg.find_first_of(" \t\"'\\$") != std::string::npos) {
      std::string quoted = "'";
      for (const char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      arg = quoted + "'";
    }
    line += (line.empty() ? "" : " ") + arg;
    at = end + 1;
  }
  return line;
}

BatchRecorder::BatchRecorder(const BatchOptions& options, std::string command, std::vector<eval::RunConfig> runs)
    : command_(std::move(command)), runs_(std::move(runs)) {
  if (!eval::is_output_process()) return;
  if (!options.checkpoint.empty()) {
    try {
      checkpoint_ = std::make_unique<eval::Checkpoint>(options.checkpoint, runs_);
    } catch (const eval::CheckpointError& e) {
      throw UsageError(std::string("--checkpoint: ") + e.what());
    }
    const std::uint64_t stored = checkpoint_->stored();
    std::uint64_t total = 0;
    for (const eval::RunConfig& r : runs_) total += r.episodes;
    resumed_finished_run_ = stored == total;
    if (stored > 0 || checkpoint_->discarded_torn_line()) {
      std::cerr << "olfsearch: resuming from the checkpoint '" << options.checkpoint << "': " << stored << " of "
                << total << " episodes done"
                << (checkpoint_->discarded_torn_line() ? " (a torn last line discarded)" : "") << "\n";
    }
  }
  if (!options.db.empty()) {
    try {
      store_ = std::make_unique<eval::ResultsStore>(options.db, eval::ResultsStore::Access::read_write);
    } catch (const eval::ResultsStoreError& e) {
      throw UsageError(std::string("--db: ") + e.what());
    }
  }
}

eval::Evaluation BatchRecorder::evaluate(std::size_t run, const eval::Scenario& scenario,
                                         const policies::Policy& policy, const eval::EvaluatorOptions& options) {
  const eval::RunConfig& planned = runs_.at(run);
  if (planned_run(scenario, policy, planned.episodes, options.seed) != planned) {
    throw std::logic_error("run " + std::to_string(run) + " is not the run the recorder was opened for");
  }
  eval::RunJournal journal;
  if (checkpoint_) journal = checkpoint_->journal(run);
  const bool all_stored = checkpoint_ && checkpoint_->records(run).size() == planned.episodes;
  eval::Evaluation evaluation =
      eval::evaluate_across_ranks(scenario, policy, planned.episodes, options, std::move(journal));
  if (checkpoint_) checkpoint_->sync();
  // Nothing ran: no time was measured, and no rate can be given.
  if (all_stored) evaluation.wall_seconds = 0.0;
  return evaluation;
}

std::int64_t BatchRecorder::record(std::span<const eval::Report> reports) {
  if (!store_) return 0;
  std::vector<eval::Evaluation> runs;
  runs.reserve(reports.size());
  for (const eval::Report& r : reports) runs.push_back(r.evaluation);
  try {
    if (resumed_finished_run_) {
      if (const std::int64_t same = store_->find_same(command_, runs); same != 0) {
        std::cout << "every episode came from the checkpoint: this is experiment " << same << " of "
                  << store_->path().string() << ", recorded before; nothing new recorded\n";
        return same;
      }
    }
    const std::int64_t id = store_->record(eval::describe_experiment(command_, command_line()), runs);
    std::cout << "recorded as experiment " << id << " in " << store_->path().string() << "\n";
    return id;
  } catch (const eval::ResultsStoreError& e) {
    throw UsageError(std::string("--db: ") + e.what());
  }
}

}  // namespace olfsearch::cli
