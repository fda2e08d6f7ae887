#include "policies/entropy_kernel.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

// This file is compiled with -ffp-contract=off (policies/CMakeLists.txt): a variant that
// fused a multiply and an add would round differently from one that does not.

#if defined(__GNUC__) && defined(__x86_64__)
#define OLFSEARCH_KERNELS_X86 1
#else
#define OLFSEARCH_KERNELS_X86 0
#endif

// The four-lane vectors never cross a function boundary (every helper taking one is
// inlined), so the ABI GCC warns about for them on the baseline target never applies.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace olfsearch::policies::kernels {

namespace {

// Four independent partial sums per quantity (lane l sums the cells l, l + 4, ...): one
// running sum would make every add wait for the previous one. The lanes are held in
// vector registers of R doubles each (GCC's vector extension rather than an Eigen packet,
// because Eigen picks its packet width when the file is compiled and each variant must
// pick its own): two SSE2 registers per quantity, or one AVX2 register. The arithmetic
// lane by lane is the same whatever R.
constexpr int kLanes = 4;
constexpr int kMostFusedTables = 7;

using Vec2 = double __attribute__((vector_size(2 * sizeof(double))));
using Vec4 = double __attribute__((vector_size(4 * sizeof(double))));
template <int R>
struct VecOf;
template <>
struct VecOf<2> {
  using type = Vec2;
};
template <>
struct VecOf<4> {
  using type = Vec4;
};
template <int R>
using Vec = typename VecOf<R>::type;

template <int R>
[[gnu::always_inline]] inline Vec<R> load(const double* p) {
  Vec<R> v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

// The lanes of one quantity, in a fixed order.
template <int R>
[[gnu::always_inline]] inline double combine(const Vec<R>* v) {
  double lane[kLanes];
  for (int g = 0; g < kLanes / R; ++g) {
    for (int r = 0; r < R; ++r) lane[g * R + r] = v[g][r];
  }
  return (lane[0] + lane[1]) + (lane[2] + lane[3]);
}

using Kernel = void (*)(const EntropyRun&, EntropySums&);

// Every table in the same pass, so that each weight is read once for all of them.
template <int R, int K>
[[gnu::always_inline]] inline void fused_sums(const EntropyRun& run, EntropySums& sums) {
  constexpr int G = kLanes / R;  // registers per quantity
  const double* w = run.w;
  const double* h = run.h_obs;
  const double* rows[K];
  for (int k = 0; k < K; ++k) rows[k] = run.like[k];
  Vec<R> a[K][G] = {};
  Vec<R> ws[G] = {};
  Vec<R> whs[G] = {};
  const std::ptrdiff_t n = run.n;
  std::ptrdiff_t i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    for (int g = 0; g < G; ++g) {
      const Vec<R> wi = load<R>(w + i + g * R);
      ws[g] += wi;
      whs[g] += wi * load<R>(h + i + g * R);
      for (int k = 0; k < K; ++k) a[k][g] += wi * load<R>(rows[k] + i + g * R);
    }
  }
  // Then the cells past the last whole group of lanes.
  double ta[K];
  for (int k = 0; k < K; ++k) ta[k] = combine<R>(a[k]);
  double tw = combine<R>(ws);
  double twh = combine<R>(whs);
  for (; i < n; ++i) {
    tw += w[i];
    twh += w[i] * h[i];
    for (int k = 0; k < K; ++k) ta[k] += w[i] * rows[k][i];
  }
  for (int k = 0; k < K; ++k) sums.a[k] += ta[k];
  sums.w += tw;
  sums.wh += twh;
}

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
  double tw = combine<R>(ws);
  double twlw = combine<R>(wlws);
  for (; i < run.n; ++i) {
    tw += run.w[i];
    twlw += run.w[i] * run.log_w[i];
  }
  sums.w += tw;
  sums.w_log_w += twlw;
}

// Any number of tables, one after the other (the fused sums cover the built-in worlds'
// alphabets; a larger one takes this path, in every variant alike).
void table_by_table_sums(const EntropyRun& run, EntropySums& sums) {
  for (int k = 0; k < run.tables; ++k) {
    double t = 0.0;
    for (std::ptrdiff_t i = 0; i < run.n; ++i) t += run.w[i] * run.like[k][i];
    sums.a[k] += t;
  }
  for (std::ptrdiff_t i = 0; i < run.n; ++i) {
    sums.w += run.w[i];
    sums.wh += run.w[i] * run.h_obs[i];
  }
}

// The build's own target: AVX registers if the build enables them, else SSE2's.
#ifdef __AVX__
constexpr int kBaselineWidth = 4;
#else
constexpr int kBaselineWidth = 2;
#endif

template <int K>
void baseline_sums(const EntropyRun& run, EntropySums& sums) {
  fused_sums<kBaselineWidth, K>(run, sums);
}

void baseline_weight_sums(const WeightRun& run, WeightSums& sums) { weight_sums<kBaselineWidth>(run, sums); }

#if OLFSEARCH_KERNELS_X86
template <int K>
[[gnu::target("avx2")]] void avx2_sums(const EntropyRun& run, EntropySums& sums) {
  fused_sums<4, K>(run, sums);
}

[[gnu::target("avx2")]] void avx2_weight_sums(const WeightRun& run, WeightSums& sums) { weight_sums<4>(run, sums); }
#endif

template <template <int> class Variant, int... K>
constexpr std::array<Kernel, sizeof...(K)> kernels_of(std::integer_sequence<int, K...>) {
  return {&Variant<K + 1>::run...};
}

template <int K>
struct Baseline {
  static void run(const EntropyRun& r, EntropySums& s) { baseline_sums<K>(r, s); }
};
constexpr auto kBaseline = kernels_of<Baseline>(std::make_integer_sequence<int, kMostFusedTables>{});

#if OLFSEARCH_KERNELS_X86
template <int K>
struct Avx2 {
  static void run(const EntropyRun& r, EntropySums& s) { avx2_sums<K>(r, s); }
};
constexpr auto kAvx2 = kernels_of<Avx2>(std::make_integer_sequence<int, kMostFusedTables>{});
#endif

std::vector<Isa> detect_isas() {
  std::vector<Isa> isas{Isa::baseline};
#if OLFSEARCH_KERNELS_X86
  if (__builtin_cpu_supports("avx2")) isas.push_back(Isa::avx2);
#endif
  return isas;
}

const std::array<Kernel, kMostFusedTables>& kernels(Isa isa) {
  switch (isa) {
#if OLFSEARCH_KERNELS_X86
    case Isa::avx2: return kAvx2;
#endif
    default: return kBaseline;
  }
}

void require_supported(Isa isa) {
  for (const Isa s : supported_isas()) {
    if (s == isa) return;
  }
  throw std::invalid_argument("this machine cannot run the " + std::string(name(isa)) + " entropy kernel");
}

}  // namespace

std::string_view name(Isa isa) {
  switch (isa) {
    case Isa::baseline: return "baseline";
    case Isa::avx2: return "avx2";
  }
  return "unknown";
}

const std::vector<Isa>& supported_isas() {
  static const std::vector<Isa> isas = detect_isas();
  return isas;
}

Isa fastest_isa() {
  static const Isa isa = supported_isas().back();
  return isa;
}

void add_entropy_sums(Isa isa, const EntropyRun& run, EntropySums& sums) {
  require_supported(isa);
  if (run.tables < 1 || run.tables > kMostFusedTables) return table_by_table_sums(run, sums);
  kernels(isa)[static_cast<std::size_t>(run.tables - 1)](run, sums);
}

void add_weight_sums(Isa isa, const WeightRun& run, WeightSums& sums) {
  require_supported(isa);
#if OLFSEARCH_KERNELS_X86
  if (isa == Isa::avx2) return avx2_weight_sums(run, sums);
#endif
  baseline_weight_sums(run, sums);
}

void add_weight_sums(const WeightRun& run, WeightSums& sums) {
  static const Isa isa = fastest_isa();
#if OLFSEARCH_KERNELS_X86
  if (isa == Isa::avx2) return avx2_weight_sums(run, sums);
#endif
  baseline_weight_sums(run, sums);
}

void add_entropy_sums(const EntropyRun& run, EntropySums& sums) {
  static const Isa isa = fastest_isa();
  if (run.tables < 1 || run.tables > kMostFusedTables) return table_by_table_sums(run, sums);
  kernels(isa)[static_cast<std::size_t>(run.tables - 1)](run, sums);
}

}  // namespace olfsearch::policies::kernels
