// SPDX-License-Identifier: BSD-3-Clause
// The row sweep (eval/exact_row_sweep.hpp) against the contact-by-contact recursion it
// replaces, which tests/eval/exact_evaluator_test.cpp holds against the enumeration of every
// contact pattern (that file runs both recursions there too). The two compute the same
// chain in a different order: every probability and pmf entry must agree within the row
// sweep's stated rounding bound plus the contact-by-contact recursion's own rounding, which
// only adds nonnegative terms (a relative 1e-13 of each value covers 10^3 terms of double
// rounding); the moments to the same relative 1e-13.

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "eval/exact_evaluator.hpp"
#include "plume/lattice_world.hpp"
#include "policies/registry.hpp"

namespace olfsearch::eval {
namespace {

constexpr double kRelative = 1e-13;

struct Case {
  std::string spec;
  plume::PlumeParams wind;
  plume::Site start;
  long double cut;
};

plume::PlumeParams drifting() {
  plume::PlumeParams w;
  w.p_left = 0.2;
  w.p_stay = 0.35;
  w.p_right = 0.45;
  w.decay = 0.01;
  return w;
}

void expect_same_law(const Case& c) {
  const auto policy = policies::builtin_registry().create(c.spec);
  const plume::LatticeWorld world(c.wind, c.start);
  ExactOptions options;
  options.cut = c.cut;
  options.method = ExactMethod::per_contact;
  ExactLaw reference = exact_law(*policy, world, options);
  options.tmax = default_tmax(reference);
  reference = exact_law(*policy, world, options);
  options.method = ExactMethod::row_sweep;
  const ExactLaw swept = exact_law(*policy, world, options);
  const std::string where =
      c.spec + " from " + plume::to_string(c.start) + ", cut " + std::to_string(double(c.cut));
  EXPECT_EQ(reference.rounding, 0.0L) << where;
  EXPECT_GT(swept.rounding, 0.0L) << where << ": the sweep subtracts, so its bound cannot be zero";
  // The bound grows with the legs per row and the rows (docs/performance.md: 2e-10 at y0 = 200).
  EXPECT_LT(static_cast<double>(swept.rounding), 1e-10) << where;
  const double r = static_cast<double>(swept.rounding);
  const auto near = [&](long double a, long double b, const char* what) {
    EXPECT_NEAR(static_cast<double>(a), static_cast<double>(b),
                r + kRelative * std::abs(static_cast<double>(b)))
        << where << ": " << what;
  };
  near(swept.found, reference.found, "P(found)");
  near(swept.missed, reference.missed, "P(miss)");
  near(swept.skipped, reference.skipped, "skipped");
  EXPECT_NEAR(static_cast<double>(swept.unresolved), static_cast<double>(reference.unresolved),
              1e-3 * static_cast<double>(reference.unresolved) + r + 1e-30)
      << where << ": the cut's bisection decides as the running product does, to rounding";
  EXPECT_NEAR(swept.mean(), reference.mean(), kRelative * reference.mean()) << where;
  EXPECT_NEAR(swept.std(), reference.std(), 1e-9 * reference.std()) << where;
  ASSERT_EQ(swept.pmf.size(), reference.pmf.size()) << where;
  double largest = 0;
  for (std::size_t t = 0; t < swept.pmf.size(); ++t) {
    ASSERT_NEAR(swept.pmf[t], reference.pmf[t], r + kRelative * reference.pmf[t])
        << where << ", t = " << t;
    largest = std::max(largest, reference.pmf[t]);
  }
  EXPECT_GT(largest, 1e-3) << where << ": the pmf must carry the law";
  EXPECT_EQ(swept.median(), reference.median()) << where;
  EXPECT_EQ(swept.quantile(0.9), reference.quantile(0.9)) << where;
}

TEST(ExactRowSweep, GivesTheLawOfTheContactByContactRecursionForCone) {
  expect_same_law({"cone", {}, {0, 40}, 0});
  expect_same_law({"cone", {}, {9, 45}, 1e-15L});
  expect_same_law({"cone", drifting(), {-5, 35}, 1e-15L});
}

TEST(ExactRowSweep, GivesTheLawOfTheContactByContactRecursionForPrunedInBothDirections) {
  expect_same_law({"pruned:p_c=0.01", {}, {0, 50}, 0});
  expect_same_law({"pruned:p_c=0.03", {}, {-8, 40}, 1e-15L});
  expect_same_law({"pruned:p_c=0.02", drifting(), {6, 40}, 1e-15L});
}

TEST(ExactRowSweep, NamesItsMethodsAndRefusesOthers) {
  for (const ExactMethod m : {ExactMethod::row_sweep, ExactMethod::per_contact}) {
    EXPECT_EQ(parse_exact_method(to_string(m)), m);
  }
  EXPECT_THROW(parse_exact_method("fft"), std::invalid_argument);
}

}  // namespace
}  // namespace olfsearch::eval
