// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The sums of an expected entropy (entropy_kernel.hpp) for a law even in x and in y
// (inference/folded_look.hpp): a table entry at offset (i, e), i, e >= 0, serves the four
// cells (+-i, +-e) around a destination, so their weights are added first and the entry
// is read once, a quarter of the products of a plain pass. The posterior is read from a
// padded copy (FoldedBelief) in which every run this kernel reads exists, zeros beyond
// the belief, so that no run has a ragged end: every cell goes through the vector lanes.
//
// The order is fixed: for each destination and quantity, lane l adds over e = 0, 1, ...
// and i = l, l + kLanes, ... the folded weight w = (up[i] + down[i]) + m (up[-i] +
// down[-i]) times the table entry, with up and down the rows at y_d + e and y_d - e (zeros
// for e = 0) and m = 0 for i = 0 (the cell on the destination's column counted once) and 1
// otherwise. Each product w L_k and w h is added to its lane with one rounding (a fused
// multiply-add: the sums are bound by the adder, and fusing halves its work), every other
// operation rounded on its own. Every variant (entropy_kernel.hpp's Isa) computes exactly
// that, the baseline with std::fma, so the sums are bit for bit the same whichever runs
// (tested).

#include <cstddef>

#include "inference/entropy_kernel.hpp"

namespace olfsearch::inference::kernels {

// The destinations one pass holds (their sums stay in registers for the whole pass).
constexpr int kMostFoldedDestinations = 4;

struct FoldedRows {
  int tables = 0;        // K summed tables, 1..kMostFusedTables
  int destinations = 0;  // 1..kMostFoldedDestinations
  int rows = 0;          // table rows e = 0 .. rows - 1
  std::ptrdiff_t columns = 0;  // table columns i = 0 .. columns - 1, a multiple of kLanes
  // Quadrant tables: entry (i, e) of table k at like[k][e * stride + i], of the
  // observation's entropy at h[e * stride + i].
  const double* const* like = nullptr;
  const double* h = nullptr;
  std::ptrdiff_t stride = 0;
  // The belief's rows: row_of[n] points at column 0 of the n-th row, so that destination d's
  // rows at y_d +- e are row_of[row[d] +- e], read from column[d] - (columns - 1) to
  // column[d] + columns - 1, for every e < rows. `zero_row` is a row of zeros readable
  // likewise, which stands for the second row at e = 0.
  const double* const* row_of = nullptr;
  const int* row = nullptr;
  const std::ptrdiff_t* column = nullptr;
  const double* zero_row = nullptr;
};

// Adds each destination's sums to sums[d] (zeroed by the caller), into the lanes only.
// Throws std::invalid_argument for counts outside the ranges above or columns not a
// multiple of kLanes; the form with an Isa also for a variant this machine lacks.
void add_folded_sums(const FoldedRows& rows, EntropySums* sums);
void add_folded_sums(Isa isa, const FoldedRows& rows, EntropySums* sums);

}  // namespace olfsearch::inference::kernels
