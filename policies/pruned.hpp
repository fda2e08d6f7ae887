// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The paper's pruned cone search: `cone`, but visiting in row k = P.y - y only the cone
// sites where the paper's Eq. 1 gives the source a probability of at least p_c,
//
//   (x - xP)^2 <= 4 D k ln(1 / (p_c sqrt(4 pi D k))),
//
// a parabola-like region (for a biased wind: centred on xP - v k, v = pR - pL, with the
// increment variance s2 in place of 2 D). The right-hand side turns negative beyond
// k_max = 1 / (4 pi D p_c^2) (1 / (2 pi s2 p_c^2) in general): the region ends there. A
// searcher that has swept its last row without a new hit gives up (status gave_up); one
// that passes the source's row is stranded. Both are misses, the price of the speed.
//
// p_c = 0 keeps the whole cone (the region is unbounded): pruned:p_c=0 is `cone`.
// p_c >= 1 / sqrt(4 pi D) (0.489 at D = 1/3) leaves row 1 empty: only P is visited.
//
// In open space (a world with a wind toward +y that is not the lattice; `cone`'s open form,
// policies/cone.hpp): the vertex is the hit's site, the rows are entered straight upwind
// and clipped to the grid, and the region's width comes from the world's transport
// (plume::World::transport()): the crosswind variance of the plume grows by 2 D / V per
// cell downwind, without drift, so the rule reads (x - xP)^2 <= 4 (D / V) k ln(1 / (p_c
// sqrt(4 pi (D / V) k))). It gives up when the region or the grid ends.

#include <optional>
#include <string_view>

#include "policies/lattice_requirement.hpp"
#include "policies/policy.hpp"
#include "policies/row_sweep.hpp"
#include "plume/world.hpp"

namespace olfsearch::policies {

class PrunedPolicy final : public Policy {
 public:
  static constexpr std::string_view kName = "pruned";
  static constexpr std::string_view kSummary =
      "cone, visiting only the sites where Eq. 1 gives the source probability >= p_c; "
      "gives up when that region ends (may miss)";
  static constexpr double kDefaultThreshold = 0.01;

  PrunedPolicy();

  std::string name() const override { return std::string(kName); }
  BeliefNeed needs() const override { return BeliefNeed::contact; }
  WorldNeeds world_needs() const override { return {.wind = true, .transport = true}; }
  // Reads D (and the drift) from the lattice plume; throws std::invalid_argument elsewhere.
  void reset(const EpisodeStart& start) override;
  Decision act(const Knowledge& k) override;
  std::unique_ptr<Policy> clone() const override { return std::make_unique<PrunedPolicy>(*this); }

  // The span of row k >= 1 of the region around `vertex` under the statistics read at
  // reset(); empty where the region has ended. A row whose interval holds no whole site
  // (possible only with a drift) keeps the site nearest the interval's centre.
  RowSpan span(plume::Site vertex, int k) const;

 private:
  LatticeStep steps_;
  RowSweep sweep_;
  double threshold_ = kDefaultThreshold;  // p_c, read from the parameters at reset()
  double log_inverse_threshold_ = 0.0;    // ln(1 / p_c), +inf for p_c = 0
  double drift_ = 0.0;                    // v = pR - pL
  double variance_ = 2.0 / 3.0;           // s2, the variance of the x increment per step
  std::optional<OpenSweepGrid> open_;     // set in open space
};

}  // namespace olfsearch::policies
