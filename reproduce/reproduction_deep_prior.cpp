// SPDX-License-Identifier: BSD-3-Clause
// Fig. 4 on a prior that does not know the distance (reproduce/reproduction_deep_prior.hpp).
#include "reproduce/reproduction_deep_prior.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <set>
#include <stdexcept>
#include <vector>

#include "policies/registry.hpp"
#include "stats/report.hpp"
#include "stats/statistics.hpp"

namespace olfsearch::reproduce {

void DeepPriorFigureOptions::validate() const {
  if (starts.empty() || policies.empty() || prior_depths.empty()) {
    throw std::invalid_argument("the deep-prior figure needs at least one start, one policy and one prior depth");
  }
  if (episodes < 1) throw std::invalid_argument("the deep-prior figure needs at least one episode");
  std::set<int> seen;
  for (const int depth : prior_depths) {
    if (depth < 0) {
      throw std::invalid_argument("the deep-prior figure's prior depths must be >= 0 (0: 2 y0), got " +
                                  std::to_string(depth));
    }
    if (!seen.insert(depth).second) {
      throw std::invalid_argument("the deep-prior figure's prior depth " + std::to_string(depth) + " is given twice");
    }
  }
}

namespace {

std::string site_text(plume::Site s) { return "(" + std::to_string(s.x) + ", " + std::to_string(s.y) + ")"; }

// The prior's two kinds, as the CSV files name them: a depth fixed for every start, or
// the scenario's default 2 y0.
std::string prior_kind(int depth) { return depth > 0 ? "fixed" : "2y0"; }

// For people: "prior 800 rows (every start)" or "prior 2 y0 = 100 rows".
std::string prior_text(int depth, int rows) {
  return depth > 0 ? "prior " + std::to_string(rows) + " rows (every start)"
                   : "prior 2 y0 = " + std::to_string(rows) + " rows";
}

std::string misses_text(const stats::MissCounts& m) {
  std::string out;
  const auto add = [&](std::uint64_t n, const char* cause) {
    if (n > 0) out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + cause;
  };
  add(m.stranded, "stranded");
  add(m.step_limit, "step limit");
  add(m.gave_up, "gave up");
  add(m.error, "error");
  return out.empty() ? "none" : out;
}

// One policy from one start under one prior.
struct Cell {
  std::string label;  // short_spec: the name, with the parameters that differ from the defaults
  std::string spec;   // every parameter's value
  bool reads_posterior = false;
  plume::Site start;
  int depth = 0;  // as asked: 0 is 2 y0
  int rows = 0;   // the scenario's resolved depth
  stats::Report report;
};

std::string cell_text(const Cell& c) {
  const stats::Summary& s = c.report.summary;
  char text[400];
  std::snprintf(text, sizeof text, "mean %s [%s, %s], median %s; misses %llu of %llu = %.4f [%.4f, %.4f] (%s)",
                format_number(s.search_time.mean, 4).c_str(), format_number(s.search_time.mean_ci.lo, 4).c_str(),
                format_number(s.search_time.mean_ci.hi, 4).c_str(), format_number(s.search_time.median, 4).c_str(),
                static_cast<unsigned long long>(s.misses.total()), static_cast<unsigned long long>(s.episodes),
                s.miss_rate, s.miss_rate_ci.lo, s.miss_rate_ci.hi, misses_text(s.misses).c_str());
  return text;
}

// The files of every cell so far, so that a long run killed midway keeps what it measured.
std::vector<std::string> write_files(const std::vector<Cell>& cells, const DeepPriorFigureOptions& options,
                                     const ExperimentContext& context) {
  OutputFile histograms(context.out, "deep_prior_histograms.csv");
  histograms.stream() << "policy,start_x,start_y,prior,prior_depth,bin_lo,bin_hi,count,density\n";
  OutputFile summary(context.out, "deep_prior_summary.csv");
  summary.stream() << "policy,start_x,start_y,prior,prior_depth,episodes,found,mean,mean_lo,mean_hi,median,"
                      "miss_rate,miss_lo,miss_hi,stranded,step_limit,gave_up,error\n";
  OutputFile episodes(context.out, "deep_prior_episodes.csv");
  episodes.stream() << "policy,start_x,start_y,prior,prior_depth,index,seed,steps,status\n";
  nlohmann::json runs = nlohmann::json::array();
  for (const Cell& c : cells) {
    const std::string where = c.label + ',' + std::to_string(c.start.x) + ',' + std::to_string(c.start.y) + ',' +
                              prior_kind(c.depth) + ',' + std::to_string(c.rows) + ',';
    const stats::Summary& s = c.report.summary;
    const stats::Histogram& h = s.log_pdf;
    for (std::size_t i = 0; i < h.counts.size(); ++i) {
      if (!(h.bin_edges[i] > 0.0)) continue;  // a log axis has no room for t = 0
      histograms.stream() << where << csv_number(h.bin_edges[i]) << ',' << csv_number(h.bin_edges[i + 1]) << ','
                          << h.counts[i] << ',' << csv_number(h.density[i]) << '\n';
    }
    summary.stream() << where << s.episodes << ',' << s.found << ',' << csv_number(s.search_time.mean) << ','
                     << csv_number(s.search_time.mean_ci.lo) << ',' << csv_number(s.search_time.mean_ci.hi) << ','
                     << csv_number(s.search_time.median) << ',' << csv_number(s.miss_rate) << ','
                     << csv_number(s.miss_rate_ci.lo) << ',' << csv_number(s.miss_rate_ci.hi) << ','
                     << s.misses.stranded << ',' << s.misses.step_limit << ',' << s.misses.gave_up << ','
                     << s.misses.error << '\n';
    for (const eval::EpisodeRecord& e : c.report.evaluation.records) {
      episodes.stream() << where << e.index << ',' << e.seed << ',' << e.steps << ',' << eval::to_string(e.status)
                        << '\n';
    }
    nlohmann::json entry = to_json(c.report);
    entry["prior"] = prior_kind(c.depth);
    entry["prior_depth"] = c.rows;
    entry["policy_label"] = c.label;
    runs.push_back(std::move(entry));
  }
  std::vector<std::string> specs;
  for (const Cell& c : cells) {
    if (std::find(specs.begin(), specs.end(), c.spec) == specs.end()) specs.push_back(c.spec);
  }
  const nlohmann::json json = {{"episodes", options.episodes}, {"seed", context.seed},
                               {"max_steps", options.max_steps}, {"prior_depths", options.prior_depths},
                               {"policies", specs},           {"runs", runs}};
  return {histograms.commit(), summary.commit(), episodes.commit(), write_json_file(context, "deep_prior.json", json)};
}

// On common episodes the paired difference is the sharper comparison: the steps `reference`
// took minus the steps `other` took, episode by episode, over the episodes both found.
struct PairedDifference {
  std::size_t pairs = 0;
  double mean = 0.0;
  stats::Interval ci;  // Student t, 95%
};
PairedDifference paired_difference(const eval::Evaluation& reference, const eval::Evaluation& other) {
  std::vector<double> differences;
  for (std::size_t i = 0; i < reference.records.size() && i < other.records.size(); ++i) {
    const eval::EpisodeRecord& a = reference.records[i];
    const eval::EpisodeRecord& b = other.records[i];
    if (a.index != b.index) throw std::logic_error("deep-prior figure: the runs' records are not the same episodes");
    if (a.found() && b.found()) differences.push_back(static_cast<double>(a.steps - b.steps));
  }
  PairedDifference d;
  d.pairs = differences.size();
  if (differences.empty()) return d;
  double sum = 0.0;
  for (const double x : differences) sum += x;
  d.mean = sum / static_cast<double>(differences.size());
  d.ci = stats::mean_interval(differences);
  return d;
}

std::string paired_verdict(const PairedDifference& d) {
  if (d.pairs < 2) return "not measured (fewer than 2 episodes found by both)";
  if (d.ci.lo > 0.0) return "faster (paired 95% interval above 0)";
  if (d.ci.hi < 0.0) return "slower (paired 95% interval below 0)";
  return "not resolved (paired 95% interval holds 0)";
}

void add_findings(const std::vector<Cell>& cells, ExperimentResult& r) {
  for (const Cell& c : cells) {
    r.findings.push_back({c.label + " from " + site_text(c.start) + ", " + prior_text(c.depth, c.rows),
                          "- (not in the paper)", cell_text(c), "-"});
  }
  const auto find = [&](const std::string& label, plume::Site start, int depth) -> const Cell* {
    for (const Cell& c : cells) {
      if (c.label == label && c.start == start && c.depth == depth) return &c;
    }
    return nullptr;
  };
  char text[400];
  // Every policy against cone, which never misses, on the same episodes.
  for (const Cell& c : cells) {
    const Cell* cone = find("cone", c.start, c.depth);
    if (cone == nullptr || &c == cone) continue;
    const stats::Summary& s = c.report.summary;
    const stats::Summary& k = cone->report.summary;
    const PairedDifference d = paired_difference(cone->report.evaluation, c.report.evaluation);
    std::snprintf(text, sizeof text,
                  "mean %s vs %s: %.2fx cone's speed; cone's steps minus its, episode by episode: %s [%s, %s] "
                  "over %zu found by both; misses %llu vs %llu of %llu",
                  format_number(s.search_time.mean, 4).c_str(), format_number(k.search_time.mean, 4).c_str(),
                  k.search_time.mean / s.search_time.mean, format_number(d.mean, 3).c_str(),
                  format_number(d.ci.lo, 3).c_str(), format_number(d.ci.hi, 3).c_str(), d.pairs,
                  static_cast<unsigned long long>(s.misses.total()), static_cast<unsigned long long>(k.misses.total()),
                  static_cast<unsigned long long>(s.episodes));
    r.findings.push_back({c.label + " against cone from " + site_text(c.start) + ", " + prior_text(c.depth, c.rows) +
                              ", same episodes",
                          "-", text, paired_verdict(d)});
  }
  // What a known distance buys: each policy's deepest fixed prior against the 2 y0 one.
  for (const Cell& known : cells) {
    if (known.depth != 0) continue;
    const Cell* deep = nullptr;
    for (const Cell& c : cells) {
      if (c.label == known.label && c.start == known.start && c.depth > 0 && (deep == nullptr || c.depth > deep->depth)) {
        deep = &c;
      }
    }
    if (deep == nullptr) continue;
    if (!known.reads_posterior) {
      // A policy that reads only the contact must not see the prior at all: the same
      // episodes give the same records.
      const bool same = known.report.evaluation.records == deep->report.evaluation.records;
      r.findings.push_back({known.label + " from " + site_text(known.start) + " reads only the contact: the same "
                                "records under the " + std::to_string(deep->rows) + "-row and the 2 y0 prior",
                            "-", same ? "identical records" : "the records differ", same ? "yes" : "no"});
      continue;
    }
    const stats::Summary& d = deep->report.summary;
    const stats::Summary& k = known.report.summary;
    const PairedDifference p = paired_difference(deep->report.evaluation, known.report.evaluation);
    std::snprintf(text, sizeof text,
                  "mean %s -> %s (steps saved, episode by episode: %s [%s, %s] over %zu found under both), misses "
                  "%.4f -> %.4f (%s -> %s)",
                  format_number(d.search_time.mean, 4).c_str(), format_number(k.search_time.mean, 4).c_str(),
                  format_number(p.mean, 3).c_str(), format_number(p.ci.lo, 3).c_str(), format_number(p.ci.hi, 3).c_str(),
                  p.pairs, d.miss_rate, k.miss_rate, misses_text(d.misses).c_str(), misses_text(k.misses).c_str());
    r.findings.push_back({known.label + " from " + site_text(known.start) + ": prior " + std::to_string(deep->rows) +
                              " rows -> 2 y0 = " + std::to_string(known.rows) + " rows (what a known distance buys)",
                          "-", text, paired_verdict(p)});
  }
}

}  // namespace

ExperimentResult deep_prior_figure(const DeepPriorFigureOptions& options, const ExperimentContext& context) {
  options.validate();
  const auto started = std::chrono::steady_clock::now();
  const policies::Registry registry = policies::builtin_registry();
  // Every spec and scenario is checked before the first episode runs.
  std::vector<std::unique_ptr<policies::Policy>> contenders;
  for (const std::string& spec : options.policies) contenders.push_back(registry.create(spec));
  std::vector<eval::Scenario> scenarios;
  std::vector<eval::LatticeScenarioConfig> configs;
  for (const int depth : options.prior_depths) {
    for (const plume::Site start : options.starts) {
      eval::LatticeScenarioConfig config;
      config.start = start;
      config.prior_depth = depth;
      config.max_steps = options.max_steps;
      scenarios.push_back(eval::make_lattice_scenario(config));
      configs.push_back(config);
    }
  }

  ExperimentResult r;
  r.name = "deep_prior";
  r.title = "Fig. 4 on a deep prior: cone, pruned and robust-infotaxis with a prior that does not know the distance";
  r.figure = "deep_prior_histograms";
  std::vector<Cell> cells;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    for (const auto& policy : contenders) {
      Cell cell;
      cell.label = short_spec(*policy);
      cell.spec = policies::to_spec(*policy);
      cell.reads_posterior = policy->needs() == policies::BeliefNeed::posterior;
      cell.start = configs[i].start;
      cell.depth = configs[i].prior_depth;
      cell.rows = configs[i].resolved_prior_depth();
      context.say(" " + cell.label + " from " + site_text(cell.start) + ", " + prior_text(cell.depth, cell.rows));
      cell.report = stats::make_report(context.evaluate(scenarios[i], *policy, options.episodes));
      cells.push_back(std::move(cell));
      r.files = write_files(cells, options, context);
    }
  }
  add_findings(cells, r);

  std::string depths;
  for (const int depth : options.prior_depths) {
    depths += (depths.empty() ? "" : "; then ") +
              (depth > 0 ? std::to_string(depth) + " rows from every start (the searcher is not told the distance)"
                         : std::string("the default 2 y0 (the searcher is told roughly how far the source is)"));
  }
  r.notes.push_back("Priors: " + depths + ".");
  r.notes.push_back(std::to_string(options.episodes) + " episodes per policy, start and prior, run seed " +
                    std::to_string(context.seed) +
                    " (episodes 0.." + std::to_string(options.episodes - 1) +
                    ": the same first contacts for every policy and prior), gauss likelihood, step limit " +
                    std::to_string(options.max_steps) + ".");
  std::string specs;
  for (const auto& policy : contenders) specs += (specs.empty() ? "" : "; ") + policies::to_spec(*policy);
  r.notes.push_back("Policies, with their registry defaults: " + specs + ".");
  r.notes.push_back("Means and medians are over the found episodes; the mean's interval is Student's t at 95%, the "
                    "miss rate's the exact Clopper-Pearson 95% interval; misses by cause. Histograms have log-spaced "
                    "bins, 10 per decade, their density over all episodes (so a policy that misses integrates below 1).");
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return r;
}

}  // namespace olfsearch::reproduce
