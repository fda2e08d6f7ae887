// SPDX-License-Identifier: BSD-3-Clause
// The folded entropy kernel (inference/folded_kernel.hpp): every instruction-set variant
// this machine runs gives the baseline's sums bit for bit, the sums are those of a plain
// loop over the four cells each table entry serves (to rounding), and it refuses shapes it
// cannot sum.
#include "inference/folded_kernel.hpp"

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace olfsearch::inference::kernels {
namespace {

// `destinations` destinations, each at the centre of its own block of belief rows (rows
// rows either side, readable `columns` either way of its column), over `tables` quadrant
// tables: drawn once per seed. Buffers start at odd offsets so that no variant gets
// aligned loads for free.
struct Case {
  int tables = 0;
  int destinations = 0;
  int rows = 0;
  std::ptrdiff_t columns = 0;
  std::vector<std::vector<double>> storage;
  std::vector<const double*> like;
  const double* h = nullptr;
  std::ptrdiff_t stride = 0;
  std::vector<const double*> row_of;
  std::vector<int> row;
  std::vector<std::ptrdiff_t> column;
  std::vector<double> zeros;

  FoldedRows rows_of() const {
    return {tables,        destinations, rows,        columns,       like.data(), h,
            stride,        row_of.data(), row.data(), column.data(), zeros.data()};
  }
  const double* up(int d, int e) const {
    return row_of[static_cast<std::size_t>(row[static_cast<std::size_t>(d)] + e)] + column[static_cast<std::size_t>(d)];
  }
  const double* down(int d, int e) const {
    return (e == 0 ? zeros.data() : row_of[static_cast<std::size_t>(row[static_cast<std::size_t>(d)] - e)]) +
           column[static_cast<std::size_t>(d)];
  }
};

Case random_case(int tables, int destinations, int rows, std::ptrdiff_t columns, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Case c;
  c.tables = tables;
  c.destinations = destinations;
  c.rows = rows;
  c.columns = columns;
  c.stride = columns + 4;
  c.zeros.assign(static_cast<std::size_t>(2 * columns + 1), 0.0);
  const auto block = [&](std::size_t n) {
    std::vector<double> v(n + 1);
    for (double& x : v) x = u(rng);
    return v;
  };
  c.storage.reserve(static_cast<std::size_t>(tables + 1 + destinations * (2 * rows + 1)));
  for (int k = 0; k <= tables; ++k) {
    c.storage.push_back(block(static_cast<std::size_t>(rows) * static_cast<std::size_t>(c.stride)));
  }
  for (int k = 0; k < tables; ++k) c.like.push_back(c.storage[static_cast<std::size_t>(k)].data() + 1);
  c.h = c.storage[static_cast<std::size_t>(tables)].data() + 1;
  for (int d = 0; d < destinations; ++d) {
    c.row.push_back(static_cast<int>(c.row_of.size()) + rows);
    c.column.push_back(columns);
    for (int n = 0; n < 2 * rows + 1; ++n) {
      c.storage.push_back(block(static_cast<std::size_t>(2 * columns + 1)));
      c.row_of.push_back(c.storage.back().data() + 1);
    }
  }
  return c;
}

struct Sums {
  std::vector<std::vector<double>> q;  // per destination: the tables' sums, then w, then wh
};

Sums run_with(Isa isa, const Case& c) {
  EntropySumsStore store(c.destinations, c.tables);
  // Twice: the sums carried from one call to the next are tested too.
  add_folded_sums(isa, c.rows_of(), store.sums());
  add_folded_sums(isa, c.rows_of(), store.sums());
  Sums s;
  for (int d = 0; d < c.destinations; ++d) {
    std::vector<double> q;
    for (int k = 0; k < c.tables + 2; ++k) q.push_back(store.total(d, k));
    s.q.push_back(q);
  }
  return s;
}

// The same sums cell by cell: each table entry (i, e) times the weights of the cells it
// serves, the destination's column and row counted once.
Sums plain_sums(const Case& c) {
  Sums s;
  for (int d = 0; d < c.destinations; ++d) {
    std::vector<double> q(static_cast<std::size_t>(c.tables + 2), 0.0);
    for (int e = 0; e < c.rows; ++e) {
      const double* up = c.up(d, e);
      const double* down = c.down(d, e);
      for (std::ptrdiff_t i = 0; i < c.columns; ++i) {
        const double w = up[i] + down[i] + (i > 0 ? up[-i] + down[-i] : 0.0);
        const std::ptrdiff_t at = e * c.stride + i;
        for (int k = 0; k < c.tables; ++k) {
          q[static_cast<std::size_t>(k)] += w * c.like[static_cast<std::size_t>(k)][at];
        }
        q[static_cast<std::size_t>(c.tables)] += w;
        q[static_cast<std::size_t>(c.tables + 1)] += w * c.h[at];
      }
    }
    for (double& x : q) x *= 2.0;  // run_with adds every case twice
    s.q.push_back(q);
  }
  return s;
}

TEST(FoldedKernel, EveryVariantSumsAsTheBaselineBitForBit) {
  for (int tables = 1; tables <= kMostFusedTables; ++tables) {
    for (int destinations = 1; destinations <= kMostFoldedDestinations; ++destinations) {
      for (const std::ptrdiff_t columns : {4, 8, 20}) {
        const std::uint64_t seed = static_cast<std::uint64_t>(100 * tables + 10 * destinations + columns);
        const Case c = random_case(tables, destinations, 5, columns, seed);
        const Sums base = run_with(Isa::baseline, c);
        for (const Isa isa : supported_isas()) {
          EXPECT_EQ(run_with(isa, c).q, base.q) << name(isa) << " tables " << tables << " destinations "
                                                << destinations << " columns " << columns;
        }
        // The entry point without an Isa runs the fastest variant.
        EntropySumsStore store(destinations, tables);
        add_folded_sums(c.rows_of(), store.sums());
        add_folded_sums(c.rows_of(), store.sums());
        EXPECT_EQ(store.total(0, 0), run_with(fastest_isa(), c).q[0][0]);
      }
    }
  }
}

TEST(FoldedKernel, SumsWhatAPlainLoopOverTheFourCellsSums) {
  for (const int tables : {1, 3, 7}) {
    const Case c = random_case(tables, 3, 6, 12, static_cast<std::uint64_t>(tables));
    const Sums got = run_with(Isa::baseline, c);
    const Sums want = plain_sums(c);
    for (int d = 0; d < c.destinations; ++d) {
      for (int k = 0; k < tables + 2; ++k) {
        const double w = want.q[static_cast<std::size_t>(d)][static_cast<std::size_t>(k)];
        // Sums of at most 2 x 6 x 12 x 4 positive terms: a relative error of 1e-13 is a
        // few hundred roundings, far below any wrong term (each is at least 1e-4 of the sum).
        EXPECT_NEAR(got.q[static_cast<std::size_t>(d)][static_cast<std::size_t>(k)], w, 1e-13 * w)
            << "destination " << d << " quantity " << k;
      }
    }
  }
}

TEST(FoldedKernel, RefusesShapesItCannotSum) {
  const Case c = random_case(2, 2, 2, 8, 7);
  EntropySumsStore store(4, 8);
  FoldedRows f = c.rows_of();
  f.columns = 6;
  EXPECT_THROW(add_folded_sums(f, store.sums()), std::invalid_argument);
  f = c.rows_of();
  f.destinations = kMostFoldedDestinations + 1;
  EXPECT_THROW(add_folded_sums(f, store.sums()), std::invalid_argument);
  f.destinations = 0;
  EXPECT_THROW(add_folded_sums(f, store.sums()), std::invalid_argument);
  f = c.rows_of();
  f.tables = kMostFusedTables + 1;
  EXPECT_THROW(add_folded_sums(f, store.sums()), std::invalid_argument);
}

}  // namespace
}  // namespace olfsearch::inference::kernels
