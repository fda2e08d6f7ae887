// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the exact evaluator's two recursions share (eval/exact_evaluator.cpp walks a vertex's
// path contact by contact; eval/exact_row_sweep.cpp gathers every path's contacts of one row
// in one sweep): the contact law of each row's sites as the exact sampler draws it, the
// arrival-time mass and pmf of a vertex, and the trim of a pmf's thin tails.

#include <array>
#include <vector>

#include "plume/exact_sampler.hpp"

namespace olfsearch::eval::exact_detail {

// What has arrived at one vertex: m0 = P(reach), m1 = E[tau 1{reach}], m2 = E[tau^2 1{reach}].
struct Mass {
  long double m0 = 0.0L;
  long double m1 = 0.0L;
  long double m2 = 0.0L;
};

// to += weight x (from delayed by shift steps).
void add_delayed(Mass& to, long double weight, const Mass& from, long shift);

// An arrival-time pmf: p[i] = P(tau = lo + i, reach).
struct Pmf {
  long lo = 0;
  std::vector<double> p;
  long hi() const { return lo + static_cast<long>(p.size()) - 1; }
};

// The contact law of one site: hit probability and P(dx | hit), dx = -1, 0, +1.
struct SiteLaw {
  double h = 0.0;
  std::array<double, 3> w{};
};

// One row's sites where a hit is possible (nonzero in the sampler's table), and within
// them those at or above the hit floor, whose contacts are followed (both intervals:
// P_y(x) is log-concave in x), with their contact laws.
struct RowLaw {
  int possible_lo = 1;
  int possible_hi = 0;
  int lo = 1;
  int hi = 0;
  std::vector<SiteLaw> sites;  // x = lo .. hi
};

// Rows 0 .. y0 (row 0 has no possible contact).
std::vector<RowLaw> contact_row_laws(const plume::ExactSampler& sampler, int y0, double hit_floor);

// P(dx | hit at (x, y)) as the sampler draws it: p_dx P_{y-1}(x - dx), normalised.
std::array<long double, 3> direction_weights(const plume::ExactSampler& sampler, int x, int y);

// Drops the longest prefix and the longest suffix of `pmf` whose masses are each at most
// `budget`; returns the mass dropped and adds the entries dropped to `dropped_entries`.
long double trim_tails(Pmf& pmf, long double budget, long& dropped_entries);

// Widens `pmf` (with zeros) to cover first .. last; returns the entries added.
long extend(Pmf& pmf, long first, long last);

}  // namespace olfsearch::eval::exact_detail
