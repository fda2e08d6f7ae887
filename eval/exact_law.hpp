// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The exact law of a search time, as the exact evaluator computes it
// (eval/exact_evaluator.hpp), and what is read from it: P(found), P(miss), the moments
// of T given found, and the probability mass function of T up to t_max with the mass
// beyond it, hence exact quantiles and the PDF of the paper's Fig. 4.
//
// What the cut leaves out. The evaluator drops every piece of probability mass smaller
// than its cut (a vertex reached with less, or what remains of a path once that little
// is left) and adds it to `unresolved` = U, computed, not estimated. Each dropped piece
// would have ended in found or missed, at a time no later than `time_bound` (cone and
// pruned; passive has none), so every reported number lies within a stated bound:
//   P(found), P(miss) are lower bounds, each within U of the truth, and found + missed +
//   U = 1; every pmf entry is a lower bound within pmf_unresolved (>= U) of the truth;
//   E[T 1{found}] lies in [time_sum, time_sum + U time_bound], E[T^2 1{found}] likewise
//   with time_bound^2; mean_bounds() turns these into bounds on E[T | found];
//   the CDF of T given found moves by at most U / found, so a quantile is exact unless
//   the CDF passes within that of its level (quantile_is_exact()).
// What the pmf trim leaves out (ExactOptions::pmf_trim): the two thin tails of each
// vertex's arrival-time pmf, counted in pmf_unresolved too, so the same bounds hold for
// the pmf, the CDF and the quantiles with the trim included; the moments are untouched.
// What the hit floor leaves out (sweeps): contacts at sites whose hit probability lies
// below the floor are not followed. The computed law is then that of a search which
// ignores them; it differs from the true one only on the event that such a contact
// happens, of probability at most `skipped` = S (a union bound summed along the paths).
// So every probability above may also be up to S too high or too low, and E[T^n 1{found}]
// off by S time_bound^n either way: with both, each lies in [value - S, value + U + S]
// (times time_bound^n for the moments). mean_lower/upper include it; the defaults keep
// U and S below 1e-10 at every start of docs/reproduction.md.

#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plume/plume_params.hpp"
#include "plume/site.hpp"

namespace olfsearch::eval {

// What one exact computation cost.
struct ExactCost {
  double seconds = 0.0;
  long vertices = 0;        // vertices whose path was walked
  long dropped_vertices = 0;
  long contact_sites = 0;   // path sites with a possible contact that were visited
  long legs = 0;            // rows' runs of path sites walked (the row sweep's unit of work)
  long trimmed_entries = 0; // pmf entries trimmed from vertices' supports (ExactOptions::pmf_trim)
  long peak_rows = 0;       // rows of vertices held at once (the contact-by-contact recursion)
  double peak_megabytes = 0.0;
};

struct ExactLaw {
  std::string policy;  // spec with every parameter
  std::string recursion;  // how it was computed: "row-sweep", "per-contact" (passive: "per-vertex")
  plume::Site start;
  plume::PlumeParams wind;
  long double cut = 0.0L;
  long double pmf_trim = 0.0L;  // 0 without a pmf
  double hit_floor = 0.0;

  long double found = 0.0L;       // P(found)
  long double missed = 0.0L;      // P(miss): gave up, stranded, or waiting forever
  long double unresolved = 0.0L;  // U: mass dropped by the cut
  // Mass whose pmf was dropped (>= unresolved; passive keeps the moments of what it drops
  // from the pmf): every pmf entry lies within this of the truth.
  long double pmf_unresolved = 0.0L;
  long double skipped = 0.0L;  // S: contacts ignored below the hit floor (union bound)
  // R: what rounding in the row sweep's running sums can move (eval/exact_row_sweep.hpp),
  // two-sided as S: every probability, pmf entry and CDF value within R, E[T^n 1{found}]
  // within R time_bound^n. 0 for the contact-by-contact recursion, which only adds.
  long double rounding = 0.0L;
  long double time_sum = 0.0L;         // E[T 1{found}]
  long double time_square_sum = 0.0L;  // E[T^2 1{found}]
  // The largest search time any dropped piece could have had (infinite for passive).
  long double time_bound = std::numeric_limits<long double>::infinity();

  long tmax = 0;             // pmf covers t = 0 .. tmax; no pmf when empty
  std::vector<double> pmf;   // P(T = t, found)
  ExactCost cost;

  bool has_pmf() const { return !pmf.empty(); }
  double miss_rate() const { return static_cast<double>(missed); }
  // E[T | found], and the standard deviation of T given found.
  double mean() const;
  double std() const;
  // Bounds on E[T | found] implied by the cut (see the header comment).
  double mean_lower() const;
  double mean_upper() const;
  // sum of the pmf, and P(found, T > tmax).
  long double pmf_mass() const;
  long double beyond_tmax() const;
  // The smallest t with P(T <= t | found) >= q, q in (0, 1); NaN when there is no pmf
  // or the quantile lies beyond tmax. Throws std::invalid_argument for q outside (0, 1).
  double quantile(double q) const;
  double median() const { return quantile(0.5); }
  // The quantile with each P(T = t) spread evenly over [t - 1/2, t + 1/2]: continuous in
  // the law, so that exponents read from it between two starts carry no rounding to
  // whole steps. NaN as quantile().
  double smooth_quantile(double q) const;
  // Whether the cut can move quantile(q) (the CDF passes within U / found of q there).
  bool quantile_is_exact(double q) const;
  // P(T <= t | found), from the pmf; t beyond tmax gives the CDF at tmax.
  double cdf(long t) const;
};

// JSON with the keys of `evaluate` where they apply: policy, start, wind, method "exact",
// found, miss_rate, search_time {mean, median, p10, p90, std, mean_bounds}, pdf
// {bin_edges, mass, density} (log bins of eval/statistics.hpp's edges, density = mass /
// width, over all starts as the evaluator's), plus unresolved, cut, tmax, beyond_tmax,
// time_bound and cost.
nlohmann::json to_json(const ExactLaw& law);

// CSV of the pmf: header "t,pmf,cdf_found", one row per t = 0 .. tmax with pmf > 0 or
// a change in the CDF.
void write_pmf_csv(std::ostream& out, const ExactLaw& law);

}  // namespace olfsearch::eval
