// SPDX-License-Identifier: BSD-3-Clause
#include "eval/prior_source_world.hpp"
#include "inference/posterior.hpp"

#include <stdexcept>
#include <utility>

namespace olfsearch::eval {

namespace {

std::shared_ptr<const BeliefFactory> checked(std::shared_ptr<const BeliefFactory> belief) {
  if (!belief) throw std::invalid_argument("the prior-source protocol needs a belief to draw the source from");
  return belief;
}

}  // namespace

// A source at most depth rows upwind of P, one row upwind of r0, is at most y0 + depth + 1
// rows upwind of any site the searcher can stand on (it never moves downwind of r0), and
// the sampler must tabulate that far.
PriorSourceWorld::PriorSourceWorld(const plume::PlumeParams& params, plume::Site start, int depth,
                                   std::shared_ptr<const BeliefFactory> belief)
    : plume::LatticeWorld(params, start, start.y + depth + 1), belief_(checked(std::move(belief))) {}

plume::Start PriorSourceWorld::first_contact(plume::Rng& rng) const {
  plume::Start start = plume::LatticeWorld::first_contact(rng);
  start.source = draw_site(belief_->prior(start), rng);
  return start;
}

plume::Site draw_site(const inference::Posterior& posterior, plume::Rng& rng) {
  const double* weights = posterior.weights();
  const std::ptrdiff_t stride = posterior.row_stride();
  const auto& segments = posterior.segments();
  const inference::SiteBox& box = posterior.box();
  double raw_total = 0.0;
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    for (int i = seg.lo; i <= seg.hi; ++i) raw_total += weights[static_cast<std::ptrdiff_t>(r) * stride + i];
  }
  if (!(raw_total > 0.0)) throw std::domain_error("cannot draw a site from a posterior without mass");
  const double target = rng.uniform() * raw_total;
  double cumulative = 0.0;
  plume::Site last{};
  bool any = false;
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    const int y = box.lo.y + static_cast<int>(r % static_cast<std::size_t>(box.rows()));
    const int z = box.lo.z + static_cast<int>(r / static_cast<std::size_t>(box.rows()));
    for (int i = seg.lo; i <= seg.hi; ++i) {
      const double w = weights[static_cast<Eigen::Index>(r) * box.width() + i];
      if (w <= 0.0) continue;
      last = {box.lo.x + i, y, z};
      any = true;
      cumulative += w;
      if (target < cumulative) return last;
    }
  }
  // Rounding can leave target a hair above the last partial sum: the last live site.
  if (!any) throw std::domain_error("cannot draw a site from a posterior without mass");
  return last;
}

}  // namespace olfsearch::eval
