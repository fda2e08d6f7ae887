// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The one-step look at a move that information-driven planners share: for a destination,
// the probability of finding the source there, the probability of every outcome of the
// observation made there, and the expected entropy of the posterior afterwards (finding
// the source counts as entropy 0).
//
// How it is cheap. With pi the posterior and L_k the likelihood of outcome k,
//   A_k = sum_s pi(s) L_k(s - r'),   B_k = sum_s pi(s) L_k (log pi + log L_k),
// the posterior after outcome k has entropy log A_k - B_k / A_k, so the expected entropy
// is sum_k (A_k log A_k - B_k). Both sums read the likelihood and log-likelihood tables
// and the log-posterior the Posterior keeps current: no logarithm per cell. Where a
// table row says nothing (every outcome at its outside value: on the lattice, every source
// off the cone below r') the sums reduce to the posterior's mass and its sum of
// pi log pi there, which come from the totals once per decision. So each destination
// costs one pass over the live cells inside the cone below it.

#include <span>
#include <vector>

#include "inference/far_field.hpp"
#include "inference/folded_look.hpp"
#include "inference/posterior.hpp"
#include "plume/site.hpp"
#include "plume/world.hpp"

namespace olfsearch::inference {

// A posterior seen as probabilities: raw weights w with probability w * scale, and their
// logs. The Posterior itself is one; a planner that looks two steps ahead builds another
// (the posterior after a hypothetical outcome) in scratch storage.
struct BeliefView {
  const inference::Posterior* shape = nullptr;  // box, segments, likelihood
  // Column i of row r at weights[r * stride + i] (and log_weights likewise), 0 <= i < width.
  const double* weights = nullptr;
  const double* log_weights = nullptr;  // log w where w > 0; anything finite where w = 0
  const std::vector<inference::Posterior::Segment>* segments = nullptr;
  double scale = 1.0;
  std::ptrdiff_t stride = 0;
  // Zero weights readable on either side of every row: columns -margin .. -1 and width ..
  // width + margin - 1.
  int margin = 0;
  // Every weight outside a row's segment is 0: a posterior's are; a lookahead's
  // hypothetical belief holds stale cells there.
  bool zero_outside_segments = false;
  // Per row, sum w and sum w log w (Posterior::row_sums, row_w_log_w), when the belief
  // keeps them: the totals, the stranded mass and the distances then come from them row by
  // row instead of from the cells. nullptr (a hypothetical posterior of a lookahead): the
  // cells are summed.
  const double* row_sums = nullptr;
  const double* row_w_log_w = nullptr;

  static BeliefView of(const inference::Posterior& p);
};

// Whole-belief sums a decision needs once, whatever the destination, over raw weights.
struct BeliefTotals {
  double weight = 0.0;             // sum w
  double weight_log_weight = 0.0;  // sum w log w
};

BeliefTotals totals(const BeliefView& b);

struct MoveLook {
  double p_found = 0.0;               // pi(r')
  std::vector<double> p_outcome;      // A_k: the observation at r' is outcome k (not found)
  std::vector<double> entropy_after;  // the posterior's entropy (nats) after outcome k
  double expected_entropy = 0.0;      // sum_k A_k * entropy_after[k]; found counts as 0
};

// The look at destination r' (which may lie outside the posterior's box), written into
// `out` so that a planner reuses its storage from one move to the next.
void look_at(const BeliefView& b, const BeliefTotals& t, plume::Site destination, MoveLook& out);
// The looks at several destinations at once: out[j] is what look_at(b, t,
// destinations[j], out[j]) gives (the same sums in the same order), with the storage of
// every look reused. Throws std::invalid_argument when the spans differ in length.
void look_at(const BeliefView& b, const BeliefTotals& t, std::span<const plume::Site> destinations,
             std::span<MoveLook> out);

// The same looks with the expected entropy and the outcome probabilities only
// (entropy_after is left empty): what a one-step planner needs, for about a third of the
// arithmetic of look_at. Since the outcome probabilities sum to 1 at every source, the
// expected entropy needs only sum_k A_k log A_k and the posterior mean of the entropy of
// the observation, -sum_k L_k log L_k, which the likelihood tabulates; and one outcome's
// A_k follows from the others'. Equal to look_at's to rounding (tested).
//
// With a cut (inference/far_field.hpp), the cells it names are summed as if they saw the
// outside law: each expected entropy is then within far_field_error_bound() of the exact
// one. The default cut leaves nothing out, and the sums are the exact ones.
//
// With `folded` (inference/folded_look.hpp) and a belief it serves, the sums fold the four
// cells that share a table entry: the same sums in another order (equal to rounding,
// tested), a quarter of the products. Otherwise, and by default, the row walk.
void look_at_expected_entropy(const BeliefView& b, const BeliefTotals& t, std::span<const plume::Site> destinations,
                              std::span<MoveLook> out, const FarFieldCut& cut = {}, FoldedSums folded = {});

// The posterior mass a searcher at `destination` can never reach again: what a move there
// abandons for good (on the lattice, every row downwind of it). World::can_reach is asked
// once per row of the posterior, at the row's first live site, which is exact for worlds
// whose reachability depends on the row alone (the lattice's, and the isotropic world's,
// where everything stays reachable).
double stranded_mass(const BeliefView& b, const plume::World& world, plume::Site destination);

// Posterior mean of the least number of moves from `destination` to the source, over the
// sources it can still reach (World::min_steps), and the mass those carry.
struct DistanceLook {
  double mean_steps = 0.0;  // conditional on reachable
  double reachable_mass = 0.0;
};
DistanceLook expected_steps(const BeliefView& b, const plume::World& world, plume::Site destination);

}  // namespace olfsearch::inference
