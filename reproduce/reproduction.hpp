// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The paper's experiments as library code (docs/reproduction.md). Each experiment takes
// its options and the run's context (output directory, seed, threads), writes exactly the
// CSV files that docs/plots/olfsearch_plots.py reads (docs/plots/README.md) and a JSON
// file with everything measured, as soon as it is done, and returns the paper's claims
// beside our measurements. reproduce() runs them all from a plan and keeps report.md up
// to date after each; `olfsearch reproduce` adds the figures.
//
// Every evaluation goes through ExperimentContext::evaluate, i.e. across the ranks of an
// MPI job when there is one. Only rank 0 runs the experiments and writes files; the other
// ranks serve the runs it announces (run/announced_runs.hpp).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "eval/exact_evaluator.hpp"
#include "reproduce/reproduction_deep_prior.hpp"
#include "reproduce/reproduction_scaling.hpp"
#include "reproduce/reproduction_support.hpp"
#include "reproduce/reproduction_filament.hpp"
#include "reproduce/reproduction_windy.hpp"
#include "plume/site.hpp"

namespace olfsearch::reproduce {

// Fig. 1: a snapshot of the brute-force plume to row `rows`, and the time-averaged profile
// of that row against the lattice law P_y(x) and the paper's Eq. 1.
// Writes fig1_plume_snapshot.csv, fig1_profile.csv, fig1_plume.json.
struct PlumeFigureOptions {
  int rows = 100;
  long profile_steps = 100000;  // time steps averaged for the profile
};
ExperimentResult plume_figure(const PlumeFigureOptions& options, const ExperimentContext& context);

// Fig. 2: the causality cone of a contact whose patch came from `vertex`, `depth` rows
// deep, with the high-likelihood region of `pruned` at threshold p_c (computed by the
// policy itself, so the figure shows what it visits). Writes fig2_cone.csv, fig2_cone.json.
struct ConeFigureOptions {
  plume::Site vertex{0, 40};
  int depth = 16;
  double p_c = 0.01;  // pruned's default
};
ExperimentResult cone_figure(const ConeFigureOptions& options, const ExperimentContext& context);

// Fig. 3: a typical trajectory of each policy from `start`. Typical: of a batch of `batch`
// episodes (seeded as every run), the found episode whose search time is the median of
// the found ones (the lower middle one for an even count). The batch also measures the
// upwind progress since the last contact against the time since it (the paper: the cone's
// upwind velocity decays as t^(-1/2), the continuous pruned search's as t^(-1/3)).
// Writes fig3_trajectories.csv, fig3_trajectories.json.
struct TrajectoryFigureOptions {
  plume::Site start{20, 100};
  std::vector<std::string> policies = {"cone", "pruned"};
  std::uint64_t batch = 101;
  long max_steps = eval::kDefaultMaxSteps;
};
ExperimentResult trajectory_figure(const TrajectoryFigureOptions& options, const ExperimentContext& context);

// Fig. 4: search-time histograms (log-spaced bins) of each policy from each start, with
// the maximum-likelihood fit of the paper's rho(t) and, for the heavy tail the paper
// gives the passive search (rho ~ t^-3), a Hill estimate of the survival's tail exponent.
// Writes fig4_histograms.csv, fig4_fits.csv, fig4_histograms.json.
struct HistogramFigureOptions {
  std::vector<plume::Site> starts = {{0, 50}, {10, 50}};
  std::vector<std::string> policies = {"passive", "cone"};
  std::uint64_t episodes = 10000;
  long max_steps = 1000000;  // far beyond the passive tail, so censoring is negligible
  double tail_fraction = 0.05;  // the largest times the Hill estimate uses
};
ExperimentResult histogram_figure(const HistogramFigureOptions& options, const ExperimentContext& context);

// The scaling of the typical search time with y0, one study per policy (each with its own
// y0 range: posterior policies cost ~ live cells ~ 4 y0^2 per step). Writes scaling.csv,
// scaling_fits.csv and scaling.json after every finished y0.
struct PolicyScaling {
  std::string policy;  // a spec
  ScalingOptions options;
  std::string range_note;  // why this y0 range, for the report
};
struct ScalingFigureOptions {
  std::vector<PolicyScaling> studies;
};
ExperimentResult scaling_figure(const ScalingFigureOptions& options, const ExperimentContext& context);

// The start's crosswind offset: the cone's typical time against the passive's growth,
// fitted against exp(x0^2 / (4 D y0)) (the paper: slope 1 for passive, 0 for cone).
// Writes x0_dependence.csv, x0_dependence.json.
struct X0FigureOptions {
  int y0 = 50;
  std::vector<int> x0 = {0, 5, 10, 15, 20};
  std::vector<std::string> policies = {"passive", "cone"};
  std::uint64_t episodes = 2000;
  long max_steps = 1000000;
};
ExperimentResult x0_figure(const X0FigureOptions& options, const ExperimentContext& context);

// pruned's trade-off: the miss rate and the mean search time over p_c, from `start`, with
// cone (p_c = 0) as the reference. Writes pruned_tradeoff.csv, pruned_tradeoff.json.
struct TradeoffFigureOptions {
  plume::Site start{0, 100};
  std::vector<double> p_c = {0.001, 0.003, 0.01, 0.03, 0.1};
  std::uint64_t episodes = 2000;
  long max_steps = eval::kDefaultMaxSteps;
};
ExperimentResult tradeoff_figure(const TradeoffFigureOptions& options, const ExperimentContext& context);

// The exact laws (eval/exact_evaluator.hpp) where they exist, with Monte Carlo beside them
// as the check: Fig. 4's exact pmf on the histograms' bins (with the exact tail exponents),
// the pruned trade-off's exact E[T | found] and P(miss), and the exact local exponents of
// cone and pruned between successive y0. The Monte Carlo runs are those of the histogram
// and trade-off experiments (the same scenarios, episodes and seed, hence the same
// episodes), and `scaling_episodes` per y0 for the exponents. Writes exact_fig4.csv,
// exact_tradeoff.csv, exact_scaling.csv and exact.json.
struct ExactClaimsOptions {
  HistogramFigureOptions histograms;
  TradeoffFigureOptions tradeoff;
  std::vector<std::string> scaling_policies = {"cone", "pruned"};
  std::vector<int> y0 = {25, 50, 100};
  // The pmf at every y0 (exact medians and their exponents); false: moments only, far cheaper.
  bool scaling_medians = false;
  std::uint64_t scaling_episodes = 1000;
  long scaling_max_steps = eval::kDefaultMaxSteps;
  eval::ExactOptions exact;  // cut, hit floor, pmf trim (its tmax is chosen per law)
};
ExperimentResult exact_claims(const ExactClaimsOptions& options, const ExperimentContext& context);

// Everything one reproduction runs, with its sizes.
struct ReproductionPlan {
  std::string name;  // quick | full
  PlumeFigureOptions plume;
  ConeFigureOptions cone;
  TrajectoryFigureOptions trajectories;
  HistogramFigureOptions histograms;
  X0FigureOptions x0;
  TradeoffFigureOptions tradeoff;
  ScalingFigureOptions scaling;
  WindyClaimsOptions windy;  // the continuous-space claims (eval/reproduction_windy.hpp)
  ExactClaimsOptions exact;
  FilamentClaimsOptions filament;  // the same claims on the filament plume (reproduce/reproduction_filament.hpp)
  DeepPriorFigureOptions deep_prior;  // Fig. 4 on a prior that does not know the distance (reproduce/reproduction_deep_prior.hpp)
  // The experiments to run, by name (experiment_names()); empty: every one.
  std::vector<std::string> only;
  double expected_minutes = 0.0;  // measured on 2 shared cores, every experiment

  // `olfsearch reproduce --quick` (and `make run`): every experiment, small.
  static ReproductionPlan quick();
  // The full run of docs/reproduction.md.
  static ReproductionPlan full();
  // Every experiment's name (ExperimentResult::name), in the order reproduce() runs them.
  static std::vector<std::string> experiment_names();
};

// Called after each experiment with every result so far.
using ExperimentDone = std::function<void(const std::vector<ExperimentResult>&)>;

// Runs every experiment of `plan` (or those plan.only names) in a fixed order (the cheap
// figures first, the scaling later); writes run_info.csv first, and report.md and reproduction.json after each
// experiment. An experiment that throws is recorded as a result with the error in its
// notes, and the run goes on to the next, except for a checkpoint or store that fails
// (run::BatchError, rethrown). Throws std::invalid_argument, before anything runs, for a
// name in plan.only that is no experiment's. In an MPI job it returns the results on rank
// 0 and nothing elsewhere: the other ranks only serve rank 0's runs, until it ends them
// here; an error leaving it on rank 0 must end the job (run::MpiSession::abort).
std::vector<ExperimentResult> reproduce(const ReproductionPlan& plan, const ExperimentContext& context,
                                        const ExperimentDone& done = {});

// Writes run_info.csv (key,value: diffusivity, seed, plan, version, ...).
std::string write_run_info(const ReproductionPlan& plan, const ExperimentContext& context);

// report.md: for each experiment, its figure (when figures/<figure>.png exists in the
// output directory), a table of claims (paper beside ours, with the verdict), and its
// notes; `preamble` lines come first. Also writes reproduction.json with the same.
void write_reproduction_report(const std::vector<ExperimentResult>& results, const ExperimentContext& context,
                               const std::vector<std::string>& preamble);

// The Hill estimate of the tail exponent alpha of P(T > t) ~ t^-alpha from the largest
// `fraction` of `times` (k of them): alpha = 1 / mean(ln(t_(i) / t_(k+1))), se alpha /
// sqrt(k). The paper's passive rho(t) ~ t^-3 is alpha = 2. NaN when k < 10.
struct TailEstimate {
  double alpha = 0.0;
  double alpha_se = 0.0;
  std::size_t k = 0;
  double threshold = 0.0;  // t_(k+1)
};
TailEstimate hill_tail_exponent(std::vector<double> times, double fraction);

}  // namespace olfsearch::reproduce
