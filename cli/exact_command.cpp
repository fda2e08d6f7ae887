// SPDX-License-Identifier: BSD-3-Clause
// `olfsearch exact`: the exact law of cone, pruned or passive from one start
// (eval/exact_evaluator.hpp); a table on stdout, JSON and the pmf as CSV on request.
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "cli/provenance.hpp"
#include "eval/exact_evaluator.hpp"
#include "cli/exact_options.hpp"
#include "policies/registry.hpp"

namespace olfsearch::cli {

namespace {

struct ExactCommandOptions {
  std::string policy;
  std::string start;
  ExactLatticeOptions lattice;
  std::string json;
  std::string csv;
};

void print_law(std::ostream& out, const eval::ExactLaw& law) {
  char line[512];
  const auto print = [&](const char* label, const std::string& value) { out << "  " << label << value << "\n"; };
  const auto fmt = [&](const char* f, double v) {
    std::snprintf(line, sizeof line, f, v);
    return std::string(line);
  };
  print("P(found)        ", fmt("%.15g", static_cast<double>(law.found)));
  print("P(miss)         ", fmt("%.6g", law.miss_rate()));
  print("E[T | found]    ", fmt("%.6f", law.mean()) + (law.unresolved > 0 || law.skipped > 0 ? "  in [" + fmt("%.6f", law.mean_lower()) +
                                                                                ", " + fmt("%.6f", law.mean_upper()) + "]"
                                                                          : std::string()));
  print("std(T | found)  ", fmt("%.6f", law.std()));
  if (law.has_pmf()) {
    print("median, p10, p90 ", fmt("%.0f", law.median()) + ", " + fmt("%.0f", law.quantile(0.1)) + ", " +
                                   fmt("%.0f", law.quantile(0.9)));
    print("P(T > tmax)     ", fmt("%.3g", static_cast<double>(law.beyond_tmax())) + "  (tmax " +
                                  std::to_string(law.tmax) + ")");
  }
  print("unresolved      ", fmt("%.3g", static_cast<double>(law.unresolved)) + "  (cut " +
                                fmt("%.3g", static_cast<double>(law.cut)) + "; pmf " +
                                fmt("%.3g", static_cast<double>(law.pmf_unresolved)) + ")");
  print("skipped         ", fmt("%.3g", static_cast<double>(law.skipped)) + "  (hit floor " +
                                fmt("%.3g", law.hit_floor) + ")");
  print("rounding        ", fmt("%.3g", static_cast<double>(law.rounding)) + "  (" + law.recursion + ")");
  print("cost            ", fmt("%.3f", law.cost.seconds) + " s, " + std::to_string(law.cost.vertices) + " vertices, " +
                                std::to_string(law.cost.contact_sites) + " contact sites, " + std::to_string(law.cost.legs) + " legs, " +
                                fmt("%.1f", law.cost.peak_megabytes) + " MB");
}

void run_exact(const ExactCommandOptions& o, const CommandContext& context) {
  const auto policy = context.registry.create(o.policy);
  const plume::Site start = parse_site(o.start, "--start");
  if (start.y < 1) throw UsageError("--start must lie downwind of the source at (0,0), i.e. Y >= 1, got " + o.start);
  const ExactRun run = o.lattice.resolve();
  const plume::LatticeWorld world(run.wind, start);
  // Refuse a policy without a fixed path before any file is opened.
  (void)eval::exact_strategy(*policy, world);
  refuse_shared_paths({{"--json", o.json}, {"--csv", o.csv}});
  const auto json = open_output(o.json, "--json");
  const auto csv = open_output(o.csv, "--csv");
  const eval::ExactLaw law = run.auto_tmax ? eval::exact_law_with_pmf(*policy, world, run.options)
                                           : eval::exact_law(*policy, world, run.options);
  std::cout << law.policy << " from " << plume::to_string(start) << ", exact law\n";
  print_law(std::cout, law);
  if (json) {
    *json << json_document(context, "exact", nlohmann::json::array({eval::to_json(law)})).dump(2) << "\n";
  }
  if (csv) {
    eval::write_pmf_csv(*csv, law);
  }
  close_outputs({json.get(), csv.get()});
}

}  // namespace

void add_exact_command(CLI::App& app, const CommandContext& context) {
  auto options = std::make_shared<ExactCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "exact", "The exact search-time law of cone, pruned or passive by dynamic programming (no Monte Carlo)");
  command->add_option("--policy", options->policy, "cone, pruned[:p_c=..] or passive")->required();
  command->add_option("--start", options->start, "Start X,Y (downwind of the source at 0,0: Y >= 1)")->required();
  add_exact_lattice_options(*command, options->lattice);
  command->add_option("--json", options->json,
                      "Write {method: exact, found, miss_rate, search_time, pdf, unresolved, cost, ...} to FILE");
  command->add_option("--csv", options->csv, "Write the pmf (t, pmf, cdf_found) to FILE");
  command->callback([options, &context] { run_exact(*options, context); });
}

}  // namespace olfsearch::cli
