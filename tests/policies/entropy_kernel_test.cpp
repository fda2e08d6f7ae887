// The entropy kernels: every instruction-set variant this machine runs gives the same sums,
// bit for bit, as the baseline, and the sums are those of a plain loop (to rounding).
#include "policies/entropy_kernel.hpp"

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace olfsearch::policies::kernels {
namespace {

// Weights, an entropy row and `tables` likelihood rows of n entries, drawn once per seed,
// each starting at an odd offset so that no variant gets aligned loads for free.
struct Rows {
  std::vector<double> storage;
  const double* w = nullptr;
  const double* h = nullptr;
  std::vector<const double*> like;
};

Rows random_rows(int tables, std::ptrdiff_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto stride = static_cast<std::size_t>(n) + 3;
  Rows r;
  r.storage.resize(stride * static_cast<std::size_t>(tables + 2));
  for (double& x : r.storage) x = u(rng);
  r.w = r.storage.data() + 1;
  r.h = r.storage.data() + stride + 1;
  for (int k = 0; k < tables; ++k) r.like.push_back(r.storage.data() + stride * static_cast<std::size_t>(k + 2) + 1);
  return r;
}

struct Sums {
  std::vector<double> a;
  double w = 0.0;
  double wh = 0.0;
};

Sums run_with(Isa isa, const Rows& rows, int tables, std::ptrdiff_t n) {
  Sums out;
  out.a.assign(static_cast<std::size_t>(tables), 0.25);  // the sums add to what is there
  EntropySums sums{out.a.data(), 0.5, 0.75};
  add_entropy_sums(isa, {rows.w, rows.h, rows.like.data(), tables, n}, sums);
  out.w = sums.w;
  out.wh = sums.wh;
  return out;
}

TEST(EntropyKernel, TheBaselineComesFirstAndTheLastSupportedIsTheOneUsed) {
  const auto& isas = supported_isas();
  ASSERT_FALSE(isas.empty());
  EXPECT_EQ(isas.front(), Isa::baseline);
  EXPECT_EQ(fastest_isa(), isas.back());
  EXPECT_EQ(name(Isa::baseline), "baseline");
  EXPECT_EQ(name(Isa::avx2), "avx2");
}

// Lengths cover empty runs, runs shorter than the lanes, and every remainder; table counts
// cover every fused count and the table-by-table path beyond.
TEST(EntropyKernel, EveryVariantAddsTheSameSumsAsTheBaselineBitForBit) {
  for (const Isa isa : supported_isas()) {
    for (int tables = 1; tables <= 9; ++tables) {
      for (std::ptrdiff_t n = 0; n <= 37; ++n) {
        const Rows rows = random_rows(tables, n, static_cast<std::uint64_t>(100 * tables + n));
        const Sums base = run_with(Isa::baseline, rows, tables, n);
        const Sums other = run_with(isa, rows, tables, n);
        EXPECT_EQ(other.w, base.w) << name(isa) << " tables " << tables << " n " << n;
        EXPECT_EQ(other.wh, base.wh) << name(isa) << " tables " << tables << " n " << n;
        for (int k = 0; k < tables; ++k) EXPECT_EQ(other.a[k], base.a[k]) << name(isa) << " table " << k << " n " << n;
        // The default entry point runs the fastest variant.
        Sums dispatched;
        dispatched.a.assign(static_cast<std::size_t>(tables), 0.25);
        EntropySums sums{dispatched.a.data(), 0.5, 0.75};
        add_entropy_sums({rows.w, rows.h, rows.like.data(), tables, n}, sums);
        const Sums fastest = run_with(fastest_isa(), rows, tables, n);
        EXPECT_EQ(sums.w, fastest.w);
        EXPECT_EQ(sums.wh, fastest.wh);
        EXPECT_EQ(dispatched.a, fastest.a);
      }
    }
  }
}

// n terms in [0, 1] summed in any order differ from the exact sum by at most about
// n * eps * sum; 1e-13 relative is far above that for n <= 1000 and far below any real error.
TEST(EntropyKernel, SumsAreThoseOfAPlainLoop) {
  for (const Isa isa : supported_isas()) {
    for (const int tables : {1, 3, 7, 8}) {
      const std::ptrdiff_t n = 1001;
      const Rows rows = random_rows(tables, n, 7);
      const Sums got = run_with(isa, rows, tables, n);
      double w = 0.5;
      double wh = 0.75;
      std::vector<double> a(static_cast<std::size_t>(tables), 0.25);
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        w += rows.w[i];
        wh += rows.w[i] * rows.h[i];
        for (int k = 0; k < tables; ++k) a[k] += rows.w[i] * rows.like[k][i];
      }
      EXPECT_NEAR(got.w, w, 1e-13 * w);
      EXPECT_NEAR(got.wh, wh, 1e-13 * wh);
      for (int k = 0; k < tables; ++k) EXPECT_NEAR(got.a[k], a[k], 1e-13 * a[k]) << "table " << k;
    }
  }
}

TEST(EntropyKernel, WeightSumsAgreeAcrossVariantsAndWithAPlainLoop) {
  for (const Isa isa : supported_isas()) {
    for (std::ptrdiff_t n = 0; n <= 37; ++n) {
      const Rows rows = random_rows(0, n, static_cast<std::uint64_t>(n));
      WeightSums base{0.5, 0.25};
      WeightSums other{0.5, 0.25};
      add_weight_sums(Isa::baseline, {rows.w, rows.h, n}, base);
      add_weight_sums(isa, {rows.w, rows.h, n}, other);
      EXPECT_EQ(other.w, base.w) << name(isa) << " n " << n;
      EXPECT_EQ(other.w_log_w, base.w_log_w) << name(isa) << " n " << n;
      double w = 0.5;
      double wlw = 0.25;
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        w += rows.w[i];
        wlw += rows.w[i] * rows.h[i];
      }
      EXPECT_NEAR(base.w, w, 1e-14 * w);
      EXPECT_NEAR(base.w_log_w, wlw, 1e-14 * wlw);
    }
  }
}

}  // namespace
}  // namespace olfsearch::policies::kernels
