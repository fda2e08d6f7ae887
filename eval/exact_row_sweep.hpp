// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The exact law of a sweeping strategy (cone, pruned) computed row by row: the same chain
// over contact vertices as the contact-by-contact recursion (eval/exact_evaluator.hpp),
// with every path's contacts in one row gathered by one sweep along that row instead of
// one site at a time.
//
// Why a sweep can gather them. A vertex V's path crosses a row y in a leg of consecutive
// sites swept in one direction, say toward +x, from site a to site b. Its contact at site
// x of the leg (a <= x <= b) happens with probability
//   s_V Q(x) / Q(a) h(x),   Q(x) = prod_{x' < x} (1 - h(x'))   (the row's prefix product),
// where s_V is V's path survival on entering the leg, and it sends the arrival-time law of
// V, delayed by offset_V(x) + 1 = c_V + (x - X) steps (X a fixed column of the row), to
// the vertex x - dx of the row below with weight w_x(dx). Both factors split into a part
// of the leg (s_V / Q(a), the delay c_V) and a part of the site (Q(x) h(x) w_x(dx), the
// delay x - X): on the sheared time u = t - (x - X) every leg contributes, at each of its
// sites, the same vector (s_V / Q(a)) f_V(u - c_V). So the sum over legs at site x is a
// running sum along the row, adding each leg's vector where the leg begins and removing it
// past its end, and each site reads the running sum once for each of its three targets.
// Legs swept toward -x are the mirror image (suffix products, u = t + (x - X)).
// A vertex's arrival-time pmf is thus added and removed once per row its path crosses,
// not once per contact site (about 2 k + 1 of them in row k of a cone): the pmf pass costs
// (vertices x rows crossed x support) + (rows x sites x support), and the moments cost
// O(1) per leg. Q(x) / Q(a) lies in [0.29, 1] (a row's hit probabilities sum to at most 1,
// each at most 1/3), so splitting the product loses nothing.
//
// What it adds to the bounds of eval/exact_law.hpp. The removal is a subtraction: an entry
// of a running sum after n additions and removals is off by at most gamma_n (n u / (1 - n
// u), u the unit roundoff) times the sum of the magnitudes that went through it. Summed
// over a row's sites, weighted by their hit probabilities, that bounds the L1 error each
// row's sweep deposits; deposits then only move on with total weight at most 1, so the sum
// over rows bounds the error of P(T = t, found) in L1, hence of every pmf entry and CDF
// value (the running sums of the moments are in long double and add their own, smaller,
// bound, times time_bound^n for E[T^n 1{found}]). That sum is ExactLaw::rounding, a
// two-sided bound computed during the run (below 2.3e-9 at every start of
// docs/performance.md, y0 <= 800). Everything else --
// the cut, the hit floor, the pmf trim, the horizon -- acts exactly as in the
// contact-by-contact recursion, and tests/eval/exact_row_sweep_test.cpp holds the two
// against each other and against the enumeration of every contact pattern.
//
// Cost, measured in docs/performance.md: the moments O(1) per leg (~50 legs per vertex for
// cone, up to a few hundred for pruned), a minute of CPU at y0 = 3200; the pmf pass (legs x
// the width each leg carries), y0^2.5 in arithmetic and y0^2.5-3 in time once the pmfs
// held outgrow the caches (cone from (0, 800): 193 s of CPU). Memory: the pmfs (and their
// cumulative sums) of the vertices whose paths still cross rows not yet swept (~50 rows of
// them), one row of targets, and the pending legs (64 bytes each).
//
// Two more savings, counted in ExactLaw::pmf_unresolved as the cut counts any piece it
// drops: a leg carries only the entries of its vertex's pmf whose part passed on by its
// contacts exceeds the cut at either tail, and a deposit that would carry less than the cut
// is not made.

#include "eval/exact_evaluator.hpp"
#include "eval/exact_strategy.hpp"
#include "plume/lattice_world.hpp"

namespace olfsearch::eval {

// The law of a sweep strategy's search from world.start(), row by row; exact_law() calls
// it for ExactMethod::row_sweep. options must be valid (ExactOptions::validate()).
ExactLaw sweep_law_by_rows(const ExactStrategy& strategy, const plume::LatticeWorld& world,
                           const ExactOptions& options);

}  // namespace olfsearch::eval
