// SPDX-License-Identifier: BSD-3-Clause
#include "inference/distance_look.hpp"

#include <algorithm>
#include <cstdlib>

#include <Eigen/Core>

namespace olfsearch::inference {

namespace {

using ConstRun = Eigen::Map<const Eigen::ArrayXd>;

}  // namespace

void mean_distance_after(const BeliefView& b, plume::Site dest, const MoveLook& look, std::vector<double>& out,
                         DistanceScratch& scratch) {
  const auto& box = b.shape->box();
  const auto& lik = b.shape->likelihood();
  const auto& tbox = lik.box();
  const int outcomes = lik.outcome_count();
  const auto width = static_cast<std::size_t>(box.width());
  const auto rows = static_cast<std::size_t>(box.rows());
  std::vector<double>& sums = scratch.sums;
  sums.assign(static_cast<std::size_t>(outcomes), 0.0);
  if (scratch.weighted.size() < width) scratch.weighted.resize(width);
  // Raw sum of w |s - r'|_1 over the cells that see every outcome at its outside value.
  double outside_sum = 0.0;

  const auto& segments = *b.segments;
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    if (seg.hi < seg.lo) continue;
    const int y = box.lo.y + static_cast<int>(r % rows);
    const int z = box.lo.z + static_cast<int>(r / rows);
    const int ey = y - dest.y;
    const int ez = z - dest.z;
    const int across = std::abs(ey) + std::abs(ez);
    const double* w = b.weights + r * static_cast<std::size_t>(b.stride);
    const auto distance = [&](int i) { return static_cast<double>(std::abs(box.lo.x + i - dest.x) + across); };
    const bool row_in_table = ey >= tbox.lo.y && ey <= tbox.hi.y && ez >= tbox.lo.z && ez <= tbox.hi.z;
    // Columns i whose e.x = box.lo.x + i - dest.x lies inside the table's x range.
    const int i_lo = row_in_table ? std::max(seg.lo, tbox.lo.x + dest.x - box.lo.x) : seg.hi + 1;
    const int i_hi = row_in_table ? std::min(seg.hi, tbox.hi.x + dest.x - box.lo.x) : seg.hi;
    for (int i = seg.lo; i <= seg.hi; ++i) {
      if (i < i_lo || i > i_hi) outside_sum += w[i] * distance(i);
    }
    if (i_hi < i_lo) continue;
    const auto n = static_cast<Eigen::Index>(i_hi - i_lo + 1);
    for (int i = i_lo; i <= i_hi; ++i) scratch.weighted[static_cast<std::size_t>(i - i_lo)] = w[i] * distance(i);
    const ConstRun wd(scratch.weighted.data(), n);
    const auto entry = static_cast<std::ptrdiff_t>(box.lo.x + i_lo - dest.x - tbox.lo.x);
    for (int k = 0; k < outcomes; ++k) {
      sums[static_cast<std::size_t>(k)] += (wd * ConstRun(lik.row(k, ey, ez) + entry, n)).sum();
    }
  }

  out.assign(static_cast<std::size_t>(outcomes), 0.0);
  for (int k = 0; k < outcomes; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const double a = look.p_outcome[ku];
    if (a <= 0.0) continue;
    out[ku] = b.scale * (sums[ku] + lik.outside(k) * outside_sum) / a;
  }
}

}  // namespace olfsearch::inference
