// SPDX-License-Identifier: BSD-3-Clause
#include "reproduce/reproduction_support.hpp"

#include "plume/numbers.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "run/announced_runs.hpp"
#include "run/atomic_file.hpp"
#include "run/distributed.hpp"
#include "stats/statistics.hpp"
#include "policies/registry.hpp"

namespace olfsearch::reproduce {

nlohmann::json to_json(const Finding& f) {
  return {{"claim", f.claim}, {"paper", f.paper}, {"measured", f.measured}, {"verdict", f.verdict}};
}

nlohmann::json to_json(const ExperimentResult& r) {
  nlohmann::json findings = nlohmann::json::array();
  for (const Finding& f : r.findings) findings.push_back(to_json(f));
  return {{"name", r.name},   {"title", r.title},       {"figure", r.figure},
          {"files", r.files}, {"findings", findings}, {"notes", r.notes},
          {"wall_seconds", r.wall_seconds}};
}

eval::EvaluatorOptions ExperimentContext::evaluator_options(const std::string& label) const {
  eval::EvaluatorOptions o;
  o.seed = seed;
  o.threads = threads;
  o.progress = run::is_output_process() ? progress : nullptr;
  o.progress_label = label;
  return o;
}

eval::Evaluation ExperimentContext::evaluate(const eval::Scenario& scenario, const policies::Policy& policy,
                                       std::uint64_t episodes) const {
  const std::string spec = short_spec(policy);
  std::optional<run::BatchRunner> plain;
  if (runner == nullptr) plain.emplace(run::BatchRequest{.command = "reproduce"});
  const eval::Evaluation evaluation =
      run::evaluate_announced(runner != nullptr ? *runner : *plain, scenario, policy, episodes, evaluator_options(spec));
  const stats::Summary s = stats::summarise(evaluation.records);
  const std::string start = scenario.config.contains("start") ? scenario.config["start"].dump() : "";
  say("  " + spec + " from " + start + ": " + std::to_string(s.found) + "/" + std::to_string(s.episodes) +
      " found, median " + format_number(s.search_time.median, 4) + ", mean " +
      format_number(s.search_time.mean, 4) + " steps (" + format_number(evaluation.wall_seconds, 2) + " s)");
  return evaluation;
}

void ExperimentContext::say(const std::string& line) const {
  if (log != nullptr && run::is_output_process()) *log << line << std::endl;
}

OutputFile::OutputFile(const std::filesystem::path& directory, std::string name)
    : directory_(directory), name_(std::move(name)) {}

std::string OutputFile::commit() {
  if (!run::is_output_process()) return name_;
  std::error_code ignored;
  std::filesystem::create_directories(directory_, ignored);
  run::AtomicFile out(directory_ / name_);
  out << text_.str();
  out.commit();
  return name_;
}

std::string write_json_file(const ExperimentContext& context, const std::string& name, const nlohmann::json& json) {
  // An object gains the provenance keys; a list becomes {provenance..., "results": list},
  // the shape of every command's JSON output.
  nlohmann::json document = json;
  if (!context.provenance.empty()) {
    if (!document.is_object()) document = {{"results", std::move(document)}};
    for (const auto& [key, value] : context.provenance.items()) document[key] = value;
  }
  OutputFile file(context.out, name);
  // NaN has no JSON spelling; nlohmann writes null for it.
  file.stream() << document.dump(2) << "\n";
  return file.commit();
}

std::string csv_number(double value) { return plume::shortest(value); }

std::string format_number(double value, int digits) {
  if (!std::isfinite(value)) return "-";
  char buffer[48];
  // Whole numbers of steps read better without an exponent.
  if (std::abs(value) >= 1e3 && std::abs(value) < 1e9) {
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  }
  return buffer;
}

std::string format_with_error(double value, double error) {
  if (!std::isfinite(value)) return "-";
  if (!std::isfinite(error) || error <= 0.0) return format_number(value, 4);
  // Two significant digits of the error decide the decimal places of both.
  const int places = std::clamp(1 - static_cast<int>(std::floor(std::log10(error))), 0, 8);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f ± %.*f", places, value, places, error);
  return buffer;
}

std::string compare_verdict(double measured, double se, double expected) {
  if (!std::isfinite(measured) || !std::isfinite(se) || se <= 0.0) return "not measured";
  const double z = (measured - expected) / se;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%s (z = %+.1f)", std::abs(z) <= 2.0 ? "consistent" : "differs", z);
  return buffer;
}

std::vector<double> found_times(const eval::Evaluation& evaluation) {
  std::vector<double> times;
  for (const eval::EpisodeRecord& r : evaluation.records) {
    if (r.found()) times.push_back(static_cast<double>(r.steps));
  }
  std::sort(times.begin(), times.end());
  return times;
}

std::string short_spec(const policies::Policy& policy) {
  std::string spec = policy.name();
  char separator = ':';
  for (const policies::ParameterSpec& p : policy.parameters().specs()) {
    const double value = policy.get(p.name);
    if (value == p.default_value) continue;
    spec += separator + p.name + "=" + csv_number(value);
    separator = ',';
  }
  return spec;
}

}  // namespace olfsearch::reproduce
