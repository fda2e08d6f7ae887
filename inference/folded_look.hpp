// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The expected-entropy sums (move_evaluation.hpp) for a law that depends on |e.x| and |e.y|
// only, in a plane: the isotropic world's in one and two dimensions, whose law depends on
// the distance alone. Around each destination the four cells (+-i, +-e) see the same table
// entry, so the look folds their weights into one and reads a quarter of the table: the
// quadrant e.x, e.y >= 0 (FoldedLaw). Each table row is one run of whole vectors per
// destination (inference/folded_kernel.hpp), read from the belief itself where every run
// lies in its storage (inside the box and in live rows, or in the zero margins a posterior
// keeps around its rows: folded_row_margin), and otherwise from a copy of the window of
// cells the destinations read, with zero margins (FoldedBelief). Each destination reads the
// same cells either way, so the sums are the same.
//
// What it reads: around each destination every cell within `reach` (|e.x| <= reach.x,
// |e.y| <= reach.y), where the law differs from its outside value (the exact look) or from
// the far field's (a bounded look: FarFieldCut::reach), and the cells beyond it that its
// last vector of each row takes in; every other cell is summed as outside, through the
// totals, as the row walk does. A bounded look's skipped rows are not read, so summed as
// outside too. Cells beyond the reach are summed with their own table entries, which for
// a bounded look only narrows the error below far_field_error_bound().

#include <memory>
#include <span>
#include <vector>

#include "inference/entropy_kernel.hpp"
#include "inference/far_field.hpp"
#include "inference/likelihood.hpp"
#include "inference/posterior.hpp"
#include "plume/site.hpp"

namespace olfsearch::inference {

struct BeliefView;

class FoldedLaw {
 public:
  // The quadrant of a likelihood whose offsets lie in one plane (e.z = 0 only), centred
  // (box.lo = -box.hi in x and y) and whose every table is even in x and in y, bit for
  // bit; nullptr for any other (the lattice's, a windy world's, the 3-D isotropic one's).
  static std::shared_ptr<const FoldedLaw> of(std::shared_ptr<const Likelihood> likelihood);

  const Likelihood* likelihood() const { return likelihood_.get(); }
  // Outcome k's probability at e = (i, e) at table(k)[e * stride() + i], for 0 <= e <
  // rows() and 0 <= i < stride(); beyond the likelihood's box, its outside value.
  const double* table(int k) const { return tables_[static_cast<std::size_t>(k)].data(); }
  const double* outcome_entropy() const { return outcome_entropy_.data(); }
  std::ptrdiff_t stride() const { return stride_; }
  int rows() const { return rows_; }
  // Where some outcome differs from its outside value.
  Reach reach() const { return reach_; }

  explicit FoldedLaw(std::shared_ptr<const Likelihood> likelihood);  // use of()

 private:
  std::shared_ptr<const Likelihood> likelihood_;
  std::vector<std::vector<double>> tables_;
  std::vector<double> outcome_entropy_;
  std::ptrdiff_t stride_ = 0;
  int rows_ = 0;
  Reach reach_;
};

// The look's copy of the belief's window and the kernel's table of rows: scratch storage a
// planner keeps from one look to the next (each copy of a planner its own).
class FoldedBelief {
 public:
  // Whether the folded sums serve these destinations of this belief: its law's, planar
  // (one layer, every destination in it, none farther than one cell from the box), at most
  // kernels::kMostDestinations destinations, and at most kernels::kMostFusedTables + 1
  // outcomes.
  static bool serves(const FoldedLaw& law, const BeliefView& b, std::span<const plume::Site> destinations);

  // Adds to sums[j] destination j's sums of w L_k for the outcomes `summed` (in order), of
  // w and of w h (the row walk's quantities), over the cells described above.
  // `skipped_rows`, when not null, marks the belief's rows summed as outside.
  // Precondition: serves(law, b, destinations).
  void add_sums(const FoldedLaw& law, const BeliefView& b, std::span<const plume::Site> destinations,
                std::span<const int> summed, Reach reach, const unsigned char* skipped_rows,
                kernels::EntropySumsStore& sums);
  // Whether the last add_sums read a copy of the window rather than the belief itself
  // (for tests and benchmarks: the sums are the same either way).
  bool copied() const { return copied_; }

 private:
  // Whether every column read, x_min - (columns - 1) .. x_max + columns - 1, is a cell of
  // the belief's storage that holds its weight or a zero: within the belief's zero margins
  // when every weight outside its segments is 0, otherwise inside the box and the live
  // segment of every window row [wy0, wy1] that is not skipped. The kernel may then read
  // the belief itself.
  static bool reads_in_place(const BeliefView& b, int wy0, int wy1, int x_min, int x_max, std::ptrdiff_t columns,
                             const unsigned char* skipped_rows);
  // Copies the window's rows that are not skipped into cells_, with `columns` zeros either
  // side; returns the copy's row stride.
  std::ptrdiff_t copy_window(const BeliefView& b, int wx0, int wx1, int wy0, int wy1, std::ptrdiff_t columns,
                             const unsigned char* skipped_rows);

  std::vector<double> cells_;
  std::vector<double> zero_row_;
  std::vector<const double*> row_of_;
  // The layout cells_ holds (its margins zero).
  std::ptrdiff_t stride_ = 0;
  std::ptrdiff_t columns_ = 0;
  int window_rows_ = 0;
  bool copied_ = false;
};

// The zero margin (Posterior's row_margin) with which a belief of this likelihood on this
// box is read in place by every folded look, however far its law reaches: the reach across
// the box in whole vectors, plus the one cell a destination may lie outside it. 0 for a
// box of more than one layer, which the folded look does not serve.
int folded_row_margin(const Likelihood& likelihood, const SiteBox& box);

// What a look needs to take the folded sums: the law and the scratch. Either null: the row
// walk.
struct FoldedSums {
  const FoldedLaw* law = nullptr;
  FoldedBelief* belief = nullptr;
};

}  // namespace olfsearch::inference
