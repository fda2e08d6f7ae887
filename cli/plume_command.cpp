// olfsearch plume: a snapshot of the brute-force plume (the paper's Fig. 1) and, as a
// check anyone can read, its profile at one row against the exact law and Eq. 1: a table
// on stdout, CSV (--profile-csv) and JSON (--json) for programs.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include <boost/math/distributions/chi_squared.hpp>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "cli/provenance.hpp"
#include "cli/validators.hpp"
#include "plume/brute_force_plume.hpp"
#include "plume/lattice_law.hpp"
#include "plume/plume_params.hpp"
#include "plume/random.hpp"

namespace olfsearch::cli {

namespace {

struct PlumeOptions {
  int rows = 0;
  std::string csv;
  std::string profile_csv;
  std::string json;
  std::uint64_t seed = kDefaultSeed;
  long steps = 100000;
  std::string wind;  // empty: the default 1/3 each
  double decay = 0.0;
  double stall = 0.0;
};

// The profile at row n: one entry per x where a patch was seen or the exact law is not
// negligible, with the exact law and Eq. 1 when they apply (no stalls).
struct ProfileRow {
  int x = 0;
  long count = 0;
  double empirical = 0.0;
  double std_err = 0.0;
  std::optional<double> exact;
  std::optional<double> eq1;
};

struct ChiSquare {
  double statistic = 0.0;
  int degrees = 0;
  double p_value = 0.0;
};

struct Profile {
  plume::PlumeParams params;
  int row = 0;
  long steps = 0;
  long warm_up = 0;
  std::size_t snapshot_patches = 0;
  std::vector<ProfileRow> rows;
  std::optional<ChiSquare> chi_square;  // against the exact law, when it applies
};

void write_snapshot(const plume::BruteForcePlume& plume, std::ofstream& out,
                    const std::string& path) {
  out << "x,y,dx\n";
  for (const plume::Patch& p : plume.patches()) {
    out << p.site.x << ',' << p.site.y << ',' << p.last_step.x << '\n';
  }
  if (!out) throw UsageError("writing the snapshot to '" + path + "' failed");
}

Profile measure_profile(const PlumeOptions& o, const plume::PlumeParams& params, std::ofstream* snapshot) {
  const int n = o.rows;
  Profile profile;
  profile.params = params;
  profile.row = n;
  profile.steps = o.steps;
  plume::BruteForcePlume plume(params, n, plume::Rng(o.seed));
  plume.warm_up();
  profile.warm_up = plume.time();

  // Each step row n holds a patch released at a different time, so the T counts are
  // independent draws of the stationary law of row n.
  std::vector<long> counts(2 * static_cast<std::size_t>(n) + 1, 0);
  for (long t = 0; t < o.steps; ++t) {
    plume.step();
    for (const plume::Patch& p : plume.patches()) {
      if (p.site.y == n && p.site.x >= -n && p.site.x <= n)
        ++counts[static_cast<std::size_t>(p.site.x + n)];
    }
  }
  profile.snapshot_patches = plume.patches().size();
  if (snapshot != nullptr) write_snapshot(plume, *snapshot, o.csv);

  // With stalls the row holds a random number of patches whose law has no closed form.
  const bool exact_known = params.p_stall == 0.0;
  std::vector<double> exact;
  const double survival = std::pow(1.0 - params.decay, n);
  if (exact_known) {
    exact = plume::LatticeLaw::compute_row(params, n);
    for (double& v : exact) v *= survival;
  }
  const double steps = static_cast<double>(o.steps);
  // Pearson's chi-square of the counts against the exact law: cells expected to see at
  // least 5 patches on their own, the rest (and the steps without a patch in the row,
  // with decay) pooled into one cell, so that the chi-square approximation holds.
  double chi2 = 0.0, pooled_expected = 0.0, pooled_observed = 0.0;
  int cells = 0;
  for (int x = -n; x <= n; ++x) {
    const auto k = static_cast<std::size_t>(x + n);
    const double e = exact_known ? exact[k] : 0.0;
    const double c = static_cast<double>(counts[k]);
    if (exact_known) {
      if (e * steps >= 5.0) {
        chi2 += (c - e * steps) * (c - e * steps) / (e * steps);
        ++cells;
      } else {
        pooled_expected += e * steps;
        pooled_observed += c;
      }
    }
    if (counts[k] == 0 && e < 1e-6) continue;  // the empty tails
    ProfileRow row;
    row.x = x;
    row.count = counts[k];
    row.empirical = c / steps;
    row.std_err = std::sqrt(row.empirical * (1.0 - row.empirical) / steps);
    if (exact_known) {
      row.exact = e;
      row.eq1 = survival * plume::gaussian_eq1(params, x, n);
    }
    profile.rows.push_back(row);
  }
  if (!exact_known) return profile;
  long in_row = 0;
  for (long c : counts) in_row += c;
  pooled_expected += steps - std::accumulate(exact.begin(), exact.end(), 0.0) * steps;
  pooled_observed += steps - static_cast<double>(in_row);
  if (pooled_expected > 0.0) {
    chi2 += (pooled_observed - pooled_expected) * (pooled_observed - pooled_expected) / pooled_expected;
    ++cells;
  }
  if (cells >= 2) {
    const boost::math::chi_squared law(cells - 1);
    profile.chi_square = ChiSquare{chi2, cells - 1, boost::math::cdf(boost::math::complement(law, chi2))};
  }
  return profile;
}

void print_profile(const Profile& p, const PlumeOptions& o, std::ostream& out) {
  const bool exact_known = p.params.p_stall == 0.0;
  out << "# brute-force plume, rows 0.." << p.row << ", wind pL,p0,pR = " << p.params.p_left << ','
      << p.params.p_stay << ',' << p.params.p_right << ", decay " << p.params.decay << ", stall "
      << p.params.p_stall << ", seed " << o.seed << '\n'
      << "# profile at row y = " << p.row << " over " << p.steps << " steps after a warm-up of "
      << p.warm_up << " steps; snapshot of " << p.snapshot_patches << " patches"
      << (o.csv.empty() ? std::string(" (not written: use --csv FILE)") : " written to " + o.csv)
      << '\n';
  out << std::setw(6) << "x" << std::setw(10) << "count" << std::setw(13) << "empirical"
      << std::setw(12) << "std.err";
  if (exact_known) out << std::setw(14) << "exact P_y(x)" << std::setw(13) << "Eq. 1";
  out << '\n';
  out << std::setprecision(4);
  for (const ProfileRow& r : p.rows) {
    out << std::setw(6) << r.x << std::setw(10) << r.count << std::setw(13) << r.empirical << std::setw(12)
        << r.std_err;
    if (r.exact) out << std::setw(14) << *r.exact << std::setw(13) << *r.eq1;
    out << '\n';
  }
  if (!exact_known) {
    out << "# with p_stall > 0 the exact law and Eq. 1 do not apply: empirical profile only\n";
    return;
  }
  if (p.chi_square) {
    out << "# chi-square of the counts against the exact law: " << p.chi_square->statistic << " on "
        << p.chi_square->degrees << " degrees of freedom, p-value " << p.chi_square->p_value << '\n';
  }
}

// x,count,empirical,std_err,exact,eq1; the last two empty where they do not apply.
void write_profile_csv(const Profile& p, std::ostream& out) {
  out << "x,count,empirical,std_err,exact,eq1\n" << std::setprecision(17);
  for (const ProfileRow& r : p.rows) {
    out << r.x << ',' << r.count << ',' << r.empirical << ',' << r.std_err << ',';
    if (r.exact) out << *r.exact << ',' << *r.eq1;
    else out << ',';
    out << '\n';
  }
}

nlohmann::json profile_json(const Profile& p, const PlumeOptions& o) {
  nlohmann::json rows = nlohmann::json::array();
  for (const ProfileRow& r : p.rows) {
    rows.push_back({{"x", r.x},
                    {"count", r.count},
                    {"empirical", r.empirical},
                    {"std_err", r.std_err},
                    {"exact", r.exact ? nlohmann::json(*r.exact) : nlohmann::json()},
                    {"eq1", r.eq1 ? nlohmann::json(*r.eq1) : nlohmann::json()}});
  }
  nlohmann::json j = {{"row", p.row},
                      {"wind", {p.params.p_left, p.params.p_stay, p.params.p_right}},
                      {"decay", p.params.decay},
                      {"p_stall", p.params.p_stall},
                      {"seed", o.seed},
                      {"steps", p.steps},
                      {"warm_up", p.warm_up},
                      {"snapshot_patches", p.snapshot_patches},
                      {"profile", std::move(rows)}};
  j["chi_square"] = p.chi_square ? nlohmann::json{{"statistic", p.chi_square->statistic},
                                                  {"degrees_of_freedom", p.chi_square->degrees},
                                                  {"p_value", p.chi_square->p_value}}
                                 : nlohmann::json();
  return j;
}

void run_plume(const PlumeOptions& o, const CommandContext& context, std::ostream& out) {
  plume::PlumeParams params;
  if (!o.wind.empty()) params = plume::parse_wind(o.wind);
  params.decay = o.decay;
  params.p_stall = o.stall;
  params.validate();
  if (params.p_stall >= 1.0)
    throw UsageError("--stall must be below 1: with 1 no patch ever leaves the source");

  // Opened first, so that an unwritable path is refused before the run, not after it.
  std::ofstream csv;
  if (!o.csv.empty()) {
    csv.open(o.csv);
    if (!csv) throw UsageError("cannot write the snapshot to '" + o.csv + "'");
  }
  const auto profile_csv = open_output(o.profile_csv, "--profile-csv");
  const auto json = open_output(o.json, "--json");

  const Profile profile = measure_profile(o, params, o.csv.empty() ? nullptr : &csv);
  print_profile(profile, o, out);
  if (profile_csv) {
    write_profile_csv(profile, *profile_csv);
    close_output(*profile_csv, o.profile_csv);
  }
  if (json) {
    *json << json_document(context, "plume", nlohmann::json::array({profile_json(profile, o)})).dump(2) << "\n";
    close_output(*json, o.json);
  }
}

}  // namespace

void add_plume_command(CLI::App& app, const CommandContext& context) {
  auto options = std::make_shared<PlumeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plume",
      "Run the brute-force plume to stationarity: snapshot (--csv) and the profile at row N");
  cmd->add_option("--rows", options->rows,
                  "Rows 0..N downwind of the source (1..100000); the profile is at row N")
      ->required()
      ->transform(count_in(1, 100000));
  cmd->add_option(
      "--csv", options->csv,
      "Write the stationary snapshot: one line per patch, columns x,y,dx (dx = its last x step)");
  cmd->add_option("--profile-csv", options->profile_csv,
                  "Write the profile at row N to FILE: x,count,empirical,std_err,exact,eq1 (the last two empty "
                  "with stalls)");
  cmd->add_option("--json", options->json,
                  "Write the profile at row N, its settings and the chi-square against the exact law to FILE");
  cmd->add_option("--seed", options->seed, "Seed of the plume's random stream")
      ->capture_default_str()
      ->transform(unsigned_in(0, std::numeric_limits<std::uint64_t>::max()));
  cmd->add_option("--steps", options->steps, "Time steps averaged for the profile at row N")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000'000));
  cmd->add_option("--wind", options->wind,
                  "Probabilities of the x increments -1,0,+1 as pL,p0,pR (default 1/3 each)")
      ->check(wind_text());
  cmd->add_option("--decay", options->decay, "Probability that a patch disappears in a step")
      ->capture_default_str()
      ->check(real_in(0.0, 1.0));
  cmd->add_option(
         "--stall", options->stall,
         "Probability that a patch does not advance downwind in a step (y-velocity fluctuations)")
      ->capture_default_str()
      ->check(real_in(0.0, 1.0));
  cmd->callback([options, &context] { run_plume(*options, context, std::cout); });
}

}  // namespace olfsearch::cli
