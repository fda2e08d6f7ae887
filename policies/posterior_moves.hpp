// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the heuristics of the isotropic benchmark (Loisy & Eloy 2022) share: the checks
// that an episode gives a policy what it needs, the deterministic choice among scored
// moves, a walk over the live cells, and the posterior's marginals along each axis, from
// which Manhattan-distance sums follow in O(cells + moves x side) rather than
// O(cells x moves).

#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "inference/posterior.hpp"
#include "plume/site.hpp"
#include "plume/world.hpp"
#include "policies/policy.hpp"

namespace olfsearch::policies {

// The world of `start`; throws std::invalid_argument naming `policy` when there is none.
const plume::World& require_world(const EpisodeStart& start, std::string_view policy);
// The posterior of `k`; throws std::logic_error naming `policy` when there is none.
const inference::Posterior& require_posterior(const Knowledge& k, std::string_view policy);
// Throws std::invalid_argument naming `policy`, the world and `reason` when `world` is the
// lattice plume, whose searcher never moves downwind (so sources it has passed are out of
// reach for good and a distance to them means nothing).
void refuse_lattice(const plume::World& world, std::string_view policy, std::string_view reason);

// Relative tolerance under which two scores tie (as infotaxis, policies/infotaxis.hpp), so
// that moves a symmetric posterior makes equal up to rounding tie deterministically.
inline constexpr double kScoreTieTolerance = 1e-12;

// The first index whose score lies within kScoreTieTolerance (relative, floor 1) of the
// smallest (largest) score: with scores in World::moves() order, ties go to the earlier
// move. Throws std::invalid_argument for no scores.
std::size_t first_best_min(std::span<const double> scores);
std::size_t first_best_max(std::span<const double> scores);

// The posterior's raw weights summed along every axis but one: along[a][i] is the weight
// of the sources whose coordinate a is box.lo[a] + i. Probabilities are weight * scale.
struct Marginals {
  plume::Site lo;  // the posterior box's low corner
  std::array<std::vector<double>, 3> along;
  double scale = 1.0;
};
Marginals marginals(const inference::Posterior& posterior);

// The posterior mean of the Manhattan distance |s - site|_1 (site anywhere), from the
// marginals: sum over axes of E|s_a - site_a|.
double mean_manhattan_distance(const Marginals& m, plume::Site site);

// Calls visit(site, w) for every live cell of the posterior with raw weight w > 0 (its
// probability is w * posterior.scale()), row by row.
template <class Visit>
void for_each_live_cell(const inference::Posterior& posterior, Visit&& visit) {
  const inference::SiteBox& box = posterior.box();
  const auto& segments = posterior.segments();
  const auto rows = static_cast<std::size_t>(box.rows());
  const auto stride = static_cast<std::size_t>(posterior.row_stride());
  const double* w = posterior.weights();
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    const int y = box.lo.y + static_cast<int>(r % rows);
    const int z = box.lo.z + static_cast<int>(r / rows);
    for (int i = seg.lo; i <= seg.hi; ++i) {
      const double weight = w[r * stride + static_cast<std::size_t>(i)];
      if (weight > 0.0) visit(plume::Site{box.lo.x + i, y, z}, weight);
    }
  }
}

}  // namespace olfsearch::policies
