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
  const double* w = b.weights + r * static_cast<std::size_t>(b.stride);
  double sum = 0.0;
  for (int i = seg.lo; i <= seg.hi; ++i) sum += w[i];
  return sum;
}

}  // namespace

RowMasses RowMasses::of(const BeliefView& b, int blocks) {
  if (blocks < 1) throw std::invalid_argument("a row needs at least one block");
  const auto& box = b.shape->box();
  RowMasses out;
  out.blocks_ = blocks;
  out.y_lo_ = box.lo.y;
  out.z_lo_ = box.lo.z;
  out.rows_ = box.rows();
  out.slices_ = box.layers();
  out.mass_.resize(b.segments->size());
  double total = 0.0;
  for (std::size_t r = 0; r < out.mass_.size(); ++r) total += out.mass_[r] = row_weight(b, r);
  if (!(total > 0.0)) throw std::invalid_argument("the belief's row masses need a positive total mass");
  for (double& m : out.mass_) m /= total;
  if (blocks == 1) return out;
  const auto stride = static_cast<std::size_t>(b.stride);
  out.row_blocks_.resize(out.mass_.size());
  for (std::size_t r = 0; r < out.mass_.size(); ++r) {
    const auto seg = (*b.segments)[r];
    if (seg.hi < seg.lo) continue;
    Blocks& row = out.row_blocks_[r];
    const double* w = b.weights + r * stride;
    const double row_total = out.mass_[r] * total;
    double so_far = 0.0;
    row.first_x.push_back(box.lo.x + seg.lo);
    row.mass.push_back(0.0);
    for (int i = seg.lo; i <= seg.hi; ++i) {
      // A new block starts once the ones before hold their share of the row.
      const auto j = row.mass.size();
      if (j < static_cast<std::size_t>(blocks) && so_far >= row_total * static_cast<double>(j) / blocks &&
          row.mass.back() > 0.0) {
        row.first_x.push_back(box.lo.x + i);
        row.mass.push_back(0.0);
      }
      row.mass.back() += w[i] / total;
      so_far += w[i];
    }
  }
  return out;
}

const RowMasses::Blocks& RowMasses::blocks_of(int y, int z) const {
  static const Blocks none;
  const int row = y - y_lo_;
  const int slice = z - z_lo_;
  if (row_blocks_.empty() || row < 0 || row >= rows_ || slice < 0 || slice >= slices_) return none;
  return row_blocks_[static_cast<std::size_t>(slice) * static_cast<std::size_t>(rows_) + static_cast<std::size_t>(row)];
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
    if (prior.blocks() == 1) {
      worst = std::max(worst, row_bayes_factor(prior.at(first.y, first.z), row_weight(b, r) * b.scale));
      continue;
    }
    const RowMasses::Blocks& blocks = prior.blocks_of(first.y, first.z);
    const double* w = b.weights + r * static_cast<std::size_t>(b.stride);
    for (std::size_t j = 0; j < blocks.mass.size(); ++j) {
      const int lo = std::max(blocks.first_x[j] - box.lo.x, seg.lo);
      const int hi = std::min(j + 1 < blocks.mass.size() ? blocks.first_x[j + 1] - box.lo.x - 1 : seg.hi, seg.hi);
      double m = 0.0;
      for (int i = lo; i <= hi; ++i) m += w[i];
      worst = std::max(worst, row_bayes_factor(blocks.mass[j], m * b.scale));
    }
    // Live cells outside the prior's blocks (none: the support only shrinks) would have no
    // prior mass; row_bayes_factor calls any mass there infinitely unlikely under the prior.
  }
  return worst;
}

}  // namespace olfsearch::inference
