#include "policies/move_evaluation.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace olfsearch::policies {

namespace {

using ConstSegment = Eigen::Map<const Eigen::ArrayXd>;

struct RowGeometry {
  int y = 0;
  int z = 0;
};

RowGeometry row_site(const inference::SiteBox& box, std::size_t r) {
  const auto rows = static_cast<std::size_t>(box.rows());
  return {box.lo.y + static_cast<int>(r % rows), box.lo.z + static_cast<int>(r / rows)};
}

}  // namespace

BeliefView BeliefView::of(const inference::Posterior& p) {
  return {&p, p.weights().data(), p.log_weights().data(), &p.segments(), p.scale()};
}

BeliefTotals totals(const BeliefView& b) {
  const auto width = static_cast<std::size_t>(b.shape->box().width());
  BeliefTotals t;
  const auto& segments = *b.segments;
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    if (seg.hi < seg.lo) continue;
    const auto offset = r * width + static_cast<std::size_t>(seg.lo);
    const auto n = static_cast<Eigen::Index>(seg.hi - seg.lo + 1);
    const ConstSegment w(b.weights + offset, n);
    const ConstSegment lw(b.log_weights + offset, n);
    t.weight += w.sum();
    t.weight_log_weight += (w * lw).sum();
  }
  return t;
}

void look_at(const BeliefView& b, const BeliefTotals& t, plume::Site dest, MoveLook& out) {
  const auto& box = b.shape->box();
  const auto& lik = b.shape->likelihood();
  const auto& tbox = lik.box();
  const int outcomes = lik.outcome_count();
  const auto width = static_cast<std::size_t>(box.width());

  out.p_outcome.assign(static_cast<std::size_t>(outcomes), 0.0);
  out.entropy_after.assign(static_cast<std::size_t>(outcomes), 0.0);
  // Raw sums over the cells where the tables are read; outcome k's go in p_outcome[k]
  // (sum w L) and entropy_after[k] (sum w L (log w + log L)) until the end.
  auto& a = out.p_outcome;
  auto& bsum = out.entropy_after;
  double w_in = 0.0;
  double wlw_in = 0.0;

  const auto& segments = *b.segments;
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    if (seg.hi < seg.lo) continue;
    const auto row = row_site(box, r);
    const int ey = row.y - dest.y;
    const int ez = row.z - dest.z;
    if (ey < tbox.lo.y || ey > tbox.hi.y || ez < tbox.lo.z || ez > tbox.hi.z) continue;
    // Columns i whose e.x = box.lo.x + i - dest.x lies inside the table's x range.
    const int i_lo = std::max(seg.lo, tbox.lo.x + dest.x - box.lo.x);
    const int i_hi = std::min(seg.hi, tbox.hi.x + dest.x - box.lo.x);
    if (i_hi < i_lo) continue;
    const auto n = static_cast<Eigen::Index>(i_hi - i_lo + 1);
    const auto cell = r * width + static_cast<std::size_t>(i_lo);
    const auto entry = static_cast<std::ptrdiff_t>(box.lo.x + i_lo - dest.x - tbox.lo.x);
    const ConstSegment w(b.weights + cell, n);
    const ConstSegment lw(b.log_weights + cell, n);
    w_in += w.sum();
    wlw_in += (w * lw).sum();
    for (int k = 0; k < outcomes; ++k) {
      const ConstSegment like(lik.row(k, ey, ez) + entry, n);
      const ConstSegment log_like(lik.log_row(k, ey, ez) + entry, n);
      a[static_cast<std::size_t>(k)] += (w * like).sum();
      bsum[static_cast<std::size_t>(k)] += (w * like * (lw + log_like)).sum();
    }
  }

  // Cells where no table was read see every outcome at its outside probability.
  const double w_out = t.weight - w_in;
  const double wlw_out = t.weight_log_weight - wlw_in;
  for (int k = 0; k < outcomes; ++k) {
    const double q = lik.outside(k);
    if (q > 0.0) {
      a[static_cast<std::size_t>(k)] += q * w_out;
      bsum[static_cast<std::size_t>(k)] += q * (wlw_out + lik.log_outside(k) * w_out);
    }
  }

  // The destination itself holds the source with probability p_found; it emits no outcome.
  double w_dest = 0.0;
  if (box.contains(dest)) {
    const auto r = b.shape->row_index(dest.y, dest.z);
    const int i = dest.x - box.lo.x;
    const auto seg = segments[r];
    if (i >= seg.lo && i <= seg.hi) w_dest = b.weights[r * width + static_cast<std::size_t>(i)];
  }
  if (w_dest > 0.0) {
    const auto cell = b.shape->row_index(dest.y, dest.z) * width + static_cast<std::size_t>(dest.x - box.lo.x);
    const double lw_dest = b.log_weights[cell];
    for (int k = 0; k < outcomes; ++k) {
      const double like = lik.probability(k, {0, 0, 0});
      if (like <= 0.0) continue;
      a[static_cast<std::size_t>(k)] -= w_dest * like;
      bsum[static_cast<std::size_t>(k)] -= w_dest * like * (lw_dest + std::log(like));
    }
  }

  // Raw sums -> probabilities: pi = c w, log pi = log w + log c.
  const double c = b.scale;
  const double log_c = std::log(c);
  out.p_found = c * w_dest;
  out.expected_entropy = 0.0;
  for (int k = 0; k < outcomes; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const double p = std::max(0.0, c * a[ku]);
    const double plogp = c * bsum[ku] + log_c * p;  // sum pi L (log pi + log L)
    a[ku] = p;
    // H_k = log A_k - B_k / A_k; rounding can leave it a hair below 0.
    bsum[ku] = p > 0.0 ? std::max(0.0, std::log(p) - plogp / p) : 0.0;
    out.expected_entropy += p * bsum[ku];
  }
}

double stranded_mass(const BeliefView& b, const plume::World& world, plume::Site destination) {
  const auto& box = b.shape->box();
  const auto width = static_cast<std::size_t>(box.width());
  double stranded = 0.0;
  const auto& segments = *b.segments;
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    if (seg.hi < seg.lo) continue;
    const auto row = row_site(box, r);
    if (world.can_reach({box.lo.x + seg.lo, row.y, row.z}, destination)) continue;
    const auto n = static_cast<Eigen::Index>(seg.hi - seg.lo + 1);
    stranded += ConstSegment(b.weights + r * width + static_cast<std::size_t>(seg.lo), n).sum();
  }
  return stranded * b.scale;
}

DistanceLook expected_steps(const BeliefView& b, const plume::World& world, plume::Site destination) {
  const auto& box = b.shape->box();
  const auto width = static_cast<std::size_t>(box.width());
  double mass = 0.0;
  double steps = 0.0;
  const auto& segments = *b.segments;
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    if (seg.hi < seg.lo) continue;
    const auto row = row_site(box, r);
    for (int i = seg.lo; i <= seg.hi; ++i) {
      const double w = b.weights[r * width + static_cast<std::size_t>(i)];
      if (w <= 0.0) continue;
      const plume::Site s{box.lo.x + i, row.y, row.z};
      if (!world.can_reach(s, destination)) continue;
      mass += w;
      steps += w * static_cast<double>(world.min_steps(destination, s));
    }
  }
  DistanceLook look;
  look.reachable_mass = mass * b.scale;
  look.mean_steps = mass > 0.0 ? steps / mass : 0.0;
  return look;
}

}  // namespace olfsearch::policies
