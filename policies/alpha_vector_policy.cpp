// SPDX-License-Identifier: BSD-3-Clause
#include "policies/alpha_vector_policy.hpp"
#include "inference/posterior.hpp"
#include "plume/world.hpp"

#include <algorithm>
#include <stdexcept>

namespace olfsearch::policies {

AlphaVectorPolicy::AlphaVectorPolicy(std::string name, std::shared_ptr<const AlphaVectorSolution> solution,
                                     const std::string& set_name)
    : name_(std::move(name)), solution_(std::move(solution)) {
  if (!solution_) throw std::invalid_argument("policy '" + name_ + "' needs a solution (olfsearch solve makes one)");
  const AlphaVectorSet& set = solution_->set(set_name);
  by_state_ = std::make_shared<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(set.vectors);
  actions_ = set.actions;
}

void AlphaVectorPolicy::reset(const EpisodeStart& start) {
  if (start.world == nullptr) throw std::invalid_argument("policy '" + name_ + "' needs a world");
  const auto world_moves = start.world->moves();
  for (const plume::Offset m : solution_->moves) {
    const bool known = std::any_of(world_moves.begin(), world_moves.end(), [&](plume::Move w) { return w.offset() == m; });
    if (!known) {
      throw std::invalid_argument("policy '" + name_ + "': the solution's move " + plume::to_string(m) +
                                  " is not a move of the world '" + start.world->name() + "'");
    }
  }
}

std::size_t AlphaVectorPolicy::state_of(plume::Offset e) const {
  const inference::OffsetBox& b = solution_->box;
  const int x = std::clamp(e.x, b.lo.x, b.hi.x) - b.lo.x;
  const int y = std::clamp(e.y, b.lo.y, b.hi.y) - b.lo.y;
  const int z = std::clamp(e.z, b.lo.z, b.hi.z) - b.lo.z;
  return (static_cast<std::size_t>(z) * static_cast<std::size_t>(b.rows()) + static_cast<std::size_t>(y)) *
             static_cast<std::size_t>(b.width()) +
         static_cast<std::size_t>(x);
}

Eigen::VectorXd AlphaVectorPolicy::scores(const inference::Posterior& posterior, plume::Site position) const {
  const auto& table = *by_state_;
  Eigen::RowVectorXd total = Eigen::RowVectorXd::Zero(table.cols());
  const inference::SiteBox& box = posterior.box();
  const double* w = posterior.weights();
  const auto& segments = posterior.segments();
  const int rows = box.rows();
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    if (seg.hi < seg.lo) continue;
    const int y = box.lo.y + static_cast<int>(r % static_cast<std::size_t>(rows));
    const int z = box.lo.z + static_cast<int>(r / static_cast<std::size_t>(rows));
    const std::size_t base = r * static_cast<std::size_t>(posterior.row_stride());
    for (int i = seg.lo; i <= seg.hi; ++i) {
      const double p = w[base + static_cast<std::size_t>(i)];
      // Only cells with mass: an infinite entry (a forbidden stranding) must not meet a 0.
      if (p <= 0.0) continue;
      const plume::Site s{box.lo.x + i, y, z};
      total.noalias() += p * table.row(static_cast<Eigen::Index>(state_of(s - position)));
    }
  }
  return (total * posterior.scale()).transpose();
}

Decision AlphaVectorPolicy::act(const Knowledge& k) {
  if (k.posterior == nullptr) throw std::logic_error("policy '" + name_ + "' was called without its posterior");
  const Eigen::VectorXd v = scores(*k.posterior, k.position);
  Eigen::Index best = 0;
  for (Eigen::Index i = 1; i < v.size(); ++i) {
    if (v[i] < v[best]) best = i;
  }
  const plume::Offset m = solution_->moves[actions_[static_cast<std::size_t>(best)]];
  return Decision::go(plume::Move(m.x, m.y, m.z));
}

void add_solution_policies(Registry& registry, std::shared_ptr<const AlphaVectorSolution> solution) {
  // Built once here so that a missing set fails now, not at the first episode.
  const AlphaVectorPolicy perseus(kPerseusPolicyName, solution, "perseus");
  const AlphaVectorPolicy qmdp(kQmdpPolicyName, solution, "qmdp");
  registry.add(kPerseusPolicyName, "acts by a solved POMDP's Perseus alpha vectors (needs --solution FILE)",
               [perseus] { return perseus.clone(); });
  registry.add(kQmdpPolicyName, "QMDP: the move whose fully observed cost is least under the belief (needs --solution FILE)",
               [qmdp] { return qmdp.clone(); });
}

}  // namespace olfsearch::policies
