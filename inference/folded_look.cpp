// SPDX-License-Identifier: BSD-3-Clause
#include "inference/folded_look.hpp"

#include <algorithm>
#include <array>
#include <utility>

#include "inference/folded_kernel.hpp"
#include "inference/move_evaluation.hpp"
#include "inference/posterior.hpp"

namespace olfsearch::inference {

namespace {

bool planar_and_centred(const Likelihood& lik) {
  const OffsetBox& box = lik.box();
  return box.lo.z == 0 && box.hi.z == 0 && box.lo.x == -box.hi.x && box.lo.y == -box.hi.y;
}

// Every table, and the observation's entropy, the same at (ex, ey), (-ex, ey) and (ex, -ey).
bool even_in_x_and_y(const Likelihood& lik) {
  const OffsetBox& box = lik.box();
  const auto width = static_cast<std::size_t>(box.width());
  const auto even_in_x = [&](const double* row) {
    for (std::size_t i = 0; i < width / 2; ++i) {
      if (row[i] != row[width - 1 - i]) return false;
    }
    return true;
  };
  for (int ey = box.lo.y; ey <= box.hi.y; ++ey) {
    const Likelihood::TableRow up = lik.table_row(ey, 0);
    const Likelihood::TableRow down = lik.table_row(-ey, 0);
    for (int k = 0; k < lik.outcome_count(); ++k) {
      if (!even_in_x(lik.table(k) + up.offset)) return false;
      if (!std::equal(lik.table(k) + up.offset, lik.table(k) + up.offset + width, lik.table(k) + down.offset)) {
        return false;
      }
    }
    if (!even_in_x(lik.outcome_entropy_table() + up.offset)) return false;
  }
  return true;
}

// out[0 .. x1 - x0] = the cells x0..x1 of row w, those outside [lo, hi] as zeros.
void copy_row(const double* w, int x0, int lo, int hi, int x1, double* out) {
  int x = x0;
  for (; x < std::min(lo, x1 + 1); ++x) out[x - x0] = 0.0;
  if (lo <= hi) {
    std::copy(w + lo, w + hi + 1, out + (lo - x0));
    x = hi + 1;
  }
  for (; x <= x1; ++x) out[x - x0] = 0.0;
}

constexpr std::ptrdiff_t round_up(std::ptrdiff_t n, std::ptrdiff_t multiple) {
  return (n + multiple - 1) / multiple * multiple;
}

}  // namespace

int folded_row_margin(const Likelihood& likelihood, const SiteBox& box) {
  if (box.layers() != 1) return 0;
  const OffsetBox& reach = likelihood.box();
  const int columns = std::min(box.width(), std::max(-reach.lo.x, reach.hi.x)) + 1;
  return static_cast<int>(round_up(columns, Posterior::kMarginMultiple));
}

std::shared_ptr<const FoldedLaw> FoldedLaw::of(std::shared_ptr<const Likelihood> likelihood) {
  if (!likelihood || !planar_and_centred(*likelihood) || !even_in_x_and_y(*likelihood)) return nullptr;
  return std::make_shared<const FoldedLaw>(std::move(likelihood));
}

FoldedLaw::FoldedLaw(std::shared_ptr<const Likelihood> likelihood) : likelihood_(std::move(likelihood)) {
  const Likelihood& lik = *likelihood_;
  const OffsetBox& box = lik.box();
  rows_ = box.hi.y + 1;
  stride_ = round_up(box.hi.x + 1, kernels::kLanes);
  const auto size = static_cast<std::size_t>(rows_) * static_cast<std::size_t>(stride_);
  const auto fill = [&](std::vector<double>& q, const double* table, double outside) {
    q.assign(size, outside);
    for (int e = 0; e < rows_; ++e) {
      const Likelihood::TableRow row = lik.table_row(e, 0);
      for (int i = 0; i <= box.hi.x; ++i) {
        q[static_cast<std::size_t>(e) * static_cast<std::size_t>(stride_) + static_cast<std::size_t>(i)] =
            table[row.offset + static_cast<std::size_t>(i - box.lo.x)];
      }
    }
  };
  tables_.resize(static_cast<std::size_t>(lik.outcome_count()));
  for (int k = 0; k < lik.outcome_count(); ++k) {
    fill(tables_[static_cast<std::size_t>(k)], lik.table(k), lik.outside(k));
  }
  fill(outcome_entropy_, lik.outcome_entropy_table(), lik.outside_outcome_entropy());
  reach_ = reach_of(lik);
}

bool FoldedBelief::serves(const FoldedLaw& law, const BeliefView& b, std::span<const plume::Site> destinations) {
  const SiteBox& box = b.shape->box();
  if (&b.shape->likelihood() != law.likelihood() || box.layers() != 1) return false;
  if (destinations.size() > static_cast<std::size_t>(kernels::kMostDestinations)) return false;
  if (law.likelihood()->outcome_count() > kernels::kMostFusedTables + 1) return false;
  return std::all_of(destinations.begin(), destinations.end(), [&](plume::Site d) {
    return d.z == box.lo.z && d.x >= box.lo.x - 1 && d.x <= box.hi.x + 1 && d.y >= box.lo.y - 1 &&
           d.y <= box.hi.y + 1;
  });
}

bool FoldedBelief::reads_in_place(const BeliefView& b, int wy0, int wy1, int x_min, int x_max,
                                  std::ptrdiff_t columns, const unsigned char* skipped_rows) {
  const auto reach_x = static_cast<int>(columns - 1);
  const int lo = x_min - reach_x;  // the columns some destination reads
  const int hi = x_max + reach_x;
  if (b.zero_outside_segments) return lo >= -b.margin && hi <= b.shape->box().width() - 1 + b.margin;
  if (lo < 0 || hi > b.shape->box().width() - 1) return false;  // some read leaves the box
  for (int y = wy0; y <= wy1; ++y) {
    const auto r = static_cast<std::size_t>(y);  // one layer: the row index is y
    if (skipped_rows != nullptr && skipped_rows[r] != 0) continue;
    const Posterior::Segment seg = (*b.segments)[r];
    if (seg.lo > lo || seg.hi < hi) return false;
  }
  return true;
}

std::ptrdiff_t FoldedBelief::copy_window(const BeliefView& b, int wx0, int wx1, int wy0, int wy1,
                                         std::ptrdiff_t columns, const unsigned char* skipped_rows) {
  // The margins are zeroed only when the layout changes; each copy writes every cell of the
  // window's rows.
  const std::ptrdiff_t width = wx1 - wx0 + 1;
  const std::ptrdiff_t stride = width + 2 * columns;
  const int window_rows = wy1 - wy0 + 1;
  if (stride != stride_ || columns != columns_ || window_rows != window_rows_) {
    cells_.assign(static_cast<std::size_t>(window_rows) * static_cast<std::size_t>(stride), 0.0);
    stride_ = stride;
    columns_ = columns;
    window_rows_ = window_rows;
  }
  for (int y = wy0; y <= wy1; ++y) {
    const auto r = static_cast<std::size_t>(y);
    if (skipped_rows != nullptr && skipped_rows[r] != 0) continue;
    const Posterior::Segment seg = (*b.segments)[r];
    double* cell_x0 = cells_.data() + static_cast<std::ptrdiff_t>(y - wy0) * stride + columns;
    const double* row = b.weights + static_cast<std::ptrdiff_t>(r) * b.stride;
    copy_row(row, wx0, std::max(seg.lo, wx0), std::min(seg.hi, wx1), wx1, cell_x0);
  }
  return stride;
}

void FoldedBelief::add_sums(const FoldedLaw& law, const BeliefView& b, std::span<const plume::Site> destinations,
                            std::span<const int> summed, Reach reach, const unsigned char* skipped_rows,
                            kernels::EntropySumsStore& sums) {
  if (destinations.empty() || reach.x < 0 || reach.y < 0) return;
  const SiteBox& box = b.shape->box();
  // Destinations in the belief's columns and rows (a destination may lie outside the box).
  int x_min = destinations[0].x - box.lo.x;
  int x_max = x_min;
  int y_min = destinations[0].y - box.lo.y;
  int y_max = y_min;
  for (const plume::Site d : destinations) {
    x_min = std::min(x_min, d.x - box.lo.x);
    x_max = std::max(x_max, d.x - box.lo.x);
    y_min = std::min(y_min, d.y - box.lo.y);
    y_max = std::max(y_max, d.y - box.lo.y);
  }
  // The table columns and rows read: out to the reach, or to the box's farthest cell from
  // a destination if nearer; columns rounded up to whole vectors.
  const int far_x = std::max({0, x_max, box.width() - 1 - x_min});
  const int far_y = std::max({0, y_max, box.rows() - 1 - y_min});
  const std::ptrdiff_t columns = round_up(std::min(far_x, reach.x) + 1, kernels::kLanes);
  const int rows = std::min(far_y, reach.y) + 1;
  // The window: every cell some destination reads.
  const int wx0 = std::max(0, x_min - static_cast<int>(columns - 1));
  const int wx1 = std::min(box.width() - 1, x_max + static_cast<int>(columns - 1));
  const int wy0 = std::max(0, y_min - (rows - 1));
  const int wy1 = std::min(box.rows() - 1, y_max + (rows - 1));
  if (wx1 < wx0 || wy1 < wy0) return;  // every cell read lies outside the box

  // The rows the kernel reads, from the lowest destination's farthest row down to the
  // highest's farthest up: a window row that is not skipped, read in place where every read
  // lies in the belief's storage (reads_in_place; the same cells either way, so the same
  // sums), otherwise from a padded copy; any other row, zeros.
  const int y_first = y_min - (rows - 1);
  const int y_last = y_max + (rows - 1);
  const std::ptrdiff_t box_width = box.width();
  const bool in_place = reads_in_place(b, wy0, wy1, x_min, x_max, columns, skipped_rows);
  copied_ = !in_place;
  const std::ptrdiff_t stride = in_place ? b.stride : copy_window(b, wx0, wx1, wy0, wy1, columns, skipped_rows);
  const std::size_t zero_size = static_cast<std::size_t>(box_width + 2 * columns + 2);
  if (zero_row_.size() < zero_size) zero_row_.assign(zero_size, 0.0);
  const double* zero_row = zero_row_.data() + columns + 1;  // column 0 of a row of zeros
  row_of_.resize(static_cast<std::size_t>(y_last - y_first + 1));
  for (int y = y_first; y <= y_last; ++y) {
    const double*& p = row_of_[static_cast<std::size_t>(y - y_first)];
    const bool in_window = y >= wy0 && y <= wy1;
    const bool read = in_window && !(skipped_rows != nullptr && skipped_rows[static_cast<std::size_t>(y)] != 0);
    if (!read) {
      p = zero_row;
    } else if (in_place) {
      p = b.weights + static_cast<std::ptrdiff_t>(y) * b.stride;
    } else {
      p = cells_.data() + static_cast<std::ptrdiff_t>(y - wy0) * stride + (columns - wx0);
    }
  }

  std::array<const double*, kernels::kMostFusedTables> like{};
  for (std::size_t k = 0; k < summed.size(); ++k) like[k] = law.table(summed[k]);
  std::array<int, kernels::kMostDestinations> row{};
  std::array<std::ptrdiff_t, kernels::kMostDestinations> column{};
  for (std::size_t j = 0; j < destinations.size(); ++j) {
    row[j] = destinations[j].y - box.lo.y - y_first;
    column[j] = destinations[j].x - box.lo.x;
  }
  for (std::size_t first = 0; first < destinations.size(); first += kernels::kMostFoldedDestinations) {
    const auto count = std::min<std::size_t>(kernels::kMostFoldedDestinations, destinations.size() - first);
    const kernels::FoldedRows f{static_cast<int>(summed.size()),
                                static_cast<int>(count),
                                rows,
                                columns,
                                like.data(),
                                law.outcome_entropy(),
                                law.stride(),
                                row_of_.data(),
                                row.data() + first,
                                column.data() + first,
                                zero_row};
    kernels::add_folded_sums(f, sums.sums() + first);
  }
}

}  // namespace olfsearch::inference
