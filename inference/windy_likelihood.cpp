// SPDX-License-Identifier: BSD-3-Clause
#include "inference/windy_likelihood.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "plume/isotropic_model.hpp"

namespace olfsearch::inference {

namespace {

OffsetBox offset_box(const plume::WindyParams& p) {
  const plume::Offset hi{p.width - 1, p.length - 1, 0};
  return {-hi, hi};
}

}  // namespace

std::shared_ptr<const Likelihood> make_windy_likelihood(const plume::WindyParams& params) {
  const plume::WindyParams p = params.resolved();
  return make_windy_likelihood(p, offset_box(p), {0, 1, 0}, "windy");
}

std::shared_ptr<const Likelihood> make_windy_likelihood(const plume::WindyParams& params, OffsetBox box,
                                                        plume::Offset downwind, std::string name) {
  params.validate();
  if (std::abs(downwind.x) + std::abs(downwind.y) != 1 || downwind.z != 0) {
    throw std::invalid_argument("the windy likelihood's wind is a unit step along x or y, got " +
                                plume::to_string(downwind));
  }
  if (static_cast<long double>(box.volume()) * params.hit_levels > static_cast<long double>(plume::kMaxWindyTableEntries)) {
    throw std::invalid_argument("the windy likelihood's tables would hold more than 2^26 entries");
  }
  // The model's frame: y along the wind, x across it (the law is even in x).
  const plume::Offset across{downwind.y, downwind.x, 0};
  const int H = params.hit_levels;
  std::vector<Eigen::ArrayXd> tables(static_cast<std::size_t>(H), Eigen::ArrayXd(static_cast<Eigen::Index>(box.volume())));
  Eigen::Index i = 0;
  for (int z = box.lo.z; z <= box.hi.z; ++z) {
    for (int y = box.lo.y; y <= box.hi.y; ++y) {
      for (int x = box.lo.x; x <= box.hi.x; ++x, ++i) {
        // e = source - searcher, the model's d = searcher - source = -e.
        const plume::Offset d{-x, -y, -z};
        const plume::Offset in_frame{d.x * across.x + d.y * across.y, d.x * downwind.x + d.y * downwind.y, d.z};
        const std::vector<double> law = plume::capped_poisson_law(plume::windy_mean_hits(params, in_frame), H);
        for (int h = 0; h < H; ++h) tables[static_cast<std::size_t>(h)][i] = law[static_cast<std::size_t>(h)];
      }
    }
  }
  std::vector<plume::Observation> outcomes;
  std::vector<double> outside(static_cast<std::size_t>(H), 0.0);
  for (int h = 0; h < H; ++h) outcomes.push_back(plume::Observation::hit_count(h));
  outside[0] = 1.0;
  return std::make_shared<const Likelihood>(std::move(name), std::move(outcomes), box, std::move(tables),
                                            std::move(outside));
}

SiteBox windy_grid_box(const plume::WindyParams& params) {
  const plume::WindyParams p = params.resolved();
  return {{0, 0, 0}, {p.width - 1, p.length - 1, 0}};
}

Posterior windy_prior(std::shared_ptr<const Likelihood> likelihood, const plume::WindyParams& params,
                      plume::Site searcher, plume::Observation contact) {
  if (!likelihood) throw std::invalid_argument("windy_prior() needs a likelihood");
  const plume::WindyParams p = params.resolved();
  const OffsetBox expected = offset_box(p);
  if (!(likelihood->box().lo == expected.lo && likelihood->box().hi == expected.hi) ||
      likelihood->outcome_count() != p.hit_levels) {
    throw std::invalid_argument("the likelihood '" + likelihood->name() + "' does not match a windy grid of " +
                                std::to_string(p.width) + " x " + std::to_string(p.length) + " cells with " +
                                std::to_string(p.hit_levels) + " hit levels");
  }
  const SiteBox box = windy_grid_box(p);
  if (!box.contains(searcher)) {
    throw std::invalid_argument("the searcher " + plume::to_string(searcher) + " lies outside the windy grid");
  }
  likelihood->outcome_index(contact);  // throws for an outcome the model cannot produce
  Posterior prior(std::move(likelihood), box);
  prior.update(searcher, contact);
  return prior;
}

}  // namespace olfsearch::inference
