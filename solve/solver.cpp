// SPDX-License-Identifier: BSD-3-Clause
#include "solve/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "solve/alpha_set.hpp"
#include "solve/lookahead_bound.hpp"
#include "solve/mdp_bounds.hpp"
#include "solve/perseus.hpp"
#include "solve/sawtooth.hpp"
#include "solve/solve_checkpoint.hpp"

namespace olfsearch::solve {

void SolveOptions::validate() const {
  collection.validate();
  if (max_iterations < 1) throw std::invalid_argument("the solver needs at least one iteration");
  if (!(stall_change >= 0.0)) throw std::invalid_argument("the stall change must be >= 0");
  if (stall_iterations < 1) throw std::invalid_argument("the stall window must be at least one iteration");
  if (!(target_gap >= 0.0)) throw std::invalid_argument("the target gap must be >= 0");
  if (!(time_limit_seconds > 0.0)) throw std::invalid_argument("the time limit must be positive");
  if (threads < 1 || threads > 1024) throw std::invalid_argument("the solver's threads must lie in [1, 1024]");
  if (batch < 1) throw std::invalid_argument("the Perseus batch must be at least 1");
  if (lookahead_depth < 0 || lookahead_depth > 30) {
    throw std::invalid_argument("the lookahead's depth must lie in [0, 30], got " + std::to_string(lookahead_depth));
  }
}

nlohmann::json SolveOptions::to_json() const {
  return {{"solver", "perseus"},
          {"beliefs", collection.beliefs},
          {"collection_steps", collection.max_steps},
          {"seed", collection.seed},
          {"batch", batch},
          {"lower_bound_points", lower_bound_points}};
}

nlohmann::json to_json(const IterationReport& r) {
  return {{"iteration", r.iteration}, {"vectors", r.vectors}, {"backups", r.backups},
          {"upper", r.upper},         {"lower", r.lower},     {"seconds", r.seconds}};
}

IterationReport iteration_report(const nlohmann::json& j) {
  IterationReport r;
  r.iteration = j.at("iteration").get<std::size_t>();
  r.vectors = j.at("vectors").get<std::size_t>();
  r.backups = j.at("backups").get<std::size_t>();
  // JSON has no infinity: a forbidden stranding's bound is written as null.
  r.upper = j.at("upper").is_null() ? INFINITY : j.at("upper").get<double>();
  r.lower = j.at("lower").is_null() ? INFINITY : j.at("lower").get<double>();
  r.seconds = j.at("seconds").get<double>();
  return r;
}

namespace {

struct StartBounds {
  double upper = 0.0;
  double lower = 0.0;
};

StartBounds start_bounds(const OffsetPomdp& pomdp, const AlphaSet& set, const SawtoothBound& lower) {
  StartBounds b;
  Eigen::RowVectorXd scratch;
  std::vector<double> dense(static_cast<std::size_t>(pomdp.state_count()), 0.0);
  for (const auto& s : pomdp.starts()) {
    b.upper += s.weight * set.best(s.belief, scratch).value;
    b.lower += s.weight * lower.at(s.belief, dense);
  }
  return b;
}

}  // namespace

namespace {

// The first vectors: the blind plan, then the seed graph's nodes best at some belief.
AlphaSet first_set(const BlindPlan& plan, const PolicyGraph* seed, const std::vector<Belief>& beliefs) {
  if (seed == nullptr) return AlphaSet(plan.cost, {static_cast<std::uint32_t>(plan.first_action)});
  const std::vector<std::size_t> nodes = nodes_best_at(*seed, beliefs);
  Eigen::MatrixXd columns(plan.cost.size(), static_cast<Eigen::Index>(nodes.size() + 1));
  std::vector<std::uint32_t> actions{static_cast<std::uint32_t>(plan.first_action)};
  columns.col(0) = plan.cost;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    columns.col(static_cast<Eigen::Index>(i + 1)) = seed->vectors.col(static_cast<Eigen::Index>(nodes[i]));
    actions.push_back(seed->actions[nodes[i]]);
  }
  return AlphaSet(columns, std::move(actions));
}

}  // namespace

SolveResult solve_pomdp(const OffsetPomdp& pomdp, const SolveOptions& options, const ProgressSink& progress,
                        const PolicyGraph* seed) {
  options.validate();
  const auto began = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count(); };

  const Eigen::VectorXd corners = mdp_values(pomdp);
  const Eigen::MatrixXd q = qmdp_vectors(pomdp, corners);
  const BlindPlan plan = blind_plan_vector(pomdp, corners);
  if (seed != nullptr && (seed->vectors.rows() != pomdp.state_count() || seed->size() == 0)) {
    throw std::invalid_argument("the seed graph's vectors are not over this POMDP's states");
  }
  const std::vector<Belief> beliefs = collect_beliefs(pomdp, q, options.collection, seed);

  AlphaSet set = first_set(plan, seed, beliefs);
  const std::size_t points = std::min(options.lower_bound_points, beliefs.size());
  SawtoothBound lower(pomdp, corners, std::vector<Belief>(beliefs.begin(), beliefs.begin() + static_cast<std::ptrdiff_t>(points)));

  SolveResult result;
  result.beliefs = beliefs.size();
  std::size_t iteration = 0;
  nlohmann::json settings = options.to_json();
  if (seed != nullptr) settings["first_vectors"] = seed->name;
  if (!options.checkpoint.empty() && std::filesystem::exists(options.checkpoint)) {
    SolveCheckpoint c = read_checkpoint(options.checkpoint);
    if (c.fingerprint != pomdp.fingerprint() || c.settings != settings) {
      throw std::invalid_argument("checkpoint '" + options.checkpoint +
                                  "' belongs to another problem or solver setting; remove it or pick another path");
    }
    if (static_cast<int>(c.vectors.rows()) != pomdp.state_count()) {
      throw std::invalid_argument("checkpoint '" + options.checkpoint + "' holds vectors of another state count");
    }
    set = AlphaSet(c.vectors, std::move(c.actions));
    lower.set_point_values(std::move(c.lower_values));
    iteration = c.iteration;
    result.history = std::move(c.history);
    result.resumed_at = iteration;
  }

  std::vector<double> values = belief_values(beliefs, set, options.threads);
  if (result.resumed_at == 0) {
    result.first_upper = start_bounds(pomdp, set, lower).upper;
    result.first_vectors = set.size();
  }
  std::size_t stalled = 0;
  result.stop_reason = "iteration limit";
  while (iteration < options.max_iterations) {
    const StartBounds before = start_bounds(pomdp, set, lower);
    PerseusIterationStats stats;
    const std::vector<double> previous = values;
    set = perseus_iteration(pomdp, beliefs, set, values, options.collection.seed, iteration, options.threads,
                            options.batch, &stats);
    // The iteration's values are upper estimates for beliefs it set aside early; the next
    // one must compare its backups against the exact V_{n+1}, or it could keep a vector
    // that is worse at its belief.
    values = belief_values(beliefs, set, options.threads);
    lower.sweep(options.threads);
    ++iteration;
    const StartBounds now = start_bounds(pomdp, set, lower);
    IterationReport r{iteration, set.size(), stats.backups, now.upper, now.lower, elapsed()};
    result.history.push_back(r);
    if (progress) progress(r);
    if (!options.checkpoint.empty()) {
      write_checkpoint(options.checkpoint,
                       {pomdp.fingerprint(), settings, iteration, set.columns(), set.actions(), lower.point_values(),
                        result.history});
    }
    // Values settle from the deepest beliefs back to the starts, so the starts' bound can
    // rest for a while and move again: the stall counts iterations in which no belief of
    // the set improved by more than stall_change.
    double rise = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (std::isfinite(previous[i])) rise = std::max(rise, previous[i] - values[i]);
    }
    const bool moved = rise > options.stall_change || !std::isfinite(before.upper);
    stalled = moved ? 0 : stalled + 1;
    if (std::isfinite(now.upper) && now.upper - now.lower <= options.target_gap * now.upper) {
      result.stop_reason = "gap reached";
      break;
    }
    if (stalled >= options.stall_iterations) {
      result.stop_reason = "upper bound settled";
      break;
    }
    if (elapsed() > options.time_limit_seconds) {
      result.stop_reason = "time limit";
      break;
    }
  }

  policies::AlphaVectorSolution& s = result.solution;
  s.fingerprint = pomdp.fingerprint();
  nlohmann::json solver = settings;
  solver["stranded_cost"] = std::isinf(pomdp.stranded_cost()) ? nlohmann::json("inf") : nlohmann::json(pomdp.stranded_cost());
  solver["iterations"] = iteration;
  solver["stop"] = result.stop_reason;
  s.solver = solver.dump();
  s.box = pomdp.box();
  s.moves = pomdp.moves();
  s.sets.push_back({"perseus", set.columns(), set.actions()});
  std::vector<std::uint32_t> q_actions;
  for (int a = 0; a < pomdp.action_count(); ++a) q_actions.push_back(static_cast<std::uint32_t>(a));
  s.sets.push_back({"qmdp", q, q_actions});
  const StartBounds final_bounds = start_bounds(pomdp, set, lower);
  s.upper_bound = final_bounds.upper;
  s.lower_bound = final_bounds.lower;
  if (options.lookahead_depth > 0) {
    const auto started = std::chrono::steady_clock::now();
    std::vector<double> dense(static_cast<std::size_t>(pomdp.state_count()), 0.0);
    result.lookahead_lower = 0.0;
    s.lower_bound = 0.0;
    for (const auto& start : pomdp.starts()) {
      const LookaheadBound tree =
          lookahead_lower_bound(pomdp, corners, start.belief, options.lookahead_depth, options.threads);
      result.lookahead_lower += start.weight * tree.value;
      result.lookahead_nodes += tree.nodes;
      s.lower_bound += start.weight * std::max(tree.value, lower.at(start.belief, dense));
    }
    result.lookahead_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }
  return result;
}

}  // namespace olfsearch::solve
