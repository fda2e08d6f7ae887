// SPDX-License-Identifier: BSD-3-Clause
#include "inference/posterior.hpp"

#include "plume/numbers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

namespace olfsearch::inference {

namespace {

// The raw total is kept within this window (the header's contract); only when it leaves
// it are the weights renormalised physically, which takes hundreds of steps at the least
// (each factor is a probability, rarely small), so the common step only updates scale_.
constexpr double kLowestTotal = 1e-200;
constexpr double kHighestTotal = 1e200;
constexpr std::size_t kNoRow = std::numeric_limits<std::size_t>::max();

using ConstRun = Eigen::Map<const Eigen::ArrayXd>;
using Run = Eigen::Map<Eigen::ArrayXd>;

// How an observation made at `searcher` weighs the columns of one row of candidate sources:
// columns [table_lo, table_hi] read entry (column + shift) of the row's table run, every
// other column reads the outcome's outside value.
struct RowPlan {
  bool has_table = false;
  int ey = 0;
  int ez = 0;
  int shift = 0;
  int table_lo = 0;
  int table_hi = -1;
};

RowPlan plan_row(const SiteBox& box, const OffsetBox& tables, plume::Site searcher, int y, int z) {
  RowPlan p;
  p.ey = y - searcher.y;
  p.ez = z - searcher.z;
  if (p.ey < tables.lo.y || p.ey > tables.hi.y || p.ez < tables.lo.z || p.ez > tables.hi.z)
    return p;
  p.has_table = true;
  // Column i is the site x = box.lo.x + i, i.e. e.x = box.lo.x + i - searcher.x, which is
  // entry e.x - tables.lo.x of the run.
  p.shift = box.lo.x - searcher.x - tables.lo.x;
  p.table_lo = -p.shift;
  p.table_hi = tables.width() - 1 - p.shift;
  return p;
}

// A run of columns that one factor applies to: the table run, or the outside value.
struct Piece {
  int begin = 0;
  int count = 0;
  bool table = false;
};
using Pieces = std::array<Piece, 4>;

// Splits the live columns [lo, hi] into at most three runs (outside, table, outside),
// leaving out the column `hole` (-1 for none), which splits one of them in two.
int split_row(int lo, int hi, const RowPlan& p, int hole, Pieces& out) {
  int n = 0;
  const auto emit = [&](int b, int e, bool table) {
    if (b > e) return;
    if (hole >= b && hole <= e) {
      if (hole > b) out[static_cast<std::size_t>(n++)] = {b, hole - b, table};
      if (hole < e) out[static_cast<std::size_t>(n++)] = {hole + 1, e - hole, table};
    } else {
      out[static_cast<std::size_t>(n++)] = {b, e - b + 1, table};
    }
  };
  const int a = std::max(lo, p.table_lo);
  const int b = std::min(hi, p.table_hi);
  if (!p.has_table || a > b) {
    emit(lo, hi, false);
  } else {
    emit(lo, a - 1, false);
    emit(a, b, true);
    emit(b + 1, hi, false);
  }
  return n;
}

// w[i] *= t[i] and the sum of the products, in one pass: chunks small enough to stay in
// L1 between the product and the sum, so each weight comes from memory once.
constexpr Eigen::Index kChunk = 256;

double multiply_and_sum(double* w, const double* t, Eigen::Index n) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; i += kChunk) {
    const Eigen::Index m = std::min(kChunk, n - i);
    Run chunk(w + i, m);
    chunk *= ConstRun(t + i, m);
    sum += chunk.sum();
  }
  return sum;
}

double scale_and_sum(double* w, double c, Eigen::Index n) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; i += kChunk) {
    const Eigen::Index m = std::min(kChunk, n - i);
    Run chunk(w + i, m);
    chunk *= c;
    sum += chunk.sum();
  }
  return sum;
}

// Rows are short streams (a few KB) starting at scattered addresses, and the hardware
// prefetcher needs a few misses to lock on to each one. Asking for the first 2 KB of
// the next row while this one streams hides most of that latency. Posteriors that stay in
// the L2 cache (below about a megabyte of weights) have no such latency to hide.
constexpr Eigen::Index kPrefetchAbove = (1 << 20) / sizeof(double);

void prefetch_start(const double* p, Eigen::Index n) {
  constexpr Eigen::Index kLine = 64 / sizeof(double);
  const Eigen::Index end = std::min<Eigen::Index>(n, 32 * kLine);
  for (Eigen::Index i = 0; i < end; i += kLine) __builtin_prefetch(p + i);
}

// Prefetches the start of row r's live weights and of its table runs for `outcome`
// (for every outcome when it is -1).
void prefetch_row(const Posterior& post, std::size_t r, plume::Site searcher, int outcome) {
  if (r >= post.segments().size()) return;
  const Posterior::Segment seg = post.segments()[r];
  if (seg.hi < seg.lo) return;
  const SiteBox& box = post.box();
  const auto rows = static_cast<std::size_t>(box.rows());
  const RowPlan p =
      plan_row(box, post.likelihood().box(), searcher, box.lo.y + static_cast<int>(r % rows),
               box.lo.z + static_cast<int>(r / rows));
  prefetch_start(post.weights() + static_cast<Eigen::Index>(r) * post.row_stride() + seg.lo, seg.hi - seg.lo + 1);
  const int a = std::max(seg.lo, p.table_lo);
  const int b = std::min(seg.hi, p.table_hi);
  if (!p.has_table || a > b) return;
  const int first = outcome < 0 ? 0 : outcome;
  const int last = outcome < 0 ? post.likelihood().outcome_count() - 1 : outcome;
  for (int k = first; k <= last; ++k) {
    prefetch_start(post.likelihood().row(k, p.ey, p.ez) + a + p.shift, b - a + 1);
  }
}

std::string describe(const SiteBox& box) {
  return plume::to_string(box.lo) + " .. " + plume::to_string(box.hi);
}

}  // namespace

Posterior::Posterior(std::shared_ptr<const Likelihood> likelihood, SiteBox box, int row_margin)
    : likelihood_(std::move(likelihood)), box_(box) {
  if (!likelihood_) throw std::invalid_argument("a posterior needs a likelihood, got none");
  if (box_.hi.x < box_.lo.x || box_.hi.y < box_.lo.y || box_.hi.z < box_.lo.z) {
    throw std::invalid_argument("the posterior's box " + describe(box_) + " is empty");
  }
  if (row_margin < 0 || row_margin % kMarginMultiple != 0) {
    throw std::invalid_argument("a posterior's row margin must be a non-negative multiple of " +
                                std::to_string(kMarginMultiple) + ", got " + std::to_string(row_margin));
  }
  margin_ = row_margin;
  stride_ = box_.width() + 2 * static_cast<Eigen::Index>(margin_);
  const std::size_t rows =
      static_cast<std::size_t>(box_.rows()) * static_cast<std::size_t>(box_.layers());
  weights_ = Eigen::ArrayXd::Zero(static_cast<Eigen::Index>(rows) * stride_);
  for (std::size_t r = 0; r < rows; ++r) Run(weights_.data() + row_offset(r), box_.width()).setOnes();
  segments_.assign(rows, Segment{0, box_.width() - 1});
  row_sums_.assign(rows, static_cast<double>(box_.width()));
  columns_ = Eigen::ArrayXd::LinSpaced(box_.width(), box_.lo.x, box_.hi.x);
  refresh_total();
}

std::size_t Posterior::row_index(int y, int z) const {
  if (y < box_.lo.y || y > box_.hi.y || z < box_.lo.z || z > box_.hi.z) {
    throw std::out_of_range("row (y = " + std::to_string(y) + ", z = " + std::to_string(z) +
                            ") lies outside the posterior's box " + describe(box_));
  }
  return static_cast<std::size_t>(z - box_.lo.z) * static_cast<std::size_t>(box_.rows()) +
         static_cast<std::size_t>(y - box_.lo.y);
}

void Posterior::trim_row(std::size_t r) {
  Segment& seg = segments_[r];
  const double* w = weights_.data() + row_offset(r);
  while (seg.lo <= seg.hi && w[seg.lo] == 0.0) ++seg.lo;
  while (seg.hi >= seg.lo && w[seg.hi] == 0.0) --seg.hi;
  if (seg.hi < seg.lo) {
    seg = Segment{};
    row_sums_[r] = 0.0;
    if (log_tracked_) row_w_log_w_[r] = 0.0;
  }
}

void Posterior::refresh_row(std::size_t r) {
  Segment& seg = segments_[r];
  const double* w = weights_.data() + row_offset(r);
  while (seg.lo <= seg.hi && w[seg.lo] == 0.0) ++seg.lo;
  while (seg.hi >= seg.lo && w[seg.hi] == 0.0) --seg.hi;
  if (seg.hi < seg.lo) {
    seg = Segment{};
    row_sums_[r] = 0.0;
    if (log_tracked_) row_w_log_w_[r] = 0.0;
    return;
  }
  row_sums_[r] = ConstRun(w + seg.lo, seg.hi - seg.lo + 1).sum();
  if (log_tracked_) refresh_row_w_log_w(r);
}

void Posterior::refresh_row_w_log_w(std::size_t r) const {
  const Segment seg = segments_[r];
  if (seg.hi < seg.lo) {
    row_w_log_w_[r] = 0.0;
    return;
  }
  const Eigen::Index at = row_offset(r) + seg.lo;
  const Eigen::Index n = seg.hi - seg.lo + 1;
  row_w_log_w_[r] = (ConstRun(weights_.data() + at, n) * ConstRun(log_weights_.data() + at, n)).sum();
}

const double* Posterior::log_weights() const {
  if (!log_tracked_) {
    log_weights_ = Eigen::ArrayXd::Zero(weights_.size());
    row_w_log_w_.assign(segments_.size(), 0.0);
    compute_log_weights();
    log_tracked_ = true;
  }
  return log_weights_.data() + margin_;
}

void Posterior::compute_log_weights() const {
  for (std::size_t r = 0; r < segments_.size(); ++r) {
    const Segment seg = segments_[r];
    if (seg.hi < seg.lo) continue;
    const Eigen::Index at = row_offset(r) + seg.lo;
    const ConstRun w(weights_.data() + at, seg.hi - seg.lo + 1);
    Run(log_weights_.data() + at, w.size()) = (w > 0.0).select(w.log(), 0.0);
    refresh_row_w_log_w(r);
  }
}

void Posterior::refresh_total() {
  const auto sum_rows = [&] { return std::accumulate(row_sums_.begin(), row_sums_.end(), 0.0); };
  const auto rescale = [&](double f) {
    for (std::size_t r = 0; r < segments_.size(); ++r) {
      const Segment seg = segments_[r];
      if (seg.hi < seg.lo) continue;
      Run(weights_.data() + row_offset(r) + seg.lo, seg.hi - seg.lo + 1) *= f;
      refresh_row(r);
    }
  };
  double total = sum_rows();
  if (!(total >= kLowestTotal && total <= kHighestTotal)) {
    // Callers never leave the total at 0 (an impossible observation is refused first).
    if (!std::isfinite(1.0 / total)) {  // a subnormal total: lift it first, exactly
      rescale(0x1p600);
      total = sum_rows();
    }
    rescale(1.0 / total);
    total = sum_rows();
    // Increments of the logs would drift from log w over a long run; resynchronise here,
    // every few hundred steps at most.
    if (log_tracked_) compute_log_weights();
  }
  scale_ = 1.0 / total;
}

bool Posterior::is_possible(plume::Site searcher, int outcome) const {
  const double outside = likelihood_->outside(outcome);
  const std::size_t hole_row = box_.contains(searcher) ? row_index(searcher.y, searcher.z) : kNoRow;
  const int rows = box_.rows();
  // The products are formed exactly as update() forms them, so "some product > 0" here is
  // "the total after the update > 0" there. Most observations are decided by the first row.
  for (std::size_t r = 0; r < segments_.size(); ++r) {
    const Segment seg = segments_[r];
    if (seg.hi < seg.lo) continue;
    const int y = box_.lo.y + static_cast<int>(r % static_cast<std::size_t>(rows));
    const int z = box_.lo.z + static_cast<int>(r / static_cast<std::size_t>(rows));
    const RowPlan p = plan_row(box_, likelihood_->box(), searcher, y, z);
    const double* t = p.has_table ? likelihood_->row(outcome, p.ey, p.ez) : nullptr;
    const double* w = weights_.data() + row_offset(r);
    Pieces pieces;
    const int n = split_row(seg.lo, seg.hi, p, r == hole_row ? searcher.x - box_.lo.x : -1, pieces);
    for (int j = 0; j < n; ++j) {
      const Piece& q = pieces[static_cast<std::size_t>(j)];
      const ConstRun wq(w + q.begin, q.count);
      if (q.table) {
        if (((wq * ConstRun(t + q.begin + p.shift, q.count)) > 0.0).any()) return true;
      } else if (outside > 0.0 && ((wq * outside) > 0.0).any()) {
        return true;
      }
    }
  }
  return false;
}

void Posterior::update(plume::Site searcher, plume::Observation o) {
  const int k = likelihood_->outcome_index(o);
  if (!is_possible(searcher, k)) {
    throw std::domain_error("observing '" + plume::to_string(o) + "' at " +
                            plume::to_string(searcher) +
                            " has probability 0 under the posterior; it is left unchanged");
  }
  const std::size_t hole_row = box_.contains(searcher) ? row_index(searcher.y, searcher.z) : kNoRow;
  if (hole_row != kNoRow) {
    weights_[row_offset(hole_row) + (searcher.x - box_.lo.x)] = 0.0;
  }
  const double outside = likelihood_->outside(k);
  const double log_outside = likelihood_->log_outside(k);
  const bool prefetch = static_cast<Eigen::Index>(box_.volume()) > kPrefetchAbove;
  const int rows = box_.rows();
  for (std::size_t r = 0; r < segments_.size(); ++r) {
    Segment& seg = segments_[r];
    if (seg.hi < seg.lo) continue;
    const int y = box_.lo.y + static_cast<int>(r % static_cast<std::size_t>(rows));
    const int z = box_.lo.z + static_cast<int>(r / static_cast<std::size_t>(rows));
    const RowPlan p = plan_row(box_, likelihood_->box(), searcher, y, z);
    double* w = weights_.data() + row_offset(r);
    // A whole row ruled out (on the lattice: a hit seen upwind of it).
    if (!p.has_table && outside == 0.0) {
      Run(w + seg.lo, seg.hi - seg.lo + 1).setZero();
      seg = Segment{};
      row_sums_[r] = 0.0;
      if (log_tracked_) row_w_log_w_[r] = 0.0;
      continue;
    }
    if (!p.has_table && outside == 1.0 && r != hole_row) continue;  // a row left as it is
    const double* t = p.has_table ? likelihood_->row(k, p.ey, p.ez) : nullptr;
    if (prefetch) prefetch_row(*this, r + 1, searcher, k);
    // With the logs tracked, log w gains log L (0 where L = 0, leaving it finite).
    const double* log_t =
        log_tracked_ && p.has_table ? likelihood_->log_row(k, p.ey, p.ez) : nullptr;
    double* lw =
        log_tracked_ ? log_weights_.data() + row_offset(r) : nullptr;
    Pieces pieces;
    const int n = split_row(seg.lo, seg.hi, p, -1, pieces);
    double sum = 0.0;
    for (int j = 0; j < n; ++j) {
      const Piece& q = pieces[static_cast<std::size_t>(j)];
      if (q.table) {
        sum += multiply_and_sum(w + q.begin, t + q.begin + p.shift, q.count);
        if (lw != nullptr) {
          Run(lw + q.begin, q.count) += ConstRun(log_t + q.begin + p.shift, q.count);
        }
      } else if (outside == 0.0) {
        Run(w + q.begin, q.count).setZero();
      } else if (outside == 1.0) {
        sum += ConstRun(w + q.begin, q.count).sum();
      } else {
        sum += scale_and_sum(w + q.begin, outside, q.count);
        if (lw != nullptr) Run(lw + q.begin, q.count) += log_outside;
      }
    }
    row_sums_[r] = sum;
    // The row's weights and logs were just written and are still in cache.
    if (lw != nullptr) refresh_row_w_log_w(r);
    trim_row(r);
  }
  refresh_total();
}

void Posterior::exclude(plume::Site site) {
  if (!box_.contains(site)) return;
  const std::size_t r = row_index(site.y, site.z);
  const Eigen::Index i = row_offset(r) + (site.x - box_.lo.x);
  const double old_weight = weights_[i];
  if (old_weight == 0.0) return;
  const Segment old_segment = segments_[r];
  const double old_sum = row_sums_[r];
  weights_[i] = 0.0;
  refresh_row(r);
  if (std::accumulate(row_sums_.begin(), row_sums_.end(), 0.0) == 0.0) {
    weights_[i] = old_weight;
    segments_[r] = old_segment;
    row_sums_[r] = old_sum;
    throw std::domain_error("excluding " + plume::to_string(site) +
                            " leaves no mass: the posterior holds the source there for certain");
  }
  refresh_total();
}

Predictive Posterior::predictive(plume::Site searcher) const {
  const int outcomes = likelihood_->outcome_count();
  Predictive out;
  out.found = mass(searcher);
  std::vector<double> acc(static_cast<std::size_t>(outcomes), 0.0);
  std::vector<const double*> t(static_cast<std::size_t>(outcomes), nullptr);
  const std::size_t hole_row = box_.contains(searcher) ? row_index(searcher.y, searcher.z) : kNoRow;
  const bool prefetch = static_cast<Eigen::Index>(box_.volume()) > kPrefetchAbove;
  const int rows = box_.rows();
  for (std::size_t r = 0; r < segments_.size(); ++r) {
    const Segment seg = segments_[r];
    if (seg.hi < seg.lo) continue;
    const int y = box_.lo.y + static_cast<int>(r % static_cast<std::size_t>(rows));
    const int z = box_.lo.z + static_cast<int>(r / static_cast<std::size_t>(rows));
    const RowPlan p = plan_row(box_, likelihood_->box(), searcher, y, z);
    if (p.has_table) {
      for (int k = 0; k < outcomes; ++k)
        t[static_cast<std::size_t>(k)] = likelihood_->row(k, p.ey, p.ez);
    }
    const double* w = weights_.data() + row_offset(r);
    if (prefetch) prefetch_row(*this, r + 1, searcher, -1);
    Pieces pieces;
    const int n = split_row(seg.lo, seg.hi, p, r == hole_row ? searcher.x - box_.lo.x : -1, pieces);
    for (int j = 0; j < n; ++j) {
      const Piece& q = pieces[static_cast<std::size_t>(j)];
      const ConstRun wq(w + q.begin, q.count);
      if (q.table) {
        // Chunks keep the weights in L1 while the outcomes' table runs stream past them.
        for (Eigen::Index c = 0; c < q.count; c += kChunk) {
          const Eigen::Index m = std::min<Eigen::Index>(kChunk, q.count - c);
          const ConstRun wc(w + q.begin + c, m);
          for (int o = 0; o < outcomes; ++o) {
            acc[static_cast<std::size_t>(o)] +=
                (wc * ConstRun(t[static_cast<std::size_t>(o)] + q.begin + p.shift + c, m)).sum();
          }
        }
      } else {
        const double s = wq.sum();
        for (int k = 0; k < outcomes; ++k)
          acc[static_cast<std::size_t>(k)] += likelihood_->outside(k) * s;
      }
    }
  }
  // The outcomes' tables sum to 1 within 1e-12 at every offset; rescaling to the mass off
  // the searcher's site makes the law sum to 1 to rounding.
  const double sum = std::accumulate(acc.begin(), acc.end(), 0.0);
  const double rest = std::max(0.0, 1.0 - out.found);
  out.outcome.resize(acc.size());
  for (std::size_t k = 0; k < acc.size(); ++k)
    out.outcome[k] = sum > 0.0 ? acc[k] * (rest / sum) : 0.0;
  return out;
}

double Posterior::entropy_nats() const {
  // H = log W - (sum w log w) / W over the raw weights w, W = sum w: the scale drops out.
  // When the log-posterior is kept (log_weights()) this is two dot products; otherwise
  // Eigen evaluates the logs here, vectorised. It is the one pass with a transcendental
  // per cell, and neither the update nor the predictive needs it.
  double total = 0.0;
  double w_log_w = 0.0;
  Eigen::Index live = 0;
  for (std::size_t r = 0; r < segments_.size(); ++r) {
    const Segment seg = segments_[r];
    if (seg.hi < seg.lo) continue;
    const Eigen::Index at = row_offset(r) + seg.lo;
    const ConstRun w(weights_.data() + at, seg.hi - seg.lo + 1);
    total += w.sum();
    live += (w > 0.0).count();
    if (log_tracked_) {
      w_log_w += (w * ConstRun(log_weights_.data() + at, w.size())).sum();
    } else {
      w_log_w += (w > 0.0).select(w * w.log(), 0.0).sum();
    }
  }
  const double h = std::log(total) - w_log_w / total;
  // Rounding may step a hair outside the exact bounds 0 <= H <= log(live cells).
  return std::clamp(h, 0.0, std::log(static_cast<double>(live)));
}

double Posterior::entropy_bits() const { return entropy_nats() / std::numbers::ln2; }

double Posterior::mass(plume::Site s) const {
  if (!box_.contains(s)) return 0.0;
  return weights_[row_offset(row_index(s.y, s.z)) + (s.x - box_.lo.x)] * scale_;
}

plume::Site Posterior::map_site() const {
  double best = -1.0;
  std::size_t best_row = 0;
  for (std::size_t r = 0; r < segments_.size(); ++r) {
    const Segment seg = segments_[r];
    if (seg.hi < seg.lo) continue;
    const double m =
        ConstRun(weights_.data() + row_offset(r) + seg.lo,
                 seg.hi - seg.lo + 1)
            .maxCoeff();
    if (m > best) {  // strict: ties keep the earlier row
      best = m;
      best_row = r;
    }
  }
  const double* w = weights_.data() + row_offset(best_row);
  int i = segments_[best_row].lo;
  while (w[i] != best) ++i;  // the first column holding the maximum
  const int rows = box_.rows();
  return {box_.lo.x + i, box_.lo.y + static_cast<int>(best_row % static_cast<std::size_t>(rows)),
          box_.lo.z + static_cast<int>(best_row / static_cast<std::size_t>(rows))};
}

std::array<double, 3> Posterior::mean() const {
  double total = 0.0;
  double sx = 0.0;
  double sy = 0.0;
  double sz = 0.0;
  const int rows = box_.rows();
  for (std::size_t r = 0; r < segments_.size(); ++r) {
    const Segment seg = segments_[r];
    if (seg.hi < seg.lo) continue;
    const Eigen::Index n = seg.hi - seg.lo + 1;
    const ConstRun w(weights_.data() + row_offset(r) + seg.lo, n);
    const double s = w.sum();
    total += s;
    sx += (w * columns_.segment(seg.lo, n)).sum();
    sy += s * (box_.lo.y + static_cast<int>(r % static_cast<std::size_t>(rows)));
    sz += s * (box_.lo.z + static_cast<int>(r / static_cast<std::size_t>(rows)));
  }
  return {sx / total, sy / total, sz / total};
}

std::size_t Posterior::live_cells() const {
  std::size_t live = 0;
  for (std::size_t r = 0; r < segments_.size(); ++r) {
    const Segment seg = segments_[r];
    if (seg.hi < seg.lo) continue;
    const ConstRun w(weights_.data() + row_offset(r) + seg.lo,
                     seg.hi - seg.lo + 1);
    live += static_cast<std::size_t>((w > 0.0).count());
  }
  return live;
}

SiteBox Posterior::live_box() const {
  SiteBox live{{std::numeric_limits<int>::max(), std::numeric_limits<int>::max(),
                std::numeric_limits<int>::max()},
               {std::numeric_limits<int>::min(), std::numeric_limits<int>::min(),
                std::numeric_limits<int>::min()}};
  const int rows = box_.rows();
  for (std::size_t r = 0; r < segments_.size(); ++r) {
    const Segment seg = segments_[r];
    if (seg.hi < seg.lo)
      continue;  // segments end on positive weights, so they bound the live cells
    const int y = box_.lo.y + static_cast<int>(r % static_cast<std::size_t>(rows));
    const int z = box_.lo.z + static_cast<int>(r / static_cast<std::size_t>(rows));
    live.lo = {std::min(live.lo.x, box_.lo.x + seg.lo), std::min(live.lo.y, y),
               std::min(live.lo.z, z)};
    live.hi = {std::max(live.hi.x, box_.lo.x + seg.hi), std::max(live.hi.y, y),
               std::max(live.hi.z, z)};
  }
  return live;
}

double Posterior::total() const {
  double sum = 0.0;
  for (std::size_t r = 0; r < segments_.size(); ++r) {
    const Segment seg = segments_[r];
    if (seg.hi < seg.lo) continue;
    sum += ConstRun(weights_.data() + row_offset(r) + seg.lo,
                    seg.hi - seg.lo + 1)
               .sum();
  }
  return sum * scale_;
}

double RowPrior::weight(int distance) const {
  if (shape == RowPriorShape::uniform) return 1.0;
  return std::pow(static_cast<double>(distance), -exponent);
}

void RowPrior::validate() const {
  if (shape == RowPriorShape::scale_free && !(exponent > 0.0 && exponent <= kMaxPriorExponent)) {
    throw std::invalid_argument("the scale-free prior's exponent must lie in (0, " +
                                plume::shortest(kMaxPriorExponent) + "], got " + plume::shortest(exponent));
  }
}

std::string_view to_string(RowPriorShape shape) {
  return shape == RowPriorShape::uniform ? "uniform" : "scale-free";
}

RowPriorShape parse_row_prior_shape(std::string_view name) {
  if (name == "uniform") return RowPriorShape::uniform;
  if (name == "scale-free") return RowPriorShape::scale_free;
  throw std::invalid_argument("unknown prior '" + std::string(name) + "' (known: uniform, scale-free)");
}

void Posterior::weight_rows(const std::vector<double>& factors) {
  if (factors.size() != segments_.size()) {
    throw std::invalid_argument("weight_rows needs one factor per row of the box (" +
                                std::to_string(segments_.size()) + "), got " + std::to_string(factors.size()));
  }
  double kept = 0.0;
  for (std::size_t r = 0; r < factors.size(); ++r) {
    if (!(factors[r] >= 0.0 && std::isfinite(factors[r]))) {
      throw std::invalid_argument("a row's prior factor must be finite and >= 0, got " + std::to_string(factors[r]));
    }
    kept += factors[r] * row_sums_[r];
  }
  if (!(kept > 0.0)) throw std::invalid_argument("the rows' prior factors leave no mass");
  for (std::size_t r = 0; r < factors.size(); ++r) {
    const Segment seg = segments_[r];
    if (seg.hi < seg.lo) continue;
    Run(weights_.data() + row_offset(r) + seg.lo, seg.hi - seg.lo + 1) *= factors[r];
    refresh_row(r);
  }
  refresh_total();
  if (log_tracked_) compute_log_weights();
}

Posterior lattice_prior(std::shared_ptr<const Likelihood> likelihood, plume::Site searcher,
                        plume::Observation contact, int depth, const RowPrior& rows) {
  rows.validate();
  if (!likelihood) throw std::invalid_argument("the lattice prior needs a likelihood, got none");
  if (depth < 0) {
    throw std::invalid_argument(
        "the prior's depth (rows upwind of the first contact's patch origin) "
        "cannot be negative, got " +
        std::to_string(depth));
  }
  if (contact.hits != 1 || contact.dx < -1 || contact.dx > 1) {
    throw std::invalid_argument(
        "the lattice prior starts from a first contact, a lattice hit with dx "
        "in {-1, 0, +1}; got '" +
        plume::to_string(contact) + "'");
  }
  // The deepest candidate row lies depth + 1 rows upwind of the searcher.
  const OffsetBox& tables = likelihood->box();
  if (tables.lo.y > -(depth + 1)) {
    throw std::invalid_argument("likelihood '" + likelihood->name() + "' is tabulated " +
                                std::to_string(-tables.lo.y) +
                                " rows upwind of the searcher, but a "
                                "prior of depth " +
                                std::to_string(depth) + " needs " + std::to_string(depth + 1) +
                                ": make it with max_depth >= " + std::to_string(depth + 1));
  }
  const plume::Site p = plume::patch_origin(searcher, contact);
  // The cone {s : s.y <= P.y, |s.x - P.x| <= P.y - s.y} down to depth rows upwind of P;
  // the contact's own update then zeroes what lies outside the cone.
  Posterior posterior(std::move(likelihood),
                      SiteBox{{p.x - depth, p.y - depth, p.z}, {p.x + depth, p.y, p.z}});
  if (rows.shape != RowPriorShape::uniform) {
    // Row index r holds y = p.y - depth + r, that is searcher.y - y rows upwind.
    std::vector<double> factors;
    for (int y = p.y - depth; y <= p.y; ++y) factors.push_back(rows.weight(searcher.y - y));
    posterior.weight_rows(factors);
  }
  posterior.update(searcher, contact);
  return posterior;
}

}  // namespace olfsearch::inference
