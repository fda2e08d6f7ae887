// SPDX-License-Identifier: BSD-3-Clause
#include "eval/exact_law.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <stdexcept>

namespace olfsearch::eval {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

// The edges of eval/statistics.hpp's log histogram, from 1 to past tmax.
std::vector<double> log_edges(long tmax, bool with_zero) {
  std::vector<double> edges;
  if (with_zero) edges.push_back(0.0);
  edges.push_back(1.0);
  for (int j = 1; edges.back() <= static_cast<double>(tmax); ++j) {
    const double edge = std::ceil(std::pow(10.0, static_cast<double>(j) / 10) - 1e-9);
    if (edge > edges.back()) edges.push_back(edge);
  }
  return edges;
}

}  // namespace

double ExactLaw::mean() const { return found > 0 ? static_cast<double>(time_sum / found) : kNaN; }

double ExactLaw::std() const {
  if (!(found > 0)) return kNaN;
  const long double m = time_sum / found;
  const long double v = time_square_sum / found - m * m;
  return static_cast<double>(std::sqrt(std::max(v, 0.0L)));
}

double ExactLaw::mean_lower() const {
  if (!(found > 0)) return kNaN;
  const long double s = skipped + rounding;
  const long double sum = s > 0 ? std::max(time_sum - s * time_bound, 0.0L) : time_sum;
  return static_cast<double>(sum / (found + unresolved + s));
}

double ExactLaw::mean_upper() const {
  const long double s = skipped + rounding;
  if (!(found > s)) return kNaN;
  if (unresolved == 0 && s == 0) return mean();
  return static_cast<double>((time_sum + (unresolved + s) * time_bound) / (found - s));
}

long double ExactLaw::pmf_mass() const {
  long double s = 0;
  for (const double p : pmf) s += p;
  return s;
}

long double ExactLaw::beyond_tmax() const { return std::max(found - pmf_mass(), 0.0L); }

double ExactLaw::quantile(double q) const {
  if (!(q > 0.0 && q < 1.0)) throw std::invalid_argument("a quantile's level lies in (0, 1), got " + std::to_string(q));
  if (pmf.empty() || !(found > 0)) return kNaN;
  const long double target = static_cast<long double>(q) * found;
  long double s = 0;
  for (std::size_t t = 0; t < pmf.size(); ++t) {
    s += pmf[t];
    if (s >= target) return static_cast<double>(t);
  }
  return kNaN;
}

double ExactLaw::smooth_quantile(double q) const {
  const double t = quantile(q);
  if (!std::isfinite(t)) return t;
  const auto i = static_cast<std::size_t>(t);
  long double below = 0;
  for (std::size_t j = 0; j < i; ++j) below += pmf[j];
  const long double target = static_cast<long double>(q) * found;
  const long double fraction = pmf[i] > 0 ? (target - below) / pmf[i] : 0.5L;
  return t - 0.5 + static_cast<double>(std::clamp(fraction, 0.0L, 1.0L));
}

bool ExactLaw::quantile_is_exact(double q) const {
  const double t = quantile(q);
  if (!std::isfinite(t)) return false;
  const long double slack = (pmf_unresolved + skipped + rounding) / found;
  const long double below = t >= 1 ? static_cast<long double>(cdf(static_cast<long>(t) - 1)) : 0.0L;
  const long double at = cdf(static_cast<long>(t));
  return below + slack < q && at - slack >= q;
}

double ExactLaw::cdf(long t) const {
  if (pmf.empty() || !(found > 0) || t < 0) return t < 0 ? 0.0 : kNaN;
  const auto end = static_cast<std::size_t>(std::min<long>(t, static_cast<long>(pmf.size()) - 1));
  long double s = 0;
  for (std::size_t i = 0; i <= end; ++i) s += pmf[i];
  return static_cast<double>(s / found);
}

nlohmann::json to_json(const ExactLaw& law) {
  nlohmann::json pdf = nullptr;
  if (law.has_pmf()) {
    const std::vector<double> edges = log_edges(law.tmax, law.pmf[0] > 0.0);
    std::vector<double> mass(edges.size() - 1, 0.0);
    std::vector<double> density(edges.size() - 1, 0.0);
    for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
      long double m = 0;
      const auto lo = static_cast<long>(edges[b]);
      const auto hi = std::min<long>(static_cast<long>(edges[b + 1]) - 1, law.tmax);
      for (long t = lo; t <= hi; ++t) m += law.pmf[static_cast<std::size_t>(t)];
      mass[b] = static_cast<double>(m);
      density[b] = mass[b] / (edges[b + 1] - edges[b]);
    }
    pdf = {{"bin_edges", edges}, {"mass", mass}, {"density", density}};
  }
  const auto tail_bound = [&](long double sum, long double scale) {
    const long double open = law.unresolved + law.skipped + law.rounding;
    return open == 0 ? sum : sum + open * scale;
  };
  return {
      {"method", "exact"},
      {"policy", law.policy},
      {"recursion", law.recursion},
      {"start", {law.start.x, law.start.y}},
      {"wind", {law.wind.p_left, law.wind.p_stay, law.wind.p_right}},
      {"decay", law.wind.decay},
      {"found", static_cast<double>(law.found)},
      {"miss_rate", law.miss_rate()},
      {"unresolved", static_cast<double>(law.unresolved)},
      {"pmf_unresolved", static_cast<double>(law.pmf_unresolved)},
      {"cut", static_cast<double>(law.cut)},
      {"pmf_trim", static_cast<double>(law.pmf_trim)},
      {"skipped", static_cast<double>(law.skipped)},
      {"hit_floor", law.hit_floor},
      {"rounding", static_cast<double>(law.rounding)},
      {"search_time",
       {{"mean", number(law.mean())},
        {"mean_bounds", {number(law.mean_lower()), number(law.mean_upper())}},
        {"median", number(law.median())},
        {"p10", number(law.has_pmf() ? law.quantile(0.1) : kNaN)},
        {"p90", number(law.has_pmf() ? law.quantile(0.9) : kNaN)},
        {"std", number(law.std())},
        {"moment_sums", {static_cast<double>(law.time_sum), static_cast<double>(law.time_square_sum)}},
        {"moment_sum_upper_bounds",
         {number(static_cast<double>(tail_bound(law.time_sum, law.time_bound))),
          number(static_cast<double>(tail_bound(law.time_square_sum, law.time_bound * law.time_bound)))}}}},
      {"tmax", law.tmax},
      {"beyond_tmax", law.has_pmf() ? nlohmann::json(static_cast<double>(law.beyond_tmax())) : nlohmann::json()},
      {"time_bound", number(static_cast<double>(law.time_bound))},
      {"pdf", pdf},
      {"cost",
       {{"seconds", law.cost.seconds},
        {"vertices", law.cost.vertices},
        {"dropped_vertices", law.cost.dropped_vertices},
        {"trimmed_entries", law.cost.trimmed_entries},
        {"contact_sites", law.cost.contact_sites},
        {"legs", law.cost.legs},
        {"peak_rows", law.cost.peak_rows},
        {"peak_megabytes", law.cost.peak_megabytes}}},
  };
}

void write_pmf_csv(std::ostream& out, const ExactLaw& law) {
  out << "t,pmf,cdf_found\n";
  long double s = 0;
  out.precision(17);
  for (std::size_t t = 0; t < law.pmf.size(); ++t) {
    s += law.pmf[t];
    if (law.pmf[t] > 0.0) out << t << ',' << law.pmf[t] << ',' << static_cast<double>(s / law.found) << '\n';
  }
}

}  // namespace olfsearch::eval
