// SPDX-License-Identifier: BSD-3-Clause
#include "reproduce/reproduction.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include "run/announced_runs.hpp"
#include "run/batch_runner.hpp"
#include "run/distributed.hpp"
#include "run/version.hpp"
#include "policies/registry.hpp"

namespace olfsearch::reproduce {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string range_text(const ScalingResult& s) {
  if (s.points.empty()) return "";
  return "y0 = " + std::to_string(s.points.front().y0) + ".." + std::to_string(s.points.back().y0);
}

// scaling.csv, scaling_fits.csv and scaling.json of every study so far.
std::vector<std::string> write_scaling_files(const std::vector<ScalingResult>& studies, const ExperimentContext& context) {
  OutputFile points(context.out, "scaling.csv");
  write_scaling_csv_header(points.stream());
  OutputFile fits(context.out, "scaling_fits.csv");
  write_scaling_fits_csv_header(fits.stream());
  nlohmann::json json = nlohmann::json::array();
  for (const ScalingResult& s : studies) {
    write_scaling_csv_rows(points.stream(), s);
    write_scaling_fits_csv_rows(fits.stream(), s, paper_scaling_exponent(policies::parse_policy_spec(s.policy).name));
    json.push_back(to_json(s));
  }
  return {points.commit(), fits.commit(), write_json_file(context, "scaling.json", json)};
}

std::string fit_text(const StatisticFit& f) {
  if (!f.fit) return f.statistic + ": -";
  return f.statistic + " " + format_with_error(f.fit->exponent, f.exponent_se_scatter);
}

}  // namespace

ExperimentResult scaling_figure(const ScalingFigureOptions& options, const ExperimentContext& context) {
  if (options.studies.empty()) throw std::invalid_argument("the scaling figure needs at least one policy");
  const auto started = std::chrono::steady_clock::now();
  const policies::Registry registry = policies::builtin_registry();
  // Every spec and range is checked before the first episode runs.
  std::vector<std::unique_ptr<policies::Policy>> contenders;
  for (const PolicyScaling& study : options.studies) {
    contenders.push_back(registry.create(study.policy));
    study.options.validate();
  }

  ExperimentResult r;
  r.name = "scaling";
  r.title = "The scaling of the typical search time with y0";
  r.figure = "scaling";
  std::vector<ScalingResult> done;
  for (std::size_t i = 0; i < options.studies.size(); ++i) {
    const PolicyScaling& study = options.studies[i];
    context.say(" scaling of " + short_spec(*contenders[i]) + " over y0 = " +
                std::to_string(study.options.y0.front()) + ".." + std::to_string(study.options.y0.back()));
    ScalingResult result = scaling_study(
        study.options, *contenders[i], context.evaluator_options(""),
        [&](const ScalingResult& partial) {
          std::vector<ScalingResult> so_far = done;
          so_far.push_back(partial);
          r.files = write_scaling_files(so_far, context);
        },
        [&](const eval::Scenario& scenario, const policies::Policy& policy, std::uint64_t episodes, const eval::EvaluatorOptions&) {
          return context.evaluate(scenario, policy, episodes);
        });
    done.push_back(std::move(result));
  }

  std::map<std::string, const ScalingResult*> by_name;
  char text[400];
  for (std::size_t i = 0; i < done.size(); ++i) {
    const ScalingResult& s = done[i];
    const std::string name = contenders[i]->name();
    const std::string label = short_spec(*contenders[i]);
    by_name[name] = &s;
    const double paper = paper_scaling_exponent(name);
    const StatisticFit& f = s.fit();
    double miss_lo = 1.0;
    double miss_hi = 0.0;
    for (const ScalingPoint& p : s.points) {
      miss_lo = std::min(miss_lo, p.report.summary.miss_rate);
      miss_hi = std::max(miss_hi, p.report.summary.miss_rate);
    }
    std::string measured = f.fit ? format_with_error(f.fit->exponent, f.exponent_se_scatter) + " (median, " +
                                       range_text(s) + "); " + fit_text(s.mean_fit) + ", " + fit_text(s.t_s_fit)
                                 : "no fit: " + f.why;
    if (!s.local_exponents.empty()) {
      const LocalExponent& last = s.local_exponents.back();
      measured += "; local " + std::to_string(last.y0_lo) + "-" + std::to_string(last.y0_hi) + ": " +
                  format_with_error(last.exponent, last.exponent_se);
    }
    if (miss_hi > 0.0) {
      std::snprintf(text, sizeof text, "; miss rate %.3g..%.3g", miss_lo, miss_hi);
      measured += text;
    }
    r.findings.push_back({label + ": the typical search time grows as y0^k",
                          std::isfinite(paper) ? "k = " + format_number(paper, 4) +
                                                     (name == "pruned" ? " (7/6)" : name == "cone" ? " (5/4)" : " (3/2)")
                          : name == "max-likelihood" ? "no exponent; \"the same drawbacks\" as passive"
                                                     : "not in the paper",
                          measured,
                          std::isfinite(paper) && f.fit ? compare_verdict(f.fit->exponent, f.exponent_se_scatter, paper)
                                                        : "-"});
    if (!options.studies[i].range_note.empty()) r.notes.push_back(name + ": " + options.studies[i].range_note);
  }
  // The paper's ordering: passive 3/2 > cone 5/4 > pruned 7/6.
  const auto ordered = [&](const std::string& slower, const std::string& faster) {
    const auto a = by_name.find(slower);
    const auto b = by_name.find(faster);
    if (a == by_name.end() || b == by_name.end() || !a->second->fit().fit || !b->second->fit().fit) return;
    const double ka = a->second->fit().fit->exponent;
    const double kb = b->second->fit().fit->exponent;
    const double se = std::hypot(a->second->fit().exponent_se_scatter, b->second->fit().exponent_se_scatter);
    std::snprintf(text, sizeof text, "%s - %s = %s", slower.c_str(), faster.c_str(), format_with_error(ka - kb, se).c_str());
    r.findings.push_back({faster + "'s exponent is below " + slower + "'s",
                          format_number(paper_scaling_exponent(slower) - paper_scaling_exponent(faster), 3), text,
                          ka - kb > 2.0 * se ? "yes" : "not resolved"});
  };
  ordered("passive", "cone");
  ordered("cone", "pruned");
  r.notes.push_back("Each y0 is evaluated from (x0, y0) with the run seed " + std::to_string(context.seed) +
                    "; the headline exponent fits the median (weighted by its order-statistic interval), with the "
                    "error widened by sqrt(reduced chi-square) when the points scatter more than their errors; the "
                    "mean's and the fitted t_s's exponents follow. The local exponent is the slope between the two "
                    "largest y0.");
  for (std::size_t i = 0; i < done.size(); ++i) {
    const ScalingResult& s = done[i];
    std::string episodes;
    std::string y0;
    for (const ScalingPoint& p : s.points) {
      episodes += (episodes.empty() ? "" : "/") + std::to_string(p.report.summary.episodes);
      y0 += (y0.empty() ? "" : "/") + std::to_string(p.y0);
    }
    r.notes.push_back(short_spec(*contenders[i]) + ": " + episodes + " episodes at y0 = " + y0 + ", step limit " +
                      std::to_string(options.studies[i].options.max_steps) + ", " + format_number(s.wall_seconds, 3) +
                      " s");
  }
  r.wall_seconds = seconds_since(started);
  return r;
}

}  // namespace olfsearch::reproduce

namespace olfsearch::reproduce {

namespace {

PolicyScaling study(std::string policy, std::vector<int> y0, std::vector<std::uint64_t> episodes, long max_steps,
                    std::string note = "") {
  PolicyScaling s;
  s.policy = std::move(policy);
  s.options.y0 = std::move(y0);
  if (episodes.size() == 1) {
    s.options.episodes = episodes.front();
  } else {
    s.options.episodes_per_y0 = std::move(episodes);
  }
  s.options.max_steps = max_steps;
  s.range_note = std::move(note);
  return s;
}

const char* kPosteriorNote =
    "a posterior policy updates every live cell of its posterior each step (about 4 y0^2 cells at the start, "
    "the prior being the first contact's cone 2 y0 rows deep), so its y0 range stops where a run would "
    "exceed its share of the budget; censored episodes (the step limit) count as misses and are left out "
    "of the median";

}  // namespace

ReproductionPlan ReproductionPlan::quick() {
  ReproductionPlan p;
  p.name = "quick";
  p.plume.profile_steps = 50000;
  p.trajectories.batch = 21;
  p.histograms.episodes = 5000;
  p.x0.episodes = 1000;
  p.tradeoff.episodes = 2000;
  p.tradeoff.p_c = {0.003, 0.01, 0.03, 0.1};
  p.scaling.studies = {
      study("passive", {25, 50, 100, 200, 400, 800}, {1000}, 4000000),
      study("cone", {25, 50, 100, 200, 400, 800}, {2000}, eval::kDefaultMaxSteps),
      study("pruned", {25, 50, 100, 200, 400, 800}, {2000}, eval::kDefaultMaxSteps),
      study("max-likelihood", {25, 50, 100}, {100, 60, 30}, 5000, kPosteriorNote),
      study("infotaxis", {25, 50, 100}, {60, 30, 12}, 5000, kPosteriorNote),
  };
  p.windy.episodes = 400;
  p.exact.histograms = p.histograms;
  p.exact.tradeoff = p.tradeoff;
  p.exact.y0 = {25, 50, 100};
  p.exact.scaling_medians = true;  // the row sweep's pmf from (0, 100): about a second
  p.exact.scaling_episodes = 1000;
  p.filament.episodes = 1000;
  p.deep_prior.episodes = 3;  // robust-infotaxis on the 800-row prior: about a second an episode
  p.expected_minutes = 1.0;  // measured: 17 s of experiments, 11 s of figures
  return p;
}

ReproductionPlan ReproductionPlan::full() {
  ReproductionPlan p;
  p.name = "full";
  p.plume.profile_steps = 1000000;
  p.trajectories.batch = 101;
  p.histograms.episodes = 20000;
  p.x0.x0 = {0, 4, 8, 12, 16, 20};
  p.x0.episodes = 4000;
  p.tradeoff.episodes = 20000;
  p.tradeoff.p_c = {0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2};
  const std::vector<int> far = {25, 50, 100, 200, 400, 800, 1600, 3200};
  p.scaling.studies = {
      study("passive", far, {4000}, 10000000),
      study("cone", far, {10000}, 1000000),
      study("pruned", far, {10000}, 1000000),
      study("max-likelihood", {25, 50, 100, 200}, {400, 400, 200, 100}, 10000, kPosteriorNote),
      study("infotaxis", {25, 50, 100, 200}, {400, 200, 100, 30}, 10000, kPosteriorNote),
  };
  p.windy.episodes = 4000;
  p.exact.histograms = p.histograms;
  p.exact.tradeoff = p.tradeoff;
  // Moments only: the row sweep's moments take seconds to y0 = 800, but its pmf pass grows
  // as y0^2.5-3 (cone from (0, 400): 21 s of CPU, from (0, 800): 193 s and 2.8 GB; pruned
  // from (0, 400): 39 s and 1.6 GB; docs/performance.md), too much for every run.
  p.exact.y0 = {25, 50, 100, 200, 400, 800};
  p.exact.scaling_episodes = 4000;
  p.filament.episodes = 5000;
  p.deep_prior.episodes = 1000;
  // measured: 17 minutes of experiments, 1 of figures; and the deep-prior figure's, scaled
  // from 500 episodes per start (robust-infotaxis on the 800-row prior: about 1 episode a second)
  p.expected_minutes = 55.0;
  return p;
}

std::string write_run_info(const ReproductionPlan& plan, const ExperimentContext& context) {
  OutputFile file(context.out, "run_info.csv");
  const plume::PlumeParams wind;
  file.stream() << "key,value\n"
                << "diffusivity," << csv_number(wind.diffusivity()) << "\n"
                << "wind," << csv_number(wind.p_left) << ' ' << csv_number(wind.p_stay) << ' '
                << csv_number(wind.p_right) << "\n"
                << "seed," << context.seed << "\n"
                << "plan," << plan.name << "\n"
                << "ranks," << run::process_count() << "\n"
                << "version," << run::olfsearch_version() << "\n";
  return file.commit();
}

namespace {

struct Step {
  std::string name;   // the experiment's ExperimentResult::name, what plan.only names
  std::string title;  // for the log
  std::function<ExperimentResult()> run;
};

std::vector<Step> steps_of(const ReproductionPlan& plan, const ExperimentContext& context) {
  return {
      {"fig1", "Fig. 1 (plume)", [&] { return plume_figure(plan.plume, context); }},
      {"fig2", "Fig. 2 (cone)", [&] { return cone_figure(plan.cone, context); }},
      {"fig3", "Fig. 3 (trajectories)", [&] { return trajectory_figure(plan.trajectories, context); }},
      {"fig4", "Fig. 4 (histograms)", [&] { return histogram_figure(plan.histograms, context); }},
      {"x0", "x0 dependence", [&] { return x0_figure(plan.x0, context); }},
      {"tradeoff", "pruned trade-off", [&] { return tradeoff_figure(plan.tradeoff, context); }},
      {"scaling", "scaling with y0", [&] { return scaling_figure(plan.scaling, context); }},
      {"exact", "exact laws", [&] { return exact_claims(plan.exact, context); }},
      {"windy", "counterturning in open space", [&] { return windy_claims(plan.windy, context); }},
      {"filament", "counterturning on the filament plume", [&] { return filament_claims(plan.filament, context); }},
      {"deep_prior", "Fig. 4 on a deep prior", [&] { return deep_prior_figure(plan.deep_prior, context); }},
  };
}

}  // namespace

std::vector<std::string> ReproductionPlan::experiment_names() {
  // The steps' closures are never called here, so the local plan and context they refer
  // to may end with this function.
  const ReproductionPlan plan;
  const ExperimentContext context;
  std::vector<std::string> names;
  for (const Step& step : steps_of(plan, context)) names.push_back(step.name);
  return names;
}

std::vector<ExperimentResult> reproduce(const ReproductionPlan& plan, const ExperimentContext& context,
                                        const ExperimentDone& done) {
  std::vector<Step> steps;
  for (Step& step : steps_of(plan, context)) {
    if (plan.only.empty() || std::find(plan.only.begin(), plan.only.end(), step.name) != plan.only.end()) {
      steps.push_back(std::move(step));
    }
  }
  const std::vector<std::string> known = ReproductionPlan::experiment_names();
  for (const std::string& name : plan.only) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw std::invalid_argument("no experiment is named '" + name + "' (known: " + list + ")");
    }
  }
  if (!run::is_output_process()) {
    // The experiments' course depends on records only rank 0 holds: the other ranks serve
    // its runs instead of following the experiments.
    std::optional<run::BatchRunner> plain;
    if (context.runner == nullptr) plain.emplace(run::BatchRequest{.command = "reproduce"});
    run::serve_announced_runs(context.runner != nullptr ? *context.runner : *plain, policies::builtin_registry(),
                              context.threads);
    return {};
  }
  write_run_info(plan, context);
  std::vector<ExperimentResult> results;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    context.say("[" + std::to_string(i + 1) + "/" + std::to_string(steps.size()) + "] " + steps[i].title);
    const auto started = std::chrono::steady_clock::now();
    try {
      results.push_back(steps[i].run());
    } catch (const run::BatchError&) {
      throw;  // the checkpoint or the store, which every later experiment would need too
    } catch (const std::exception& e) {
      // A failed experiment is a result too: the others still run, and the report says why.
      ExperimentResult failed;
      failed.name = steps[i].name;
      failed.title = steps[i].title;
      failed.notes.push_back(std::string("failed: ") + e.what());
      failed.wall_seconds = seconds_since(started);
      results.push_back(std::move(failed));
    }
    context.say("    done in " + format_number(results.back().wall_seconds, 3) + " s: " +
                [&] {
                  std::string files;
                  for (const std::string& f : results.back().files) files += (files.empty() ? "" : ", ") + f;
                  return files.empty() ? std::string("no file") : files;
                }());
    write_reproduction_report(results, context, {"Plan: " + plan.name + " (in progress: " + std::to_string(i + 1) +
                                                 " of " + std::to_string(steps.size()) + " experiments done)."});
    if (done) done(results);
  }
  run::announce_end_of_runs();
  return results;
}

}  // namespace olfsearch::reproduce
