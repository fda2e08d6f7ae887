#include "policies/voting.hpp"

#include "plume/isotropic_world.hpp"
#include "policies/posterior_moves.hpp"

namespace olfsearch::policies {

namespace {

// The half-space votes of a world whose distance is Manhattan and whose moves are single
// steps along one axis (the isotropic world): a blocked move stays put and gets nothing.
std::vector<double> half_space_votes(const plume::World& world, const inference::Posterior& posterior,
                                     plume::Site from) {
  const Marginals m = marginals(posterior);
  std::vector<double> votes;
  for (const plume::Move move : world.moves()) {
    const plume::Offset step = move.offset();
    const int axis = step.x != 0 ? 0 : step.y != 0 ? 1 : 2;
    const int sign = step.x + step.y + step.z;
    const int value = axis == 0 ? from.x : axis == 1 ? from.y : from.z;
    votes.push_back(world.apply(from, move) == from ? 0.0 : half_space_mass(m, axis, sign, value));
  }
  return votes;
}

}  // namespace

std::vector<double> votes_by_source(const plume::World& world, const inference::Posterior& posterior,
                                    plume::Site from) {
  const auto moves = world.moves();
  std::vector<plume::Site> destinations;
  for (const plume::Move m : moves) destinations.push_back(world.apply(from, m));
  std::vector<double> votes(moves.size(), 0.0);
  const inference::SiteBox& box = posterior.box();
  const auto& segments = posterior.segments();
  const auto rows = static_cast<std::size_t>(box.rows());
  const auto width = static_cast<std::size_t>(box.width());
  const double* w = posterior.weights().data();
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    for (int i = seg.lo; i <= seg.hi; ++i) {
      const double weight = w[r * width + static_cast<std::size_t>(i)];
      if (weight <= 0.0) continue;
      const plume::Site s{box.lo.x + i, box.lo.y + static_cast<int>(r % rows), box.lo.z + static_cast<int>(r / rows)};
      if (!world.can_reach(s, from)) continue;
      const long here = world.min_steps(from, s);
      for (std::size_t j = 0; j < destinations.size(); ++j) {
        if (world.can_reach(s, destinations[j]) && world.min_steps(destinations[j], s) < here) votes[j] += weight;
      }
    }
  }
  for (double& v : votes) v *= posterior.scale();
  return votes;
}

void VotingPolicy::reset(const EpisodeStart& start) {
  require_world(start, kName);
  scores_.clear();
}

Decision VotingPolicy::act(const Knowledge& k) {
  const inference::Posterior& posterior = require_posterior(k, kName);
  const bool manhattan = dynamic_cast<const plume::IsotropicWorld*>(k.world) != nullptr;
  scores_ = manhattan ? half_space_votes(*k.world, posterior, k.position)
                      : votes_by_source(*k.world, posterior, k.position);
  return Decision::go(k.world->moves()[first_best_max(scores_)]);
}

}  // namespace olfsearch::policies
