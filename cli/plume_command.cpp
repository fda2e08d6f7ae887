// SPDX-License-Identifier: BSD-3-Clause
// olfsearch plume: a snapshot of the brute-force plume (the paper's Fig. 1) and, as a
// check anyone can read, its profile at one row against the exact law and Eq. 1: a table
// on stdout, CSV (--profile-csv) and JSON (--json) for programs.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "cli/provenance.hpp"
#include "cli/stateful_options.hpp"
#include "cli/validators.hpp"
#include "eval/filament_scenario.hpp"
#include "plume/brute_force_plume.hpp"
#include "plume/filament_movie.hpp"
#include "plume/movie_file.hpp"
#include "plume/lattice_law.hpp"
#include "plume/numbers.hpp"
#include "plume/plume_params.hpp"
#include "plume/random.hpp"
#include "stats/chi_square.hpp"

namespace olfsearch::cli {

namespace {

// Numbers checked by the parser (cli/validators.hpp); the filament plume's options are
// text checked by cli/stateful_options.hpp, as on every command that runs that world.
struct PlumeOptions {
  int rows = 0;  // given or not: rows_flag
  std::string csv;
  std::string profile_csv;
  std::string json;
  std::uint64_t seed = kDefaultSeed;
  long steps = 100000;
  std::string wind;  // empty: the default 1/3 each
  double decay = 0.0;
  double stall = 0.0;
  // `--model filament --movie FILE`: record the filament plume as a movie instead.
  std::string model = "lattice";
  int frames = 200;
  StatefulPlumeOptions filament;
  const CLI::Option* rows_flag = nullptr;
};

// The profile at row n: one entry per x where a patch was seen or the exact law is not
// negligible, with the exact law and Eq. 1 where they apply (no stalls).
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
  long batch_steps = 0;                 // with stalls: the batch-means error's batches
};

// Patch moves a run may make: a few minutes of one core (a move is a few random draws).
constexpr double kMaxPatchMoves = 2e10;
// Batches of the batch-means standard error with stalls: counts of nearby steps are
// correlated (a stalled patch stays in the row), the means of long batches are not.
constexpr int kBatches = 32;
// A batch must span this many mean stall lengths 1 / (1 - p_stall) for its mean to be
// nearly independent of the next one's.
constexpr double kStallLengthsPerBatch = 20.0;

// The movie for plots without an HDF5 reader: per cell (x, y from the source), the first
// frame's concentration and the mean over the frames.
void write_frames_csv(const plume::Movie& movie, run::AtomicFile& out) {
  out << "x,y,first,mean\n";
  for (int row = 0; row < movie.rows; ++row) {
    for (int column = 0; column < movie.columns; ++column) {
      double sum = 0.0;
      for (int f = 0; f < movie.frames; ++f) sum += movie.at(f, row, column);
      out << column - movie.source[0] << ',' << row - movie.source[1] << ',' << movie.at(0, row, column) << ','
          << sum / movie.frames << '\n';
    }
  }
}

// Records `frames` frames of the filament plume over its arena into an HDF5 movie.
void run_filament_movie(const PlumeOptions& o, std::ostream& out) {
  if (o.rows_flag->count() > 0 || !o.wind.empty()) {
    throw UsageError("--rows and --wind belong to the lattice plume; --model filament writes --movie FILE");
  }
  if (o.filament.movie.empty()) throw UsageError("--model filament here writes a movie: give --movie FILE");
  for (const CLI::Option* f : o.filament.posterior_flags) {
    if (f != nullptr && f->count() > 0) {
      throw UsageError(f->get_name() + " sets a posterior's likelihood; the plume command has none");
    }
  }
  if (!o.profile_csv.empty() || !o.json.empty()) {
    throw UsageError("--profile-csv and --json write the lattice plume's profile; --model filament writes --movie FILE");
  }
  const int frames = o.frames;
  const std::uint64_t seed = o.seed;
  StatefulPlumeOptions options = o.filament;
  options.movie.clear();
  const eval::FilamentScenarioConfig c = options.filament_config();
  const plume::Arena arena = c.arena();
  const long cells = static_cast<long>(arena.hi.x - arena.lo.x + 1) * (arena.hi.y - arena.lo.y + 1);
  if (cells * frames > (1L << 30)) throw UsageError("the movie would hold more than 2^30 values; fewer --frames");
  refuse_shared_paths({{"--csv", o.csv}, {"--movie", o.filament.movie}});
  // Opened first, so that an unwritable path is refused before the run, not after it.
  const auto csv = open_output(o.csv, "--csv");
  plume::Rng rng(seed);
  const plume::Movie movie = plume::record_filament_movie(c.plume, arena, frames, rng);
  if (csv) {
    write_frames_csv(movie, *csv);
    csv->prepare();  // a full disk refuses the CSV before the movie replaces its old file
  }
  try {
    plume::write_movie(movie, o.filament.movie);
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("--movie: ") + e.what());
  }
  if (csv) close_output(*csv, o.csv);
  out << "filament plume movie: " << movie.frames << " frames of " << movie.columns << " x " << movie.rows
      << " cells of " << movie.grid_spacing << " m, " << movie.frame_interval << " s apart, source at cell ("
      << movie.source[0] << ", " << movie.source[1] << "), seed " << seed << "; written to " << o.filament.movie
      << '\n';
}

void write_snapshot(const plume::BruteForcePlume& plume, run::AtomicFile& out) {
  out << "x,y,dx\n";
  for (const plume::Patch& p : plume.patches()) {
    out << p.site.x << ',' << p.site.y << ',' << p.last_step.x << '\n';
  }
}

std::string scientific(double value, int digits = 2) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

// Refuses a run whose work no machine finishes in minutes: the stationary plume holds
// about 1 / (1 - p_stall) patches per row, each moved at every step, and the warm-up
// lasts about as long as a patch takes to cross the rows, (rows + 1) / (1 - p_stall).
// Checked in floating point before any count of steps is formed, so that p_stall a hair
// below 1 cannot overflow one.
void refuse_endless_run(const plume::PlumeParams& params, int rows, long steps) {
  const double patches = (rows + 1.0) / (1.0 - params.p_stall);
  const double moves = patches * (patches + static_cast<double>(steps));
  if (moves > kMaxPatchMoves) {
    throw UsageError("--stall " + scientific(params.p_stall, 16) + " with --rows " + std::to_string(rows) +
                     " and --steps " + std::to_string(steps) + " needs about " + scientific(moves) +
                     " patch moves, beyond the limit of " + scientific(kMaxPatchMoves) +
                     " (minutes of CPU): lower --stall, --rows or --steps");
  }
  if (params.p_stall > 0.0) {
    const double needed = kBatches * kStallLengthsPerBatch / (1.0 - params.p_stall);
    if (static_cast<double>(steps) < needed) {
      throw UsageError("--stall " + scientific(params.p_stall, 16) + " needs --steps of at least " +
                       std::to_string(static_cast<long>(std::ceil(needed))) +
                       " for a standard error: a stalled patch stays about 1 / (1 - p_stall) steps in a row, "
                       "and the error comes from " + std::to_string(kBatches) + " batches each " +
                       std::to_string(static_cast<int>(kStallLengthsPerBatch)) + " times that long");
    }
  }
}

// The batch-means standard error of a mean over kBatches equal batches.
double batch_means_error(const std::vector<long>& batch_counts, double batch_steps) {
  double mean = 0.0;
  for (const long c : batch_counts) mean += static_cast<double>(c) / batch_steps;
  mean /= kBatches;
  double square = 0.0;
  for (const long c : batch_counts) {
    const double d = static_cast<double>(c) / batch_steps - mean;
    square += d * d;
  }
  return std::sqrt(square / (kBatches - 1.0) / kBatches);
}

// Pearson's chi-square of the counts against the exact law (stats/chi_square.hpp), with
// the steps that found no patch in the row (with decay) as one more cell.
std::optional<ChiSquare> chi_square_against(const std::vector<long>& counts, const std::vector<double>& exact,
                                            double steps) {
  std::vector<double> observed, expected;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    observed.push_back(static_cast<double>(counts[k]));
    expected.push_back(exact[k] * steps);
  }
  const long in_row = std::accumulate(counts.begin(), counts.end(), 0L);
  observed.push_back(steps - static_cast<double>(in_row));
  expected.push_back(std::max(0.0, steps - std::accumulate(exact.begin(), exact.end(), 0.0) * steps));
  const stats::ChiSquareTest test = stats::pearson_chi_square(observed, expected);
  if (test.dof < 1) return std::nullopt;
  return ChiSquare{test.statistic, test.dof, test.p_value};
}

plume::PlumeParams lattice_params(const PlumeOptions& o) {
  plume::PlumeParams params;
  if (!o.wind.empty()) params = plume::parse_wind(o.wind);
  params.decay = o.decay;
  params.p_stall = o.stall;
  params.validate();
  if (params.p_stall >= 1.0)
    throw UsageError("--stall must be below 1: with 1 no patch ever leaves the source");
  return params;
}

// Runs the plume to stationarity, then counts the patches of row n over `steps` steps.
// Without stalls, each step row n holds a patch released at a different time, so the counts
// are independent draws of the stationary law of row n. With stalls a cell may hold several
// patches, and the same one for several steps: the profile is the mean number of patches
// per step, its error from batch means.
Profile measure_profile(const PlumeOptions& o, const plume::PlumeParams& params, run::AtomicFile* snapshot) {
  const int n = o.rows;
  Profile profile;
  profile.params = params;
  profile.row = n;
  profile.steps = o.steps;
  plume::BruteForcePlume plume(params, n, plume::Rng(o.seed));
  plume.warm_up();
  profile.warm_up = plume.time();

  const bool stalls = params.p_stall > 0.0;
  const std::size_t width = 2 * static_cast<std::size_t>(n) + 1;
  std::vector<long> counts(width, 0);
  std::vector<std::vector<long>> batch_counts(stalls ? width : 0, std::vector<long>(kBatches, 0));
  const long batch_steps = o.steps / kBatches;
  profile.batch_steps = batch_steps;
  for (long t = 0; t < o.steps; ++t) {
    plume.step();
    const auto batch = static_cast<std::size_t>(std::min<long>(t / std::max(batch_steps, 1L), kBatches - 1));
    for (const plume::Patch& p : plume.patches()) {
      if (p.site.y == n && p.site.x >= -n && p.site.x <= n) {
        const auto k = static_cast<std::size_t>(p.site.x + n);
        ++counts[k];
        if (stalls && t < batch_steps * kBatches) ++batch_counts[k][batch];
      }
    }
  }
  profile.snapshot_patches = plume.patches().size();
  if (snapshot != nullptr) write_snapshot(plume, *snapshot);

  // With stalls the row holds a random number of patches whose law has no closed form.
  std::vector<double> exact;
  const double survival = std::pow(1.0 - params.decay, n);
  if (!stalls) {
    exact = plume::LatticeLaw::compute_row(params, n);
    for (double& v : exact) v *= survival;
  }
  const double steps = static_cast<double>(o.steps);
  for (int x = -n; x <= n; ++x) {
    const auto k = static_cast<std::size_t>(x + n);
    const double e = stalls ? 0.0 : exact[k];
    if (counts[k] == 0 && e < 1e-6) continue;  // the empty tails
    ProfileRow row;
    row.x = x;
    row.count = counts[k];
    row.empirical = static_cast<double>(counts[k]) / steps;
    row.std_err = stalls ? batch_means_error(batch_counts[k], static_cast<double>(batch_steps))
                         : std::sqrt(row.empirical * (1.0 - row.empirical) / steps);
    if (!stalls) {
      row.exact = e;
      row.eq1 = survival * plume::gaussian_eq1(params, x, n);
    }
    profile.rows.push_back(row);
  }
  if (!stalls) profile.chi_square = chi_square_against(counts, exact, steps);
  return profile;
}

void print_profile(const Profile& p, const PlumeOptions& o, std::ostream& out) {
  const bool stalls = p.params.p_stall > 0.0;
  out << "# brute-force plume, rows 0.." << p.row << ", wind pL,p0,pR = " << p.params.p_left << ','
      << p.params.p_stay << ',' << p.params.p_right << ", decay " << p.params.decay << ", stall "
      << p.params.p_stall << ", seed " << o.seed << '\n'
      << "# profile at row y = " << p.row << " over " << p.steps << " steps after a warm-up of "
      << p.warm_up << " steps; snapshot of " << p.snapshot_patches << " patches"
      << (o.csv.empty() ? std::string(" (not written: use --csv FILE)") : " written to " + o.csv)
      << '\n';
  if (stalls) {
    out << "# with stalls a cell can hold several patches: 'empirical' is the mean number of patches per "
           "step, its std.err from "
        << kBatches << " batch means of " << p.batch_steps << " steps\n";
  }
  out << std::setw(6) << "x" << std::setw(10) << "count" << std::setw(13) << "empirical"
      << std::setw(12) << "std.err";
  if (!stalls) out << std::setw(14) << "exact P_y(x)" << std::setw(13) << "Eq. 1";
  out << '\n' << std::setprecision(4);
  for (const ProfileRow& r : p.rows) {
    out << std::setw(6) << r.x << std::setw(10) << r.count << std::setw(13) << r.empirical << std::setw(12)
        << r.std_err;
    if (r.exact) out << std::setw(14) << *r.exact << std::setw(13) << *r.eq1;
    out << '\n';
  }
  if (stalls) {
    out << "# with p_stall > 0 the exact law and Eq. 1 do not apply: empirical profile only\n";
    return;
  }
  if (p.chi_square) {
    out << "# chi-square of the counts against the exact law: " << p.chi_square->statistic << " on "
        << p.chi_square->degrees << " degrees of freedom, p-value " << p.chi_square->p_value << '\n';
  }
}

// x,count,empirical,std_err,exact,eq1; the last two empty where they do not apply.
void write_profile_csv(const Profile& p, run::AtomicFile& out) {
  out << "x,count,empirical,std_err,exact,eq1\n";
  for (const ProfileRow& r : p.rows) {
    out << r.x << ',' << r.count << ',' << plume::shortest(r.empirical) << ',' << plume::shortest(r.std_err) << ',';
    if (r.exact) out << plume::shortest(*r.exact) << ',' << plume::shortest(*r.eq1);
    else out << ',';
    out << '\n';
  }
}

nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json();
}

nlohmann::json profile_json(const Profile& p, const PlumeOptions& o) {
  nlohmann::json rows = nlohmann::json::array();
  for (const ProfileRow& r : p.rows) {
    rows.push_back({{"x", r.x},
                    {"count", r.count},
                    {"empirical", r.empirical},
                    {"std_err", r.std_err},
                    {"exact", optional_json(r.exact)},
                    {"eq1", optional_json(r.eq1)}});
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
  if (o.model == "filament") return run_filament_movie(o, out);
  if (o.model != "lattice") throw UsageError("plume runs --model lattice or filament, got '" + o.model + "'");
  o.filament.refuse_all("lattice");
  if (o.rows_flag->count() == 0) throw UsageError("the lattice plume needs --rows N");
  const plume::PlumeParams params = lattice_params(o);
  refuse_endless_run(params, o.rows, o.steps);
  refuse_shared_paths({{"--csv", o.csv}, {"--profile-csv", o.profile_csv}, {"--json", o.json}});
  // Opened first, so that an unwritable path is refused before the run, not after it.
  const auto csv = open_output(o.csv, "--csv");
  const auto profile_csv = open_output(o.profile_csv, "--profile-csv");
  const auto json = open_output(o.json, "--json");

  const Profile profile = measure_profile(o, params, csv.get());
  print_profile(profile, o, out);
  if (profile_csv) {
    write_profile_csv(profile, *profile_csv);
  }
  if (json) {
    *json << json_document(context, "plume", nlohmann::json::array({profile_json(profile, o)})).dump(2) << "\n";
  }
  close_outputs({csv.get(), profile_csv.get(), json.get()});
}

}  // namespace

void add_plume_command(CLI::App& app, const CommandContext& context) {
  auto options = std::make_shared<PlumeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plume",
      "Run the brute-force plume to stationarity: snapshot (--csv) and the profile at row N");
  options->rows_flag =
      cmd->add_option("--rows", options->rows,
                      "Lattice: rows 0..N downwind of the source (1..100000); the profile is at row N (required)")
          ->transform(count_in(1, 100000));
  cmd->add_option("--model", options->model, "lattice (the brute-force plume) or filament (writes --movie FILE)")
      ->capture_default_str()
      ->check(CLI::IsMember({"lattice", "filament"}));
  cmd->add_option("--frames", options->frames, "Filament: frames of the movie, one per time step")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000));
  add_stateful_plume_options(*cmd, options->filament, false);
  cmd->add_option(
      "--csv", options->csv,
      "Lattice: write the stationary snapshot, one line per patch, columns x,y,dx (dx = its last x step); "
      "filament: the movie's first frame and mean, columns x,y,first,mean");
  cmd->add_option("--profile-csv", options->profile_csv,
                  "Lattice: write the profile at row N to FILE, columns x,count,empirical,std_err,exact,eq1 (the "
                  "last two empty with stalls)");
  cmd->add_option("--json", options->json,
                  "Lattice: write the profile at row N, its settings and the chi-square against the exact law "
                  "to FILE");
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
         "Probability that a patch does not advance downwind in a step (y-velocity fluctuations); the profile is "
         "then the mean number of patches per step with a batch-means error, and a run whose work grows past "
         "2e10 patch moves (about (rows / (1 - stall))^2) is refused")
      ->capture_default_str()
      ->check(real_in(0.0, 1.0));
  cmd->callback([options, &context] { run_plume(*options, context, std::cout); });
}

}  // namespace olfsearch::cli
