// SPDX-License-Identifier: BSD-3-Clause
// evaluate / compare / scaling / tune, as the CLI's commands of the same names: the same
// library calls, the same defaults, and the report as the CLI's JSON (eval/report's
// to_json) with each run's per-episode records added as numpy columns ("records").
//
// The GIL is released while the library runs a library policy, so its threads run in
// parallel; a policy written in Python runs on one thread, this one, holding the GIL
// (its report says threads: 1, and asking for more warns).
#include <cstdint>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "run/distributed.hpp"
#include "eval/evaluator.hpp"
#include "stats/report.hpp"
#include "reproduce/reproduction_scaling.hpp"
#include "run/batch_runner.hpp"
#include "run/results_store.hpp"
#include "stats/survival_estimator.hpp"
#include "tune/tune_report.hpp"
#include "tune/tuner.hpp"
#include "policies/registry.hpp"
#include "python/bindings.hpp"

namespace olfsearch::python {

namespace {

// The batch options every call shares, checked as the CLI checks them.
struct Batch {
  std::uint64_t episodes = 1000;
  std::uint64_t seed = 1;
  unsigned threads = 0;
  py::object rollouts;  // "auto" or a count
  py::object db;        // None or a path
  py::object checkpoint = py::none();  // None or a path

  eval::EvaluatorOptions evaluator(const policies::Policy& policy) const {
    if (episodes < 1) throw std::invalid_argument("episodes must be at least 1");
    if (threads > 1024)
      throw std::invalid_argument("threads must lie in [0, 1024], got " + std::to_string(threads));
    eval::EvaluatorOptions o;
    o.seed = seed;
    o.threads = threads;
    o.progress_label = policy.name();
    if (is_python_policy(policy)) {
      if (threads > 1) {
        PyErr_WarnEx(
            PyExc_UserWarning,
            ("policy '" + policy.name() + "' is written in Python and runs on one thread").c_str(),
            1);
        if (PyErr_Occurred()) throw py::error_already_set();
      }
      o.threads = 1;
    }
    return o;
  }

  // As the CLI's --rollouts: "auto" runs as many as episodes when the scenario's
  // posterior is exact (the isotropic model), none otherwise.
  std::uint64_t rollout_count(const eval::Scenario& scenario) const {
    if (py::isinstance<py::str>(rollouts) && rollouts.cast<std::string>() == "auto") {
      const bool exact = scenario.belief && scenario.belief->exact();
      return exact && run::process_count() == 1 ? episodes : 0;
    }
    if (!py::isinstance<py::int_>(rollouts) || rollouts.cast<long long>() < 0) {
      throw std::invalid_argument("rollouts expects 'auto' or a whole number >= 0, got " +
                                  std::string(py::repr(rollouts)));
    }
    const auto n = rollouts.cast<std::uint64_t>();
    if (n > 0 && !scenario.belief)
      throw std::invalid_argument("rollouts needs a world that offers a posterior");
    return n;
  }
};

// Runs the library with the GIL released, unless the policy is written in Python.
template <class F>
auto run_library(const policies::Policy& policy, F&& f) {
  if (is_python_policy(policy)) {
    auto result = f();
    rethrow_python_interrupt(policy);
    return result;
  }
  py::gil_scoped_release release;
  return f();
}

stats::Report run_report(run::BatchRunner& runner, const eval::Scenario& scenario,
                         const policies::Policy& policy, const Batch& batch) {
  const eval::EvaluatorOptions options = batch.evaluator(policy);
  const std::uint64_t rollouts = batch.rollout_count(scenario);
  return run_library(policy, [&] {
    stats::Report report =
        stats::make_report(runner.evaluate(scenario, policy, batch.episodes, options));
    if (rollouts > 0) {
      stats::RolloutOptions o;
      o.seed = options.seed;
      o.threads = options.threads;
      report.rollouts =
          stats::summarise_rollouts(stats::run_rollouts(scenario, policy, rollouts, o), o.tolerance);
    }
    return report;
  });
}

py::dict report_to_python(const stats::Report& report) {
  py::dict out = to_python(stats::to_json(report));
  out["records"] = records_to_numpy(report.evaluation.config.policy, report.evaluation.records);
  return out;
}

// The runner's store errors as the store's own (olfsearch.ResultsStoreError, an OSError),
// as ResultsStore raises them; its checkpoint errors stay RuntimeError.
template <class F>
auto store_errors_as_results_store_error(F&& f) {
  try {
    return f();
  } catch (const run::BatchError& e) {
    if (e.source == run::BatchError::Source::store) throw run::ResultsStoreError(e.what());
    throw;
  }
}

std::string optional_path(const py::object& path) { return path.is_none() ? "" : std::string(py::str(path)); }

// The command's batch runner (run/batch_runner.hpp), as the CLI's --checkpoint and --db:
// both opened (and so checked) before any episode runs; the checkpoint resumes only the
// same call's runs.
std::unique_ptr<run::BatchRunner> open_runner(const std::string& command, const std::string& call,
                                              const eval::Scenario& scenario,
                                              const std::vector<std::shared_ptr<policies::Policy>>& policies,
                                              const Batch& batch) {
  std::vector<eval::RunConfig> runs;
  for (const auto& p : policies) runs.push_back(run::planned_run(scenario, *p, batch.episodes, batch.seed));
  return store_errors_as_results_store_error([&] {
    return std::make_unique<run::BatchRunner>(run::BatchRequest{.command = command,
                                                                .job = {{"runs", runs}},
                                                                .checkpoint = optional_path(batch.checkpoint),
                                                                .store = optional_path(batch.db),
                                                                .command_line = call});
  });
}

std::string call_text(const std::string& function, const py::object& policy, const Batch& batch,
                      const py::dict& options) {
  std::ostringstream text;
  text << "olfsearch." << function << "(" << std::string(py::repr(policy));
  for (const auto& [key, value] : options)
    text << ", " << std::string(py::str(key)) << "=" << std::string(py::repr(value));
  text << ", episodes=" << batch.episodes << ", seed=" << batch.seed << ")";
  return text.str();
}

py::dict evaluate(const py::object& policy_object, const py::object& scenario_object,
                  const Batch& batch, const std::string& world, const py::kwargs& options) {
  const std::shared_ptr<policies::Policy> policy = policy_from(policy_object);
  const eval::Scenario scenario = scenario_from(scenario_object, world, options);
  batch.evaluator(*policy);  // checked before any file is opened
  const auto runner =
      open_runner("evaluate", call_text("evaluate", policy_object, batch, options), scenario, {policy}, batch);
  const stats::Report report = run_report(*runner, scenario, *policy, batch);
  store_errors_as_results_store_error([&] { return runner->record(); });
  return report_to_python(report);
}

py::list compare(const py::object& list, const py::object& scenario_object, const Batch& batch,
                 const std::string& world, const py::kwargs& options) {
  // Every policy is made (and so checked) before the first episode runs.
  std::vector<std::shared_ptr<policies::Policy>> contenders;
  if (py::isinstance<py::str>(list)) {
    for (const std::string& spec : policies::split_policy_list(list.cast<std::string>())) {
      contenders.push_back(policy_from(py::str(spec)));
    }
  } else {
    for (const py::handle p : list) contenders.push_back(policy_from(p));
  }
  if (contenders.empty()) throw std::invalid_argument("compare needs at least one policy");
  const eval::Scenario scenario = scenario_from(scenario_object, world, options);
  for (const auto& p : contenders) batch.evaluator(*p);
  const auto runner = open_runner("compare", call_text("compare", list, batch, options), scenario, contenders, batch);
  std::vector<stats::Report> reports;
  for (const auto& p : contenders) reports.push_back(run_report(*runner, scenario, *p, batch));
  store_errors_as_results_store_error([&] { return runner->record(); });
  py::list out;
  for (const stats::Report& r : reports) out.append(report_to_python(r));
  return out;
}

py::dict scaling(const py::object& policy_object, const std::vector<int>& y0, int x0,
                 const Batch& batch, long max_steps, const std::string& likelihood,
                 const py::object& wind) {
  const auto policy = policy_from(policy_object);
  reproduce::ScalingOptions s;
  s.y0 = y0;
  s.x0 = x0;
  s.episodes = batch.episodes;
  s.max_steps = max_steps;
  s.likelihood = likelihood;
  if (!wind.is_none()) {
    py::dict w;
    w["start"] = py::make_tuple(0, 1);
    w["wind"] = wind;
    s.wind = eval::lattice_scenario_config(make_scenario("lattice", w).config).wind;
  }
  s.validate();
  const eval::EvaluatorOptions evaluator = batch.evaluator(*policy);
  // Every y0's run is planned (and its scenario checked) before the runner opens its files.
  std::vector<eval::RunConfig> planned;
  for (std::size_t i = 0; i < s.y0.size(); ++i) {
    planned.push_back(run::planned_run(reproduce::scaling_scenario(s, s.y0[i]), *policy, s.episodes_at(i), evaluator.seed));
  }
  const std::string call = "olfsearch.scaling(" + std::string(py::repr(policy_object)) + ", " +
                           std::string(py::repr(py::cast(y0))) + ", x0=" + std::to_string(x0) +
                           ", episodes=" + std::to_string(batch.episodes) + ", seed=" + std::to_string(batch.seed) + ")";
  const auto runner = store_errors_as_results_store_error([&] {
    return std::make_unique<run::BatchRunner>(run::BatchRequest{.command = "scaling",
                                                                .job = {{"runs", planned}},
                                                                .checkpoint = optional_path(batch.checkpoint),
                                                                .store = optional_path(batch.db),
                                                                .command_line = call});
  });
  const reproduce::ScalingResult result = run_library(*policy, [&] {
    return reproduce::scaling_study(s, *policy, evaluator, {},
                                    [&](const eval::Scenario& scenario, const policies::Policy& p,
                                        std::uint64_t episodes, const eval::EvaluatorOptions& e) {
                                      return runner->evaluate(scenario, p, episodes, e);
                                    });
  });
  store_errors_as_results_store_error([&] { return runner->record(); });
  py::dict out = to_python(reproduce::to_json(result));
  py::list runs = out["runs"];
  for (std::size_t i = 0; i < result.points.size(); ++i) {
    const eval::Evaluation& e = result.points[i].report.evaluation;
    runs[i]["records"] = records_to_numpy(e.config.policy, e.records);
  }
  return out;
}

std::vector<tune::ParameterRange> ranges_from(const py::object& params) {
  std::vector<tune::ParameterRange> ranges;
  if (py::isinstance<py::str>(params)) {
    ranges.push_back(tune::parse_parameter_range(params.cast<std::string>()));
  } else if (py::isinstance<py::dict>(params)) {
    // {"p_c": (lo, hi)} or {"p_c": (lo, hi, "log")}
    for (const auto& [key, value] : params.cast<py::dict>()) {
      const auto t = value.cast<py::sequence>();
      std::string text = std::string(py::str(key)) + "=" + std::string(py::str(py::float_(t[0]))) +
                         ":" + std::string(py::str(py::float_(t[1])));
      if (t.size() == 3) text += ":" + t[2].cast<std::string>();
      ranges.push_back(tune::parse_parameter_range(text));
    }
  } else {
    for (const py::handle p : params)
      ranges.push_back(tune::parse_parameter_range(p.cast<std::string>()));
  }
  return ranges;
}

py::dict tune(const py::object& policy_object, const py::object& params,
              const py::object& scenario_object, const Batch& batch, const std::string& algorithm,
              int max_evals, const std::string& objective, const py::object& max_miss,
              const std::string& cap_on, std::uint64_t fresh_episodes, bool restarts,
              const std::string& world, const py::kwargs& options) {
  const auto policy = policy_from(policy_object);
  const eval::Scenario scenario = scenario_from(scenario_object, world, options);
  tune::TunerOptions t;
  t.ranges = ranges_from(params);
  t.algorithm = tune::parse_tune_algorithm(algorithm);
  t.statistic = tune::parse_tune_statistic(objective);
  t.max_evaluations = max_evals;
  if (!max_miss.is_none()) {
    t.max_miss = max_miss.cast<double>();
    if (!(t.max_miss >= 0.0 && t.max_miss <= 1.0)) {
      throw std::invalid_argument("max_miss must lie in [0, 1], got " +
                                  std::string(py::repr(max_miss)));
    }
  }
  t.cap_on = tune::parse_cap_on(cap_on);
  t.episodes = batch.episodes;
  t.fresh_episodes = fresh_episodes;
  t.restarts = restarts;
  const eval::EvaluatorOptions evaluator = batch.evaluator(*policy);
  t.seed = evaluator.seed;
  t.threads = evaluator.threads;
  t.validate(*policy);
  // The same request makes the same runs (the next point depends only on the last's
  // episodes), so its checkpoint resumes the search, as the CLI's.
  std::vector<std::string> ranges;
  for (const tune::ParameterRange& r : t.ranges) ranges.push_back(tune::to_string(r));
  const nlohmann::json job = {{"policy", policies::to_spec(*policy)},
                              {"params", ranges},
                              {"algorithm", algorithm},
                              {"max_evaluations", t.max_evaluations},
                              {"objective", objective},
                              {"max_miss", t.max_miss},
                              {"cap_on", cap_on},
                              {"episodes", t.episodes},
                              {"fresh_episodes", t.resolved_fresh_episodes()},
                              {"restarts", t.restarts},
                              {"seed", t.seed},
                              {"scenario", scenario.to_json()}};
  const std::string call = "olfsearch.tune(" + std::string(py::repr(policy_object)) + ", " +
                           std::string(py::repr(params)) + ", episodes=" + std::to_string(batch.episodes) +
                           ", seed=" + std::to_string(batch.seed) + ")";
  const auto runner = store_errors_as_results_store_error([&] {
    return std::make_unique<run::BatchRunner>(run::BatchRequest{.command = "tune",
                                                                .job = job,
                                                                .checkpoint = optional_path(batch.checkpoint),
                                                                .store = optional_path(batch.db),
                                                                .command_line = call});
  });
  const tune::TuneResult result =
      run_library(*policy, [&] { return tune::tune(scenario, *policy, t, *runner); });
  store_errors_as_results_store_error([&] { return runner->record(); });
  if (result.failed()) throw std::runtime_error("the search stopped: " + result.error);
  return to_python(tune::to_json(result));
}

}  // namespace

void bind_evaluation(py::module_& m) {
  m.def(
      "evaluate",
      [](const py::object& policy, const py::object& scenario, std::uint64_t episodes,
         std::uint64_t seed, unsigned threads, const py::object& rollouts, const py::object& db,
         const py::object& checkpoint, const std::string& world, const py::kwargs& options) {
        return evaluate(policy, scenario, {episodes, seed, threads, rollouts, db, checkpoint}, world, options);
      },
      py::arg("policy"), py::arg("scenario") = py::none(), py::kw_only(),
      py::arg("episodes") = 1000, py::arg("seed") = 1, py::arg("threads") = 0,
      py::arg("rollouts") = "auto", py::arg("db") = py::none(), py::arg("checkpoint") = py::none(),
      py::arg("world") = "lattice",
      "Evaluates one policy over episodes 0 .. episodes - 1, as `olfsearch evaluate`: "
      "evaluate(policy='cone', start=(0, 50), episodes=2000, seed=9). Returns the CLI's JSON "
      "report as a dict, "
      "with 'records': the per-episode columns (as the CSV) as numpy arrays. The world's options "
      "(start, wind, "
      "likelihood, ...) are keyword arguments, or pass a Scenario. db: a results store to record "
      "the run in; checkpoint: a file to append finished episodes to and, when it holds this call's "
      "run, resume from (as the CLI's --checkpoint).");
  m.def(
      "compare",
      [](const py::object& policies, const py::object& scenario, std::uint64_t episodes,
         std::uint64_t seed, unsigned threads, const py::object& rollouts, const py::object& db,
         const py::object& checkpoint, const std::string& world, const py::kwargs& options) {
        return compare(policies, scenario, {episodes, seed, threads, rollouts, db, checkpoint}, world, options);
      },
      py::arg("policies"), py::arg("scenario") = py::none(), py::kw_only(),
      py::arg("episodes") = 1000, py::arg("seed") = 1, py::arg("threads") = 0,
      py::arg("rollouts") = "auto", py::arg("db") = py::none(), py::arg("checkpoint") = py::none(),
      py::arg("world") = "lattice",
      "Several policies (a list, or 'a,b:k=v,c') on the same episodes, as `olfsearch compare`; a "
      "list of reports.");
  m.def(
      "scaling",
      [](const py::object& policy, const std::vector<int>& y0, int x0, std::uint64_t episodes,
         std::uint64_t seed, unsigned threads, long max_steps, const std::string& likelihood,
         const py::object& wind, const py::object& db, const py::object& checkpoint) {
        return scaling(policy, y0, x0, {episodes, seed, threads, py::str("auto"), db, checkpoint}, max_steps,
                       likelihood, wind);
      },
      py::arg("policy"), py::arg("y0"), py::kw_only(), py::arg("x0") = 0,
      py::arg("episodes") = 1000, py::arg("seed") = 1, py::arg("threads") = 0,
      py::arg("max_steps") = eval::kDefaultMaxSteps, py::arg("likelihood") = "gauss",
      py::arg("wind") = py::none(), py::arg("db") = py::none(), py::arg("checkpoint") = py::none(),
      "One policy at every y0 and power-law fits of its typical search time, as `olfsearch "
      "scaling`; db and checkpoint as evaluate's.");
  m.def(
      "tune",
      [](const py::object& policy, const py::object& params, const py::object& scenario,
         std::uint64_t episodes, std::uint64_t seed, unsigned threads, const std::string& algorithm,
         int max_evals, const std::string& objective, const py::object& max_miss,
         const std::string& cap_on, std::uint64_t fresh_episodes, bool restarts, const py::object& db,
         const py::object& checkpoint, const std::string& world, const py::kwargs& options) {
        return tune(policy, params, scenario,
                    {episodes, seed, threads, py::str("auto"), db, checkpoint}, algorithm, max_evals,
                    objective, max_miss, cap_on, fresh_episodes, restarts, world, options);
      },
      py::arg("policy"), py::arg("params"), py::arg("scenario") = py::none(), py::kw_only(),
      py::arg("episodes") = 1000, py::arg("seed") = 1, py::arg("threads") = 0,
      py::arg("algorithm") = "sbplx", py::arg("max_evals") = 50, py::arg("objective") = "mean",
      py::arg("max_miss") = py::none(), py::arg("cap_on") = "estimate",
      py::arg("fresh_episodes") = 0, py::arg("restarts") = true, py::arg("db") = py::none(),
      py::arg("checkpoint") = py::none(), py::arg("world") = "lattice",
      "Tunes declared parameters with NLopt, as `olfsearch tune`: params {'p_c': (0.001, 0.1, "
      "'log')} or "
      "['p_c=0.001:0.1:log']. Returns the CLI's tuning report; db and checkpoint as evaluate's.");
}

}  // namespace olfsearch::python
