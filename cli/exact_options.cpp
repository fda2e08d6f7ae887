// SPDX-License-Identifier: BSD-3-Clause
#include "cli/exact_options.hpp"

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/options.hpp"

namespace olfsearch::cli {

ExactRun ExactLatticeOptions::resolve() const {
  ExactRun run;
  try {
    if (!wind.empty()) run.wind = plume::parse_wind(wind);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--wind: ") + e.what());
  }
  run.wind.decay = parse_real(decay, "--decay");
  if (!(run.wind.decay >= 0.0 && run.wind.decay < 1.0)) {
    throw UsageError("--decay is a probability per step in [0, 1), got " + decay);
  }
  if (tmax == "auto") {
    run.auto_tmax = true;
  } else {
    run.auto_tmax = false;
    run.options.tmax = static_cast<long>(parse_integer(tmax, "--tmax", 0, 1'000'000'000));
  }
  const double c = parse_real(cut, "--cut");
  if (!(c >= 0.0 && c < 1.0)) throw UsageError("--cut must lie in [0, 1), got " + cut);
  run.options.cut = c;
  const double f = parse_real(hit_floor, "--hit-floor");
  if (!(f >= 0.0 && f < 1.0)) throw UsageError("--hit-floor must lie in [0, 1), got " + hit_floor);
  run.options.hit_floor = f;
  const double trim = parse_real(pmf_trim, "--pmf-trim");
  if (!(trim >= 0.0 && trim < 1.0)) throw UsageError("--pmf-trim must lie in [0, 1), got " + pmf_trim);
  run.options.pmf_trim = trim;
  try {
    run.options.method = eval::parse_exact_method(method);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--method: ") + e.what());
  }
  return run;
}

void add_exact_lattice_options(CLI::App& command, ExactLatticeOptions& options, bool with_wind) {
  if (with_wind) command.add_option("--wind", options.wind, "Wind increments pL,p0,pR (default 1/3 each)");
  command.add_option("--decay", options.decay, "Probability that a patch disappears per step (finite lifetime)")
      ->capture_default_str();
  command
      .add_option("--tmax", options.tmax,
                  "Horizon of the exact pmf: auto (mean + 12 std from a first pass), 0 (moments only) or a step count")
      ->capture_default_str();
  command
      .add_option("--cut", options.cut,
                  "Drop probability mass below this (reported as unresolved, which bounds every number); 0: none")
      ->capture_default_str();
  command
      .add_option("--hit-floor", options.hit_floor,
                  "cone/pruned: do not follow contacts at sites whose hit probability is below this (what that "
                  "ignores is reported as skipped, a two-sided bound); 0: follow all")
      ->capture_default_str();
  command
      .add_option("--pmf-trim", options.pmf_trim,
                  "With a pmf: trim each vertex's arrival-time pmf of its two tails up to this fraction of its "
                  "mass (reported in pmf_unresolved, which bounds every pmf entry and quantile); 0: none")
      ->capture_default_str();
  command
      .add_option("--method", options.method,
                  "cone/pruned: row-sweep (every path's contacts of a row in one sweep) or per-contact (each "
                  "path contact by contact, the slower reference); the same law")
      ->check(CLI::IsMember(std::vector<std::string>{"row-sweep", "per-contact"}))
      ->capture_default_str();
}

}  // namespace olfsearch::cli
