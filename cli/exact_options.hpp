// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The options of the exact evaluator shared by `olfsearch exact` and `olfsearch scaling
// --exact`: the lattice plume it supports (wind increments, patch lifetime) and the
// recursion's pmf horizon and cut (eval/exact_evaluator.hpp). Taken as text and parsed
// strictly, as cli/options.hpp does.

#include <string>

#include <CLI/CLI.hpp>

#include "eval/exact_evaluator.hpp"
#include "plume/plume_params.hpp"

namespace olfsearch::cli {

struct ExactRun {
  plume::PlumeParams wind;
  eval::ExactOptions options;
  bool auto_tmax = true;  // tmax from a first, moments-only pass (eval::default_tmax)
};

struct ExactLatticeOptions {
  std::string wind;  // "pL,p0,pR"; empty: 1/3 each
  std::string decay = "0";
  std::string tmax = "auto";
  std::string cut = "1e-15";
  std::string hit_floor = "1e-20";
  std::string pmf_trim = "1e-12";
  std::string method = "row-sweep";

  // Validated values; throws UsageError naming the option.
  ExactRun resolve() const;
};

// --decay, --tmax, --cut, --hit-floor, --pmf-trim, --method, and --wind unless the command has its own.
void add_exact_lattice_options(CLI::App& command, ExactLatticeOptions& options, bool with_wind = true);

}  // namespace olfsearch::cli
