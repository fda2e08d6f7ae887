// SPDX-License-Identifier: BSD-3-Clause
#include "cli/options.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <limits>
#include <optional>

#include <sys/stat.h>
#include <unistd.h>

#include "cli/command.hpp"
#include "cli/threads.hpp"
#include "cli/validators.hpp"
#include "eval/episode_record.hpp"
#include "inference/lattice_likelihood.hpp"
#include "plume/numbers.hpp"
#include "run/distributed.hpp"
#include "stats/survival_estimator.hpp"

namespace olfsearch::cli {

plume::Site parse_site(const std::string& text, const std::string& option) {
  const auto comma = text.find(',');
  const std::optional<long long> x = comma == std::string::npos ? std::nullopt : plume::read_integer(text.substr(0, comma));
  const std::optional<long long> y = comma == std::string::npos ? std::nullopt : plume::read_integer(text.substr(comma + 1));
  const auto fits = [](const std::optional<long long>& v) {
    return v && *v >= std::numeric_limits<int>::min() && *v <= std::numeric_limits<int>::max();
  };
  if (!fits(x) || !fits(y)) throw UsageError(option + " expects two whole numbers X,Y, got '" + text + "'");
  return {static_cast<int>(*x), static_cast<int>(*y)};
}

long long parse_integer(const std::string& text, const std::string& option, long long lowest, long long highest) {
  const std::optional<long long> value = plume::read_integer(text);
  if (!value) throw UsageError(option + " expects a whole number, got '" + text + "'");
  if (*value < lowest || *value > highest) {
    throw UsageError(option + " must lie in [" + std::to_string(lowest) + ", " + std::to_string(highest) +
                     "], got " + text);
  }
  return *value;
}

std::uint64_t parse_unsigned(const std::string& text, const std::string& option, std::uint64_t lowest) {
  const std::optional<unsigned long long> value = plume::read_unsigned(text);
  if (!value) {
    throw UsageError(option + " expects a whole number >= " + std::to_string(lowest) + ", got '" + text + "'");
  }
  if (*value < lowest) throw UsageError(option + " must be at least " + std::to_string(lowest) + ", got " + text);
  return *value;
}

double parse_real(const std::string& text, const std::string& option) {
  const std::optional<double> value = plume::read_real(text);
  if (!value) throw UsageError(option + " expects a finite number, got '" + text + "'");
  return *value;
}

bool ScenarioOptions::isotropic() const { return model == "isotropic"; }

eval::LatticeScenarioConfig ScenarioOptions::config() const {
  if (model != "lattice") throw UsageError("this command runs the lattice model only; drop --model " + model);
  if (start.empty()) throw UsageError("--model lattice needs --start X,Y");
  eval::LatticeScenarioConfig c;
  c.start = parse_site(start, "--start");
  if (c.start.y < 1) {
    throw UsageError("--start must lie downwind of the source at (0,0), i.e. Y >= 1, got " + start);
  }
  c.max_steps = max_steps;
  c.likelihood = likelihood;
  c.prior_depth = prior_depth;
  try {
    c.prior_rows.shape = inference::parse_row_prior_shape(prior);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--prior: ") + e.what());
  }
  try {
    c.source = eval::parse_source_protocol(source);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--source: ") + e.what());
  }
  if (!prior_exponent.empty()) {
    if (c.prior_rows.shape != inference::RowPriorShape::scale_free) {
      throw UsageError("--prior-exponent applies to --prior scale-free only");
    }
    c.prior_rows.exponent = parse_real(prior_exponent, "--prior-exponent");
    if (!(c.prior_rows.exponent > 0.0 && c.prior_rows.exponent <= inference::kMaxPriorExponent)) {
      throw UsageError("--prior-exponent must lie in (0, 10], got " + prior_exponent);
    }
  }
  if (!wind.empty()) c.wind = plume::parse_wind(wind);
  c.validate();
  return c;
}

eval::IsotropicScenarioConfig ScenarioOptions::isotropic_config() const {
  eval::IsotropicScenarioConfig c;
  if (!dims.empty()) c.model.dims = static_cast<int>(parse_integer(dims, "--dims", 1, 3));
  if (!lambda.empty()) c.model.lambda = parse_real(lambda, "--lambda");
  if (!intensity.empty()) c.model.intensity = parse_real(intensity, "--intensity");
  if (!grid.empty()) c.model.grid_size = static_cast<int>(parse_integer(grid, "--grid", 3, 1'000'001));
  if (!hit_levels.empty()) {
    c.model.hit_levels = static_cast<int>(parse_integer(hit_levels, "--hit-levels", 2, plume::kMaxIsotropicHitLevels));
  }
  c.max_steps = max_steps;
  c.validate();
  return c;
}

eval::WindyScenarioConfig ScenarioOptions::windy_config() const {
  eval::WindyScenarioConfig c;
  if (!v_bar.empty()) c.model.v_bar = parse_real(v_bar, "--v-bar");
  if (!tau_bar.empty()) c.model.tau_bar = parse_real(tau_bar, "--tau-bar");
  if (!r_bar.empty()) c.model.r_bar = parse_real(r_bar, "--r-bar");
  if (!dx_over_a.empty()) c.model.dx_over_a = parse_real(dx_over_a, "--dx-over-a");
  if (!kernel.empty()) c.model.kernel = plume::parse_windy_kernel(kernel);
  if (!windy_grid.empty()) {
    const plume::Site g = parse_site(windy_grid, "--windy-grid");
    c.model.width = g.x;
    c.model.length = g.y;
  }
  if (!windy_start.empty()) c.model.start = parse_site(windy_start, "--windy-start");
  if (!windy_hit_levels.empty()) {
    c.model.hit_levels = static_cast<int>(parse_integer(windy_hit_levels, "--windy-hit-levels", 2, 1000));
  }
  if (!cells_per_lambda.empty()) c.model.cells_per_lambda = parse_real(cells_per_lambda, "--cells-per-lambda");
  const auto factor = [](const std::string& text, const char* option) {
    if (text.empty()) return 1.0;
    const double f = parse_real(text, option);
    if (!(f >= eval::ModelFactors::kLowest && f <= eval::ModelFactors::kHighest)) {
      throw UsageError(std::string(option) + " must lie in [0.001, 1000], got " + text);
    }
    return f;
  };
  c.model_factors.diffusivity = factor(model_d_factor, "--model-d-factor");
  c.model_factors.wind_speed = factor(model_v_factor, "--model-v-factor");
  c.model_factors.emission = factor(model_r_factor, "--model-r-factor");
  c.max_steps = max_steps;
  c.validate();
  return c;

}

namespace {

std::string gigabytes(double bytes) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g GB", bytes / 1e9);
  return buffer;
}

}  // namespace

std::uint64_t physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return 0;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
}

void ScenarioOptions::check_posterior_memory(const policies::Policy& policy, unsigned threads) const {
  if (policy.needs() != policies::BeliefNeed::posterior) return;
  const double memory = static_cast<double>(physical_memory_bytes());
  if (memory <= 0.0) return;
  // A lower bound of what the run holds: one posterior per worker thread, 8 bytes a cell
  // (the likelihood tables and the planners' scratch come on top).
  const auto refuse_beyond = [&](double cells, const std::string& options, const std::string& grid) {
    const double bytes = 8.0 * cells * std::max(threads, 1U);
    if (bytes > memory) {
      throw UsageError(options + ": the posterior of " + policy.name() + " over " + grid + " would need at least " +
                       gigabytes(bytes) + " on " + std::to_string(std::max(threads, 1U)) +
                       " thread(s), more than this machine's " + gigabytes(memory) +
                       " (the limit: 8 bytes a cell per thread within the machine's memory)");
    }
  };
  if (isotropic()) {
    const plume::IsotropicParams p = isotropic_config().model.resolved();
    refuse_beyond(std::pow(static_cast<double>(p.grid_size), p.dims), "--grid/--dims",
                  std::to_string(p.grid_size) + "^" + std::to_string(p.dims) + " cells");
    return;
  }
  if (model != "lattice" || start.empty()) return;
  const double depth = static_cast<double>(config().resolved_prior_depth());
  // The prior is the contact's cone, depth rows deep and up to 2 depth + 1 cells wide.
  refuse_beyond((depth + 1.0) * (2.0 * depth + 1.0), "--start/--prior-depth",
                "a prior " + std::to_string(static_cast<long long>(depth)) + " rows deep");
}

eval::Scenario ScenarioOptions::scenario() const {
  const auto refuse = [&](const std::vector<const CLI::Option*>& flags, const std::string& why) {
    for (const CLI::Option* f : flags) {
      if (f != nullptr && f->count() > 0) throw UsageError(f->get_name() + " does not apply to --model " + model + why);
    }
  };
  if (model == "filament" || model == "movie") {
    refuse(lattice_flags, " (it belongs to --model lattice)");
    refuse(isotropic_flags, " (it belongs to --model isotropic)");
    std::vector<const CLI::Option*> windy_only;
    for (const CLI::Option* f : windy_flags) {
      if (std::find(model_factor_flags.begin(), model_factor_flags.end(), f) == model_factor_flags.end()) {
        windy_only.push_back(f);
      }
    }
    refuse(windy_only, " (it belongs to --model windy)");
    if (model == "filament" && !stateful.movie.empty()) {
      throw UsageError("--movie does not apply to --model filament here (it is the input of --model movie)");
    }
    StatefulPlumeOptions o = stateful;
    o.model_d_factor = model_d_factor;
    o.model_v_factor = model_v_factor;
    o.model_r_factor = model_r_factor;
    if (max_steps_flag != nullptr && max_steps_flag->count() > 0) o.max_steps = std::to_string(max_steps);
    return o.scenario(model);
  }
  stateful.refuse_all(model);
  if (model == "lattice") {
    refuse(isotropic_flags, " (it belongs to --model isotropic)");
    refuse(windy_flags, " (it belongs to --model windy)");
    return eval::make_lattice_scenario(config());
  }
  if (model == "isotropic") {
    refuse(lattice_flags, ": the searcher starts at the centre of the grid after its first hit, and the "
                          "likelihood is the model's own");
    refuse(windy_flags, " (it belongs to --model windy)");
    return eval::make_isotropic_scenario(isotropic_config());
  }
  if (model == "windy") {
    refuse(lattice_flags, ": the searcher starts at --windy-start after its first hit, and the likelihood is "
                          "the model's own");
    refuse(isotropic_flags, " (it belongs to --model isotropic)");
    return eval::make_windy_scenario(windy_config());
  }
  throw UsageError("--model expects lattice, isotropic, windy, filament or movie, got '" + model + "'");
}

std::uint64_t BatchOptions::episode_count() const {
  const double bytes = static_cast<double>(episodes) * static_cast<double>(sizeof(eval::EpisodeRecord));
  const double memory = static_cast<double>(physical_memory_bytes());
  if (memory > 0.0 && bytes > memory) {
    throw UsageError("--episodes " + std::to_string(episodes) + ": the run keeps a record of " +
                     std::to_string(sizeof(eval::EpisodeRecord)) + " bytes per episode, " + gigabytes(bytes) +
                     ", more than this machine's " + gigabytes(memory) + " (the limit: about " +
                     std::to_string(static_cast<std::uint64_t>(memory / sizeof(eval::EpisodeRecord))) +
                     " episodes here; split the run with --checkpoint or several seeds)");
  }
  return episodes;
}

std::uint64_t BatchOptions::rollout_count(const eval::Scenario& scenario) const {
  if (rollouts == "auto") {
    const bool exact = scenario.belief && scenario.belief->exact();
    return exact && run::process_count() == 1 ? episode_count() : 0;
  }
  const std::uint64_t n = parse_unsigned(rollouts, "--rollouts", 0);  // checked by the parser already
  if (n > 0 && !scenario.belief) throw UsageError("--rollouts needs a world that offers a posterior");
  return n;
}

eval::EvaluatorOptions BatchOptions::evaluator_options(const std::string& label) const {
  eval::EvaluatorOptions o;
  o.seed = seed;
  o.threads = resolve_threads(threads);
  if (isatty(STDERR_FILENO) != 0) o.progress = &std::cerr;
  o.progress_label = label;
  return o;
}

void add_scenario_options(CLI::App& command, ScenarioOptions& options) {
  command
      .add_option("--model", options.model,
                  "World: lattice (the paper's plume), isotropic (the Poisson-hit benchmark of Loisy & Eloy "
                  "2022; alone it means --dims 2 --lambda 1 --intensity 2), windy (the windy Poisson-hit "
                  "benchmark of Loisy & Heinonen 2023; alone it means their medium-detections setting), filament "
                  "(a puff plume, docs/turbulence.md) or movie (a recorded plume, --movie FILE)")
      ->capture_default_str()
      ->check(CLI::IsMember(std::vector<std::string>{"lattice", "isotropic", "windy", "filament", "movie"}));
  options.max_steps_flag =
      command.add_option("--max-steps", options.max_steps, "Step limit per episode (censored beyond)")
          ->capture_default_str()
          ->transform(count_in(1, static_cast<std::uint64_t>(std::numeric_limits<long>::max())));
  options.lattice_flags = {
      command.add_option("--start", options.start,
                         "Lattice: start X,Y (downwind of the source at 0,0: Y >= 1); required for --model lattice")
          ->check(site_text()),
      command.add_option("--likelihood", options.likelihood, "Lattice: posterior likelihood, gauss (Eq. 1) or exact")
          ->capture_default_str()
          ->check(CLI::IsMember(inference::lattice_likelihood_names())),
      command.add_option("--wind", options.wind, "Lattice: wind increments pL,p0,pR (default 1/3 each)")
          ->check(wind_text()),
      command
          .add_option("--prior-depth", options.prior_depth,
                      "Lattice: rows of the prior upwind of the first contact (0: twice Y)")
          ->capture_default_str()
          ->transform(whole_in(0, 1'000'000)),
      command
          .add_option("--prior", options.prior,
                      "Lattice: how the prior weighs its rows before the contact, uniform or scale-free (a site d "
                      "rows upwind of the start weighs d^-A, A = --prior-exponent)")
          ->capture_default_str(),
      command.add_option("--prior-exponent", options.prior_exponent,
                         "Lattice, --prior scale-free: the exponent A, in (0, 10] (default 1: the same mass in "
                         "every octave of distance)"),
      command
          .add_option("--source", options.source,
                      "Lattice: fixed (the paper's source at 0,0) or prior (drawn from the policy's own prior given "
                      "the first contact: the Bayes-consistent protocol)")
          ->capture_default_str(),
  };
  add_stateful_plume_options(command, options.stateful, false);
  options.isotropic_flags = {
      command.add_option("--dims", options.dims, "Isotropic: dimensions, 1, 2 or 3 (default 2)")
          ->transform(whole_in(1, 3))
          ->type_name("INT"),
      command
          .add_option("--lambda", options.lambda,
                      "Isotropic: dispersion length L in cells, > 0.5 in 1-2 D, > 0 in 3-D (default 1)")
          ->check(finite_real())
          ->type_name("FLOAT"),
      command
          .add_option("--intensity", options.intensity, "Isotropic: source intensity I, hits per step scale (default 2)")
          ->check(finite_real())
          ->type_name("FLOAT"),
      command
          .add_option("--grid", options.grid,
                      "Isotropic: cells per side, odd >= 3 (default: the smallest that holds the source "
                      "with probability 0.999 after any first hit)")
          ->transform(whole_in(3, 1'000'001))
          ->type_name("INT"),
      command
          .add_option("--hit-levels", options.hit_levels,
                      "Isotropic: hit levels H >= 2, the top one meaning H - 1 or more "
                      "(default ceil(mu(1) + sqrt(mu(1))) + 1)")
          ->transform(whole_in(2, plume::kMaxIsotropicHitLevels))
          ->type_name("INT"),
  };
  options.windy_flags = {
      command.add_option("--v-bar", options.v_bar, "Windy: mean wind V dx / D (default 2)"),
      command.add_option("--tau-bar", options.tau_bar, "Windy: particle lifetime V^2 tau / D (default 150)"),
      command.add_option("--r-bar", options.r_bar,
                         "Windy: emission, hits per step scale (default 2.5; 0.25 is the low-detections setting)"),
      command.add_option("--dx-over-a", options.dx_over_a, "Windy: cell size over searcher size, 2d kernel (default 2)"),
      command.add_option("--kernel", options.kernel,
                         "Windy: 3d (a searcher in a plane of 3-D space, as published) or 2d (K0 kernel)"),
      command.add_option("--windy-grid", options.windy_grid, "Windy: cells crosswind,along the wind W,L (default 41,81)"),
      command.add_option("--windy-start", options.windy_start, "Windy: the searcher's start X,Y (default 20,65)"),
      command.add_option("--windy-hit-levels", options.windy_hit_levels, "Windy: hit levels H >= 2 (default 2)"),
      command.add_option("--cells-per-lambda", options.cells_per_lambda,
                         "Windy: refine the same physical search to this many cells per lambda (default: the "
                         "grid as given, lambda = 0.987 cells)"),
      command.add_option("--model-d-factor", options.model_d_factor,
                         "Windy, and --formula windy on filament/movie: the posterior's diffusivity D is the "
                         "world's (the formula's) times this, in [0.001, 1000] (default 1: the exact model)"),
      command.add_option("--model-v-factor", options.model_v_factor,
                         "Windy, and --formula windy: the posterior's wind speed V times this, in [0.001, 1000] "
                         "(default 1)"),
      command.add_option("--model-r-factor", options.model_r_factor,
                         "Windy, and --formula windy: the posterior's emission rate R times this, in [0.001, 1000] "
                         "(default 1)"),
  };
  options.model_factor_flags.assign(options.windy_flags.end() - 3, options.windy_flags.end());
}

void add_batch_options(CLI::App& command, BatchOptions& options) {
  command.add_option("--episodes", options.episodes, "Number of episodes (1e4 is 10000)")
      ->capture_default_str()
      ->transform(count_in(1, kMaxEpisodes));
  command.add_option("--seed", options.seed, "Run seed (episode i draws from stream (seed, i))")
      ->capture_default_str()
      ->transform(unsigned_in(0, std::numeric_limits<std::uint64_t>::max()));
  add_threads_option(command, options.threads);
  command.add_option("--json", options.json, "Write the JSON report to FILE");
  command.add_option("--csv", options.csv, "Write one CSV row per episode to FILE");
}

void add_rollouts(stats::Report& report, const eval::Scenario& scenario, const policies::Policy& policy,
                  const BatchOptions& options) {
  const std::uint64_t count = options.rollout_count(scenario);
  if (count == 0) return;
  const eval::EvaluatorOptions batch = options.evaluator_options("");
  stats::RolloutOptions o;
  o.seed = batch.seed;
  o.threads = batch.threads;
  report.rollouts = stats::summarise_rollouts(stats::run_rollouts(scenario, policy, count, o), o.tolerance);
}

void add_rollout_options(CLI::App& command, BatchOptions& options) {
  command
      .add_option("--rollouts", options.rollouts,
                  "Rollouts for the variance-reduced mean and miss probability (Loisy & Eloy 2022): a number, "
                  "or auto (as many as episodes for --model isotropic, none for the lattice)")
      ->capture_default_str()
      ->transform(count_or("auto", 0, kMaxEpisodes));
}

void add_recording_options(CLI::App& command, BatchOptions& options) {
  command.add_option("--checkpoint", options.checkpoint,
                     "Append finished episodes to FILE and, when it exists, resume the run it holds");
  command.add_option("--db", options.db, "Record the experiment in the SQLite results store FILE");
}

std::unique_ptr<run::AtomicFile> open_output(const std::string& path, const std::string& option) {
  if (path.empty() || !run::is_output_process()) return nullptr;
  try {
    return std::make_unique<run::AtomicFile>(path);
  } catch (const run::OutputFileError& e) {
    throw UsageError(option + ": " + e.what());
  }
}

void close_output(run::AtomicFile& out, const std::string& /*path: the error names it*/) {
  try {
    out.commit();
  } catch (const run::OutputFileError& e) {
    throw UsageError(e.what());
  }
}

void close_outputs(std::initializer_list<run::AtomicFile*> outputs) {
  try {
    run::commit_together(outputs);
  } catch (const run::OutputFileError& e) {
    throw UsageError(e.what());
  }
}

namespace {

// A device or a pipe (/dev/null, /dev/stdout): written in place, it holds nothing that one
// output could destroy for another. Where a file is needed (a checkpoint, a store) it is
// refused on its own.
bool holds_nothing(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

}  // namespace

bool flush_standard_output() {
  errno = 0;
  std::cout.flush();
  const bool flushed = std::fflush(stdout) == 0;
  const bool ok = flushed && std::cout.good() && std::ferror(stdout) == 0;
  if (!ok) {
    // A write that failed earlier in the run left its reason in an errno long since
    // overwritten: one more byte asks the device again (the output is lost already).
    std::clearerr(stdout);
    errno = 0;
    if (std::fputc('\n', stdout) != EOF) std::fflush(stdout);
    if (errno == 0) errno = EIO;
  }
  return ok;
}

void refuse_shared_paths(const std::vector<NamedPath>& paths) {
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (std::size_t j = i + 1; j < paths.size(); ++j) {
      if (paths[i].path.empty() || paths[j].path.empty() || holds_nothing(paths[i].path)) continue;
      if (run::same_file(paths[i].path, paths[j].path)) {
        throw UsageError(paths[i].option + " and " + paths[j].option + " name the same file ('" + paths[i].path +
                         "', '" + paths[j].path + "'): give each its own");
      }
    }
  }
}

void refuse_shared_paths(const BatchOptions& options, std::vector<NamedPath> extra) {
  std::vector<NamedPath> paths = {
      {"--json", options.json}, {"--csv", options.csv}, {"--checkpoint", options.checkpoint}, {"--db", options.db}};
  paths.insert(paths.end(), extra.begin(), extra.end());
  refuse_shared_paths(paths);
}

}  // namespace olfsearch::cli
