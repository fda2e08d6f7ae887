// SPDX-License-Identifier: BSD-3-Clause
#include "inference/entropy_kernel.hpp"

#include "inference/kernel_lanes.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

// This file is compiled with -ffp-contract=off (inference/CMakeLists.txt): a variant that
// fused a multiply and an add would round differently from one that does not.

namespace olfsearch::inference::kernels {

namespace {

// Four independent partial sums per quantity (kLanes; lane l of a run sums its cells l,
// l + 4, ...): one running sum would make every add wait for the previous one. The lanes
// are held in vector registers of R doubles each (inference/kernel_lanes.hpp); they persist
// from row to row and are combined once, at the end.
using lanes::load;
using lanes::store;
using lanes::Vec;

// D destinations' sums over the same n table columns, from w[d] (weights), h and rows[k]
// (table entries): each table entry is loaded once for all D. Whole groups of kLanes cells
// go to the lanes, the rest to the tails; each destination's own arithmetic is that of D
// = 1, in the same order, whatever D.
//
// Fold: destination d's weight of a cell is w[d][i] + w2[d][i], the pair added first.
template <int R, int D, int K, bool Fold>
[[gnu::always_inline]] inline void shared_run(const double* const* w, const double* const* w2, const double* h,
                                              const double* const* rows, std::ptrdiff_t n,
                                              EntropySums* const* sums) {
  constexpr int G = kLanes / R;  // registers per quantity
  std::ptrdiff_t i = 0;
  if (n >= kLanes) {
    Vec<R> a[D][K][G];
    Vec<R> ws[D][G];
    Vec<R> whs[D][G];
    for (int d = 0; d < D; ++d) {
      for (int g = 0; g < G; ++g) {
        for (int k = 0; k < K; ++k) a[d][k][g] = load<R>(sums[d]->lanes + k * kLanes + g * R);
        ws[d][g] = load<R>(sums[d]->lanes + K * kLanes + g * R);
        whs[d][g] = load<R>(sums[d]->lanes + (K + 1) * kLanes + g * R);
      }
    }
    for (; i + kLanes <= n; i += kLanes) {
      for (int g = 0; g < G; ++g) {
        Vec<R> t[K];
        for (int k = 0; k < K; ++k) t[k] = load<R>(rows[k] + i + g * R);
        const Vec<R> hv = load<R>(h + i + g * R);
        for (int d = 0; d < D; ++d) {
          Vec<R> wi = load<R>(w[d] + i + g * R);
          if constexpr (Fold) wi += load<R>(w2[d] + i + g * R);
          ws[d][g] += wi;
          whs[d][g] += wi * hv;
          for (int k = 0; k < K; ++k) a[d][k][g] += wi * t[k];
        }
      }
    }
    for (int d = 0; d < D; ++d) {
      for (int g = 0; g < G; ++g) {
        for (int k = 0; k < K; ++k) store<R>(sums[d]->lanes + k * kLanes + g * R, a[d][k][g]);
        store<R>(sums[d]->lanes + K * kLanes + g * R, ws[d][g]);
        store<R>(sums[d]->lanes + (K + 1) * kLanes + g * R, whs[d][g]);
      }
    }
  }
  for (int d = 0; d < D; ++d) {
    double* tail = sums[d]->tail;
    for (std::ptrdiff_t j = i; j < n; ++j) {
      const double wj = Fold ? w[d][j] + w2[d][j] : w[d][j];
      for (int k = 0; k < K; ++k) tail[k] += wj * rows[k][j];
      tail[K] += wj;
      tail[K + 1] += wj * h[j];
    }
  }
}

// `count` (1..S) destinations' sums over the same columns, D chosen at compile time.
template <int R, int K, int S, bool Fold>
[[gnu::always_inline]] inline void shared_chunk(int count, const double* const* w, const double* const* w2,
                                                const double* h, const double* const* rows, std::ptrdiff_t n,
                                                EntropySums* const* sums) {
  if constexpr (S >= 4) {
    if (count == 4) return shared_run<R, 4, K, Fold>(w, w2, h, rows, n, sums);
  }
  if constexpr (S >= 3) {
    if (count == 3) return shared_run<R, 3, K, Fold>(w, w2, h, rows, n, sums);
  }
  if constexpr (S >= 2) {
    if (count == 2) return shared_run<R, 2, K, Fold>(w, w2, h, rows, n, sums);
  }
  shared_run<R, 1, K, Fold>(w, w2, h, rows, n, sums);
}

// Destination d's sums over table columns from..to alone. (A function, not a lambda: a
// lambda would not take on the instruction set of the variant it is written in.)
template <int R, int K, bool Fold>
[[gnu::always_inline]] inline void alone(const SharedRow& row, EntropySums* sums, int d, std::ptrdiff_t from,
                                         std::ptrdiff_t to) {
  if (to < from) return;
  const double* rows_at[K];
  for (int k = 0; k < K; ++k) rows_at[k] = row.like[k] + from;
  const double* w = row.w[d] + (from - row.lo[d]);
  const double* w2 = Fold ? row.mirror[d] + (from - row.lo[d]) : nullptr;
  EntropySums* s = sums + d;
  shared_run<R, 1, K, Fold>(&w, &w2, row.h_obs + from, rows_at, to - from + 1, &s);
}

// One table row for every destination. The columns every destination sees are summed as
// one piece (S destinations at a time: what the variant's registers hold), the columns
// before and after them destination by destination; each destination adds its pieces in
// column order. The pieces depend on the row alone, not on S, so neither do the sums.
template <int R, int K, int S, bool Fold>
[[gnu::always_inline]] inline void row_sums_of(const SharedRow& row, EntropySums* sums) {
  int member[kMostDestinations];
  int m = 0;
  std::ptrdiff_t lo = std::numeric_limits<std::ptrdiff_t>::min();
  std::ptrdiff_t hi = std::numeric_limits<std::ptrdiff_t>::max();
  for (int d = 0; d < row.destinations; ++d) {
    if (row.hi[d] < row.lo[d]) continue;
    member[m++] = d;
    lo = std::max(lo, row.lo[d]);
    hi = std::min(hi, row.hi[d]);
  }
  const double* rows_at[K];
  if (m < 2 || hi < lo) {
    for (int c = 0; c < m; ++c) alone<R, K, Fold>(row, sums, member[c], row.lo[member[c]], row.hi[member[c]]);
    return;
  }
  for (int c = 0; c < m; ++c) alone<R, K, Fold>(row, sums, member[c], row.lo[member[c]], lo - 1);
  for (int k = 0; k < K; ++k) rows_at[k] = row.like[k] + lo;
  for (int first = 0; first < m; first += S) {
    const int count = std::min(S, m - first);
    const double* w_at[S];
    const double* w2_at[S];
    EntropySums* s_at[S];
    for (int c = 0; c < count; ++c) {
      const int d = member[first + c];
      w_at[c] = row.w[d] + (lo - row.lo[d]);
      w2_at[c] = Fold ? row.mirror[d] + (lo - row.lo[d]) : nullptr;
      s_at[c] = sums + d;
    }
    shared_chunk<R, K, S, Fold>(count, w_at, w2_at, row.h_obs + lo, rows_at, hi - lo + 1, s_at);
  }
  for (int c = 0; c < m; ++c) alone<R, K, Fold>(row, sums, member[c], hi + 1, row.hi[member[c]]);
}

template <int R, int K, int S>
[[gnu::always_inline]] inline void row_sums(const SharedRow& row, EntropySums* sums) {
  if (row.mirror != nullptr) return row_sums_of<R, K, S, true>(row, sums);
  row_sums_of<R, K, S, false>(row, sums);
}

// Any number of tables, cell by cell into the tails, destination by destination (the
// fused sums cover the built-in worlds' alphabets; a larger one takes this path, in every
// variant alike).
void table_by_table_sums(const SharedRow& row, EntropySums* sums) {
  const int q = row.tables;
  for (int d = 0; d < row.destinations; ++d) {
    double* tail = sums[d].tail;
    for (std::ptrdiff_t c = row.lo[d]; c <= row.hi[d]; ++c) {
      const double w = row.w[d][c - row.lo[d]] + (row.mirror != nullptr ? row.mirror[d][c - row.lo[d]] : 0.0);
      for (int k = 0; k < q; ++k) tail[k] += w * row.like[k][c];
      tail[q] += w;
      tail[q + 1] += w * row.h_obs[c];
    }
  }
}

using lanes::combine;

template <int R>
[[gnu::always_inline]] inline void weight_sums(const WeightRun& run, WeightSums& sums) {
  constexpr int G = kLanes / R;
  Vec<R> ws[G] = {};
  Vec<R> wlws[G] = {};
  std::ptrdiff_t i = 0;
  for (; i + kLanes <= run.n; i += kLanes) {
    for (int g = 0; g < G; ++g) {
      const Vec<R> wi = load<R>(run.w + i + g * R);
      ws[g] += wi;
      wlws[g] += wi * load<R>(run.log_w + i + g * R);
    }
  }
  double lanes[2][kLanes];
  for (int g = 0; g < G; ++g) {
    store<R>(lanes[0] + g * R, ws[g]);
    store<R>(lanes[1] + g * R, wlws[g]);
  }
  double tw = combine(lanes[0]);
  double twlw = combine(lanes[1]);
  for (; i < run.n; ++i) {
    tw += run.w[i];
    twlw += run.w[i] * run.log_w[i];
  }
  sums.w += tw;
  sums.w_log_w += twlw;
}

// The build's own target: AVX registers if the build enables them, else SSE2's; and as
// many destinations at once as its registers hold (K = 3 takes 5 sums per destination:
// 10 SSE2 registers, 5 AVX ones; sixteen registers without AVX-512, 32 with it).
#ifdef __AVX__
constexpr int kBaselineWidth = 4;
#ifdef __AVX512VL__
constexpr int kBaselineShared = 4;
#else
constexpr int kBaselineShared = 2;
#endif
#else
constexpr int kBaselineWidth = 2;
constexpr int kBaselineShared = 1;
#endif

using RowKernel = void (*)(const SharedRow&, EntropySums*);
using WeightKernel = void (*)(const WeightRun&, WeightSums&);

template <int K>
struct Baseline {
  static void rows(const SharedRow& r, EntropySums* s) { row_sums<kBaselineWidth, K, kBaselineShared>(r, s); }
};
void baseline_weight_sums(const WeightRun& run, WeightSums& sums) { weight_sums<kBaselineWidth>(run, sums); }

#if OLFSEARCH_KERNELS_X86
template <int K>
struct Avx2 {
  [[gnu::target("avx2")]] static void rows(const SharedRow& r, EntropySums* s) { row_sums<4, K, 2>(r, s); }
};
[[gnu::target("avx2")]] void avx2_weight_sums(const WeightRun& run, WeightSums& sums) { weight_sums<4>(run, sums); }

template <int K>
struct Avx512 {
  [[gnu::target("avx2,avx512f,avx512vl")]] static void rows(const SharedRow& r, EntropySums* s) {
    row_sums<4, K, 4>(r, s);
  }
};
#endif

template <template <int> class Variant, int... K>
constexpr std::array<RowKernel, sizeof...(K)> kernels_of(std::integer_sequence<int, K...>) {
  return {&Variant<K + 1>::rows...};
}

struct Kernels {
  std::array<RowKernel, kMostFusedTables> rows;
  WeightKernel weights;
};

constexpr Kernels kBaseline{kernels_of<Baseline>(std::make_integer_sequence<int, kMostFusedTables>{}),
                            &baseline_weight_sums};
#if OLFSEARCH_KERNELS_X86
constexpr Kernels kAvx2{kernels_of<Avx2>(std::make_integer_sequence<int, kMostFusedTables>{}), &avx2_weight_sums};
constexpr Kernels kAvx512{kernels_of<Avx512>(std::make_integer_sequence<int, kMostFusedTables>{}),
                          &avx2_weight_sums};
#endif

std::vector<Isa> detect_isas() {
  std::vector<Isa> isas{Isa::baseline};
#if OLFSEARCH_KERNELS_X86
  if (__builtin_cpu_supports("avx2")) isas.push_back(Isa::avx2);
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl")) {
    isas.push_back(Isa::avx512);
  }
#endif
  return isas;
}

const Kernels& kernels(Isa isa) {
  switch (isa) {
#if OLFSEARCH_KERNELS_X86
    case Isa::avx2: return kAvx2;
    case Isa::avx512: return kAvx512;
#endif
    default: return kBaseline;
  }
}

const Kernels& checked_kernels(Isa isa) {
  for (const Isa s : supported_isas()) {
    if (s == isa) return kernels(isa);
  }
  throw std::invalid_argument("this machine cannot run the " + std::string(name(isa)) + " entropy kernel");
}

const Kernels& fastest_kernels() {
  static const Kernels& k = kernels(fastest_isa());
  return k;
}

void add_row_sums(const Kernels& k, const SharedRow& row, EntropySums* sums) {
  if (row.destinations < 0 || row.destinations > kMostDestinations) {
    throw std::invalid_argument("an entropy row shared by " + std::to_string(row.destinations) +
                                " destinations (at most " + std::to_string(kMostDestinations) + ")");
  }
  if (row.tables < 1 || row.tables > kMostFusedTables) return table_by_table_sums(row, sums);
  k.rows[static_cast<std::size_t>(row.tables - 1)](row, sums);
}

}  // namespace

EntropySumsStore::EntropySumsStore(int destinations, int tables) : quantities_(tables + 2) {
  const auto n = static_cast<std::size_t>(destinations) * static_cast<std::size_t>(quantities_);
  if (destinations <= kMostDestinations && n <= kInlineQuantities) {
    lanes_ = inline_lanes_.data();
    tail_ = inline_tail_.data();
    sums_ = inline_sums_.data();
  } else {
    more_lanes_.resize(n * kLanes);
    more_tail_.resize(n);
    more_sums_.resize(static_cast<std::size_t>(destinations));
    lanes_ = more_lanes_.data();
    tail_ = more_tail_.data();
    sums_ = more_sums_.data();
  }
  std::fill(lanes_, lanes_ + n * kLanes, 0.0);
  std::fill(tail_, tail_ + n, 0.0);
  for (int d = 0; d < destinations; ++d) {
    sums_[d] = {lanes_ + static_cast<std::size_t>(d * quantities_ * kLanes),
                tail_ + static_cast<std::size_t>(d * quantities_)};
  }
}

std::string_view name(Isa isa) {
  switch (isa) {
    case Isa::baseline: return "baseline";
    case Isa::avx2: return "avx2";
    case Isa::avx512: return "avx512";
  }
  return "unknown";
}

const std::vector<Isa>& supported_isas() {
  static const std::vector<Isa> isas = detect_isas();
  return isas;
}

Isa fastest_isa() { return supported_isas().back(); }

void add_entropy_sums(const SharedRow& row, EntropySums* sums) { add_row_sums(fastest_kernels(), row, sums); }

RowSumsFunction row_sums_for(int tables) {
  if (tables < 1 || tables > kMostFusedTables) return &table_by_table_sums;
  return fastest_kernels().rows[static_cast<std::size_t>(tables - 1)];
}

void add_entropy_sums(Isa isa, const SharedRow& row, EntropySums* sums) {
  add_row_sums(checked_kernels(isa), row, sums);
}

void add_weight_sums(const WeightRun& run, WeightSums& sums) { fastest_kernels().weights(run, sums); }

void add_weight_sums(Isa isa, const WeightRun& run, WeightSums& sums) { checked_kernels(isa).weights(run, sums); }

}  // namespace olfsearch::inference::kernels
