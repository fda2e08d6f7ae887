// SPDX-License-Identifier: BSD-3-Clause
// `olfsearch solve`: a near-optimal policy of the scenario's POMDP (solve/solver.hpp),
// written as a solution file for the `perseus` and `qmdp` policies of `compare` and
// `evaluate` (--solution FILE). One line per iteration on stderr: the vectors and the
// bounds on the optimal mean cost from the first contact.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <unistd.h>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "policies/alpha_vector_solution.hpp"
#include "solve/cassandra_export.hpp"
#include "solve/offset_pomdp.hpp"
#include "solve/solver.hpp"
#include "solve/sweep_graph.hpp"
#include "solve/sweep_relaxation.hpp"

namespace olfsearch::cli {

namespace {

struct SolveCommandOptions {
  ScenarioOptions scenario;
  std::string out;
  std::string checkpoint;
  std::string export_pomdp;
  std::string export_discount = "0.999";
  std::string beliefs = "2000";
  std::string iterations = "200";
  std::string seed = "1";
  std::string threads = "2";
  std::string stranded_cost = "inf";
  std::string time_limit = "600";
  std::string lower_points = "400";
  std::string lower_depth = "0";
  std::string target_gap = "0.0001";
  std::string first_vectors = "blind";
  bool sweep_bound = false;
  bool sweep_at_source = false;
  std::string sweep_margin = "-1";
};

double parse_cost(const std::string& text) {
  if (text == "inf") return std::numeric_limits<double>::infinity();
  const double c = parse_real(text, "--stranded-cost");
  if (c < 0.0) throw UsageError("--stranded-cost must be >= 0 or inf, got " + text);
  return c;
}

std::string percent(double upper, double lower) {
  if (!std::isfinite(upper)) return "n/a";
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << 100.0 * (upper - lower) / upper << "%";
  return os.str();
}

// The lower bound that charges the sweeps (solve/sweep_relaxation.hpp) and, for scale, the
// cone's exact cost in the same model: its policy graph in a box wide enough that its
// moves never clamp an offset.
void report_sweep_bound(const eval::Scenario& scenario, solve::SweepRelaxationOptions options) {
  // On a terminal, one line rewritten in place; logs and pipes get the result alone.
  const bool terminal = isatty(STDERR_FILENO) != 0;
  if (terminal) {
    options.progress = [](const solve::SweepRelaxationProgress& p) {
      std::cerr << "\rsweep bound: " << p.blocks << " blocks, " << p.states << " states, " << p.sources_done << " of "
                << p.sources << " sources, " << std::fixed << std::setprecision(0) << p.seconds << " s"
                << std::defaultfloat << std::flush;
    };
  }
  const auto started = std::chrono::steady_clock::now();
  const solve::SweepRelaxationBound bound = solve::sweep_relaxation_bound(scenario, options);
  if (terminal) std::cerr << "\n";
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const eval::LatticeScenarioConfig config = eval::lattice_scenario_config(scenario.to_json());
  solve::PomdpOptions wide;
  wide.crosswind_margin = 2 * config.resolved_prior_depth() + 2;
  const solve::OffsetPomdp unclamped = solve::make_offset_pomdp(scenario, wide);
  const solve::PolicyGraph graph = solve::sweep_policy_graph(unclamped, scenario, "cone");
  std::ostringstream cost_line;
  cost_line << bound.blocks << " blocks, " << bound.states << " states, margin " << bound.margin << ", "
            << std::setprecision(3) << seconds << " s";
  const std::string cost = cost_line.str();
  if (!options.at_source_only) {
    const double cone = graph.start_value(unclamped);
    std::cout << "lower bound that charges the sweeps (the unclamped lattice, stranding forbidden): "
              << std::setprecision(6) << bound.value << " at the starts (" << cost
              << "); the cone's cost in the same model " << cone << ", x" << std::setprecision(4)
              << cone / bound.value << " the bound\n";
  }
  // The fixed-source protocol: the world's source, whatever the searcher's prior beyond its row.
  const double cone_at_source = graph.value_at_source(unclamped, config.start);
  std::cout << "with the source fixed at the origin, from " << plume::to_string(config.start)
            << ": lower bound " << std::setprecision(6) << bound.at_source << ", the cone's cost " << cone_at_source
            << ", x" << std::setprecision(4) << cone_at_source / bound.at_source << " the bound"
            << (options.at_source_only ? " (" + cost + ")" : std::string()) << "\n";
}

void run_solve(const SolveCommandOptions& o) {
  const eval::Scenario scenario = o.scenario.scenario();
  solve::PomdpOptions pomdp_options;
  pomdp_options.stranded_cost = parse_cost(o.stranded_cost);
  solve::SolveOptions options;
  options.collection.beliefs = parse_unsigned(o.beliefs, "--beliefs", 1);
  options.collection.seed = parse_unsigned(o.seed, "--seed", 0);
  options.max_iterations = parse_unsigned(o.iterations, "--iterations", 1);
  options.threads = static_cast<unsigned>(parse_integer(o.threads, "--threads", 1, 1024));
  options.time_limit_seconds = parse_real(o.time_limit, "--time-limit");
  if (!(options.time_limit_seconds > 0.0)) throw UsageError("--time-limit must be positive");
  options.lower_bound_points = parse_unsigned(o.lower_points, "--lower-points", 0);
  options.lookahead_depth = static_cast<int>(parse_integer(o.lower_depth, "--lower-depth", 0, 30));
  options.target_gap = parse_real(o.target_gap, "--target-gap");
  if (options.target_gap < 0.0) throw UsageError("--target-gap must be >= 0");
  options.checkpoint = o.checkpoint;
  options.validate();
  const double discount = parse_real(o.export_discount, "--export-discount");
  if (!(discount > 0.0 && discount <= 1.0)) throw UsageError("--export-discount must lie in (0, 1]");
  if (o.out.empty() && o.export_pomdp.empty() && !o.sweep_bound) {
    throw UsageError("solve needs --out FILE, --export-pomdp FILE or --sweep-bound");
  }
  solve::SweepRelaxationOptions sweep_options;
  sweep_options.margin = static_cast<int>(parse_integer(o.sweep_margin, "--sweep-margin", -1, 10000));
  if (!o.sweep_bound && sweep_options.margin != -1) throw UsageError("--sweep-margin needs --sweep-bound");
  if (!o.sweep_bound && o.sweep_at_source) throw UsageError("--sweep-at-source needs --sweep-bound");
  sweep_options.at_source_only = o.sweep_at_source;
  if (o.sweep_bound && scenario.world->name() != "lattice") {
    throw UsageError("--sweep-bound needs the lattice world (it charges the sweeps of its rows)");
  }
  if (o.sweep_bound && std::isfinite(pomdp_options.stranded_cost)) {
    throw UsageError("--sweep-bound needs stranding forbidden (--stranded-cost inf): its rule is what a finite cost lifts");
  }
  // Unwritable paths fail before any work.
  for (const std::string* path : {&o.out, &o.export_pomdp}) {
    if (path->empty()) continue;
    std::FILE* probe = std::fopen((*path + ".tmp").c_str(), "wb");
    if (probe == nullptr) throw UsageError("cannot write '" + *path + "'");
    std::fclose(probe);
    std::remove((*path + ".tmp").c_str());
  }

  if (o.first_vectors != "blind" && scenario.world->name() != "lattice") {
    throw UsageError("--first-vectors " + o.first_vectors + " needs the lattice world (a sweep steers by its wind)");
  }
  const solve::OffsetPomdp pomdp = solve::make_offset_pomdp(scenario, pomdp_options);
  std::cerr << "solving " << scenario.describe() << ": " << pomdp.state_count() << " states, " << pomdp.action_count()
            << " moves, " << pomdp.outcome_count() << " outcomes, " << pomdp.starts().size() << " start beliefs\n";
  if (!o.export_pomdp.empty()) {
    solve::export_cassandra(pomdp, o.export_pomdp, discount);
    std::cerr << "wrote " << o.export_pomdp << "\n";
  }
  if (o.sweep_bound) report_sweep_bound(scenario, sweep_options);
  if (o.out.empty()) return;
  const auto progress = [](const solve::IterationReport& r) {
    std::cerr << "iteration " << r.iteration << ": " << r.vectors << " vectors, " << r.backups << " backups, cost in ["
              << std::setprecision(6) << r.lower << ", " << r.upper << "], gap " << percent(r.upper, r.lower) << ", "
              << std::setprecision(3) << r.seconds << " s\n";
  };
  std::optional<solve::PolicyGraph> seed;
  if (o.first_vectors != "blind") {
    seed = solve::sweep_policy_graph(pomdp, scenario, o.first_vectors);
    std::cerr << "first vectors: the policy graph of " << seed->name << ", " << seed->size()
              << " nodes, its cost from the first contact " << std::setprecision(6) << seed->start_value(pomdp) << "\n";
  }
  const solve::SolveResult result = solve::solve_pomdp(pomdp, options, progress, seed ? &*seed : nullptr);
  if (seed && result.resumed_at == 0) {
    std::cerr << "seeded with " << result.first_vectors << " vectors (the blind plan and the graph's best at some belief): "
              << "upper bound " << std::setprecision(6) << result.first_upper << " before the first iteration\n";
  }
  if (result.resumed_at > 0) std::cerr << "resumed from iteration " << result.resumed_at << " of " << o.checkpoint << "\n";
  if (options.lookahead_depth > 0) {
    std::cerr << "lower bound of a " << options.lookahead_depth << "-step lookahead over the belief tree: "
              << std::setprecision(6) << result.lookahead_lower << " at the starts (" << result.lookahead_nodes
              << " beliefs expanded, " << std::setprecision(3) << result.lookahead_seconds << " s)\n";
  }
  policies::write_solution(o.out, result.solution);
  std::cout << "optimal mean cost from the first contact in [" << std::setprecision(6) << result.solution.lower_bound
            << ", " << result.solution.upper_bound << "] (gap "
            << percent(result.solution.upper_bound, result.solution.lower_bound) << "), " << result.beliefs
            << " beliefs, " << result.history.size() << " iterations (" << result.stop_reason << "); wrote " << o.out
            << "\n";
}

}  // namespace

void add_solve_command(CLI::App& app) {
  auto o = std::make_shared<SolveCommandOptions>();
  CLI::App* command = app.add_subcommand("solve", "Solve the scenario's POMDP near-optimally (Perseus, with bounds)");
  add_scenario_options(*command, o->scenario);
  command->add_option("--out", o->out, "Write the solution (alpha vectors) to FILE");
  command->add_option("--checkpoint", o->checkpoint, "Resume from and save to FILE after every iteration");
  command->add_option("--export-pomdp", o->export_pomdp, "Write the POMDP in Cassandra's .pomdp format to FILE");
  command->add_option("--export-discount", o->export_discount, "Discount written to the .pomdp file")->capture_default_str();
  command->add_option("--beliefs", o->beliefs, "Beliefs to collect for the backups")->capture_default_str();
  command->add_option("--iterations", o->iterations, "Most Perseus iterations")->capture_default_str();
  command->add_option("--seed", o->seed, "Seed of the belief collection and of Perseus")->capture_default_str();
  command->add_option("--threads", o->threads, "Worker threads")->capture_default_str();
  command->add_option("--stranded-cost", o->stranded_cost, "Lattice: cost of stranding the source, or inf to forbid it")
      ->capture_default_str();
  command->add_option("--time-limit", o->time_limit, "Seconds of iterations at most")->capture_default_str();
  command->add_option("--lower-points", o->lower_points, "Beliefs that carry the lower bound")->capture_default_str();
  command->add_option("--lower-depth", o->lower_depth,
                      "Bound the optimal cost from below by a lookahead of this many steps over each start's belief "
                      "tree, after the iterations (0: none; up to (moves x outcomes)^depth belief steps)")
      ->capture_default_str();
  command->add_option("--target-gap", o->target_gap, "Stop at this relative gap between the bounds")->capture_default_str();
  command->add_option("--first-vectors", o->first_vectors,
                      "Lattice: Perseus's first vectors, the blind plan's, or also the cone's own policy graph")
      ->check(CLI::IsMember({"blind", "cone"}))
      ->capture_default_str();
  command->add_flag("--sweep-bound", o->sweep_bound,
                    "Lattice: print the lower bound of a searcher told the source but bound to sweep every row that "
                    "can still hold it, and the cone's cost in the same model: over the first contact's belief, and "
                    "with the source where the world puts it");
  command->add_option("--sweep-margin", o->sweep_margin,
                      "Sites crosswind beyond the source row's possible ones where the sweep bound's state space is cut "
                      "(past it a state counts only its distance to the source, which keeps the bound); -1: the prior's "
                      "depth + 2")
      ->capture_default_str();
  command->add_flag("--sweep-at-source", o->sweep_at_source,
                    "With --sweep-bound: only the bound with the source where the world puts it (the states reachable "
                    "from there alone, so farther starts fit)");
  command->callback([o] { run_solve(*o); });
}

}  // namespace olfsearch::cli
