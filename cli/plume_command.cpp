// olfsearch plume: a snapshot of the brute-force plume (the paper's Fig. 1) and, as a
// check anyone can read, its profile at one row against the exact law and Eq. 1.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include <boost/math/distributions/chi_squared.hpp>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "cli/stateful_options.hpp"
#include "eval/filament_scenario.hpp"
#include "plume/brute_force_plume.hpp"
#include "plume/filament_movie.hpp"
#include "plume/movie_file.hpp"
#include "plume/lattice_law.hpp"
#include "plume/plume_params.hpp"
#include "plume/random.hpp"

namespace olfsearch::cli {

namespace {

// Taken as text and parsed strictly by cli/options.hpp, like every command's numbers.
struct PlumeOptions {
  std::string rows;
  std::string csv;
  std::string seed = std::to_string(kDefaultSeed);
  std::string steps = "100000";
  std::string wind;  // empty: the default 1/3 each
  std::string decay = "0";
  std::string stall = "0";
  // `--model filament --movie FILE`: record the filament plume as a movie instead.
  std::string model = "lattice";
  std::string frames = "200";
  StatefulPlumeOptions filament;
};

// The movie for plots without an HDF5 reader: per cell (x, y from the source), the first
// frame's concentration and the mean over the frames.
void write_frames_csv(const plume::Movie& movie, std::ofstream& out, const std::string& path) {
  out << "x,y,first,mean\n";
  for (int row = 0; row < movie.rows; ++row) {
    for (int column = 0; column < movie.columns; ++column) {
      double sum = 0.0;
      for (int f = 0; f < movie.frames; ++f) sum += movie.at(f, row, column);
      out << column - movie.source[0] << ',' << row - movie.source[1] << ',' << movie.at(0, row, column) << ','
          << sum / movie.frames << '\n';
    }
  }
  out.close();
  if (!out) throw UsageError("writing the frames to '" + path + "' failed");
}

// Records `frames` frames of the filament plume over its arena into an HDF5 movie.
void run_filament_movie(const PlumeOptions& o, std::ostream& out) {
  if (!o.rows.empty() || !o.wind.empty()) {
    throw UsageError("--rows and --wind belong to the lattice plume; --model filament writes --movie FILE");
  }
  if (o.filament.movie.empty()) throw UsageError("--model filament here writes a movie: give --movie FILE");
  if (!o.filament.table.empty() || !o.filament.iso_lambda.empty() || !o.filament.iso_intensity.empty()) {
    throw UsageError("--table, --iso-lambda and --iso-intensity set a posterior; the plume command has none");
  }
  const int frames = static_cast<int>(parse_integer(o.frames, "--frames", 1, 1'000'000));
  const std::uint64_t seed = parse_unsigned(o.seed, "--seed", 0);
  StatefulPlumeOptions options = o.filament;
  options.movie.clear();
  const eval::FilamentScenarioConfig c = options.filament_config();
  const plume::Arena arena = c.arena();
  const long cells = static_cast<long>(arena.hi.x - arena.lo.x + 1) * (arena.hi.y - arena.lo.y + 1);
  if (cells * frames > (1L << 30)) throw UsageError("the movie would hold more than 2^30 values; fewer --frames");
  // Opened first, so that an unwritable path is refused before the run, not after it.
  std::ofstream csv;
  if (!o.csv.empty()) {
    csv.open(o.csv);
    if (!csv) throw UsageError("--csv: cannot write '" + o.csv + "'");
  }
  plume::Rng rng(seed);
  const plume::Movie movie = plume::record_filament_movie(c.plume, arena, frames, rng);
  if (csv.is_open()) write_frames_csv(movie, csv, o.csv);
  try {
    plume::write_movie(movie, o.filament.movie);
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("--movie: ") + e.what());
  }
  out << "filament plume movie: " << movie.frames << " frames of " << movie.columns << " x " << movie.rows
      << " cells of " << movie.grid_spacing << " m, " << movie.frame_interval << " s apart, source at cell ("
      << movie.source[0] << ", " << movie.source[1] << "), seed " << seed << "; written to " << o.filament.movie
      << '\n';
}

void write_snapshot(const plume::BruteForcePlume& plume, std::ofstream& out,
                    const std::string& path) {
  out << "x,y,dx\n";
  for (const plume::Patch& p : plume.patches()) {
    out << p.site.x << ',' << p.site.y << ',' << p.last_step.x << '\n';
  }
  if (!out) throw UsageError("writing the snapshot to '" + path + "' failed");
}

void run_plume(const PlumeOptions& o, std::ostream& out) {
  if (o.model == "filament") return run_filament_movie(o, out);
  if (o.model != "lattice") throw UsageError("plume runs --model lattice or filament, got '" + o.model + "'");
  o.filament.refuse_all("lattice");
  if (o.rows.empty()) throw UsageError("the lattice plume needs --rows N");
  const int n = static_cast<int>(parse_integer(o.rows, "--rows", 1, 100000));
  const long steps_count = static_cast<long>(parse_integer(o.steps, "--steps", 1, 1'000'000'000));
  const std::uint64_t seed = parse_unsigned(o.seed, "--seed", 0);
  plume::PlumeParams params;
  if (!o.wind.empty()) params = plume::parse_wind(o.wind);
  params.decay = parse_real(o.decay, "--decay");
  params.p_stall = parse_real(o.stall, "--stall");
  params.validate();
  if (params.p_stall >= 1.0)
    throw UsageError("--stall must be below 1: with 1 no patch ever leaves the source");

  // Opened first, so that an unwritable path is refused before the run, not after it.
  std::ofstream csv;
  if (!o.csv.empty()) {
    csv.open(o.csv);
    if (!csv) throw UsageError("cannot write the snapshot to '" + o.csv + "'");
  }

  plume::BruteForcePlume plume(params, n, plume::Rng(seed));
  plume.warm_up();
  const long warm = plume.time();

  // Each step row n holds a patch released at a different time, so the T counts are
  // independent draws of the stationary law of row n.
  std::vector<long> counts(2 * static_cast<std::size_t>(n) + 1, 0);
  for (long t = 0; t < steps_count; ++t) {
    plume.step();
    for (const plume::Patch& p : plume.patches()) {
      if (p.site.y == n && p.site.x >= -n && p.site.x <= n)
        ++counts[static_cast<std::size_t>(p.site.x + n)];
    }
  }
  if (!o.csv.empty()) write_snapshot(plume, csv, o.csv);

  // With stalls the row holds a random number of patches whose law has no closed form.
  const bool exact_known = params.p_stall == 0.0;
  std::vector<double> exact;
  if (exact_known) {
    exact = plume::LatticeLaw::compute_row(params, n);
    const double survival = std::pow(1.0 - params.decay, n);
    for (double& v : exact) v *= survival;
  }

  out << "# brute-force plume, rows 0.." << n << ", wind pL,p0,pR = " << params.p_left << ','
      << params.p_stay << ',' << params.p_right << ", decay " << params.decay << ", stall "
      << params.p_stall << ", seed " << seed << '\n'
      << "# profile at row y = " << n << " over " << steps_count << " steps after a warm-up of "
      << warm << " steps; snapshot of " << plume.patches().size() << " patches"
      << (o.csv.empty() ? std::string(" (not written: use --csv FILE)") : " written to " + o.csv)
      << '\n';
  out << std::setw(6) << "x" << std::setw(10) << "count" << std::setw(13) << "empirical"
      << std::setw(12) << "std.err";
  if (exact_known) out << std::setw(14) << "exact P_y(x)" << std::setw(13) << "Eq. 1";
  out << '\n';

  const double steps = static_cast<double>(steps_count);
  // Pearson's chi-square of the counts against the exact law: cells expected to see at
  // least 5 patches on their own, the rest (and the steps without a patch in the row,
  // with decay) pooled into one cell, so that the chi-square approximation holds.
  double chi2 = 0.0, pooled_expected = 0.0, pooled_observed = 0.0;
  int cells = 0;
  out << std::setprecision(4);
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
    const double f = c / steps;
    out << std::setw(6) << x << std::setw(10) << counts[k] << std::setw(13) << f << std::setw(12)
        << std::sqrt(f * (1.0 - f) / steps);
    if (exact_known) {
      const double survival = std::pow(1.0 - params.decay, n);
      out << std::setw(14) << e << std::setw(13) << survival * plume::gaussian_eq1(params, x, n);
    }
    out << '\n';
  }
  if (!exact_known) {
    out << "# with p_stall > 0 the exact law and Eq. 1 do not apply: empirical profile only\n";
    return;
  }
  long in_row = 0;
  for (long c : counts) in_row += c;
  pooled_expected += steps - std::accumulate(exact.begin(), exact.end(), 0.0) * steps;
  pooled_observed += steps - static_cast<double>(in_row);
  if (pooled_expected > 0.0) {
    chi2 +=
        (pooled_observed - pooled_expected) * (pooled_observed - pooled_expected) / pooled_expected;
    ++cells;
  }
  if (cells >= 2) {
    const boost::math::chi_squared law(cells - 1);
    out << "# chi-square of the counts against the exact law: " << chi2 << " on " << cells - 1
        << " degrees of freedom, p-value " << boost::math::cdf(boost::math::complement(law, chi2))
        << '\n';
  }
}

}  // namespace

void add_plume_command(CLI::App& app) {
  auto options = std::make_shared<PlumeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plume",
      "Run the brute-force plume to stationarity: snapshot (--csv) and the profile at row N");
  cmd->add_option("--rows", options->rows,
                  "Lattice: rows 0..N downwind of the source (1..100000); the profile is at row N (required)");
  cmd->add_option("--model", options->model, "lattice (the brute-force plume) or filament (writes --movie FILE)")
      ->capture_default_str();
  cmd->add_option("--frames", options->frames, "Filament: frames of the movie, one per time step")
      ->capture_default_str();
  add_stateful_plume_options(*cmd, options->filament, false);
  cmd->add_option(
      "--csv", options->csv,
      "Lattice: write the stationary snapshot, one line per patch, columns x,y,dx (dx = its last x step); "
      "filament: the movie's first frame and mean, columns x,y,first,mean");
  cmd->add_option("--seed", options->seed, "Seed of the plume's random stream")
      ->capture_default_str();
  cmd->add_option("--steps", options->steps, "Time steps averaged for the profile at row N")
      ->capture_default_str();
  cmd->add_option("--wind", options->wind,
                  "Probabilities of the x increments -1,0,+1 as pL,p0,pR (default 1/3 each)");
  cmd->add_option("--decay", options->decay, "Probability that a patch disappears in a step")
      ->capture_default_str();
  cmd->add_option(
         "--stall", options->stall,
         "Probability that a patch does not advance downwind in a step (y-velocity fluctuations)")
      ->capture_default_str();
  cmd->callback([options] { run_plume(*options, std::cout); });
}

}  // namespace olfsearch::cli
