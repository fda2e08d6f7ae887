// SPDX-License-Identifier: BSD-3-Clause
#include "policies/posterior_moves.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "plume/lattice_world.hpp"
#include "inference/posterior.hpp"
#include "plume/world.hpp"

namespace olfsearch::policies {

namespace {

double tolerance(double best) { return kScoreTieTolerance * std::max(1.0, std::abs(best)); }

int coordinate(plume::Site s, int axis) { return axis == 0 ? s.x : axis == 1 ? s.y : s.z; }

}  // namespace

const plume::World& require_world(const EpisodeStart& start, std::string_view policy) {
  if (start.world == nullptr) {
    throw std::invalid_argument("policy '" + std::string(policy) + "' was started without a world");
  }
  return *start.world;
}

const inference::Posterior& require_posterior(const Knowledge& k, std::string_view policy) {
  if (k.posterior == nullptr || k.world == nullptr) {
    throw std::logic_error("policy '" + std::string(policy) + "' acts on the posterior, but none was given");
  }
  return *k.posterior;
}

void refuse_lattice(const plume::World& world, std::string_view policy, std::string_view reason) {
  if (dynamic_cast<const plume::LatticeWorld*>(&world) == nullptr) return;
  throw std::invalid_argument("policy '" + std::string(policy) + "' does not run in world '" + world.name() +
                              "': " + std::string(reason));
}

std::size_t first_best_min(std::span<const double> scores) {
  if (scores.empty()) throw std::invalid_argument("no move to choose from");
  const double best = *std::min_element(scores.begin(), scores.end());
  const double bound = best + tolerance(best);
  return static_cast<std::size_t>(
      std::find_if(scores.begin(), scores.end(), [&](double s) { return s <= bound; }) - scores.begin());
}

std::size_t first_best_max(std::span<const double> scores) {
  if (scores.empty()) throw std::invalid_argument("no move to choose from");
  const double best = *std::max_element(scores.begin(), scores.end());
  const double bound = best - tolerance(best);
  return static_cast<std::size_t>(
      std::find_if(scores.begin(), scores.end(), [&](double s) { return s >= bound; }) - scores.begin());
}

Marginals marginals(const inference::Posterior& posterior) {
  const inference::SiteBox& box = posterior.box();
  Marginals m;
  m.lo = box.lo;
  m.scale = posterior.scale();
  m.along[0].assign(static_cast<std::size_t>(box.width()), 0.0);
  m.along[1].assign(static_cast<std::size_t>(box.rows()), 0.0);
  m.along[2].assign(static_cast<std::size_t>(box.layers()), 0.0);
  Eigen::Map<Eigen::ArrayXd> columns(m.along[0].data(), box.width());
  const auto& segments = posterior.segments();
  const auto rows = static_cast<std::size_t>(box.rows());
  const double* w = posterior.weights();
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    if (seg.hi < seg.lo) continue;
    const Eigen::Index n = seg.hi - seg.lo + 1;
    const Eigen::Map<const Eigen::ArrayXd> run(w + r * static_cast<std::size_t>(posterior.row_stride()) + seg.lo, n);
    columns.segment(seg.lo, n) += run;
    const double sum = run.sum();
    m.along[1][r % rows] += sum;
    m.along[2][r / rows] += sum;
  }
  return m;
}

double mean_manhattan_distance(const Marginals& m, plume::Site site) {
  double total = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const std::vector<double>& along = m.along[static_cast<std::size_t>(axis)];
    const int first = coordinate(m.lo, axis);
    const int target = coordinate(site, axis);
    for (std::size_t i = 0; i < along.size(); ++i) {
      total += along[i] * std::abs(first + static_cast<int>(i) - target);
    }
  }
  return total * m.scale;
}

}  // namespace olfsearch::policies
