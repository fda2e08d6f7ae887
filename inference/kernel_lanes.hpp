// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The vector registers the entropy kernels hold their partial sums in (internal to the
// kernels' files, which are compiled with -ffp-contract=off).
//
// A quantity has kLanes partial sums (entropy_kernel.hpp), held in registers of R doubles
// each: two SSE2 registers, or one AVX register. GCC's vector extension rather than an
// Eigen packet, because Eigen picks its packet width when the file is compiled and each
// variant must pick its own. The arithmetic lane by lane is the same whatever R.

#include "inference/entropy_kernel.hpp"

// Whether the kernels are compiled for variants of x86-64 (the AVX2 and AVX-512 ones).
#if defined(__GNUC__) && defined(__x86_64__)
#define OLFSEARCH_KERNELS_X86 1
#else
#define OLFSEARCH_KERNELS_X86 0
#endif

// The vectors never cross a function boundary (every helper taking one is inlined), so
// the ABI GCC warns about for them on the baseline target never applies.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace olfsearch::inference::kernels::lanes {

using Vec2 = double __attribute__((vector_size(2 * sizeof(double))));
using Vec4 = double __attribute__((vector_size(4 * sizeof(double))));
using Index2 = long long __attribute__((vector_size(2 * sizeof(long long))));
using Index4 = long long __attribute__((vector_size(4 * sizeof(long long))));

template <int R>
struct VecOf;
template <>
struct VecOf<2> {
  using type = Vec2;
  static constexpr Index2 reversed{1, 0};
};
template <>
struct VecOf<4> {
  using type = Vec4;
  static constexpr Index4 reversed{3, 2, 1, 0};
};
template <int R>
using Vec = typename VecOf<R>::type;

template <int R>
[[gnu::always_inline]] inline Vec<R> load(const double* p) {
  Vec<R> v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

template <int R>
[[gnu::always_inline]] inline void store(double* p, Vec<R> v) {
  __builtin_memcpy(p, &v, sizeof v);
}

// The lanes of one quantity, in a fixed order.
inline double combine(const double* lane) { return (lane[0] + lane[1]) + (lane[2] + lane[3]); }

}  // namespace olfsearch::inference::kernels::lanes
