// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What every experiment of the reproduction (reproduce/reproduction.hpp) shares: the run-wide
// settings, the paper's claims set beside our measurements, and files written so that a
// killed run never leaves half of one (each is written to a temporary name and renamed).

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/evaluator.hpp"
#include "eval/scenario.hpp"
#include "policies/policy.hpp"
#include "run/batch_runner.hpp"

namespace olfsearch::reproduce {

// One claim of the paper beside what we measured.
struct Finding {
  std::string claim;     // e.g. "cone: t_s grows as y0^(5/4)"
  std::string paper;     // what the paper says, e.g. "5/4 = 1.25"
  std::string measured;  // e.g. "1.27 +- 0.02 (median, y0 = 25..800)"
  std::string verdict;   // e.g. "consistent (z = 0.9)", "differs (z = 4.1)", "yes", "no"
};

// What one experiment wrote and found.
struct ExperimentResult {
  std::string name;    // short key, e.g. "fig4"
  std::string title;   // e.g. "Fig. 4: search-time histograms"
  std::string figure;  // the plotting script's figure name (its PNG is figures/<figure>.png)
  std::vector<std::string> files;  // written, relative to the output directory
  std::vector<Finding> findings;
  std::vector<std::string> notes;  // how it was run: sizes, seeds, choices made
  double wall_seconds = 0.0;
};

nlohmann::json to_json(const Finding& finding);
nlohmann::json to_json(const ExperimentResult& result);

// The run-wide settings every experiment takes.
struct ExperimentContext {
  std::filesystem::path out;  // created when absent (on the output process)
  std::uint64_t seed = 1;
  unsigned threads = 0;              // 0: one per hardware thread
  std::ostream* progress = nullptr;  // the evaluator's progress line (a terminal), or none
  std::ostream* log = nullptr;       // one line per finished evaluation, or none
  // What every JSON file of the run carries (the command's version, commit, command line
  // and time: cli/provenance.hpp); empty: nothing.
  nlohmann::json provenance = nlohmann::json::object();

  // The command's batch runner (checkpoint, store); null: one with neither, per call.
  run::BatchRunner* runner = nullptr;

  eval::EvaluatorOptions evaluator_options(const std::string& label) const;
  // Runs episodes 0 .. episodes - 1 through the runner, across the ranks of the job: rank 0
  // runs the experiments and announces each run to the other ranks, which only serve it
  // (run/announced_runs.hpp), so the records are rank 0's alone. Logs one line saying what
  // ran, how fast, with what result.
  eval::Evaluation evaluate(const eval::Scenario& scenario, const policies::Policy& policy, std::uint64_t episodes) const;
  // Writes a line to the log, when there is one.
  void say(const std::string& line) const;
};

// A file of the output directory, written whole or not at all through eval/atomic_file.hpp
// (a temporary beside NAME, renamed to NAME once synced). Only the output process (rank 0)
// writes; elsewhere the text is dropped. Throws OutputFileError (a std::runtime_error)
// naming the file when it cannot be written.
class OutputFile {
 public:
  OutputFile(const std::filesystem::path& directory, std::string name);
  std::ostream& stream() { return text_; }
  // Writes and renames; returns the name (for ExperimentResult::files).
  std::string commit();

 private:
  std::filesystem::path directory_;
  std::string name_;
  std::ostringstream text_;
};

// Writes `json` (indented) as `name` in context.out, with context.provenance; returns the name.
std::string write_json_file(const ExperimentContext& context, const std::string& name, const nlohmann::json& json);

// A number for CSV: the shortest text that reads back exactly; "nan" for NaN (the
// plotting script reads it as a missing value), "inf"/"-inf" for infinities.
std::string csv_number(double value);
// A number for people with `digits` significant digits; "-" when not finite.
std::string format_number(double value, int digits = 3);
// "1.27 +- 0.02" with the error's two significant digits deciding the places.
std::string format_with_error(double value, double error);

// The verdict on a measured value with standard error `se` against the paper's `expected`:
// "consistent (z = 0.9)" when |z| <= 2, "differs (z = 4.1)" otherwise, "not measured"
// for a value or error that is not finite.
std::string compare_verdict(double measured, double se, double expected);

// The found episodes' search times, ascending.
std::vector<double> found_times(const eval::Evaluation& evaluation);

// A policy's name with the parameters that differ from their declared defaults, e.g.
// "pruned:p_c=0.03", "infotaxis": shorter than policies::to_spec, for people.
std::string short_spec(const policies::Policy& policy);

}  // namespace olfsearch::reproduce
