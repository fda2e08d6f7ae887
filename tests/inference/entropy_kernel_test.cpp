// SPDX-License-Identifier: BSD-3-Clause
// The entropy kernels: every instruction-set variant this machine runs gives the same sums,
// bit for bit, as the baseline, and the sums are those of a plain loop (to rounding), for
// a table row shared by any number of destinations.
#include "inference/entropy_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace olfsearch::inference::kernels {
namespace {

// One table row (an entropy row and `tables` likelihood rows of `columns` entries) seen by
// `destinations` destinations, each over a random range of columns (some empty, some
// overlapping the others' partly), with weights of their own: drawn once per seed. The
// rows start at odd offsets so that no variant gets aligned loads for free.
struct Row {
  std::vector<std::vector<double>> storage;
  std::vector<const double*> like;
  const double* h = nullptr;
  std::vector<const double*> w;
  std::vector<std::ptrdiff_t> lo;
  std::vector<std::ptrdiff_t> hi;
  std::vector<const double*> mirror;  // empty: the row is not paired
  int tables = 0;

  SharedRow shared() const {
    return {like.data(), h,         tables,    static_cast<int>(w.size()),
            w.data(),    lo.data(), hi.data(), mirror.empty() ? nullptr : mirror.data()};
  }
};

Row random_row(int tables, int destinations, std::ptrdiff_t columns, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<std::ptrdiff_t> column(-3, columns - 1);  // -3: now and then empty
  const auto block = [&](std::ptrdiff_t n) {
    std::vector<double> v(static_cast<std::size_t>(n) + 1);
    for (double& x : v) x = u(rng);
    return v;
  };
  Row r;
  r.tables = tables;
  r.storage.reserve(static_cast<std::size_t>(tables + destinations + 1));
  for (int k = 0; k < tables + 1; ++k) r.storage.push_back(block(columns));
  for (int k = 0; k < tables; ++k) r.like.push_back(r.storage[static_cast<std::size_t>(k)].data() + 1);
  r.h = r.storage[static_cast<std::size_t>(tables)].data() + 1;
  for (int d = 0; d < destinations; ++d) {
    std::ptrdiff_t a = std::max<std::ptrdiff_t>(0, column(rng));
    std::ptrdiff_t b = column(rng);
    if (b >= 0 && b < a) std::swap(a, b);
    r.lo.push_back(a);
    r.hi.push_back(b);  // b < a (empty) when b < 0
    r.storage.push_back(block(std::max<std::ptrdiff_t>(0, b - a + 1)));
    r.w.push_back(r.storage.back().data() + 1);
  }
  return r;
}

struct Sums {
  std::vector<std::vector<double>> a;
  std::vector<double> w;
  std::vector<double> wh;
};

Sums totals_of(const EntropySumsStore& store, int destinations, int tables) {
  Sums out;
  for (int d = 0; d < destinations; ++d) {
    std::vector<double> a;
    for (int k = 0; k < tables; ++k) a.push_back(store.total(d, k));
    out.a.push_back(a);
    out.w.push_back(store.total(d, tables));
    out.wh.push_back(store.total(d, tables + 1));
  }
  return out;
}

// Every row twice, so that the sums carried from one call to the next are tested too.
Sums run_with(Isa isa, const Row& row) {
  const int destinations = static_cast<int>(row.w.size());
  EntropySumsStore store(destinations, row.tables);
  add_entropy_sums(isa, row.shared(), store.sums());
  add_entropy_sums(isa, row.shared(), store.sums());
  return totals_of(store, destinations, row.tables);
}

TEST(EntropyKernel, TheBaselineComesFirstAndTheLastSupportedIsTheOneUsed) {
  const auto& isas = supported_isas();
  ASSERT_FALSE(isas.empty());
  EXPECT_EQ(isas.front(), Isa::baseline);
  EXPECT_EQ(fastest_isa(), isas.back());
  EXPECT_EQ(name(Isa::baseline), "baseline");
  EXPECT_EQ(name(Isa::avx2), "avx2");
  EXPECT_EQ(name(Isa::avx512), "avx512");
}

// Rows cover empty ranges, ranges shorter than the lanes, every remainder, one to six
// destinations (more than any variant sums at once), every fused table count and the
// table-by-table path beyond.
TEST(EntropyKernel, EveryVariantAddsTheSameSumsAsTheBaselineBitForBit) {
  for (int tables = 1; tables <= 9; ++tables) {
    for (int destinations = 1; destinations <= 6; ++destinations) {
      for (std::uint64_t seed = 0; seed < 40; ++seed) {
        const Row row = random_row(tables, destinations, 37, seed + 1000 * static_cast<std::uint64_t>(tables));
        const Sums base = run_with(Isa::baseline, row);
        for (const Isa isa : supported_isas()) {
          const Sums other = run_with(isa, row);
          EXPECT_EQ(other.w, base.w) << name(isa) << " tables " << tables << " seed " << seed;
          EXPECT_EQ(other.wh, base.wh) << name(isa) << " tables " << tables << " seed " << seed;
          EXPECT_EQ(other.a, base.a) << name(isa) << " tables " << tables << " seed " << seed;
        }
        // The entry point without an Isa runs the fastest variant.
        EntropySumsStore store(destinations, tables);
        add_entropy_sums(row.shared(), store.sums());
        add_entropy_sums(row.shared(), store.sums());
        const Sums dispatched = totals_of(store, destinations, tables);
        const Sums fastest = run_with(fastest_isa(), row);
        EXPECT_EQ(dispatched.a, fastest.a);
        EXPECT_EQ(dispatched.w, fastest.w);
        EXPECT_EQ(dispatched.wh, fastest.wh);
      }
    }
  }
}

// n terms in [0, 1] summed in any order differ from the exact sum by at most about
// n * eps * sum; 1e-13 relative is far above that for n <= 2000 and far below any real error.
TEST(EntropyKernel, SumsAreThoseOfAPlainLoop) {
  for (const Isa isa : supported_isas()) {
    for (const int tables : {1, 3, 7, 8}) {
      for (const int destinations : {1, 4, 6}) {
        const Row row = random_row(tables, destinations, 1001, 7);
        const Sums got = run_with(isa, row);
        for (int d = 0; d < destinations; ++d) {
          double w = 0.0;
          double wh = 0.0;
          std::vector<double> a(static_cast<std::size_t>(tables), 0.0);
          for (int pass = 0; pass < 2; ++pass) {  // run_with adds every row twice
            for (std::ptrdiff_t c = row.lo[d]; c <= row.hi[d]; ++c) {
              const double wc = row.w[d][c - row.lo[d]];
              w += wc;
              wh += wc * row.h[c];
              for (int k = 0; k < tables; ++k) a[k] += wc * row.like[k][c];
            }
          }
          EXPECT_NEAR(got.w[d], w, 1e-13 * w);
          EXPECT_NEAR(got.wh[d], wh, 1e-13 * wh);
          for (int k = 0; k < tables; ++k) EXPECT_NEAR(got.a[d][k], a[k], 1e-13 * a[k]) << "table " << k;
        }
      }
    }
  }
}

// A paired row (two rows of cells seen through one table row) adds each pair's weights
// first: it gives, bit for bit, what the unpaired row gives on the pairs' sums, in every
// variant, including destinations whose second row is all zeros.
TEST(EntropyKernel, APairedRowSumsThePairedWeightsFirst) {
  for (const int tables : {1, 3, 7, 9}) {
    for (int destinations = 1; destinations <= 6; ++destinations) {
      for (std::uint64_t seed = 0; seed < 20; ++seed) {
        Row paired = random_row(tables, destinations, 37, seed + 77);
        Row summed = paired;
        std::vector<std::vector<double>> second;
        std::vector<std::vector<double>> sums;
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int d = 0; d < destinations; ++d) {
          const auto n = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, paired.hi[d] - paired.lo[d] + 1));
          std::vector<double> v(n + 1);
          for (double& x : v) x = d % 3 == 2 ? 0.0 : u(rng);
          std::vector<double> total(n + 1);
          for (std::size_t i = 0; i < n; ++i) total[i + 1] = paired.w[d][i] + v[i + 1];
          second.push_back(std::move(v));
          sums.push_back(std::move(total));
        }
        for (int d = 0; d < destinations; ++d) {
          paired.mirror.push_back(second[static_cast<std::size_t>(d)].data() + 1);
          summed.w[static_cast<std::size_t>(d)] = sums[static_cast<std::size_t>(d)].data() + 1;
        }
        const Sums expected = run_with(Isa::baseline, summed);
        for (const Isa isa : supported_isas()) {
          const Sums got = run_with(isa, paired);
          EXPECT_EQ(got.w, expected.w) << name(isa) << " tables " << tables << " seed " << seed;
          EXPECT_EQ(got.wh, expected.wh) << name(isa) << " tables " << tables << " seed " << seed;
          EXPECT_EQ(got.a, expected.a) << name(isa) << " tables " << tables << " seed " << seed;
        }
      }
    }
  }
}

// The function chosen once for a walk is the dispatched one's: the same sums, bit for bit,
// for every fused table count and the table-by-table path beyond.
TEST(EntropyKernel, TheRowSumsChosenOnceAddWhatTheDispatchedSumsAdd) {
  for (int tables = 1; tables <= 9; ++tables) {
    for (int destinations = 1; destinations <= 6; ++destinations) {
      for (std::uint64_t seed = 0; seed < 10; ++seed) {
        const Row row = random_row(tables, destinations, 37, seed + 7000 + 100 * static_cast<std::uint64_t>(tables));
        EntropySumsStore dispatched(destinations, tables);
        add_entropy_sums(row.shared(), dispatched.sums());
        add_entropy_sums(row.shared(), dispatched.sums());
        EntropySumsStore chosen(destinations, tables);
        const RowSumsFunction f = row_sums_for(tables);
        f(row.shared(), chosen.sums());
        f(row.shared(), chosen.sums());
        const Sums a = totals_of(dispatched, destinations, tables);
        const Sums b = totals_of(chosen, destinations, tables);
        EXPECT_EQ(a.a, b.a) << "tables " << tables << " seed " << seed;
        EXPECT_EQ(a.w, b.w) << "tables " << tables << " seed " << seed;
        EXPECT_EQ(a.wh, b.wh) << "tables " << tables << " seed " << seed;
      }
    }
  }
}

TEST(EntropyKernel, RefusesMoreDestinationsThanItHolds) {
  const Row row = random_row(3, kMostDestinations + 1, 10, 1);
  EntropySumsStore store(kMostDestinations + 1, 3);
  EXPECT_THROW(add_entropy_sums(row.shared(), store.sums()), std::invalid_argument);
}

TEST(EntropyKernel, WeightSumsAgreeAcrossVariantsAndWithAPlainLoop) {
  for (std::ptrdiff_t n = 0; n <= 37; ++n) {
    const Row row = random_row(1, 1, n + 1, static_cast<std::uint64_t>(n));
    const double* w = row.like[0];  // any two rows of n entries
    const double* log_w = row.h;
    WeightSums base{0.5, 0.25};
    add_weight_sums(Isa::baseline, {w, log_w, n}, base);
    for (const Isa isa : supported_isas()) {
      WeightSums other{0.5, 0.25};
      add_weight_sums(isa, {w, log_w, n}, other);
      EXPECT_EQ(other.w, base.w) << name(isa) << " n " << n;
      EXPECT_EQ(other.w_log_w, base.w_log_w) << name(isa) << " n " << n;
    }
    double ws = 0.5;
    double wlw = 0.25;
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      ws += w[i];
      wlw += w[i] * log_w[i];
    }
    EXPECT_NEAR(base.w, ws, 1e-14 * ws);
    EXPECT_NEAR(base.w_log_w, wlw, 1e-14 * wlw);
  }
}

}  // namespace
}  // namespace olfsearch::inference::kernels
