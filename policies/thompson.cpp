// SPDX-License-Identifier: BSD-3-Clause
#include "policies/thompson.hpp"

#include <stdexcept>

#include <Eigen/Core>

#include "policies/max_likelihood.hpp"
#include "policies/posterior_moves.hpp"
#include "inference/posterior.hpp"

namespace olfsearch::policies {

plume::Site draw_source(const inference::Posterior& posterior, plume::Rng& rng) {
  const inference::SiteBox& box = posterior.box();
  const auto& segments = posterior.segments();
  const auto stride = static_cast<std::size_t>(posterior.row_stride());
  const auto rows = static_cast<std::size_t>(box.rows());
  const double* w = posterior.weights();
  const auto run = [&](std::size_t r) {
    const auto seg = segments[r];
    return Eigen::Map<const Eigen::ArrayXd>(w + r * stride + static_cast<std::size_t>(seg.lo), seg.hi - seg.lo + 1);
  };
  const auto site = [&](std::size_t r, int i) {
    return plume::Site{box.lo.x + i, box.lo.y + static_cast<int>(r % rows), box.lo.z + static_cast<int>(r / rows)};
  };
  double total = 0.0;
  for (std::size_t r = 0; r < segments.size(); ++r) {
    if (segments[r].hi >= segments[r].lo) total += run(r).sum();
  }
  if (!(total > 0.0)) throw std::logic_error("the posterior has no live cell to draw from");
  double u = rng.uniform() * total;
  // Rounding can leave u a hair above the last partial sum: then the last live cell
  // passed. Segments end on positive weights, so a row's last live cell is seg.hi.
  plume::Site last{};
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    if (seg.hi < seg.lo) continue;
    const double row_sum = run(r).sum();
    if (u >= row_sum) {
      u -= row_sum;
      last = site(r, seg.hi);
      continue;
    }
    for (int i = seg.lo; i <= seg.hi; ++i) {
      const double weight = w[r * stride + static_cast<std::size_t>(i)];
      if (weight <= 0.0) continue;
      last = site(r, i);
      if (u < weight) return last;
      u -= weight;
    }
    return last;
  }
  return last;
}

ThompsonPolicy::ThompsonPolicy() {
  parameters_.declare({"k", 1.0, 1.0, 1e6, "steps between two draws of the target source (1: every step)", true});
}

void ThompsonPolicy::reset(const EpisodeStart& start) {
  require_world(start, kName);
  rng_.emplace(start.seed);
  target_.reset();
  steps_since_draw_ = 0;
}

Decision ThompsonPolicy::act(const Knowledge& k) {
  const inference::Posterior& posterior = require_posterior(k, kName);
  if (!rng_) throw std::logic_error("policy 'thompson' acted before reset()");
  const long every = static_cast<long>(get("k"));
  if (!target_ || steps_since_draw_ >= every || posterior.mass(*target_) <= 0.0) {
    target_ = draw_source(posterior, *rng_);
    steps_since_draw_ = 0;
  }
  ++steps_since_draw_;
  return Decision::go(step_toward(*k.world, k.position, *target_));
}

}  // namespace olfsearch::policies
