// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A bounded approximation of the expected entropy (inference/move_evaluation.hpp) for
// beliefs whose cells mostly say nothing: sources far from the destination, where every
// outcome's likelihood is within a hair of its outside value (the isotropic world's
// large grids), and rows of negligible posterior mass (the deep rows of a lattice prior
// once hits have concentrated the mass). Such cells are summed as if they saw the outside
// law, which the totals give at once, so a look reads only the cells that matter.
//
// The bound. Let S be the cells summed as outside, pi the posterior, L_k(s) the
// likelihood of outcome k at s and l_k its outside value, h(s) = -sum_k L_k log L_k and
// h_out that of the outside law. The expected entropy of a move is
//   E = sum_k phi(A_k) + H_rest + sum_s pi(s) h(s),   phi(a) = a log a,
// with A_k = sum_s pi L_k and H_rest not depending on the likelihood (move_evaluation.hpp;
// E = H(S | O) = H(S) + H(O | S) - H(O)). Replacing L(s) by l on S changes
//   - the last sum by at most sum_S pi |h - h_out|;
//   - each A_k by dA_k = sum_S pi (l_k - L_k), with sum_k |dA_k| <= 2 tau,
//     tau = sum_S pi d(s), d(s) = (1/2) sum_k |L_k(s) - l_k| (the total variation);
//   - so sum_k phi(A_k) by at most sum_k eta(|dA_k|), eta(t) = -t log t, since
//     |phi(a) - phi(b)| <= eta(|a - b|) for a, b in [0, 1] with |a - b| <= 1/2 (the lemma
//     behind Fannes' inequality), and by concavity of eta at most 2 tau log(K / (2 tau))
//     over K outcomes when 2 tau <= K / e.
// A cell of the far field (d <= theta and |h - h_out| <= theta) adds at most theta pi(s)
// to tau and to the first term; a cell of a skipped row at most pi(s) to tau and
// pi(s) log K to the first (d <= 1, h <= log K). With m the mass of the skipped rows and
// the far field's mass at most 1:
//   |E_approx - E| <= theta + m log K + 2 tau log(K / (2 tau)),   tau = theta + m,
// for every move, whatever the posterior (valid while tau <= 1/4). The policy states the
// tolerance; half of it goes to the far field (theta), the rest to the rows.

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "inference/likelihood.hpp"

namespace olfsearch::inference {

struct BeliefView;

// The bound above (nats) for K outcomes, a far field at theta and skipped rows of mass m.
double far_field_error_bound(int outcomes, double theta, double skipped_mass);

// The budget a tolerance allows: the largest theta whose bound with no rows skipped is at
// most tolerance / 2, and the largest row mass that keeps the whole bound under tolerance.
// Throws std::invalid_argument for a tolerance outside (0, 0.1].
struct FarFieldBudget {
  double theta = 0.0;
  double row_mass = 0.0;
};
FarFieldBudget far_field_budget(int outcomes, double tolerance);

// The largest |e.x| and |e.y| at which a look reads cells around a destination; -1 when it
// reads none.
struct Reach {
  int x = -1;
  int y = -1;
};

// The reach of per-row columns of a likelihood's table rows (Likelihood::table_row order):
// the largest |e.x| of a column they hold and |e.y| of a row holding one. With nullptr,
// the likelihood's own supports (Likelihood::row_support).
Reach reach_of(const Likelihood& likelihood, const Likelihood::Columns* supports = nullptr);

// Per table row of a likelihood (Likelihood::table_row order), the columns outside which
// every offset is in the far field at theta: d(e) <= theta and |h(e) - h_out| <= theta.
// Narrower than Likelihood::row_support (which is the same at theta = 0).
class FarField {
 public:
  // Holds the likelihood, so that a planner may compare the one it was built for by address.
  FarField(std::shared_ptr<const Likelihood> likelihood, double theta);
  const Likelihood* likelihood() const { return likelihood_.get(); }
  double theta() const { return theta_; }
  // Indexed as the tables' rows: (ez - box.lo.z) * box.rows() + (ey - box.lo.y).
  const Likelihood::Columns* supports() const { return supports_.data(); }
  Reach reach() const { return reach_; }

 private:
  std::shared_ptr<const Likelihood> likelihood_;
  double theta_;
  std::vector<Likelihood::Columns> supports_;
  Reach reach_;
};

// What a bounded look leaves out: the far field's columns, and whole posterior rows.
struct FarFieldCut {
  const Likelihood::Columns* supports = nullptr;  // FarField::supports(); nullptr: the tables' own
  const unsigned char* skipped_rows = nullptr;    // per posterior row, 1 = summed as outside
  // reach_of(supports) (FarField::reach()), for the folded sums; derived when not given.
  std::optional<Reach> reach;
};

// Marks in `skipped` (one entry per posterior row) the rows of least mass whose total
// probability stays within `mass_budget`, and returns that total. Needs the view's row sums.
// `order` is scratch storage, reused from one call to the next.
double choose_negligible_rows(const BeliefView& b, double mass_budget, std::vector<unsigned char>& skipped,
                              std::vector<std::size_t>& order);

}  // namespace olfsearch::inference
