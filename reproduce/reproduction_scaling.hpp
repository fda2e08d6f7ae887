// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The scaling of the typical search time with the start's distance y0 (the paper: passive
// 3/2, cone 5/4, pruned 7/6), written once for `olfsearch scaling` and `olfsearch
// reproduce`.
//
// At every y0 the study evaluates the policy from (x0, y0) and reads three estimates of the
// typical search time, each over the found episodes:
//   median  with the order-statistic 95% interval; se = interval width / (2 * 1.96);
//   mean    with se = std / sqrt(found) (unreliable where the law's tail is heavy: the
//           paper's passive rho(t) ~ t^-3 has a finite mean but no variance);
//   t_s     the maximum-likelihood fit of the paper's law (stats/fit_pdf.hpp), whose t_s
//           is that law's median; NaN where the sample does not determine it.
// Each is fitted with a power law value = A y0^k (stats/fit_power_law.hpp), weighted by
// those standard errors. The headline fit is the median's: it needs no model of the law
// and no finite variance, and under the paper's law it estimates t_s itself.
//
// A weighted fit's errors assume the points scatter as their errors say; its
// reduced_chi_square tells whether they do. Corrections to scaling at small y0 make the
// points leave a pure power law as the episodes grow, so the study also reports the
// scatter-based error se * sqrt(max(1, reduced chi-square)) and the local exponents
// between consecutive y0, which show whether the exponent drifts.

#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/evaluator.hpp"
#include "eval/local_exponent.hpp"
#include "stats/fit_power_law.hpp"
#include "stats/report.hpp"
#include "eval/scenario.hpp"
#include "plume/plume_params.hpp"
#include "policies/policy.hpp"
#include "run/batch_runner.hpp"

namespace olfsearch::reproduce {

struct ScalingOptions {
  std::vector<int> y0 = {25, 50, 100, 200, 400, 800};
  int x0 = 0;
  std::uint64_t episodes = 1000;
  // Empty: `episodes` at every y0. Otherwise one count per y0, for policies whose episodes
  // cost more the farther they start (a posterior policy's cost per step grows as y0^2).
  std::vector<std::uint64_t> episodes_per_y0;
  long max_steps = eval::kDefaultMaxSteps;
  std::string likelihood = "gauss";
  plume::PlumeParams wind;
  // Another world than the lattice, or a lattice set up beyond the fields above: the
  // scenario at each value of the study's axis (`y0` then holds the axis's values, which
  // need not be distances), named by `axis` (e.g. "lambda"). Empty: the lattice from
  // (x0, y0) with the fields above, and the axis is "y0".
  std::function<eval::Scenario(int value)> scenario_at;
  std::string axis = "y0";

  // The episodes at the i-th y0.
  std::uint64_t episodes_at(std::size_t i) const { return episodes_per_y0.empty() ? episodes : episodes_per_y0.at(i); }
  // Throws std::invalid_argument naming what is wrong: no y0, a y0 < 1, a y0 given twice,
  // |x0| > y0 on the axis y0 (no patch reaches the start), episodes < 1 (or episodes_per_y0 not one
  // count >= 1 per y0), max_steps < 1.
  void validate() const;
};

// One y0 of the study.
struct ScalingPoint {
  int y0 = 0;
  stats::Report report;
  double median = 0.0;
  double median_lo = 0.0;
  double median_hi = 0.0;
  double median_se = 0.0;
  double mean = 0.0;
  double mean_se = 0.0;
  double t_s = 0.0;  // NaN when the law's fit failed (t_s_note says why)
  double t_s_se = 0.0;
  double b = 0.0;
  std::string t_s_note;
};

// A power-law fit of one statistic; `fit` is absent (and `why` says so) when fewer than
// two y0 have a usable value.
struct StatisticFit {
  std::string statistic;  // median | mean | t_s
  std::optional<stats::PowerLawFit> fit;
  double exponent_se_scatter = 0.0;  // se * sqrt(max(1, reduced chi-square))
  std::string why;
};

// The slope between consecutive y0, with its standard error from the two points'
// (eval/local_exponent.hpp).
using LocalExponent = eval::LocalExponent;

struct ScalingResult {
  std::string policy;  // the spec with every parameter
  std::string axis = "y0";  // what the points' `y0` are (ScalingOptions::axis)
  int x0 = 0;
  std::vector<ScalingPoint> points;
  StatisticFit median_fit;
  StatisticFit mean_fit;
  StatisticFit t_s_fit;
  std::vector<LocalExponent> local_exponents;  // of the median
  double wall_seconds = 0.0;

  // The headline fit (the median's).
  const StatisticFit& fit() const { return median_fit; }
};

// Runs one evaluation of the study; the default runs it through a batch runner with
// neither checkpoint nor store. A command hands in its own runner's, to resume and record.
using EvaluationRunner = std::function<eval::Evaluation(const eval::Scenario&, const policies::Policy&,
                                                        std::uint64_t episodes, const eval::EvaluatorOptions&)>;

// The scenario of one y0 of the study (options.scenario_at's, when set).
eval::Scenario scaling_scenario(const ScalingOptions& options, int y0);

// Evaluates `policy` at every y0 in the order given (same seed at each) and fits the
// results. `on_point` (if any) is called after each y0 with the points so far, so that a
// caller can save finished work at once. Throws std::invalid_argument as
// ScalingOptions::validate() and the evaluator do.
ScalingResult scaling_study(const ScalingOptions& options, const policies::Policy& policy,
                            const eval::EvaluatorOptions& evaluator,
                            const std::function<void(const ScalingResult&)>& on_point = {},
                            const EvaluationRunner& runner = {});

// Refits the points already in `result` (what scaling_study does after the last y0).
void fit_scaling(ScalingResult& result);

// JSON: {"policy", "x0", ("axis" when it is not "y0"), "runs": [one evaluate-style object per y0, with "y0" and
// "t_s_fit" added], "fit": {statistic, exponent, exponent_se, exponent_se_scatter,
// prefactor, prefactor_se, reduced_chi_square, points, y0_range}, "fits": {"median",
// "mean", "t_s"} of the same shape (null when not fitted), "local_exponents", "wall_seconds"}.
nlohmann::json to_json(const ScalingResult& result);

// The plotting script's scaling.csv (docs/plots/README.md): header, then one row per y0.
void write_scaling_csv_header(std::ostream& out);
void write_scaling_csv_rows(std::ostream& out, const ScalingResult& result);
// scaling_fits.csv: header, then one row per fitted statistic; `paper_exponent` is NaN
// when the paper states none for this policy.
void write_scaling_fits_csv_header(std::ostream& out);
void write_scaling_fits_csv_rows(std::ostream& out, const ScalingResult& result, double paper_exponent);

// A table for people: one row per y0, then the three fits.
void print_scaling_table(std::ostream& out, const ScalingResult& result);

// The paper's exponent for a policy name (passive 3/2, cone 5/4, pruned 7/6), NaN for others.
double paper_scaling_exponent(const std::string& policy_name);

}  // namespace olfsearch::reproduce
