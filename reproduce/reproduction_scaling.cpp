// SPDX-License-Identifier: BSD-3-Clause
#include "reproduce/reproduction_scaling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <stdexcept>

#include "run/batch_runner.hpp"
#include "stats/fit_pdf.hpp"
#include "reproduce/reproduction_support.hpp"
#include "stats/statistics.hpp"
#include "policies/registry.hpp"

namespace olfsearch::reproduce {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The normal quantile of a two-sided 95% interval: an interval's half width over it is
// the standard error it implies.
constexpr double kZ95 = 1.959963984540054;

std::vector<double> times_of(const std::vector<eval::EpisodeRecord>& records) {
  std::vector<double> times;
  for (const eval::EpisodeRecord& r : records) {
    if (r.found()) times.push_back(static_cast<double>(r.steps));
  }
  return times;
}

ScalingPoint make_point(int y0, stats::Report report) {
  ScalingPoint p;
  p.y0 = y0;
  const stats::SearchTimeStatistics& t = report.summary.search_time;
  p.median = t.count > 0 ? t.median : kNaN;
  p.median_lo = t.count > 0 ? t.median_ci.lo : kNaN;
  p.median_hi = t.count > 0 ? t.median_ci.hi : kNaN;
  p.median_se = (p.median_hi - p.median_lo) / (2.0 * kZ95);
  p.mean = t.count > 0 ? t.mean : kNaN;
  p.mean_se = t.count > 1 ? t.std / std::sqrt(static_cast<double>(t.count)) : kNaN;
  p.t_s = p.t_s_se = p.b = kNaN;
  try {
    const stats::PdfFit fit = stats::fit_search_time_pdf(times_of(report.evaluation.records));
    p.t_s = fit.t_s;
    p.t_s_se = fit.t_s_se;
    p.b = fit.b;
  } catch (const std::exception& e) {
    p.t_s_note = e.what();
  }
  p.report = std::move(report);
  return p;
}

// The usable (y0, value, se) of one statistic; weights only when every se is usable.
StatisticFit fit_statistic(const std::string& name, const std::vector<ScalingPoint>& points,
                           double ScalingPoint::*value, double ScalingPoint::*se) {
  StatisticFit out;
  out.statistic = name;
  std::vector<double> y0;
  std::vector<double> v;
  std::vector<double> e;
  bool all_errors = true;
  for (const ScalingPoint& p : points) {
    const double x = p.*value;
    if (!(std::isfinite(x) && x > 0.0)) continue;
    y0.push_back(p.y0);
    v.push_back(x);
    e.push_back(p.*se);
    if (!(std::isfinite(p.*se) && p.*se > 0.0)) all_errors = false;
  }
  if (y0.size() < 2) {
    out.why = "fewer than two y0 with a " + name;
    return out;
  }
  try {
    const stats::PowerLawFit fit = all_errors ? stats::fit_power_law(y0, v, e) : stats::fit_power_law(y0, v);
    const double inflation = std::isfinite(fit.reduced_chi_square) ? std::max(1.0, fit.reduced_chi_square) : 1.0;
    out.exponent_se_scatter = fit.exponent_se * std::sqrt(inflation);
    out.fit = fit;
    if (!all_errors) out.why = "unweighted: a standard error was missing";
  } catch (const std::exception& error) {
    out.why = error.what();
  }
  return out;
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json fit_json(const StatisticFit& f, const std::vector<ScalingPoint>& points) {
  if (!f.fit) return nullptr;
  const stats::PowerLawFit& p = *f.fit;
  int lo = std::numeric_limits<int>::max();
  int hi = 0;
  for (const ScalingPoint& q : points) {
    lo = std::min(lo, q.y0);
    hi = std::max(hi, q.y0);
  }
  return {{"statistic", f.statistic},
          {"exponent", number(p.exponent)},
          {"exponent_se", number(p.exponent_se)},
          {"exponent_se_scatter", number(f.exponent_se_scatter)},
          {"prefactor", number(p.prefactor)},
          {"prefactor_se", number(p.prefactor_se)},
          {"reduced_chi_square", number(p.reduced_chi_square)},
          {"weighted", p.weighted},
          {"points", p.points},
          {"y0_range", {lo, hi}},
          {"note", f.why}};
}

}  // namespace

void ScalingOptions::validate() const {
  if (y0.empty()) throw std::invalid_argument("a scaling study needs at least one y0");
  std::set<int> seen;
  for (const int y : y0) {
    if (y < 1) throw std::invalid_argument("every y0 must be >= 1 (downwind of the source), got " + std::to_string(y));
    if (!seen.insert(y).second) throw std::invalid_argument("y0 " + std::to_string(y) + " is given twice");
    if (axis == "y0" && std::abs(x0) > y) {
      throw std::invalid_argument("no patch reaches (" + std::to_string(x0) + ", " + std::to_string(y) +
                                  "): |x0| must not exceed y0");
    }
  }
  if (episodes < 1) throw std::invalid_argument("a scaling study needs at least one episode per y0");
  if (!episodes_per_y0.empty()) {
    if (episodes_per_y0.size() != y0.size()) {
      throw std::invalid_argument("a scaling study needs one episode count per y0: " + std::to_string(y0.size()) +
                                  " y0, " + std::to_string(episodes_per_y0.size()) + " counts");
    }
    for (const std::uint64_t n : episodes_per_y0) {
      if (n < 1) throw std::invalid_argument("a scaling study needs at least one episode per y0");
    }
  }
  if (max_steps < 1) throw std::invalid_argument("the step limit must be at least 1");
}

eval::Scenario scaling_scenario(const ScalingOptions& options, int y0) {
  if (options.scenario_at) return options.scenario_at(y0);
  eval::LatticeScenarioConfig config;
  config.wind = options.wind;
  config.start = {options.x0, y0};
  config.likelihood = options.likelihood;
  config.max_steps = options.max_steps;
  return eval::make_lattice_scenario(config);
}

void fit_scaling(ScalingResult& result) {
  result.median_fit = fit_statistic("median", result.points, &ScalingPoint::median, &ScalingPoint::median_se);
  result.mean_fit = fit_statistic("mean", result.points, &ScalingPoint::mean, &ScalingPoint::mean_se);
  result.t_s_fit = fit_statistic("t_s", result.points, &ScalingPoint::t_s, &ScalingPoint::t_s_se);
  std::vector<eval::ScaledValue> medians;
  for (const ScalingPoint& p : result.points) medians.push_back({p.y0, p.median, p.median_se});
  result.local_exponents = eval::local_exponents(std::move(medians));
}

ScalingResult scaling_study(const ScalingOptions& options, const policies::Policy& policy,
                            const eval::EvaluatorOptions& evaluator,
                            const std::function<void(const ScalingResult&)>& on_point,
                            const EvaluationRunner& runner) {
  std::optional<run::BatchRunner> plain;
  if (!runner) plain.emplace(run::BatchRequest{.command = "scaling"});
  options.validate();
  const auto started = std::chrono::steady_clock::now();
  // Every scenario is built (and checked) before the first episode runs.
  std::vector<eval::Scenario> scenarios;
  for (const int y : options.y0) scenarios.push_back(scaling_scenario(options, y));

  ScalingResult result;
  result.policy = policies::to_spec(policy);
  result.x0 = options.x0;
  result.axis = options.axis;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    eval::EvaluatorOptions o = evaluator;
    o.progress_label = result.policy + " " + options.axis + "=" + std::to_string(options.y0[i]);
    const std::uint64_t episodes = options.episodes_at(i);
    eval::Evaluation evaluation = runner ? runner(scenarios[i], policy, episodes, o)
                                         : plain->evaluate(scenarios[i], policy, episodes, o);
    // Off rank 0 of an MPI job a run holds no records (run/distributed.hpp) and makes no point.
    if (evaluation.records.empty()) continue;
    result.points.push_back(make_point(options.y0[i], stats::make_report(std::move(evaluation))));
    fit_scaling(result);
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (on_point) on_point(result);
  }
  return result;
}

nlohmann::json to_json(const ScalingResult& result) {
  nlohmann::json runs = nlohmann::json::array();
  for (const ScalingPoint& p : result.points) {
    nlohmann::json run = to_json(p.report);
    run["y0"] = p.y0;
    run["t_s_fit"] = {{"t_s", number(p.t_s)}, {"t_s_se", number(p.t_s_se)}, {"b", number(p.b)}};
    if (!p.t_s_note.empty()) run["t_s_fit"]["note"] = p.t_s_note;
    runs.push_back(std::move(run));
  }
  nlohmann::json local = nlohmann::json::array();
  for (const LocalExponent& l : result.local_exponents) {
    local.push_back({{"y0", {l.y0_lo, l.y0_hi}}, {"exponent", number(l.exponent)}, {"exponent_se", number(l.exponent_se)}});
  }
  nlohmann::json out = {{"policy", result.policy},
          {"x0", result.x0},
          {"runs", runs},
          {"fit", fit_json(result.fit(), result.points)},
          {"fits",
           {{"median", fit_json(result.median_fit, result.points)},
            {"mean", fit_json(result.mean_fit, result.points)},
            {"t_s", fit_json(result.t_s_fit, result.points)}}},
          {"local_exponents", local},
          {"wall_seconds", result.wall_seconds}};
  if (result.axis != "y0") out["axis"] = result.axis;
  return out;
}

void write_scaling_csv_header(std::ostream& out) {
  out << "policy,y0,x0,episodes,found,miss_rate,median,median_lo,median_hi,mean,mean_se,t_s,t_s_se,b\n";
}

void write_scaling_csv_rows(std::ostream& out, const ScalingResult& result) {
  const std::string name = policies::parse_policy_spec(result.policy).name;
  for (const ScalingPoint& p : result.points) {
    const stats::Summary& s = p.report.summary;
    out << name << ',' << p.y0 << ',' << result.x0 << ',' << s.episodes << ',' << s.found << ','
        << csv_number(s.miss_rate) << ',' << csv_number(p.median) << ',' << csv_number(p.median_lo) << ','
        << csv_number(p.median_hi) << ',' << csv_number(p.mean) << ',' << csv_number(p.mean_se) << ','
        << csv_number(p.t_s) << ',' << csv_number(p.t_s_se) << ',' << csv_number(p.b) << '\n';
  }
}

void write_scaling_fits_csv_header(std::ostream& out) {
  out << "policy,statistic,exponent,exponent_se,exponent_se_scatter,prefactor,reduced_chi_square,points,"
         "paper_exponent\n";
}

void write_scaling_fits_csv_rows(std::ostream& out, const ScalingResult& result, double paper_exponent) {
  const std::string name = policies::parse_policy_spec(result.policy).name;
  for (const StatisticFit* f : {&result.median_fit, &result.mean_fit, &result.t_s_fit}) {
    if (!f->fit) continue;
    out << name << ',' << f->statistic << ',' << csv_number(f->fit->exponent) << ','
        << csv_number(f->fit->exponent_se) << ',' << csv_number(f->exponent_se_scatter) << ','
        << csv_number(f->fit->prefactor) << ',' << csv_number(f->fit->reduced_chi_square) << ','
        << f->fit->points << ',' << csv_number(paper_exponent) << '\n';
  }
}

void print_scaling_table(std::ostream& out, const ScalingResult& result) {
  char line[256];
  const bool lattice_axis = result.axis == "y0";
  out << result.policy << (lattice_axis ? " from x0 = " + std::to_string(result.x0) : " against " + result.axis)
      << ":\n";
  std::snprintf(line, sizeof line, "%7s %9s %9s %10s %21s %18s %18s\n", result.axis.substr(0, 7).c_str(), "episodes", "miss", "median",
                "median 95% CI", "mean +- se", "t_s +- se");
  out << line;
  for (const ScalingPoint& p : result.points) {
    const stats::Summary& s = p.report.summary;
    const std::string ci = "[" + format_number(p.median_lo, 5) + ", " + format_number(p.median_hi, 5) + "]";
    std::snprintf(line, sizeof line, "%7d %9llu %9.4f %10s %21s %18s %18s\n", p.y0,
                  static_cast<unsigned long long>(s.episodes), s.miss_rate, format_number(p.median, 5).c_str(),
                  ci.c_str(), format_with_error(p.mean, p.mean_se).c_str(),
                  format_with_error(p.t_s, p.t_s_se).c_str());
    out << line;
  }
  // The paper's exponents are those of the lattice's distance y0.
  const double paper =
      lattice_axis ? paper_scaling_exponent(policies::parse_policy_spec(result.policy).name) : std::nan("");
  for (const StatisticFit* f : {&result.median_fit, &result.mean_fit, &result.t_s_fit}) {
    out << "  fit of the " << f->statistic << (f == &result.median_fit ? " (the headline `fit`)" : "") << ": ";
    if (!f->fit) {
      out << "none (" << f->why << ")\n";
      continue;
    }
    out << "exponent " << format_with_error(f->fit->exponent, f->fit->exponent_se) << " (scatter-based se "
        << format_number(f->exponent_se_scatter, 2) << ", reduced chi-square "
        << format_number(f->fit->reduced_chi_square, 3) << "), prefactor " << format_number(f->fit->prefactor, 4);
    if (std::isfinite(paper)) out << "; paper " << format_number(paper, 4);
    out << "\n";
  }
  if (!result.local_exponents.empty()) {
    out << "  local exponents of the median:";
    for (const LocalExponent& l : result.local_exponents) {
      out << " " << l.y0_lo << "-" << l.y0_hi << ": " << format_with_error(l.exponent, l.exponent_se) << ";";
    }
    out << "\n";
  }
}

double paper_scaling_exponent(const std::string& policy_name) {
  if (policy_name == "passive") return 1.5;
  if (policy_name == "cone") return 1.25;
  if (policy_name == "pruned") return 7.0 / 6.0;
  return kNaN;
}

}  // namespace olfsearch::reproduce
