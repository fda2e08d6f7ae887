#pragma once
// The paper's cone search: after a hit from P, step to P, then sweep every site of the
// causality cone {s : s.y <= P.y, |s.x - P.x| <= P.y - s.y} row by row (3 sites, then
// 5, ...), counterturning at the ends (policies/row_sweep.hpp gives the exact order);
// restart at every new hit. The source lies in every hit's cone and every cone site is
// visited row by row, so it never misses.

#include <string_view>

#include "policies/lattice_requirement.hpp"
#include "policies/policy.hpp"
#include "policies/row_sweep.hpp"

namespace olfsearch::policies {

class ConePolicy final : public Policy {
 public:
  static constexpr std::string_view kName = "cone";
  static constexpr std::string_view kSummary =
      "after a hit from P step to P, then sweep the whole cone upwind of P row by row, "
      "counterturning; restart at every hit (never misses)";

  std::string name() const override { return std::string(kName); }
  BeliefNeed needs() const override { return BeliefNeed::contact; }
  WorldNeeds world_needs() const override { return {.lattice_plume = true}; }
  void reset(const EpisodeStart& start) override;
  Decision act(const Knowledge& k) override;
  std::unique_ptr<Policy> clone() const override { return std::make_unique<ConePolicy>(*this); }

 private:
  LatticeStep steps_;
  RowSweep sweep_;
};

}  // namespace olfsearch::policies
