// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The innermost sums of an expected entropy (see move_evaluation.hpp). For one likelihood
// table row seen from several destinations at once, and for each destination d over the
// cells it sees at table columns lo[d]..hi[d] (weights w[d]):
//   a[k] += sum w like[k],   w += sum w,   wh += sum w h_obs;
// and over a run of weights and their logs, the belief's totals sum w and sum w log w.
//
// Why a row is taken for several destinations at once: a planner's destinations are
// neighbours, so each of them sees the same table row from a posterior row of its own.
// Over the columns they all see, each table entry is then loaded once for all of them
// rather than once per destination, which halves what the sums read.
//
// An information planner spends nearly all its time here, so the sums are compiled for
// more than one instruction set and each call runs the widest one the machine has. Every
// variant adds the same products in the same order (four interleaved partial sums,
// combined in a fixed order; multiplies and adds never fused; the columns all destinations
// see summed apart from those only some see, whatever the variant), so the sums are bit
// for bit the same whichever variant runs: results do not depend on the machine (tested).

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

namespace olfsearch::inference::kernels {

// The instruction sets the kernels are compiled for. baseline is the build's own target;
// avx512 runs four-lane vectors too, but has twice the registers to hold more
// destinations' sums at once.
enum class Isa { baseline, avx2, avx512 };

std::string_view name(Isa isa);
// Every variant this machine runs, baseline first; the last is the one used.
const std::vector<Isa>& supported_isas();
Isa fastest_isa();

// The destinations a row is shared by at most (a lattice searcher has six moves, an
// isotropic one two per dimension).
constexpr int kMostDestinations = 8;

struct SharedRow {
  const double* const* like = nullptr;  // `tables` likelihood table rows, from column 0
  const double* h_obs = nullptr;        // the observation-entropy table row, from column 0
  int tables = 0;
  int destinations = 0;
  // Per destination: w[d][i] weighs the cell seen at table column lo[d] + i; no cells
  // when hi[d] < lo[d].
  const double* const* w = nullptr;
  const std::ptrdiff_t* lo = nullptr;
  const std::ptrdiff_t* hi = nullptr;
  // When not null, destination d sees two rows of cells through this table row, the
  // second weighted by mirror[d] over the same columns: each cell pair's weights are added
  // first, and the table is read once for both (a law even in y: Likelihood::even_in_y).
  // A row of zeros stands in for a destination without a second row.
  const double* const* mirror = nullptr;
};

// One destination's running sums, kept across rows as the kernels accumulate them:
// quantity q (q < tables: a[q]; q = tables: w; q = tables + 1: wh) has kLanes partial sums
// at lanes[q * kLanes ...] and a sum of the cells no group of lanes took at tail[q].
// Zero them to start; total() gives the sums.
constexpr int kLanes = 4;

struct EntropySums {
  double* lanes = nullptr;  // (tables + 2) * kLanes
  double* tail = nullptr;   // tables + 2
};

// The most tables the fused sums cover (a likelihood of up to 8 outcomes: one is derived);
// more take a table-by-table path.
constexpr int kMostFusedTables = 7;

// Storage for the sums of `destinations` destinations over `tables` tables, zeroed. Held
// in the object itself up to kMostDestinations destinations and kMostFusedTables tables
// (every built-in world), so that a look allocates nothing: on the standard isotropic grid
// a whole decision takes about 2 us, of which each allocation and release took some 40 ns.
// Not copyable (the sums point into the object).
class EntropySumsStore {
 public:
  EntropySumsStore(int destinations, int tables);
  EntropySumsStore(const EntropySumsStore&) = delete;
  EntropySumsStore& operator=(const EntropySumsStore&) = delete;
  EntropySums* sums() { return sums_; }
  // Destination d's sum of quantity q, its lanes combined in a fixed order, then its tail.
  // (Inline: a look asks for every quantity of every destination.)
  double total(int d, int q) const {
    const EntropySums& s = sums_[d];
    const double* lane = s.lanes + q * kLanes;
    return ((lane[0] + lane[1]) + (lane[2] + lane[3])) + s.tail[q];
  }

 private:
  static constexpr std::size_t kInlineQuantities =
      static_cast<std::size_t>(kMostDestinations) * static_cast<std::size_t>(kMostFusedTables + 2);
  int quantities_;
  double* lanes_ = nullptr;
  double* tail_ = nullptr;
  EntropySums* sums_ = nullptr;
  std::array<double, kInlineQuantities * kLanes> inline_lanes_;
  std::array<double, kInlineQuantities> inline_tail_;
  std::array<EntropySums, kMostDestinations> inline_sums_;
  // Only beyond the inline sizes.
  std::vector<double> more_lanes_;
  std::vector<double> more_tail_;
  std::vector<EntropySums> more_sums_;
};

// sums[d] accumulates destination d's sums. Throws std::invalid_argument for more than
// kMostDestinations destinations, and the form with an Isa also for a variant this machine
// lacks.
void add_entropy_sums(const SharedRow& row, EntropySums* sums);
void add_entropy_sums(Isa isa, const SharedRow& row, EntropySums* sums);

// The fastest variant's sums for rows of `tables` tables, chosen once: what a walk that
// adds many rows of the same tables calls, without the choice and checks of
// add_entropy_sums per row (a few percent of a decision on the standard isotropic grid).
// The caller keeps row.tables == tables and row.destinations <= kMostDestinations.
using RowSumsFunction = void (*)(const SharedRow& row, EntropySums* sums);
RowSumsFunction row_sums_for(int tables);

struct WeightRun {
  const double* w = nullptr;
  const double* log_w = nullptr;
  std::ptrdiff_t n = 0;
};

struct WeightSums {
  double w = 0.0;        // sum w
  double w_log_w = 0.0;  // sum w log w
};

void add_weight_sums(const WeightRun& run, WeightSums& sums);
void add_weight_sums(Isa isa, const WeightRun& run, WeightSums& sums);

}  // namespace olfsearch::inference::kernels
