// SPDX-License-Identifier: BSD-3-Clause
#include "inference/stranding_odds.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "inference/move_evaluation.hpp"
#include "inference/posterior.hpp"
#include "plume/world.hpp"

namespace olfsearch::inference {

namespace {

// The raw sum of w over row r's live cells, from the kept row sums when the belief has them.
double row_weight(const BeliefView& b, std::size_t r) {
  const auto seg = (*b.segments)[r];
  if (seg.hi < seg.lo) return 0.0;
  if (b.row_sums != nullptr) return b.row_sums[r];
  const auto width = static_cast<std::size_t>(b.shape->box().width());
  const double* w = b.weights + r * width;
  double sum = 0.0;
  for (int i = seg.lo; i <= seg.hi; ++i) sum += w[i];
  return sum;
}

}  // namespace

RowMasses RowMasses::of(const BeliefView& b) {
  const auto& box = b.shape->box();
  RowMasses out;
  out.y_lo_ = box.lo.y;
  out.z_lo_ = box.lo.z;
  out.rows_ = box.rows();
  out.slices_ = box.layers();
  out.mass_.resize(b.segments->size());
  double total = 0.0;
  for (std::size_t r = 0; r < out.mass_.size(); ++r) total += out.mass_[r] = row_weight(b, r);
  if (!(total > 0.0)) throw std::invalid_argument("the belief's row masses need a positive total mass");
  for (double& m : out.mass_) m /= total;
  return out;
}

double RowMasses::at(int y, int z) const {
  const int row = y - y_lo_;
  const int slice = z - z_lo_;
  if (row < 0 || row >= rows_ || slice < 0 || slice >= slices_) return 0.0;
  return mass_[static_cast<std::size_t>(slice) * static_cast<std::size_t>(rows_) + static_cast<std::size_t>(row)];
}

double row_bayes_factor(double prior_mass, double posterior_mass) {
  if (posterior_mass <= 0.0) return 0.0;
  if (prior_mass <= 0.0) return std::numeric_limits<double>::infinity();
  if (posterior_mass >= 1.0) return std::numeric_limits<double>::infinity();
  if (prior_mass >= 1.0) return 0.0;  // evidence cannot favour the only row over nothing
  return (posterior_mass * (1.0 - prior_mass)) / (prior_mass * (1.0 - posterior_mass));
}

double worst_stranding_factor(const BeliefView& b, const RowMasses& prior, const plume::World& world,
                              plume::Site from, plume::Site destination) {
  const auto& box = b.shape->box();
  const auto rows = static_cast<std::size_t>(box.rows());
  double worst = 0.0;
  const auto& segments = *b.segments;
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    if (seg.hi < seg.lo) continue;
    const plume::Site first{box.lo.x + seg.lo, box.lo.y + static_cast<int>(r % rows),
                            box.lo.z + static_cast<int>(r / rows)};
    if (!world.can_reach(first, from) || world.can_reach(first, destination)) continue;
    worst = std::max(worst, row_bayes_factor(prior.at(first.y, first.z), row_weight(b, r) * b.scale));
  }
  return worst;
}

}  // namespace olfsearch::inference
