// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A lower bound on the lattice's optimal cost (stranding forbidden) that charges the
// sweeps: the searcher is told where the source is, but must still obey the rule that
// makes every never-stranding searcher sweep its rows (docs/optimality.md).
//
// Why it holds. With stranding forbidden a move upwind is allowed only when no site of the
// searcher's row can still hold the source. Which sites can is the support of the
// posterior, a function of the history alone, so every policy that never strands obeys the
// same rule whatever the true source e is. For the belief b after the first contact,
//
//   V*(b) = min_pi sum_e b(e) J(pi, e)  >=  sum_e b(e) min_pi J(pi, e)  =:  sum_e b(e) W(e),
//
// both minima over the policies that obey the rule. W(e) is the value of a Markov decision
// process: the searcher knows e, its state is its position and what its history has ruled
// out, and its observations are drawn from the likelihood at e.
//
// The state. In the source's frame (the source at the origin, rows counted downwind, y >= 0)
// a hit with direction dx at p confines the source to the cone of P = p - (dx, 1), the
// sites c with c.x + c.y <= P.x + P.y and c.x - c.y >= P.x - P.y. The cones of all the
// contacts so far intersect in the same form, c.x + c.y <= U and c.x - c.y >= V, so two
// numbers carry every hit's information. In row y the sites still possible are
// [V + y, U - y] less those stood on, a run around the searcher (a move changes x by one
// at most), so a state is (y, U, V, x, nl, nr) with nl (nr) the row's sites still to visit
// left (right) of x. Rows upwind of the source never constrain a searcher that knows
// where it is and are left out: leaving out part of the rule only lowers W.
//
// What must hold, and is checked: the possible set above lies inside the posterior's
// support, so that the rule used is implied by the real one. That needs nothing to have a
// positive probability at every offset but the source's, every hit a positive probability
// on the whole cone of its origin, and each first contact's belief to cover the whole cone
// of its apex to the prior's depth.
//
// The model. The lattice itself, as the world runs it: a crosswind move is never clamped.
// The POMDP's box (solve/offset_pomdp.hpp) clamps an offset driven past a face, which
// moves a hypothesis, so this bound is for the unclamped model; the cone's cost in that
// model is its policy graph's value in a box wide enough for its moves
// (PomdpOptions::crosswind_margin).
//
// Crosswind the state space is cut `margin` sites beyond [V, U], the possible sites of
// the source's row: a move past the cut is valued 1 + max(|x|, y), the known source's
// cost with no rule at all, which again only lowers W.
//
// Values. The states sharing (y, U, V, nl, nr) form a block whose moves cycle (back over
// visited sites, or waiting for a hit), solved by value iteration from the rule-free cost
// max(|x|, y), which is below W; the Bellman operator is monotone, so every iterate stays
// below W and a stop at the tolerance keeps the bound. Every other move leaves the block
// for one with fewer rows, a tighter cone or fewer sites to visit, solved first.

#include <cstdint>
#include <functional>
#include <vector>

#include "eval/scenario.hpp"

namespace olfsearch::solve {

// How far a long bound has got (the states to value are not known in advance).
struct SweepRelaxationProgress {
  std::uint64_t blocks = 0;        // blocks solved so far
  std::uint64_t states = 0;        // states valued so far
  std::uint64_t sources_done = 0;  // start sources whose W is known
  std::uint64_t sources = 0;       // start sources in all (the deepest come first and cost most)
  double seconds = 0.0;
};

struct SweepRelaxationOptions {
  // Sites beyond [V, U] before the cut; -1: the prior's depth + 2.
  int margin = -1;
  // A block's value iteration stops once no value moves by more than this.
  double tolerance = 1e-12;
  // Called about once a second while the bound is computed, if set.
  std::function<void(const SweepRelaxationProgress&)> progress;
  // Only the bound at the scenario's own source (SweepRelaxationBound::at_source): the
  // blocks reachable from its first contacts alone, about a quarter of the time and the
  // memory of the whole bound at 15 and 20 rows, so farther starts fit. `value` is then
  // NaN and `per_start` empty.
  bool at_source_only = false;
};

struct SweepRelaxationBound {
  double value = 0.0;              // sum over the start beliefs of weight x sum_e b(e) W(e); NaN: not asked
  std::vector<double> per_start;   // sum_e b(e) W(e) for each start belief, in the POMDP's order
  // W at the scenario's own source (the origin), averaged over the law of the first
  // contact there: a lower bound on the mean cost of every never-stranding searcher with
  // the source where the world puts it. W(e) reads the rows from the searcher's to the source's only,
  // so this holds for every prior that covers the first contact's cone down to the
  // source's row, whatever its depth beyond (tested): the fixed-source protocol's bound.
  double at_source = 0.0;
  std::uint64_t blocks = 0;        // blocks of states solved
  std::uint64_t states = 0;        // states valued
  int margin = 0;                  // the cut used
};

// The bound for a lattice scenario, stranding forbidden. Throws std::invalid_argument for
// another world, a margin < 0 other than -1, or a likelihood or prior that breaks the
// requirements above (the message says which).
SweepRelaxationBound sweep_relaxation_bound(const eval::Scenario& scenario, const SweepRelaxationOptions& options = {});

}  // namespace olfsearch::solve
