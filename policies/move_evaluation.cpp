#include "policies/move_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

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

// The hot sums run in kLanes independent partial sums (an Eigen fixed-size block, which
// it maps onto vector registers): one running sum would make every add wait for the
// previous one, and the loop would run at the adder's latency instead of its
// throughput. Lane j sums the entries j, j + kLanes, ...; the lanes are added at the end
// in a fixed order, so the result does not depend on the machine's vector width.
constexpr Eigen::Index kLanes = 8;
using Lanes = Eigen::Array<double, kLanes, 1>;
using LaneRun = Eigen::Map<const Lanes>;
using Sums = std::pair<double, double>;

// sum w and sum w lw.
Sums weight_sums(const double* w, const double* lw, Eigen::Index n) {
  Lanes s0 = Lanes::Zero();
  Lanes s1 = Lanes::Zero();
  Eigen::Index i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    const LaneRun wi(w + i);
    s0 += wi;
    s1 += wi * LaneRun(lw + i);
  }
  double t0 = s0.sum();
  double t1 = s1.sum();
  for (; i < n; ++i) {
    t0 += w[i];
    t1 += w[i] * lw[i];
  }
  return {t0, t1};
}

// sum w L and sum w L (lw + log L) in one pass, so that each table entry is read once.
Sums outcome_sums(const double* w, const double* lw, const double* like, const double* log_like, Eigen::Index n) {
  Lanes s0 = Lanes::Zero();
  Lanes s1 = Lanes::Zero();
  Eigen::Index i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    const Lanes wl = LaneRun(w + i) * LaneRun(like + i);
    s0 += wl;
    s1 += wl * (LaneRun(lw + i) + LaneRun(log_like + i));
  }
  double t0 = s0.sum();
  double t1 = s1.sum();
  for (; i < n; ++i) {
    const double wl = w[i] * like[i];
    t0 += wl;
    t1 += wl * (lw[i] + log_like[i]);
  }
  return {t0, t1};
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

namespace {

// The raw sums of one destination, gathered row by row.
struct RawLook {
  double w_in = 0.0;    // sum w over the cells whose tables were read
  double wlw_in = 0.0;  // sum w log w over the same cells
};

// The row-by-row part of a look is done; add what the cells outside the tables, and the
// destination's own cell, contribute, and turn raw sums into probabilities and entropies.
// On entry out.p_outcome[k] holds sum w L_k and out.entropy_after[k] sum w L_k (lw + log L_k)
// over the table cells.
void finish_look(const BeliefView& b, const BeliefTotals& t, plume::Site dest, const RawLook& raw, MoveLook& out) {
  const auto& box = b.shape->box();
  const auto& lik = b.shape->likelihood();
  const int outcomes = lik.outcome_count();
  const auto width = static_cast<std::size_t>(box.width());
  auto& a = out.p_outcome;
  auto& bsum = out.entropy_after;

  // Cells where no table was read see every outcome at its outside probability.
  const double w_out = t.weight - raw.w_in;
  const double wlw_out = t.weight_log_weight - raw.wlw_in;
  for (int k = 0; k < outcomes; ++k) {
    const double q = lik.outside(k);
    if (q > 0.0) {
      a[static_cast<std::size_t>(k)] += q * w_out;
      bsum[static_cast<std::size_t>(k)] += q * (wlw_out + lik.log_outside(k) * w_out);
    }
  }

  // The destination itself holds the source with probability p_found; it emits no outcome.
  const auto& segments = *b.segments;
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

}  // namespace

void look_at(const BeliefView& b, const BeliefTotals& t, std::span<const plume::Site> destinations,
             std::span<MoveLook> out) {
  if (destinations.size() != out.size()) {
    throw std::invalid_argument("look_at: " + std::to_string(destinations.size()) + " destinations but " +
                                std::to_string(out.size()) + " looks");
  }
  const auto& box = b.shape->box();
  const auto& lik = b.shape->likelihood();
  const auto& tbox = lik.box();
  const int outcomes = lik.outcome_count();
  const auto width = static_cast<std::size_t>(box.width());

  // Raw sums over the cells where the tables are read; outcome k's go in p_outcome[k]
  // (sum w L) and entropy_after[k] (sum w L (log w + log L)) until finish_look().
  std::vector<RawLook> raw(destinations.size());
  for (MoveLook& look : out) {
    look.p_outcome.assign(static_cast<std::size_t>(outcomes), 0.0);
    look.entropy_after.assign(static_cast<std::size_t>(outcomes), 0.0);
  }

  // One destination after the other, each a pass over the live rows: the tables are
  // then read in order, which the prefetcher follows (rows outside and destinations
  // inside measured no faster: the weights stay in cache either way).
  const auto& segments = *b.segments;
  for (std::size_t j = 0; j < destinations.size(); ++j) {
    const plume::Site dest = destinations[j];
    auto& a = out[j].p_outcome;
    auto& bsum = out[j].entropy_after;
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
      const double* w = b.weights + cell;
      const double* lw = b.log_weights + cell;
      const Sums in = weight_sums(w, lw, n);
      raw[j].w_in += in.first;
      raw[j].wlw_in += in.second;
      for (int k = 0; k < outcomes; ++k) {
        const Sums o = outcome_sums(w, lw, lik.row(k, ey, ez) + entry, lik.log_row(k, ey, ez) + entry, n);
        a[static_cast<std::size_t>(k)] += o.first;
        bsum[static_cast<std::size_t>(k)] += o.second;
      }
    }
  }
  for (std::size_t j = 0; j < destinations.size(); ++j) finish_look(b, t, destinations[j], raw[j], out[j]);
}

void look_at(const BeliefView& b, const BeliefTotals& t, plume::Site dest, MoveLook& out) {
  look_at(b, t, std::span<const plume::Site>(&dest, 1), std::span<MoveLook>(&out, 1));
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
