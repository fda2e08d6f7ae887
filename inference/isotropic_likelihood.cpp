// SPDX-License-Identifier: BSD-3-Clause
#include "inference/isotropic_likelihood.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "inference/folded_look.hpp"

namespace olfsearch::inference {

namespace {

int used(int axis, int dims) {
  return axis < dims ? 1 : 0;
}

OffsetBox offset_box(const plume::IsotropicParams& p) {
  const int r = p.grid_size - 1;
  const plume::Offset hi{r * used(0, p.dims), r * used(1, p.dims), r * used(2, p.dims)};
  return {-hi, hi};
}

}  // namespace

std::shared_ptr<const Likelihood> make_isotropic_likelihood(const plume::IsotropicParams& params) {
  const plume::IsotropicParams p = params.resolved();
  const int H = p.hit_levels;
  const OffsetBox box = offset_box(p);

  // The law depends on e only through |e|^2: one law per squared distance, computed when
  // first met.
  const std::int64_t side = p.grid_size - 1;
  std::vector<std::vector<double>> by_squared_distance(
      static_cast<std::size_t>(p.dims * side * side + 1));
  const auto law_at = [&](plume::Offset e) -> const std::vector<double>& {
    std::vector<double>& law = by_squared_distance[static_cast<std::size_t>(e.squared_norm())];
    if (law.empty()) {
      law = plume::capped_poisson_law(
          plume::mean_hits(p, std::sqrt(static_cast<double>(e.squared_norm()))), H);
    }
    return law;
  };

  std::vector<Eigen::ArrayXd> tables(static_cast<std::size_t>(H),
                                     Eigen::ArrayXd(static_cast<Eigen::Index>(box.volume())));
  Eigen::Index i = 0;
  for (int z = box.lo.z; z <= box.hi.z; ++z) {
    for (int y = box.lo.y; y <= box.hi.y; ++y) {
      for (int x = box.lo.x; x <= box.hi.x; ++x, ++i) {
        const std::vector<double>& law = law_at({x, y, z});
        for (int h = 0; h < H; ++h)
          tables[static_cast<std::size_t>(h)][i] = law[static_cast<std::size_t>(h)];
      }
    }
  }

  std::vector<plume::Observation> outcomes;
  std::vector<double> outside(static_cast<std::size_t>(H), 0.0);
  for (int h = 0; h < H; ++h) outcomes.push_back(plume::Observation::hit_count(h));
  outside[0] = 1.0;
  return std::make_shared<const Likelihood>("isotropic", std::move(outcomes), box,
                                            std::move(tables), std::move(outside));
}

SiteBox isotropic_grid_box(const plume::IsotropicParams& params) {
  const plume::IsotropicParams p = params.resolved();
  const int last = p.grid_size - 1;
  return {{0, 0, 0}, {last * used(0, p.dims), last * used(1, p.dims), last * used(2, p.dims)}};
}

Posterior isotropic_prior(std::shared_ptr<const Likelihood> likelihood,
                          const plume::IsotropicParams& params, plume::Site searcher,
                          plume::Observation contact) {
  if (!likelihood) throw std::invalid_argument("isotropic_prior() needs a likelihood");
  const plume::IsotropicParams p = params.resolved();
  const OffsetBox expected = offset_box(p);
  if (!(likelihood->box().lo == expected.lo && likelihood->box().hi == expected.hi) ||
      likelihood->outcome_count() != p.hit_levels) {
    throw std::invalid_argument(
        "the likelihood '" + likelihood->name() + "' does not match an isotropic grid of " +
        std::to_string(p.grid_size) + " cells per side in " + std::to_string(p.dims) +
        " dimension(s) with " + std::to_string(p.hit_levels) + " hit levels");
  }
  const SiteBox box = isotropic_grid_box(p);
  if (!box.contains(searcher)) {
    throw std::invalid_argument("the searcher " + plume::to_string(searcher) +
                                " lies outside the isotropic grid");
  }
  likelihood->outcome_index(contact);  // throws for an outcome the model cannot produce
  // Rows with zero margins: the folded look then reads the posterior itself, no copy.
  const int margin = folded_row_margin(*likelihood, box);
  Posterior prior(std::move(likelihood), box, margin);
  prior.update(searcher, contact);
  return prior;
}

}  // namespace olfsearch::inference
