// SPDX-License-Identifier: BSD-3-Clause
// The folded kernel's passes (inference/folded_kernel.hpp), included by folded_kernel.cpp
// twice: once for every machine, and once under the target of the fused multiply-add, so
// that the instruction may be called from the templates themselves (GCC inlines a function
// of a target only into one of the same target). Not a header: it defines templates in the
// namespace it is included in.

// The R doubles that, reversed, are lanes g R .. g R + R - 1 of p[0], p[-1], ...,
// p[-(kLanes - 1)].
template <int R>
[[gnu::always_inline]] inline Vec<R> load_back(const double* p, int g) {
  return load<R>(p - (g + 1) * R + 1);
}

template <int R>
[[gnu::always_inline]] inline Vec<R> reversed(Vec<R> v) {
  return __builtin_shuffle(v, lanes::VecOf<R>::reversed);
}

// Lane 0 of group 0 off (the destination's own column, already counted forwards), the
// others on.
template <int R>
[[gnu::always_inline]] inline Vec<R> first_column_off(int g) {
  Vec<R> m;
  for (int j = 0; j < R; ++j) m[j] = 1.0;
  if (g == 0) m[0] = 0.0;
  return m;
}

// a + b c rounded once: the instruction where this copy is compiled for it; otherwise
// std::fma, which rounds the same (IEEE 754's fusedMultiplyAdd), in software on a machine
// without the instruction.
template <int R>
[[gnu::always_inline]] inline Vec<R> fused(Vec<R> a, Vec<R> b, Vec<R> c) {
#ifdef OLFSEARCH_FOLDED_FMA_INSTRUCTION
  if constexpr (R == 4) return reinterpret_cast<Vec<R>>(_mm256_fmadd_pd(b, c, a));
#endif
  Vec<R> r;
  for (int j = 0; j < R; ++j) r[j] = std::fma(b[j], c[j], a[j]);
  return r;
}

template <int R, int D, int K>
[[gnu::always_inline]] inline void folded_pass(const FoldedRows& f, EntropySums* sums) {
  constexpr int G = kLanes / R;  // registers per quantity
  Vec<R> a[D][K][G];
  Vec<R> ws[D][G];
  Vec<R> whs[D][G];
  for (int d = 0; d < D; ++d) {
    for (int g = 0; g < G; ++g) {
      for (int k = 0; k < K; ++k) a[d][k][g] = load<R>(sums[d].lanes + k * kLanes + g * R);
      ws[d][g] = load<R>(sums[d].lanes + K * kLanes + g * R);
      whs[d][g] = load<R>(sums[d].lanes + (K + 1) * kLanes + g * R);
    }
  }
  for (int e = 0; e < f.rows; ++e) {
    const double* t[K];
    for (int k = 0; k < K; ++k) t[k] = f.like[k] + e * f.stride;
    const double* h = f.h + e * f.stride;
    const double* up[D];
    const double* down[D];
    for (int d = 0; d < D; ++d) {
      up[d] = f.row_of[f.row[d] + e] + f.column[d];
      down[d] = (e == 0 ? f.zero_row : f.row_of[f.row[d] - e]) + f.column[d];
    }
    for (std::ptrdiff_t i = 0; i < f.columns; i += kLanes) {
      for (int g = 0; g < G; ++g) {
        Vec<R> tv[K];
        for (int k = 0; k < K; ++k) tv[k] = load<R>(t[k] + i + g * R);
        const Vec<R> hv = load<R>(h + i + g * R);
        for (int d = 0; d < D; ++d) {
          const Vec<R> ahead = load<R>(up[d] + i + g * R) + load<R>(down[d] + i + g * R);
          // Reversing lanes commutes with adding them: one reversal for both rows.
          Vec<R> behind = reversed<R>(load_back<R>(up[d] - i, g) + load_back<R>(down[d] - i, g));
          if (i == 0) behind *= first_column_off<R>(g);
          const Vec<R> wi = ahead + behind;
          ws[d][g] += wi;
          whs[d][g] = fused<R>(whs[d][g], wi, hv);
          for (int k = 0; k < K; ++k) a[d][k][g] = fused<R>(a[d][k][g], wi, tv[k]);
        }
      }
    }
  }
  for (int d = 0; d < D; ++d) {
    for (int g = 0; g < G; ++g) {
      for (int k = 0; k < K; ++k) store<R>(sums[d].lanes + k * kLanes + g * R, a[d][k][g]);
      store<R>(sums[d].lanes + K * kLanes + g * R, ws[d][g]);
      store<R>(sums[d].lanes + (K + 1) * kLanes + g * R, whs[d][g]);
    }
  }
}

template <int R, int K>
[[gnu::always_inline]] inline void folded_sums(const FoldedRows& f, EntropySums* sums) {
  switch (f.destinations) {
    case 4: return folded_pass<R, 4, K>(f, sums);
    case 3: return folded_pass<R, 3, K>(f, sums);
    case 2: return folded_pass<R, 2, K>(f, sums);
    default: return folded_pass<R, 1, K>(f, sums);
  }
}

