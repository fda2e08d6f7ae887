// SPDX-License-Identifier: BSD-3-Clause
#include "plume/windy_model.hpp"

#include <gtest/gtest.h>

#include <boost/math/special_functions/bessel.hpp>
#include <cmath>
#include <stdexcept>

namespace olfsearch::plume {
namespace {

TEST(WindyParams, DefaultsAreThePublishedMediumDetectionsSetting) {
  const WindyParams p;
  EXPECT_EQ(p.v_bar, 2.0);
  EXPECT_EQ(p.tau_bar, 150.0);
  EXPECT_EQ(p.r_bar, 2.5);
  EXPECT_EQ(p.width, 41);
  EXPECT_EQ(p.length, 81);
  EXPECT_EQ(p.start, (Site{20, 65, 0}));
  EXPECT_EQ(p.hit_levels, 2);
  EXPECT_EQ(p.kernel, WindyKernel::three_d);
}

TEST(WindyParams, LambdaIsTheAdvectionDiffusionLengthInCells) {
  // lambda = sqrt(D tau / (1 + V^2 tau / (4 D))) with D = 1, dx = 1, V = V_bar, tau = tau_bar / V^2.
  for (const auto& [v, tau] : {std::pair{2.0, 150.0}, std::pair{0.5, 3.0}, std::pair{4.0, 10.0}}) {
    WindyParams p;
    p.v_bar = v;
    p.tau_bar = tau;
    const double D = 1.0;
    const double t = tau / (v * v);
    EXPECT_NEAR(p.lambda_bar(), std::sqrt(D * t / (1.0 + v * v * t / (4.0 * D))), 1e-14);
  }
}

TEST(WindyMeanHits, TheThreeDimensionalKernelMatchesItsFormula) {
  WindyParams p;
  const double lambda = std::sqrt(150.0 / 4.0 / (1.0 + 150.0 / 4.0));
  for (const Offset d : {Offset{1, 0, 0}, Offset{0, 3, 0}, Offset{0, -3, 0}, Offset{-4, 7, 0}, Offset{2, -5, 0}}) {
    const double dist = std::hypot(d.x, d.y);
    const double expected = 2.5 / dist * std::exp(0.5 * 2.0 * d.y - dist / lambda);
    EXPECT_NEAR(windy_mean_hits(p, d), expected, 1e-13 * expected) << to_string(d);
  }
}

TEST(WindyMeanHits, TheTwoDimensionalKernelMatchesItsFormula) {
  WindyParams p;
  p.kernel = WindyKernel::two_d;
  p.v_bar = 0.5;
  p.tau_bar = 2.0;
  p.dx_over_a = 3.0;
  const double lambda = std::sqrt(2.0 / 0.25 / 1.5);
  for (const Offset d : {Offset{1, 0, 0}, Offset{0, 3, 0}, Offset{0, -3, 0}, Offset{-4, 7, 0}}) {
    const double dist = std::hypot(d.x, d.y);
    const double expected =
        2.5 * std::exp(0.25 * d.y) * boost::math::cyl_bessel_k(0, dist / lambda) / std::log(3.0 * lambda);
    EXPECT_NEAR(windy_mean_hits(p, d), expected, 1e-13 * expected) << to_string(d);
  }
}

TEST(WindyMeanHits, HitsAreLikelierDownwindThanUpwind) {
  const WindyParams p;
  // At the same distance k downwind and upwind of the source the rates differ by the
  // advection factor alone, exp(V_bar k).
  for (int k = 1; k < 10; ++k) {
    const double ratio = windy_mean_hits(p, {0, k, 0}) / windy_mean_hits(p, {0, -k, 0});
    EXPECT_NEAR(ratio, std::exp(2.0 * k), 1e-12 * std::exp(2.0 * k)) << k;
  }
}

TEST(WindyParams, RefinementKeepsThePhysicalSearch) {
  WindyParams p;
  p.cells_per_lambda = 2.0;
  const double k = 2.0 / p.lambda_bar();
  const WindyParams r = p.resolved();
  EXPECT_NEAR(r.lambda_bar(), 2.0, 1e-12);  // the new cell is lambda / 2
  EXPECT_NEAR(r.v_bar, 2.0 / k, 1e-14);
  EXPECT_EQ(r.tau_bar, 150.0);
  EXPECT_EQ(r.r_bar, 2.5);  // R a dt / dx: dt and dx shrink alike
  EXPECT_NEAR(r.step_duration, 1.0 / k, 1e-14);
  EXPECT_EQ(r.width, static_cast<int>(std::lround(40 * k)) + 1);
  EXPECT_EQ(r.length, static_cast<int>(std::lround(80 * k)) + 1);
  EXPECT_EQ(r.start, (Site{static_cast<int>(std::lround(20 * k)), static_cast<int>(std::lround(65 * k)), 0}));
  // The same physical offset has the same advection factor: V_bar y / 2 is V y_phys / (2 D).
  const double phys = 4.0;  // cells of the given grid, downwind
  EXPECT_NEAR(0.5 * r.v_bar * phys * k, 0.5 * p.v_bar * phys, 1e-12);
}

TEST(WindyParams, RefinementOfTheTwoDimensionalKernelScalesItsRate) {
  WindyParams p;
  p.kernel = WindyKernel::two_d;
  p.cells_per_lambda = 4.0;
  const double k = 4.0 / p.lambda_bar();
  const WindyParams r = p.resolved();
  EXPECT_NEAR(r.r_bar, 2.5 / k, 1e-14);
  EXPECT_NEAR(r.dx_over_a, 2.0 / k, 1e-14);
  // lambda / a is physical, so unchanged.
  EXPECT_NEAR(r.lambda_bar() * r.dx_over_a, p.lambda_bar() * p.dx_over_a, 1e-12);
}

TEST(WindyParams, RejectsWhatCannotBeSimulated) {
  const auto rejects = [](auto edit) {
    WindyParams p;
    edit(p);
    EXPECT_THROW(p.validate(), std::invalid_argument);
  };
  rejects([](WindyParams& p) { p.v_bar = 0.0; });
  rejects([](WindyParams& p) { p.tau_bar = -1.0; });
  rejects([](WindyParams& p) { p.r_bar = std::nan(""); });
  rejects([](WindyParams& p) { p.width = 2; });
  rejects([](WindyParams& p) { p.start = {41, 3, 0}; });
  rejects([](WindyParams& p) { p.hit_levels = 1; });
  rejects([](WindyParams& p) { p.cells_per_lambda = -1.0; });
  rejects([](WindyParams& p) {
    p.kernel = WindyKernel::two_d;
    p.dx_over_a = 0.5;  // lambda / a < 1
  });
  EXPECT_THROW(parse_windy_kernel("4d"), std::invalid_argument);
}

}  // namespace
}  // namespace olfsearch::plume
