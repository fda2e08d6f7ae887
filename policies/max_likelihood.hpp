#pragma once
// The paper's maximum-likelihood strategy: step toward the posterior's most probable
// source (its MAP site). The step is the legal move whose destination lies nearest the
// MAP in squared Euclidean distance, ties going to the earlier move of World::moves()
// (the lattice's tie-break order). On the lattice the components separate, so the step is
// (sign(MAP.x - x), -1) when the MAP lies upwind of the searcher's row and (sign(MAP.x - x), 0)
// otherwise: a MAP downwind of the searcher, which it cannot go back to, makes it move
// crosswind to the MAP's column and then stay, waiting, like `passive`, for a patch whose
// cone removes the mass left downwind. It works in any world that offers a posterior.

#include <string_view>

#include "policies/policy.hpp"

namespace olfsearch::policies {

class MaxLikelihoodPolicy final : public Policy {
 public:
  static constexpr std::string_view kName = "max-likelihood";
  static constexpr std::string_view kSummary =
      "step toward the posterior's most probable source (the paper's ML strategy)";

  std::string name() const override { return std::string(kName); }
  BeliefNeed needs() const override { return BeliefNeed::posterior; }
  void reset(const EpisodeStart& start) override;
  // Throws std::logic_error without a posterior.
  Decision act(const Knowledge& k) override;
  std::unique_ptr<Policy> clone() const override { return std::make_unique<MaxLikelihoodPolicy>(*this); }
};

// The legal move of `world` from `from` whose destination lies nearest `target` in
// squared Euclidean distance; ties go to the earlier move in world.moves().
plume::Move step_toward(const plume::World& world, plume::Site from, plume::Site target);

}  // namespace olfsearch::policies
