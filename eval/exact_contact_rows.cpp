// SPDX-License-Identifier: BSD-3-Clause
#include "eval/exact_contact_rows.hpp"

#include <algorithm>

namespace olfsearch::eval::exact_detail {

void add_delayed(Mass& to, long double weight, const Mass& from, long shift) {
  const long double s = shift;
  to.m0 += weight * from.m0;
  to.m1 += weight * (from.m1 + s * from.m0);
  to.m2 += weight * (from.m2 + 2 * s * from.m1 + s * s * from.m0);
}

std::vector<RowLaw> contact_row_laws(const plume::ExactSampler& sampler, int y0, double hit_floor) {
  std::vector<RowLaw> rows(static_cast<std::size_t>(y0) + 1);
  const auto hit = [&](int x, int y) { return sampler.hit_probability(plume::Offset{x, y, 0}); };
  for (int y = 1; y <= y0; ++y) {
    RowLaw& r = rows[static_cast<std::size_t>(y)];
    r.possible_lo = -y;
    while (r.possible_lo <= y && hit(r.possible_lo, y) == 0.0) ++r.possible_lo;
    r.possible_hi = y;
    while (r.possible_hi >= r.possible_lo && hit(r.possible_hi, y) == 0.0) --r.possible_hi;
    r.lo = r.possible_lo;
    while (r.lo <= r.possible_hi && hit(r.lo, y) < hit_floor) ++r.lo;
    r.hi = r.possible_hi;
    while (r.hi >= r.lo && hit(r.hi, y) < hit_floor) --r.hi;
    for (int x = r.lo; x <= r.hi; ++x) {
      const auto w = direction_weights(sampler, x, y);
      r.sites.push_back(
          {hit(x, y),
           {static_cast<double>(w[0]), static_cast<double>(w[1]), static_cast<double>(w[2])}});
    }
  }
  return rows;
}

std::array<long double, 3> direction_weights(const plume::ExactSampler& sampler, int x, int y) {
  const plume::PlumeParams& p = sampler.params();
  const plume::LatticeLaw& law = sampler.law();
  std::array<long double, 3> w{static_cast<long double>(p.p_left) * law(y - 1, x + 1),
                               static_cast<long double>(p.p_stay) * law(y - 1, x),
                               static_cast<long double>(p.p_right) * law(y - 1, x - 1)};
  const long double total = w[0] + w[1] + w[2];
  for (long double& v : w) v = total > 0 ? v / total : 0.0L;
  return w;
}

long double trim_tails(Pmf& pmf, long double budget, long& dropped_entries) {
  if (!(budget > 0) || pmf.p.empty()) return 0.0L;
  std::size_t first = 0;
  long double head = 0;
  while (first < pmf.p.size() && head + pmf.p[first] <= budget) head += pmf.p[first++];
  std::size_t end = pmf.p.size();
  long double tail = 0;
  while (end > first && tail + pmf.p[end - 1] <= budget) tail += pmf.p[--end];
  if (first == 0 && end == pmf.p.size()) return 0.0L;
  dropped_entries += static_cast<long>(pmf.p.size() - (end - first));
  std::vector<double> kept(pmf.p.begin() + static_cast<std::ptrdiff_t>(first),
                           pmf.p.begin() + static_cast<std::ptrdiff_t>(end));
  pmf.lo += static_cast<long>(first);
  pmf.p = std::move(kept);
  return head + tail;
}

long extend(Pmf& pmf, long first, long last) {
  if (pmf.p.empty()) {
    pmf.lo = first;
    pmf.p.assign(static_cast<std::size_t>(last - first + 1), 0.0);
    return static_cast<long>(pmf.p.size());
  }
  const long lo = std::min(pmf.lo, first);
  const long hi = std::max(pmf.hi(), last);
  if (lo == pmf.lo && hi == pmf.hi()) return 0;
  const long before = static_cast<long>(pmf.p.size());
  if (lo == pmf.lo) {
    pmf.p.resize(static_cast<std::size_t>(hi - lo + 1), 0.0);
  } else {
    std::vector<double> grown(static_cast<std::size_t>(hi - lo + 1), 0.0);
    std::copy(pmf.p.begin(), pmf.p.end(), grown.begin() + (pmf.lo - lo));
    pmf.p = std::move(grown);
    pmf.lo = lo;
  }
  return static_cast<long>(pmf.p.size()) - before;
}

}  // namespace olfsearch::eval::exact_detail
