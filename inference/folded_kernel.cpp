// SPDX-License-Identifier: BSD-3-Clause
#include "inference/folded_kernel.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "inference/kernel_lanes.hpp"

// This file is compiled with -ffp-contract=off (inference/CMakeLists.txt): the products
// that are fused are fused explicitly, in every variant, and no other is.

#if OLFSEARCH_KERNELS_X86
#include <immintrin.h>
#endif

namespace olfsearch::inference::kernels {

namespace {

using lanes::load;
using lanes::store;
using lanes::Vec;

// The passes, twice (inference/folded_pass.inc): `portable` for every machine, `with_fma`
// where the fused multiply-add is an instruction. Both compute the same sums.
namespace portable {
#include "inference/folded_pass.inc"
}  // namespace portable

#if OLFSEARCH_KERNELS_X86
#pragma GCC push_options
#pragma GCC target("avx2,fma")
#define OLFSEARCH_FOLDED_FMA_INSTRUCTION 1
namespace with_fma {
#include "inference/folded_pass.inc"
}  // namespace with_fma
#undef OLFSEARCH_FOLDED_FMA_INSTRUCTION
#pragma GCC pop_options
#endif

#ifdef __AVX__
constexpr int kBaselineWidth = 4;
#else
constexpr int kBaselineWidth = 2;
#endif

using FoldedKernel = void (*)(const FoldedRows&, EntropySums*);

template <int K>
struct Baseline {
  static void sums(const FoldedRows& f, EntropySums* s) { portable::folded_sums<kBaselineWidth, K>(f, s); }
};

#if OLFSEARCH_KERNELS_X86
template <int K>
struct Avx2 {
  [[gnu::target("avx2,fma")]] static void sums(const FoldedRows& f, EntropySums* s) {
    with_fma::folded_sums<4, K>(f, s);
  }
};
// Four-lane vectors too: the 32 registers hold four destinations' sums at once.
template <int K>
struct Avx512 {
  [[gnu::target("avx2,fma,avx512f,avx512vl")]] static void sums(const FoldedRows& f, EntropySums* s) {
    with_fma::folded_sums<4, K>(f, s);
  }
};
#endif

template <template <int> class Variant, int... K>
constexpr std::array<FoldedKernel, sizeof...(K)> kernels_of(std::integer_sequence<int, K...>) {
  return {&Variant<K + 1>::sums...};
}

using Kernels = std::array<FoldedKernel, kMostFusedTables>;

constexpr Kernels kBaseline = kernels_of<Baseline>(std::make_integer_sequence<int, kMostFusedTables>{});
#if OLFSEARCH_KERNELS_X86
constexpr Kernels kAvx2 = kernels_of<Avx2>(std::make_integer_sequence<int, kMostFusedTables>{});
constexpr Kernels kAvx512 = kernels_of<Avx512>(std::make_integer_sequence<int, kMostFusedTables>{});
#endif

// The AVX2 and AVX-512 variants need the fused multiply-add too; a machine with either but
// without it (none is known) runs the baseline, which sums alike.
const Kernels& kernels(Isa isa) {
#if OLFSEARCH_KERNELS_X86
  if (!__builtin_cpu_supports("fma")) return kBaseline;
  switch (isa) {
    case Isa::avx2: return kAvx2;
    case Isa::avx512: return kAvx512;
    default: return kBaseline;
  }
#else
  (void)isa;
  return kBaseline;
#endif
}

void check(const FoldedRows& f) {
  if (f.tables < 1 || f.tables > kMostFusedTables) {
    throw std::invalid_argument("folded entropy sums over " + std::to_string(f.tables) + " tables (1 to " +
                                std::to_string(kMostFusedTables) + ")");
  }
  if (f.destinations < 1 || f.destinations > kMostFoldedDestinations) {
    throw std::invalid_argument("folded entropy sums for " + std::to_string(f.destinations) +
                                " destinations at once (1 to " + std::to_string(kMostFoldedDestinations) + ")");
  }
  if (f.rows < 0 || f.columns < 0 || f.columns % kLanes != 0) {
    throw std::invalid_argument("folded entropy sums over " + std::to_string(f.columns) +
                                " columns, not a multiple of " + std::to_string(kLanes));
  }
}

void run(const Kernels& k, const FoldedRows& f, EntropySums* sums) {
  check(f);
  k[static_cast<std::size_t>(f.tables - 1)](f, sums);
}

}  // namespace

void add_folded_sums(const FoldedRows& rows, EntropySums* sums) {
  static const Kernels& fastest = kernels(fastest_isa());
  run(fastest, rows, sums);
}

void add_folded_sums(Isa isa, const FoldedRows& rows, EntropySums* sums) {
  for (const Isa s : supported_isas()) {
    if (s == isa) return run(kernels(isa), rows, sums);
  }
  throw std::invalid_argument("this machine cannot run the " + std::string(name(isa)) + " entropy kernel");
}

}  // namespace olfsearch::inference::kernels
