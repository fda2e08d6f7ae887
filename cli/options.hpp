// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Option parsing shared by the commands that run episodes (evaluate, compare, trajectory,
// scaling, tune). Every value is checked by the parser (cli/validators.hpp), so that
// "--start 1,x", "--episodes -3" or "--rollouts abc" get one clear message before any
// work, rather than a silent wrap-around or a failure after the run; counts are typed
// numbers, compound values ("X,Y", "pL,p0,pR") text checked at parse time.

#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "run/atomic_file.hpp"
#include "eval/evaluator.hpp"
#include "eval/isotropic_scenario.hpp"
#include "stats/report.hpp"
#include "eval/scenario.hpp"
#include "eval/windy_scenario.hpp"
#include "cli/stateful_options.hpp"
#include "plume/site.hpp"

namespace olfsearch::cli {

// Defaults of the command line (DESIGN §5).
inline constexpr std::uint64_t kDefaultEpisodes = 1000;
inline constexpr std::uint64_t kDefaultSeed = 1;
// The most episodes of one run: each keeps a record (eval/episode_record.hpp) in memory,
// and the run's records must also fit in this machine's memory (BatchOptions::episode_count).
inline constexpr std::uint64_t kMaxEpisodes = 1'000'000'000;
// The most worker threads --threads accepts.
inline constexpr unsigned kMaxThreads = 1024;

// "X,Y" -> a site; throws UsageError naming `option` for anything else.
plume::Site parse_site(const std::string& text, const std::string& option);
// A whole number in [lowest, highest], decimal only; throws UsageError naming `option`.
long long parse_integer(const std::string& text, const std::string& option, long long lowest, long long highest);
std::uint64_t parse_unsigned(const std::string& text, const std::string& option, std::uint64_t lowest);

// A real number, finite, decimal; throws UsageError naming `option`.
double parse_real(const std::string& text, const std::string& option);

// The scenario options as given on the command line. `--model` picks the world: the
// paper's lattice plume (the default), or the isotropic Poisson-hit benchmark of Loisy &
// Eloy (eval/isotropic_scenario.hpp). Each model's own options are refused for the other.
struct ScenarioOptions {
  std::string model = "lattice";  // lattice | isotropic | windy | filament | movie
  long max_steps = eval::kDefaultMaxSteps;
  // The lattice's.
  std::string start;  // "X,Y", required
  std::string likelihood = "gauss";
  std::string wind;  // "pL,p0,pR"; empty: 1/3 each
  int prior_depth = 0;
  std::string prior = "uniform";  // uniform | scale-free
  std::string prior_exponent;     // empty: inference::RowPrior's default
  std::string source = "fixed";   // fixed | prior
  // The isotropic model's, checked by the parser; empty: eval/isotropic_scenario.hpp's defaults (2-D, lambda 1,
  // intensity 2) and plume/isotropic_model.hpp's default grid size and hit levels.
  std::string dims;
  std::string lambda;
  std::string intensity;
  std::string grid;
  std::string hit_levels;
  // The windy model's; empty: plume/windy_model.hpp's defaults (the published
  // windy-medium-detections setting).
  std::string v_bar;
  std::string tau_bar;
  std::string r_bar;
  std::string dx_over_a;
  std::string kernel;
  std::string windy_grid;   // "W,L"
  std::string windy_start;  // "X,Y"
  std::string windy_hit_levels;
  std::string cells_per_lambda;
  // Factors by which the posterior's D, V and R are wrong (eval::ModelFactors); empty: 1.
  std::string model_d_factor;
  std::string model_v_factor;
  std::string model_r_factor;
  // The options of each model as registered, to tell whether one was given.
  std::vector<const CLI::Option*> lattice_flags;
  std::vector<const CLI::Option*> isotropic_flags;
  std::vector<const CLI::Option*> windy_flags;
  // --model-*-factor, among windy_flags, which also apply to --formula windy on filament and movie.
  std::vector<const CLI::Option*> model_factor_flags;

  // The worlds whose plume has a state: --model filament, --model movie --movie FILE
  // (cli/stateful_options.hpp). Their step limit defaults to
  // eval::kDefaultFilamentMaxSteps unless --max-steps is given.
  StatefulPlumeOptions stateful;
  const CLI::Option* max_steps_flag = nullptr;

  bool isotropic() const;
  // Validated values of the lattice; throws UsageError or std::invalid_argument with the
  // reason (also for --model isotropic: use scenario()).
  eval::LatticeScenarioConfig config() const;
  // Validated values of the isotropic model; throws UsageError or std::invalid_argument.
  eval::IsotropicScenarioConfig isotropic_config() const;
  // Validated values of the windy model; throws UsageError or std::invalid_argument.
  eval::WindyScenarioConfig windy_config() const;
  // The scenario of the chosen model; throws as config() and isotropic_config() do, and
  // UsageError for an unknown model or an option of the other model.
  eval::Scenario scenario() const;
  // Refuses, naming the options and the limit, a scenario whose posterior (for a policy
  // that needs one, on `threads` workers) would not fit in this machine's memory: the
  // lattice's grows as the square of the prior depth (twice the start's Y by default),
  // the isotropic model's as --grid to the power --dims.
  void check_posterior_memory(const policies::Policy& policy, unsigned threads) const;
};

// The options of a batch of episodes.
struct BatchOptions {
  std::uint64_t episodes = kDefaultEpisodes;
  std::uint64_t seed = kDefaultSeed;
  unsigned threads = 0;  // 0: cli/threads.hpp's usable_threads()
  std::string json;  // file for the JSON report; empty: none
  std::string csv;   // file for the per-episode records; empty: none
  std::string checkpoint;  // file of finished episodes to resume from (add_recording_options)
  std::string db;          // results store to record the experiment in (add_recording_options)

  // Rollouts for the variance-reduced mean (stats/survival_estimator.hpp): "auto" runs as
  // many as episodes when the scenario's posterior is exact (the isotropic model) in a job
  // of one process, and none otherwise; a number runs that many (add_rollout_options).
  std::string rollouts = "auto";

  // The episodes; throws UsageError naming --episodes when their records would not fit in
  // this machine's memory.
  std::uint64_t episode_count() const;
  std::uint64_t rollout_count(const eval::Scenario& scenario) const;
  // Seed and threads (0 resolved by cli/threads.hpp), and a progress line on stderr when
  // stderr is a terminal.
  eval::EvaluatorOptions evaluator_options(const std::string& label) const;
};

void add_scenario_options(CLI::App& command, ScenarioOptions& options);
void add_batch_options(CLI::App& command, BatchOptions& options);
// --rollouts, for the commands that report the variance-reduced mean (evaluate, compare).
void add_rollout_options(CLI::App& command, BatchOptions& options);
// --checkpoint and --db, for the commands that resume and record their runs through
// run/batch_runner.hpp.
void add_recording_options(CLI::App& command, BatchOptions& options);

// Runs options.rollout_count(scenario) rollouts of `policy` with the batch's seed and
// threads and attaches their summary to `report` (the variance-reduced mean); nothing for
// a count of 0.
void add_rollouts(stats::Report& report, const eval::Scenario& scenario, const policies::Policy& policy,
                  const BatchOptions& options);

// Bytes of memory this machine has (0 when unknown: then no memory check refuses).
std::uint64_t physical_memory_bytes();

// An output file, opened before any work so that an unwritable path fails at once, and
// written atomically (eval/atomic_file.hpp): the old file stays as it was until
// close_output() puts the complete new one in place. Returns null for an empty path, and
// on the ranks of an MPI job other than 0 (only rank 0 writes output); throws UsageError
// naming the option and the reason.
std::unique_ptr<run::AtomicFile> open_output(const std::string& path, const std::string& option);
// Flushes, syncs and renames `out` into place; throws UsageError when that fails (e.g. a
// full disk), the old file then untouched.
void close_output(run::AtomicFile& out, const std::string& path);
// The outputs of one command, put in place together (run::commit_together): a failure to
// write any leaves every old file as it was. Null entries are skipped.
void close_outputs(std::initializer_list<run::AtomicFile*> outputs);

// Flushes std::cout and the C stdout beneath it; false (errno set) when any write to the
// standard output failed, then or before.
bool flush_standard_output();

// A file a command reads or writes, named by the option that gives it.
struct NamedPath {
  std::string option;
  std::string path;  // empty: not given
};
// Refuses (UsageError) two of `paths` that name the same file (run::same_file), so that
// no output overwrites another output or an input of the same command.
void refuse_shared_paths(const std::vector<NamedPath>& paths);
// The same for a batch's --json, --csv, --checkpoint and --db, and `extra` files.
void refuse_shared_paths(const BatchOptions& options, std::vector<NamedPath> extra = {});

}  // namespace olfsearch::cli
