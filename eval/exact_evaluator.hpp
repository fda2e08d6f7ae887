// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The exact evaluator: the law of the search time of cone, pruned and passive on the
// lattice, by dynamic programming over the contact sites instead of Monte Carlo.
//
// Why it is exact. Given the source the searcher's observations are independent (it
// never meets a patch twice, DESIGN §1), and for these strategies the path after a
// contact is fixed until the next one: from the vertex P of the contact (where the patch
// came from, reached one step after the contact) the searcher follows P's no-contact
// path (eval/exact_path.hpp; passive: it waits at P). So the search is a chain over
// vertices: from vertex V, arrived at time tau, the path's k-th site s_k (k = 0 is V)
// is reached at tau + k with probability S_k = prod_{j<k} (1 - h(s_j)), where h is the
// exact sampler's hit probability; a contact there with direction dx (law of the
// sampler) makes s_k - (dx, 1) the next vertex, reached at tau + k + 1; a path that
// reaches the source ends the search at tau + k; one that ends (pruned gives up, or
// steps past the source's row) is a miss. Every next vertex lies in a lower row, so
// processing the rows from the start's downward to the source's sees each vertex once,
// after all its mass has arrived: the recursion is forward (from the start), carrying for
// every vertex the mass m0 = P(reach), m1 = E[tau 1{reach}], m2 = E[tau^2 1{reach}] in
// long double, and the arrival-time pmf (double: it only ever adds nonnegative terms, so
// each entry keeps a relative error of at most its number of terms times the double's
// epsilon) when a pmf is asked for.
//
// Speed-ups, and what each costs in exactness:
//   - sites whose hit probability is 0 in the sampler's table (P_y(x)(1 - q)^y below the
//     smallest normal double, where the sampler itself can never draw a hit) are skipped
//     a whole run at a time, their time added in closed form (legs of the path): exact;
//   - sweeps: a site whose hit probability lies below `hit_floor` is passed as if no hit
//     could happen there, in the same closed-form runs; what that ignores is at most
//     (mass on the path) x hit_floor per such site, summed into ExactLaw::skipped, a
//     two-sided bound (eval/exact_law.hpp). It narrows the rows to follow from ~60 sqrt(y)
//     sites to ~16 sqrt(y) at the default 1e-20;
//   - a vertex reached with mass below `cut` is dropped, and so is what remains of a path
//     once its mass falls below `cut`; every dropped piece is added to ExactLaw::unresolved,
//     which then bounds every reported number (eval/exact_law.hpp). Passive keeps its
//     moments exact (a vertex costs O(1) there) and drops only the pmf of such vertices,
//     counted in pmf_unresolved;
//   - with a pmf, each vertex's arrival-time pmf is trimmed of its two tails up to
//     `pmf_trim` of its mass (ExactOptions::pmf_trim), what is trimmed counted in
//     pmf_unresolved: the support of a vertex then spans the body of its law, not every
//     time from the fastest path to tmax.
//
// Cost. Let y0 be the start's row, w(y) ~ 60 sqrt(y) the width of the rows where a hit is
// possible, and L the number of possible-contact sites a path visits before its mass falls
// below the cut (with sweeps a row of the plume is crossed with contact probability ~0.6,
// so L ~ w times a few tens of rows, independent of y0 for large rows). Cone and pruned:
// time ~ (vertices above the cut) x L, with vertices above the cut ~ y0 w(y0), so about
// y0^2 for moments (y0^(3/2) vertices x y0^(1/2) sites); a pmf multiplies each contact by the
// length of the vertex's arrival-time support (~ its spread, y0^(5/8) for cone), bounded by
// tmax. Passive: y0^2 vertices at O(1) each for moments, times tmax for the pmf. Memory:
// the rows of pending vertices (48 bytes per site of a row, rows allocated on first
// deposit and freed once processed) plus their pmf supports; docs/performance.md has the
// measured seconds and megabytes per start.
//
// That is the contact-by-contact recursion (ExactMethod::per_contact), kept as the
// reference. The default for the sweeps, ExactMethod::row_sweep (eval/exact_row_sweep.hpp),
// computes the same law with every path's contacts in a row gathered by one sweep along
// it: moments cost O(1) per leg (a row crossed by a path), ~50 legs per vertex, so y0 =
// 3200 takes about a minute of CPU; the pmf costs (legs x their support), about y0^2.5-3
// (cone from (0, 400): 21 s of CPU, from (0, 800): 193 s), and it adds a computed bound
// on its rounding
// (ExactLaw::rounding).

#include <string>

#include "eval/exact_law.hpp"
#include "eval/exact_strategy.hpp"
#include "plume/lattice_world.hpp"
#include "policies/policy.hpp"

namespace olfsearch::eval {

// How the recursion gathers the contacts of the sweeps (passive has one way).
enum class ExactMethod {
  row_sweep,    // every path's contacts in a row by one sweep along it (eval/exact_row_sweep.hpp)
  per_contact,  // each vertex's path contact by contact (below); the reference
};

// "row-sweep", "per-contact"; parse throws std::invalid_argument naming the choices.
const char* to_string(ExactMethod method);
ExactMethod parse_exact_method(const std::string& name);

struct ExactOptions {
  // The pmf covers t = 0 .. tmax; 0 computes the moments only.
  long tmax = 0;
  // Pieces of mass below this are dropped (see above); 0 drops nothing.
  long double cut = 1e-15L;
  // Sweeps only: contacts at sites whose hit probability is below this are not followed
  // (the site is passed as a miss); the union bound of what that ignores is
  // ExactLaw::skipped. 0 follows every possible contact.
  double hit_floor = 1e-20;
  // With a pmf: before a vertex is processed, the longest head and the longest tail of its
  // arrival-time pmf that each carry at most pmf_trim x (its reach probability) are dropped
  // and added to ExactLaw::pmf_unresolved. Every pmf entry, and P(T <= t, found) at every
  // t, then stays a lower bound within pmf_unresolved of the untrimmed value (a dropped
  // piece of mass only ever removes nonnegative terms, and no piece is counted twice);
  // moments, P(found) and P(miss) are not touched. Passive also stops its geometric wait's
  // tail once what it would still add within the horizon is below that budget. Each vertex
  // then drops at most 3 pmf_trim of its mass, at most 3 pmf_trim E[contacts] in all, and
  // what was dropped is counted exactly; it narrows each vertex's support to its body. 0: no trim.
  long double pmf_trim = 1e-12L;
  // The sweeps' recursion; both compute the same law (tests/eval/exact_row_sweep_test.cpp).
  ExactMethod method = ExactMethod::row_sweep;

  // Throws std::invalid_argument for tmax < 0, or a cut, floor or trim outside [0, 1).
  void validate() const;
};

// The exact law of `policy` (cone, pruned or passive) from world.start() in `world`.
// Throws std::invalid_argument as exact_strategy() and ExactOptions::validate() do.
ExactLaw exact_law(const policies::Policy& policy, const plume::LatticeWorld& world,
                   const ExactOptions& options = {});

// The same for a start and plume given as values: the world is built here.
ExactLaw exact_law(const policies::Policy& policy, const plume::PlumeParams& wind, plume::Site start,
                   const ExactOptions& options = {});

// The law with its pmf up to default_tmax() of a first, moments-only pass (two passes);
// options.tmax is ignored, the other options hold for both passes.
ExactLaw exact_law_with_pmf(const policies::Policy& policy, const plume::LatticeWorld& world,
                            const ExactOptions& options = {});

// A pmf horizon that holds all but a sliver of the law: mean + 12 std of T given found,
// from a law's moments, at least 4 means and at most 40 (passive's std can be huge).
long default_tmax(const ExactLaw& moments);

}  // namespace olfsearch::eval
