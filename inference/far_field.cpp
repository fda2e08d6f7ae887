// SPDX-License-Identifier: BSD-3-Clause
#include "inference/far_field.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "inference/move_evaluation.hpp"

namespace olfsearch::inference {

Reach reach_of(const Likelihood& likelihood, const Likelihood::Columns* supports) {
  const OffsetBox& box = likelihood.box();
  Reach reach;
  std::size_t n = 0;
  for (int ez = box.lo.z; ez <= box.hi.z; ++ez) {
    for (int ey = box.lo.y; ey <= box.hi.y; ++ey, ++n) {
      const Likelihood::Columns c = supports != nullptr ? supports[n] : likelihood.row_support(ey, ez);
      if (c.hi < c.lo) continue;
      reach.y = std::max(reach.y, std::abs(ey));
      reach.x = std::max({reach.x, std::abs(c.lo + box.lo.x), std::abs(c.hi + box.lo.x)});
    }
  }
  return reach;
}

double far_field_error_bound(int outcomes, double theta, double skipped_mass) {
  const double k = static_cast<double>(outcomes);
  const double tau = theta + skipped_mass;
  const double fannes = tau > 0.0 ? 2.0 * tau * std::log(k / (2.0 * tau)) : 0.0;
  return theta + skipped_mass * std::log(k) + fannes;
}

namespace {

// The largest x in [0, hi] with f(x) <= target, f increasing from f(0) = 0: bisection
// in log scale, ending on the safe side.
template <class F>
double largest_within(F f, double target, double hi) {
  double good = 0.0;
  double bad = hi;
  if (f(hi) <= target) return hi;
  double lo = hi * 1e-30;
  if (f(lo) > target) return 0.0;
  good = lo;
  for (int i = 0; i < 200; ++i) {
    const double mid = std::sqrt(good * bad);
    if (f(mid) <= target) good = mid;
    else bad = mid;
  }
  return good;
}

}  // namespace

FarFieldBudget far_field_budget(int outcomes, double tolerance) {
  if (!(tolerance > 0.0 && tolerance <= 0.1)) {
    throw std::invalid_argument("a far-field tolerance must lie in (0, 0.1] nats, got " + std::to_string(tolerance));
  }
  if (outcomes < 1) throw std::invalid_argument("a far-field budget needs at least one outcome");
  FarFieldBudget b;
  // tau <= theta + m stays far below 1/4 for tolerances up to 0.1 (the bound exceeds tau).
  b.theta = largest_within([&](double t) { return far_field_error_bound(outcomes, t, 0.0); }, tolerance / 2.0, 0.1);
  b.row_mass = largest_within([&](double m) { return far_field_error_bound(outcomes, b.theta, m); }, tolerance, 0.1);
  return b;
}

FarField::FarField(std::shared_ptr<const Likelihood> shared, double theta)
    : likelihood_(std::move(shared)), theta_(theta) {
  if (!likelihood_) throw std::invalid_argument("a far field needs a likelihood");
  if (!(theta >= 0.0)) throw std::invalid_argument("a far field needs theta >= 0");
  const Likelihood& likelihood = *likelihood_;
  const OffsetBox& box = likelihood.box();
  const int outcomes = likelihood.outcome_count();
  const double h_out = likelihood.outside_outcome_entropy();
  supports_.reserve(static_cast<std::size_t>(box.rows()) * static_cast<std::size_t>(box.layers()));
  for (int ez = box.lo.z; ez <= box.hi.z; ++ez) {
    for (int ey = box.lo.y; ey <= box.hi.y; ++ey) {
      const Likelihood::TableRow row = likelihood.table_row(ey, ez);
      const double* h = likelihood.outcome_entropy_table() + row.offset;
      // Only the tables' own support can hold a deviation.
      const auto far = [&](int c) {
        double tv = 0.0;
        for (int k = 0; k < outcomes; ++k) tv += std::abs(likelihood.table(k)[row.offset + c] - likelihood.outside(k));
        return 0.5 * tv <= theta && std::abs(h[c] - h_out) <= theta;
      };
      Likelihood::Columns s = row.support;
      while (s.lo <= s.hi && far(s.lo)) ++s.lo;
      while (s.hi >= s.lo && far(s.hi)) --s.hi;
      if (s.hi < s.lo) s = Likelihood::Columns{0, -1};
      supports_.push_back(s);
    }
  }
  reach_ = reach_of(likelihood, supports_.data());
}

double choose_negligible_rows(const BeliefView& b, double mass_budget, std::vector<unsigned char>& skipped,
                              std::vector<std::size_t>& live) {
  if (b.row_sums == nullptr) throw std::invalid_argument("choose_negligible_rows needs a belief with row sums");
  const auto& segments = *b.segments;
  skipped.assign(segments.size(), 0);
  live.clear();
  // Rows lighter than the whole budget are the only candidates: most rows are not, and
  // need no sorting.
  const double raw_budget = mass_budget / b.scale;
  for (std::size_t r = 0; r < segments.size(); ++r) {
    if (segments[r].hi >= segments[r].lo && b.row_sums[r] <= raw_budget) live.push_back(r);
  }
  // Least mass first; ties in row order, so the choice is deterministic.
  std::stable_sort(live.begin(), live.end(),
                   [&](std::size_t p, std::size_t q) { return b.row_sums[p] < b.row_sums[q]; });
  double taken = 0.0;
  for (const std::size_t r : live) {
    const double m = b.row_sums[r] * b.scale;
    if (taken + m > mass_budget) break;
    taken += m;
    skipped[r] = 1;
  }
  return taken;
}

}  // namespace olfsearch::inference
