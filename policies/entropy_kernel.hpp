#pragma once
// The innermost sums of an expected entropy (see move_evaluation.hpp). Over one run of n
// cells of a posterior row against `tables` likelihood rows:
//   a[j] += sum_i w[i] like[j][i],   w += sum_i w[i],   wh += sum_i w[i] h_obs[i];
// and over a run of weights and their logs, the belief's totals sum w and sum w log w.
// An information planner spends nearly all its time here, so the sums are compiled for
// more than one instruction set and each call runs the widest one the machine has. Every
// variant adds the same products in the same order (four interleaved partial sums,
// combined in a fixed order; multiplies and adds never fused), so the sums are bit for bit
// the same whichever variant runs: results do not depend on the machine (tested).

#include <cstddef>
#include <string_view>
#include <vector>

namespace olfsearch::policies::kernels {

// The instruction sets a kernel is compiled for. baseline is the build's own target.
enum class Isa { baseline, avx2 };

std::string_view name(Isa isa);
// Every variant this machine runs, baseline first; the last is the one used.
const std::vector<Isa>& supported_isas();
Isa fastest_isa();

struct EntropyRun {
  const double* w = nullptr;       // n weights
  const double* h_obs = nullptr;   // n entries of the observation's entropy table row
  const double* const* like = nullptr;  // `tables` likelihood table rows of n entries
  int tables = 0;
  std::ptrdiff_t n = 0;
};

struct EntropySums {
  double* a = nullptr;  // `tables` running sums, added to
  double w = 0.0;
  double wh = 0.0;
};

void add_entropy_sums(const EntropyRun& run, EntropySums& sums);
// The same with a given variant; throws std::invalid_argument if this machine lacks it.
void add_entropy_sums(Isa isa, const EntropyRun& run, EntropySums& sums);

struct WeightRun {
  const double* w = nullptr;
  const double* log_w = nullptr;
  std::ptrdiff_t n = 0;
};

struct WeightSums {
  double w = 0.0;      // sum w
  double w_log_w = 0.0;  // sum w log w
};

void add_weight_sums(const WeightRun& run, WeightSums& sums);
void add_weight_sums(Isa isa, const WeightRun& run, WeightSums& sums);

}  // namespace olfsearch::policies::kernels
