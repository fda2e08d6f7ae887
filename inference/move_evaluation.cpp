// SPDX-License-Identifier: BSD-3-Clause
#include "inference/move_evaluation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "inference/entropy_kernel.hpp"

namespace olfsearch::inference {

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
// Four lanes fill an AVX register; on the x86-64 baseline (SSE2) two registers of two
// would run short of registers in the fused runs below, so two lanes there (measured:
// four and eight lanes are slower on SSE2, eight slower than four on AVX-512).
#ifdef __AVX__
constexpr Eigen::Index kLanes = 4;
#else
constexpr Eigen::Index kLanes = 2;
#endif
using Lanes = Eigen::Array<double, kLanes, 1>;
using LaneRun = Eigen::Map<const Lanes>;

// The raw sums of one destination, gathered row by row: for each outcome k,
//   a[k] = sum w L_k   and   b[k] = sum w L_k (lw + log L_k) = sum (w lw) L_k + w (L_k log L_k),
// and over the same cells sum w and sum w lw, from which the cells left out (beyond the
// tables' support) are accounted for at once. a and b are the look's own storage.
struct RawLook {
  double* a = nullptr;
  double* b = nullptr;
  double w_in = 0.0;
  double wlw_in = 0.0;
};

// One run of n cells of one row against the table entries like[k], plogp[k] (k < K): every
// outcome in the same pass, so that each weight and log-weight is read once for all of
// them, and the tables of L log L spare the sum w L log L a multiply per cell.
template <int K>
void fused_run(const double* w, const double* lw, const double* const* like, const double* const* plogp,
               Eigen::Index n, RawLook& raw) {
  std::array<Lanes, K> a;
  std::array<Lanes, K> b;
  a.fill(Lanes::Zero());
  b.fill(Lanes::Zero());
  Lanes w_in = Lanes::Zero();
  Lanes wlw_in = Lanes::Zero();
  Eigen::Index i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    const Lanes wi = LaneRun(w + i);
    const Lanes wlwi = wi * LaneRun(lw + i);
    w_in += wi;
    wlw_in += wlwi;
    for (int k = 0; k < K; ++k) {
      const Lanes l = LaneRun(like[k] + i);
      a[k] += wi * l;
      b[k] += wlwi * l + wi * LaneRun(plogp[k] + i);
    }
  }
  std::array<double, K> ta;
  std::array<double, K> tb;
  for (int k = 0; k < K; ++k) {
    ta[k] = a[k].sum();
    tb[k] = b[k].sum();
  }
  double tw = w_in.sum();
  double twlw = wlw_in.sum();
  for (; i < n; ++i) {
    const double wlwi = w[i] * lw[i];
    tw += w[i];
    twlw += wlwi;
    for (int k = 0; k < K; ++k) {
      ta[k] += w[i] * like[k][i];
      tb[k] += wlwi * like[k][i] + w[i] * plogp[k][i];
    }
  }
  for (int k = 0; k < K; ++k) {
    raw.a[k] += ta[k];
    raw.b[k] += tb[k];
  }
  raw.w_in += tw;
  raw.wlw_in += twlw;
}

// The same for any number of outcomes, one outcome after the other (the fused runs are
// compiled for the alphabets of the built-in worlds; a larger one takes this path).
void outcome_by_outcome_run(const double* w, const double* lw, const double* const* like, const double* const* plogp,
                            int outcomes, Eigen::Index n, RawLook& raw) {
  for (int k = 0; k < outcomes; ++k) {
    double ta = 0.0;
    double tb = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      ta += w[i] * like[k][i];
      tb += w[i] * lw[i] * like[k][i] + w[i] * plogp[k][i];
    }
    raw.a[k] += ta;
    raw.b[k] += tb;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    raw.w_in += w[i];
    raw.wlw_in += w[i] * lw[i];
  }
}

constexpr int kMostFusedOutcomes = 8;

void run_sums(const double* w, const double* lw, const double* const* like, const double* const* plogp, int outcomes,
              Eigen::Index n, RawLook& raw) {
  switch (outcomes) {
    case 1: return fused_run<1>(w, lw, like, plogp, n, raw);
    case 2: return fused_run<2>(w, lw, like, plogp, n, raw);
    case 3: return fused_run<3>(w, lw, like, plogp, n, raw);
    case 4: return fused_run<4>(w, lw, like, plogp, n, raw);
    case 5: return fused_run<5>(w, lw, like, plogp, n, raw);
    case 6: return fused_run<6>(w, lw, like, plogp, n, raw);
    case 7: return fused_run<7>(w, lw, like, plogp, n, raw);
    case kMostFusedOutcomes: return fused_run<kMostFusedOutcomes>(w, lw, like, plogp, n, raw);
    default: return outcome_by_outcome_run(w, lw, like, plogp, outcomes, n, raw);
  }
}

// The outcome whose probability is derived rather than summed: the one most probable
// outside the tables, where it dominates, so that its difference loses no precision.
int complement_outcome(const inference::Likelihood& lik) {
  int c = 0;
  for (int k = 1; k < lik.outcome_count(); ++k) {
    if (lik.outside(k) > lik.outside(c)) c = k;
  }
  return c;
}

// The run of live cells of posterior row r (its segment `seg`, at `row`) that a likelihood
// table row covers as seen from `dest`: n cells from cell index `cell`, against the table
// entries from offset `entry` of every table (Likelihood::table). Only the columns of the
// row's support are covered; every other cell sees the outside law, which the looks add
// from the whole-belief totals. n = 0 when the row has no such run. `to_cell` is
// tbox.lo.x + dest.x - box.lo.x: table column c sees cell column c + to_cell.
struct TableRun {
  std::size_t cell = 0;
  std::size_t entry = 0;
  Eigen::Index n = 0;
};

inline TableRun table_run(const inference::Likelihood& lik, inference::Posterior::Segment seg, std::size_t r,
                          std::size_t stride, RowGeometry row, plume::Site dest, int to_cell,
                          const inference::Likelihood::Columns* supports = nullptr) {
  const int ey = row.y - dest.y;
  const int ez = row.z - dest.z;
  if (!lik.has_table_row(ey, ez)) return {};
  const inference::Likelihood::TableRow table_row = lik.table_row(ey, ez);
  // A bounded look reads only the columns outside the far field (FarField::supports).
  const inference::Likelihood::Columns support =
      supports == nullptr
          ? table_row.support
          : supports[static_cast<std::size_t>(ez - lik.box().lo.z) * static_cast<std::size_t>(lik.box().rows()) +
                     static_cast<std::size_t>(ey - lik.box().lo.y)];
  const int i_lo = std::max(seg.lo, support.lo + to_cell);
  const int i_hi = std::min(seg.hi, support.hi + to_cell);
  if (i_hi < i_lo) return {};
  return {r * stride + static_cast<std::size_t>(i_lo), table_row.offset + static_cast<std::size_t>(i_lo - to_cell),
          static_cast<Eigen::Index>(i_hi - i_lo + 1)};
}

int to_cell_of(const BeliefView& b, plume::Site dest) {
  return b.shape->likelihood().box().lo.x + dest.x - b.shape->box().lo.x;
}

// Calls visit(run) for every table run of the belief as seen from `dest`, row by row.
template <class Visit>
void for_each_table_run(const BeliefView& b, plume::Site dest, Visit&& visit) {
  const auto& box = b.shape->box();
  const auto& lik = b.shape->likelihood();
  const auto stride = static_cast<std::size_t>(b.stride);
  const int to_cell = to_cell_of(b, dest);
  for (std::size_t r = 0; r < b.segments->size(); ++r) {
    const auto seg = (*b.segments)[r];
    if (seg.hi < seg.lo) continue;
    const TableRun run = table_run(lik, seg, r, stride, row_site(box, r), dest, to_cell);
    if (run.n > 0) visit(run);
  }
}

// The destination's own cell: its raw weight (0 when it is not live) and its index.
struct DestinationCell {
  double weight = 0.0;
  std::size_t cell = 0;
};

DestinationCell destination_cell(const BeliefView& b, plume::Site dest) {
  const auto& box = b.shape->box();
  if (!box.contains(dest)) return {};
  const auto r = b.shape->row_index(dest.y, dest.z);
  const int i = dest.x - box.lo.x;
  const auto seg = (*b.segments)[r];
  if (i < seg.lo || i > seg.hi) return {};
  const std::size_t cell = r * static_cast<std::size_t>(b.stride) + static_cast<std::size_t>(i);
  return {b.weights[cell], cell};
}

void require_one_look_per_destination(const char* who, std::size_t destinations, std::size_t looks) {
  if (destinations != looks) {
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(destinations) + " destinations but " +
                                std::to_string(looks) + " looks");
  }
}

}  // namespace

BeliefView BeliefView::of(const inference::Posterior& p) {
  const double* log_weights = p.log_weights();  // starts the tracking of row_w_log_w
  BeliefView b;
  b.shape = &p;
  b.weights = p.weights();
  b.log_weights = log_weights;
  b.segments = &p.segments();
  b.scale = p.scale();
  b.row_sums = p.row_sums().data();
  b.row_w_log_w = p.row_w_log_w().data();
  b.stride = p.row_stride();
  b.margin = p.row_margin();
  b.zero_outside_segments = true;
  return b;
}

BeliefTotals totals(const BeliefView& b) {
  const auto& segments = *b.segments;
  if (b.row_sums != nullptr && b.row_w_log_w != nullptr) {
    // Kept by the posterior's update: one add per row, none per cell.
    BeliefTotals t;
    for (std::size_t r = 0; r < segments.size(); ++r) {
      t.weight += b.row_sums[r];
      t.weight_log_weight += b.row_w_log_w[r];
    }
    return t;
  }
  const auto stride = static_cast<std::size_t>(b.stride);
  kernels::WeightSums sums;
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    if (seg.hi < seg.lo) continue;
    const auto offset = r * stride + static_cast<std::size_t>(seg.lo);
    kernels::add_weight_sums({b.weights + offset, b.log_weights + offset, seg.hi - seg.lo + 1}, sums);
  }
  return {sums.w, sums.w_log_w};
}

namespace {

// The row-by-row part of a look is done; add what the cells outside the tables' support,
// and the destination's own cell, contribute, and turn raw sums into probabilities and
// entropies.
void finish_look(const BeliefView& b, const BeliefTotals& t, plume::Site dest, const RawLook& raw, MoveLook& out) {
  const auto& lik = b.shape->likelihood();
  const int outcomes = lik.outcome_count();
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
  const DestinationCell d = destination_cell(b, dest);
  const double w_dest = d.weight;
  if (w_dest > 0.0) {
    const double lw_dest = b.log_weights[d.cell];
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
  require_one_look_per_destination("look_at", destinations.size(), out.size());
  const auto& lik = b.shape->likelihood();
  const int outcomes = lik.outcome_count();

  // Raw sums over the cells where the tables are read, in each look's own storage until
  // finish_look(): p_outcome[k] holds sum w L_k, entropy_after[k] sum w L_k (lw + log L_k).
  std::vector<RawLook> raw(destinations.size());
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j].p_outcome.assign(static_cast<std::size_t>(outcomes), 0.0);
    out[j].entropy_after.assign(static_cast<std::size_t>(outcomes), 0.0);
    raw[j].a = out[j].p_outcome.data();
    raw[j].b = out[j].entropy_after.data();
  }
  std::vector<const double*> like(static_cast<std::size_t>(outcomes));
  std::vector<const double*> plogp(static_cast<std::size_t>(outcomes));

  // One destination after the other, each a pass over the live rows: the tables are
  // then read in order, which the prefetcher follows (rows outside and destinations
  // inside measured no faster: the weights stay in cache either way).
  for (std::size_t j = 0; j < destinations.size(); ++j) {
    for_each_table_run(b, destinations[j], [&](const TableRun& run) {
      for (int k = 0; k < outcomes; ++k) {
        like[static_cast<std::size_t>(k)] = lik.table(k) + run.entry;
        plogp[static_cast<std::size_t>(k)] = lik.plogp_table(k) + run.entry;
      }
      run_sums(b.weights + run.cell, b.log_weights + run.cell, like.data(), plogp.data(), outcomes, run.n, raw[j]);
    });
  }
  for (std::size_t j = 0; j < destinations.size(); ++j) finish_look(b, t, destinations[j], raw[j], out[j]);
}

namespace {

// The outcomes an expected entropy sums, in order: every one but the complement c. Held
// inline (no allocation per look) up to the fused kernels' table count; beyond, in `more`.
struct SummedOutcomes {
  std::array<int, kernels::kMostFusedTables> inline_k{};
  std::vector<int> more;
  int count = 0;

  SummedOutcomes(int outcomes, int c) {
    if (outcomes - 1 > kernels::kMostFusedTables) more.reserve(static_cast<std::size_t>(outcomes));
    for (int k = 0; k < outcomes; ++k) {
      if (k == c) continue;
      if (more.capacity() > 0) {
        more.push_back(k);
      } else {
        inline_k[static_cast<std::size_t>(count)] = k;
      }
      ++count;
    }
  }
  int size() const { return count; }
  int operator[](int i) const {
    return more.empty() ? inline_k[static_cast<std::size_t>(i)] : more[static_cast<std::size_t>(i)];
  }
};

// Adds to `sums` every destination's sums over the table runs of the belief: table row by
// table row, with every destination at once. The destinations are neighbours, so each sees
// the same table row, from a posterior row of its own, and the kernel loads each table
// entry once for all of them. When the law is even in y (Likelihood::even_in_y), table rows
// ey and -ey are one: each destination's two rows at +-ey go to the kernel as a pair whose
// weights it adds before reading the table, which halves the products.
class TableRowWalk {
 public:
  TableRowWalk(const BeliefView& b, std::span<const plume::Site> destinations, const SummedOutcomes& summed,
               kernels::EntropySumsStore& sums, const FarFieldCut& cut)
      : b_(b),
        cut_(cut),
        lik_(b.shape->likelihood()),
        box_(b.shape->box()),
        width_(static_cast<std::size_t>(box_.width())),
        stride_(static_cast<std::size_t>(b.stride)),
        rows_(static_cast<std::size_t>(box_.rows())),
        destinations_(destinations),
        sums_(sums),
        tables_(summed.size()),
        row_sums_(kernels::row_sums_for(tables_)) {
    if (tables_ > kernels::kMostFusedTables) {
      more_tables_of_.resize(static_cast<std::size_t>(tables_));
      more_like_.resize(static_cast<std::size_t>(tables_));
    }
    for (int k = 0; k < tables_; ++k) tables_of()[k] = lik_.table(summed[k]);
    for (std::size_t j = 0; j < destinations.size(); ++j) to_cell_[j] = to_cell_of(b, destinations[j]);
  }

  void run() {
    if (destinations_.empty()) return;
    const auto& tbox = lik_.box();
    // Only the table rows some destination sees from inside the box.
    const auto [y_lo, y_hi] = std::minmax_element(destinations_.begin(), destinations_.end(),
                                                  [](plume::Site p, plume::Site q) { return p.y < q.y; });
    const auto [z_lo, z_hi] = std::minmax_element(destinations_.begin(), destinations_.end(),
                                                  [](plume::Site p, plume::Site q) { return p.z < q.z; });
    const int ey_first = std::max(tbox.lo.y, box_.lo.y - y_hi->y);
    const int ey_last = std::min(tbox.hi.y, box_.hi.y - y_lo->y);
    const int ez_first = std::max(tbox.lo.z, box_.lo.z - z_hi->z);
    const int ez_last = std::min(tbox.hi.z, box_.hi.z - z_lo->z);
    for (int ez = ez_first; ez <= ez_last; ++ez) {
      if (!lik_.even_in_y()) {
        for (int ey = ey_first; ey <= ey_last; ++ey) single_rows(ey, ez);
        continue;
      }
      single_rows(0, ez);
      for (int e = 1; e <= std::max(-ey_first, ey_last); ++e) mirrored_rows(e, ez);
    }
  }

 private:
  // Destination j's cells at table row (ey, ez): n cells from weight index `cell`, at
  // table columns lo..lo + n - 1; n = 0 when it sees none. (Plain scalars: this runs for
  // every destination and table row, and small structs copied through the stack stall.)
  struct Seen {
    std::size_t cell;
    std::ptrdiff_t lo;
    std::ptrdiff_t n;
  };
  // The table row (ey, ez) and the columns a look reads of it (the far field's, for a
  // bounded look): the same for every destination, so found once per table row.
  struct ReadRow {
    inference::Likelihood::TableRow row;
    inference::Likelihood::Columns columns;
  };
  [[gnu::always_inline]] ReadRow read_row(int ey, int ez) const {
    if (!lik_.has_table_row(ey, ez)) return {};  // no columns: no destination sees it
    const inference::Likelihood::TableRow row = lik_.table_row(ey, ez);
    if (cut_.supports == nullptr) return {row, row.support};
    const auto& tbox = lik_.box();
    return {row, cut_.supports[static_cast<std::size_t>(ez - tbox.lo.z) * static_cast<std::size_t>(tbox.rows()) +
                               static_cast<std::size_t>(ey - tbox.lo.y)]};
  }

  // (The same cells as table_run(), with the table row found once for all destinations.)
  [[gnu::always_inline]] Seen seen(std::size_t j, int ey, int ez, const ReadRow& t) const {
    const int y = ey + destinations_[j].y;
    const int z = ez + destinations_[j].z;
    if (y < box_.lo.y || y > box_.hi.y || z < box_.lo.z || z > box_.hi.z) return {0, 0, 0};
    const std::size_t r = static_cast<std::size_t>(z - box_.lo.z) * rows_ + static_cast<std::size_t>(y - box_.lo.y);
    const auto seg = (*b_.segments)[r];
    if (cut_.skipped_rows != nullptr && cut_.skipped_rows[r] != 0) return {0, 0, 0};
    const int to_cell = to_cell_[j];
    const int i_lo = std::max(seg.lo, t.columns.lo + to_cell);
    const int i_hi = std::min(seg.hi, t.columns.hi + to_cell);
    if (i_hi < i_lo) return {0, 0, 0};  // also an empty row (seg.hi < seg.lo) or no columns
    return {r * stride_ + static_cast<std::size_t>(i_lo), static_cast<std::ptrdiff_t>(i_lo - to_cell),
            static_cast<std::ptrdiff_t>(i_hi - i_lo + 1)};
  }

  void take(std::size_t j, Seen s, const double* mirror) {
    lo_[j] = s.lo;
    hi_[j] = s.lo + s.n - 1;
    w_of_[j] = b_.weights + s.cell;
    mirror_of_[j] = mirror;
  }
  void skip(std::size_t j) {
    lo_[j] = 0;
    hi_[j] = -1;
    mirror_of_[j] = nullptr;  // a destination without cells is never read
  }

  // Table row (ey, ez), each destination seeing it from one posterior row.
  void single_rows(int ey, int ez) {
    const ReadRow read = read_row(ey, ez);
    if (read.columns.hi < read.columns.lo) return;  // all far field: no destination reads it
    const inference::Likelihood::TableRow& table_row = read.row;
    bool any = false;
    for (std::size_t j = 0; j < destinations_.size(); ++j) {
      const Seen s = seen(j, ey, ez, read);
      if (s.n == 0) {
        skip(j);
        continue;
      }
      take(j, s, nullptr);
      any = true;
    }
    if (any) add(table_row, false);
  }

  // Table rows (e, ez) and (-e, ez), the same entries: a destination whose two rows cover
  // the same columns gives them as a pair; one with a single row gives it with zeros; one
  // whose rows cover different columns gives its row at -e in a second, unpaired pass.
  void mirrored_rows(int e, int ez) {
    const ReadRow up_read = read_row(e, ez);
    const ReadRow down_read = read_row(-e, ez);
    // Both rows all far field (most rows of a bounded look on a large grid): nothing to read.
    if (up_read.columns.hi < up_read.columns.lo && down_read.columns.hi < down_read.columns.lo) return;
    const inference::Likelihood::TableRow& up_row = up_read.row;
    const inference::Likelihood::TableRow& down_row = down_read.row;
    bool any = false;
    unsigned deferred = 0;  // bit j: destination j's row at -e waits for the second pass
    Seen below[kernels::kMostDestinations];
    for (std::size_t j = 0; j < destinations_.size(); ++j) {
      const Seen up = seen(j, e, ez, up_read);
      const Seen down = seen(j, -e, ez, down_read);
      if (up.n > 0 && down.n > 0 && up.lo == down.lo && up.n == down.n) {
        take(j, up, b_.weights + down.cell);
      } else if (up.n > 0) {
        take(j, up, zeros());
        if (down.n > 0) {
          below[j] = down;
          deferred |= 1U << j;
        }
      } else if (down.n > 0) {
        take(j, down, zeros());
      } else {
        skip(j);
        continue;
      }
      any = true;
    }
    if (any) add(up_row, true);
    if (deferred == 0) return;
    for (std::size_t j = 0; j < destinations_.size(); ++j) {
      if ((deferred >> j) & 1U) {
        take(j, below[j], nullptr);
      } else {
        skip(j);
      }
    }
    add(down_row, false);
  }

  void add(const inference::Likelihood::TableRow& table_row, bool paired) {
    const double* const* tables_of = this->tables_of();
    const double** like = this->like();
    for (int k = 0; k < tables_; ++k) like[k] = tables_of[k] + table_row.offset;
    const kernels::SharedRow row{like,
                                 lik_.outcome_entropy_table() + table_row.offset,
                                 tables_,
                                 static_cast<int>(destinations_.size()),
                                 w_of_.data(),
                                 lo_.data(),
                                 hi_.data(),
                                 paired ? mirror_of_.data() : nullptr};
    row_sums_(row, sums_.sums());  // destinations <= kMostDestinations: checked by the look
  }

  const double* zeros() {
    if (zeros_.empty()) zeros_.assign(width_, 0.0);
    return zeros_.data();
  }

  const BeliefView& b_;
  const FarFieldCut& cut_;
  const inference::Likelihood& lik_;
  const inference::SiteBox& box_;
  std::size_t width_;
  std::size_t stride_;
  std::size_t rows_;
  std::span<const plume::Site> destinations_;
  kernels::EntropySumsStore& sums_;
  // Per summed outcome, its table, and its row being summed; inline up to the fused
  // kernels' count (no allocation per look), beyond in the vectors.
  int tables_;
  kernels::RowSumsFunction row_sums_;
  std::array<const double*, kernels::kMostFusedTables> tables_of_{};
  std::array<const double*, kernels::kMostFusedTables> like_{};
  std::vector<const double*> more_tables_of_;
  std::vector<const double*> more_like_;
  std::array<int, kernels::kMostDestinations> to_cell_{};
  std::vector<double> zeros_;

  const double** tables_of() { return more_tables_of_.empty() ? tables_of_.data() : more_tables_of_.data(); }
  const double** like() { return more_like_.empty() ? like_.data() : more_like_.data(); }
  std::array<const double*, kernels::kMostDestinations> w_of_{};
  std::array<const double*, kernels::kMostDestinations> mirror_of_{};
  std::array<std::ptrdiff_t, kernels::kMostDestinations> lo_{};
  std::array<std::ptrdiff_t, kernels::kMostDestinations> hi_{};
};

void add_table_rows(const BeliefView& b, std::span<const plume::Site> destinations, const SummedOutcomes& summed,
                    kernels::EntropySumsStore& sums, const FarFieldCut& cut) {
  TableRowWalk(b, destinations, summed, sums, cut).run();
}

// Destination j's look from its sums: the complement outcome, the cells outside the
// tables' support and the destination's own cell added, raw sums turned into probabilities.
// What every destination's finish shares: the scale's logarithm, once per look, and the
// law of an observation at the destination's own cell, which the likelihood keeps
// (Likelihood::source_law; the logarithms were a tenth of a decision on the standard
// isotropic grid).
struct SharedFinish {
  double log_scale = 0.0;
  double h_dest = 0.0;  // the entropy of the observation at the destination's own cell
  const std::vector<double>& like_dest;  // the outcomes' probabilities there

  SharedFinish(const BeliefView& b, const inference::Likelihood& lik)
      : log_scale(std::log(b.scale)), h_dest(lik.source_entropy()), like_dest(lik.source_law()) {}
  double like_at_dest(int k) const { return like_dest[static_cast<std::size_t>(k)]; }
};

void finish_expected_entropy(const BeliefView& b, const BeliefTotals& t, plume::Site dest,
                             const kernels::EntropySumsStore& sums, int j, const SummedOutcomes& summed, int c,
                             const SharedFinish& shared, MoveLook& look) {
  const auto& lik = b.shape->likelihood();
  const int outcomes = lik.outcome_count();
  auto& a = look.p_outcome;
  a.assign(static_cast<std::size_t>(outcomes), 0.0);
  look.entropy_after.clear();
  const int q = summed.size();
  const double w_in = sums.total(j, q);
  const double wh_in = sums.total(j, q + 1);
  double summed_weight = 0.0;
  for (int k = 0; k < q; ++k) {
    const double a_k = sums.total(j, k);
    a[static_cast<std::size_t>(summed[k])] = a_k;
    summed_weight += a_k;
  }
  a[static_cast<std::size_t>(c)] = w_in - summed_weight;

  // The cells outside the tables' support see the outside law.
  const double w_out = t.weight - w_in;
  for (int k = 0; k < outcomes; ++k) a[static_cast<std::size_t>(k)] += lik.outside(k) * w_out;
  double b_total = t.weight_log_weight - (wh_in + lik.outside_outcome_entropy() * w_out);

  // The destination holds the source with probability p_found and emits no outcome.
  const DestinationCell d = destination_cell(b, dest);
  const double w_dest = d.weight;
  if (w_dest > 0.0) {
    for (int k = 0; k < outcomes; ++k) a[static_cast<std::size_t>(k)] -= w_dest * shared.like_at_dest(k);
    b_total -= w_dest * (b.log_weights[d.cell] - shared.h_dest);
  }

  // Raw sums -> probabilities: pi = c w, log pi = log w + log c.
  const double scale = b.scale;
  const double log_scale = shared.log_scale;
  double p_total = 0.0;
  double a_log_a = 0.0;
  for (double& p : a) {
    p = std::max(0.0, scale * p);
    p_total += p;
    if (p > 0.0) a_log_a += p * std::log(p);
  }
  look.p_found = scale * w_dest;
  // E = sum_k A_k log A_k - sum_k B_k; rounding can leave it a hair below 0.
  look.expected_entropy = std::max(0.0, a_log_a - (scale * b_total + log_scale * p_total));
}

}  // namespace

void look_at_expected_entropy(const BeliefView& b, const BeliefTotals& t, std::span<const plume::Site> destinations,
                              std::span<MoveLook> out, const FarFieldCut& cut, FoldedSums folded) {
  require_one_look_per_destination("look_at_expected_entropy", destinations.size(), out.size());
  if (destinations.size() > static_cast<std::size_t>(kernels::kMostDestinations)) {
    throw std::invalid_argument("look_at_expected_entropy: " + std::to_string(destinations.size()) +
                                " destinations, at most " + std::to_string(kernels::kMostDestinations));
  }
  const auto& lik = b.shape->likelihood();
  const int c = complement_outcome(lik);
  const SummedOutcomes summed(lik.outcome_count(), c);
  // Destination j's sums of w L_k for the summed outcomes in order, of w, and of w H_obs.
  kernels::EntropySumsStore sums(static_cast<int>(destinations.size()), summed.size());
  if (folded.law != nullptr && folded.belief != nullptr && FoldedBelief::serves(*folded.law, b, destinations)) {
    std::array<int, kernels::kMostFusedTables> outcomes{};  // serves(): at most this many summed
    for (int k = 0; k < summed.size(); ++k) outcomes[static_cast<std::size_t>(k)] = summed[k];
    const Reach reach = cut.supports == nullptr ? folded.law->reach()
                        : cut.reach            ? *cut.reach
                                               : reach_of(lik, cut.supports);
    folded.belief->add_sums(*folded.law, b, destinations,
                            std::span<const int>(outcomes.data(), static_cast<std::size_t>(summed.size())), reach,
                            cut.skipped_rows, sums);
  } else {
    add_table_rows(b, destinations, summed, sums, cut);
  }
  const SharedFinish shared(b, lik);
  for (std::size_t j = 0; j < destinations.size(); ++j) {
    finish_expected_entropy(b, t, destinations[j], sums, static_cast<int>(j), summed, c, shared, out[j]);
  }
}

void look_at(const BeliefView& b, const BeliefTotals& t, plume::Site dest, MoveLook& out) {
  look_at(b, t, std::span<const plume::Site>(&dest, 1), std::span<MoveLook>(&out, 1));
}

double stranded_mass(const BeliefView& b, const plume::World& world, plume::Site destination) {
  const auto& box = b.shape->box();
  const auto stride = static_cast<std::size_t>(b.stride);
  double stranded = 0.0;
  const auto& segments = *b.segments;
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    if (seg.hi < seg.lo) continue;
    const auto row = row_site(box, r);
    if (world.can_reach({box.lo.x + seg.lo, row.y, row.z}, destination)) continue;
    if (b.row_sums != nullptr) {
      stranded += b.row_sums[r];
      continue;
    }
    const auto n = static_cast<Eigen::Index>(seg.hi - seg.lo + 1);
    stranded += ConstSegment(b.weights + r * stride + static_cast<std::size_t>(seg.lo), n).sum();
  }
  return stranded * b.scale;
}

namespace {

// Raw sums of w and of w max(|x - x_d| + a, b) over the cells [from, to] of one row, cell
// by cell (x_d - box.lo.x = `centre`, in columns).
struct StepSums {
  double mass = 0.0;
  double steps = 0.0;
};

StepSums cell_steps(const double* row, int from, int to, int centre, plume::World::RowSteps along) {
  if (to < from) return {};
  const auto n = static_cast<Eigen::Index>(to - from + 1);
  const ConstSegment w(row + from, n);
  // dx = x - destination.x over the cells: integers, exact in doubles.
  const double dx_lo = static_cast<double>(from - centre);
  const auto dx = Eigen::ArrayXd::LinSpaced(n, dx_lo, dx_lo + static_cast<double>(n - 1));
  const auto row_steps = (dx.abs() + static_cast<double>(along.a)).max(static_cast<double>(along.b));
  return {w.sum(), (w * row_steps).sum()};
}

}  // namespace

DistanceLook expected_steps(const BeliefView& b, const plume::World& world, plume::Site destination) {
  const auto& box = b.shape->box();
  const auto stride = static_cast<std::size_t>(b.stride);
  const int centre = destination.x - box.lo.x;
  double mass = 0.0;
  double steps = 0.0;
  const auto& segments = *b.segments;
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    if (seg.hi < seg.lo) continue;
    const auto row = row_site(box, r);
    // Reachability is asked per row, as in stranded_mass().
    if (!world.can_reach({box.lo.x + seg.lo, row.y, row.z}, destination)) continue;
    const plume::World::RowSteps along = world.min_steps_along_row(destination, row.y, row.z);
    const double* w = b.weights + r * stride;
    // Where |dx| + a <= b the steps are b whatever the cell (on the lattice: every source
    // inside the destination's upwind cone), so with the row's sum known only the cells
    // beyond that plateau are read.
    const long reach = along.b - along.a;
    if (b.row_sums != nullptr && reach >= 0) {
      const int p_lo = static_cast<int>(std::max<long>(seg.lo, centre - reach));
      const int p_hi = static_cast<int>(std::min<long>(seg.hi, centre + reach));
      if (p_lo <= p_hi && 2 * (p_hi - p_lo + 1) >= seg.hi - seg.lo + 1) {
        const StepSums left = cell_steps(w, seg.lo, p_lo - 1, centre, along);
        const StepSums right = cell_steps(w, p_hi + 1, seg.hi, centre, along);
        const double row_mass = b.row_sums[r];
        const double plateau = row_mass - left.mass - right.mass;
        mass += row_mass;
        steps += left.steps + right.steps + static_cast<double>(along.b) * std::max(0.0, plateau);
        continue;
      }
    }
    const StepSums all = cell_steps(w, seg.lo, seg.hi, centre, along);
    mass += all.mass;
    steps += all.steps;
  }
  DistanceLook look;
  look.reachable_mass = mass * b.scale;
  look.mean_steps = mass > 0.0 ? steps / mass : 0.0;
  return look;
}

}  // namespace olfsearch::inference
