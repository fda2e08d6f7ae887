// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The observation model seen by the posterior: for every outcome of a world's finite
// outcome alphabet, its probability as a function of where the source sits relative to
// the searcher. Stored as dense tables over a box of relative positions, so that the
// posterior's hot loops read a contiguous run per row of candidate sources and never
// call a transcendental function per cell.
//
// Convention: tables are indexed by e = source - searcher (the negative of DESIGN's
// d = r - s), so that a row of candidate sources with increasing x reads increasing
// table addresses. probability_at_offset() takes DESIGN's d for users.
//
// Outside the box every outcome has a constant probability, outside(k) (on the lattice:
// 1 for nothing, 0 for every hit), so tables stay finite while the grid is not.
//
// Log tables follow the convention 0 log 0 = 0: where a probability is 0 its log entry
// holds 0, so that sums of p log p over tables never produce NaN.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "plume/observation.hpp"
#include "plume/site.hpp"

namespace olfsearch::inference {

// A box of relative positions e, bounds inclusive.
struct OffsetBox {
  plume::Offset lo;
  plume::Offset hi;

  bool contains(plume::Offset e) const {
    return e.x >= lo.x && e.x <= hi.x && e.y >= lo.y && e.y <= hi.y && e.z >= lo.z && e.z <= hi.z;
  }
  int width() const { return hi.x - lo.x + 1; }
  int rows() const { return hi.y - lo.y + 1; }
  int layers() const { return hi.z - lo.z + 1; }
  std::size_t volume() const {
    return static_cast<std::size_t>(width()) * static_cast<std::size_t>(rows()) *
           static_cast<std::size_t>(layers());
  }
};

class Likelihood {
 public:
  // `outcomes[k]` is the observation of outcome k; `tables[k]` its probabilities over
  // `box` (x fastest, then y, then z); `outside[k]` its probability outside the box.
  // Validates: one table per outcome, each of box.volume() entries in [0, 1], and the
  // outcomes' probabilities summing to 1 within 1e-12 at every e (and outside).
  Likelihood(std::string name, std::vector<plume::Observation> outcomes, OffsetBox box,
             std::vector<Eigen::ArrayXd> tables, std::vector<double> outside);

  const std::string& name() const { return name_; }
  int outcome_count() const { return static_cast<int>(outcomes_.size()); }
  const plume::Observation& outcome(int k) const { return outcomes_[static_cast<std::size_t>(k)]; }
  // Throws std::invalid_argument for an observation this model cannot produce.
  int outcome_index(plume::Observation o) const;

  // P(outcome k | source = searcher + e). e = 0 is the source itself, which ends the
  // search before any observation; its entries are defined but never used by the posterior.
  double probability(int k, plume::Offset e) const;
  // The same in DESIGN's convention, d = searcher - source.
  double probability_at_offset(int k, plume::Offset d) const { return probability(k, -d); }

  // Hot-loop access. row(k, ey, ez) points at the entry e = (box.lo.x, ey, ez); it is
  // valid for box.width() entries; nullptr when (ey, ez) lies outside the box.
  const OffsetBox& box() const { return box_; }
  // (Inline: planners call these once per row of the posterior and destination.)
  const double* row(int k, int ey, int ez) const { return at(tables_, k, ey, ez); }
  const double* log_row(int k, int ey, int ez) const { return at(log_tables_, k, ey, ez); }
  // The same row of p log p (0 where p = 0): what an expected entropy sums.
  const double* plogp_row(int k, int ey, int ez) const { return at(plogp_tables_, k, ey, ez); }
  // The row of the entropy of the outcome, -sum_k p_k log p_k, for a source at each e.
  const double* outcome_entropy_row(int ey, int ez) const {
    return has_row(ey, ez) ? outcome_entropy_.data() + index(ey, ez) : nullptr;
  }
  double outside(int k) const { return outside_[static_cast<std::size_t>(k)]; }
  double outside_outcome_entropy() const { return outside_entropy_; }
  // The outcomes' probabilities at e = 0, and their entropy, -sum_k p_k log p_k summed in
  // outcome order: what a look at a destination subtracts for the destination's own cell,
  // kept here so that no look takes their logarithms again.
  const std::vector<double>& source_law() const { return source_law_; }
  double source_entropy() const { return source_entropy_; }

  // The columns [lo, hi] (0 = box.lo.x) of row (ey, ez) where some outcome's probability
  // differs from its outside value; lo > hi when none does. Beyond them the row is the
  // outside law exactly, so a sum over sources may treat those cells as outside the box
  // (on the lattice: hits are confined to the cone |e.x| <= e.y). Throws
  // std::out_of_range for a row outside the box.
  struct Columns {
    int lo = 0;
    int hi = -1;
  };
  Columns row_support(int ey, int ez) const {
    if (!has_row(ey, ez)) throw_outside_rows(ey, ez);
    return supports_[index(ey, ez) / static_cast<std::size_t>(box_.width())];
  }
  double log_outside(int k) const;

  // The same rows as offsets, for loops that visit many rows of many tables: row(k, ey,
  // ez) is table(k) + table_row(ey, ez).offset (plogp_row likewise), and outcome_entropy_row(ey, ez) is
  // outcome_entropy_table() + the same offset. Precondition (unchecked): (ey, ez) lies
  // inside the box's rows.
  struct TableRow {
    std::size_t offset = 0;
    Columns support;
  };
  TableRow table_row(int ey, int ez) const {
    const std::size_t n = static_cast<std::size_t>(ez - box_.lo.z) * static_cast<std::size_t>(box_.rows()) +
                          static_cast<std::size_t>(ey - box_.lo.y);
    return {n * static_cast<std::size_t>(box_.width()), supports_[n]};
  }
  const double* table(int k) const { return tables_[static_cast<std::size_t>(k)].data(); }
  const double* plogp_table(int k) const { return plogp_tables_[static_cast<std::size_t>(k)].data(); }
  const double* outcome_entropy_table() const { return outcome_entropy_.data(); }
  bool has_table_row(int ey, int ez) const { return has_row(ey, ez); }
  // Whether every table row (ey, ez) holds the same entries as row (-ey, ez), bit for bit
  // (as the isotropic model's do: its law depends on the distance alone). A sum over
  // sources may then add the weights of two mirrored rows first and read the table once.
  bool even_in_y() const { return even_in_y_; }

 private:
  bool has_row(int ey, int ez) const {
    return ey >= box_.lo.y && ey <= box_.hi.y && ez >= box_.lo.z && ez <= box_.hi.z;
  }
  std::size_t index(int ey, int ez) const {
    return (static_cast<std::size_t>(ez - box_.lo.z) * static_cast<std::size_t>(box_.rows()) +
            static_cast<std::size_t>(ey - box_.lo.y)) *
           static_cast<std::size_t>(box_.width());
  }
  const double* at(const std::vector<Eigen::ArrayXd>& tables, int k, int ey, int ez) const {
    return has_row(ey, ez) ? tables[static_cast<std::size_t>(k)].data() + index(ey, ez) : nullptr;
  }
  [[noreturn]] void throw_outside_rows(int ey, int ez) const;
  bool tables_are_even_in_y() const;

  std::string name_;
  std::vector<plume::Observation> outcomes_;
  OffsetBox box_;
  std::vector<Eigen::ArrayXd> tables_;
  std::vector<Eigen::ArrayXd> log_tables_;
  std::vector<Eigen::ArrayXd> plogp_tables_;
  Eigen::ArrayXd outcome_entropy_;
  double outside_entropy_ = 0.0;
  std::vector<Columns> supports_;  // per row, z-major as the tables
  std::vector<double> outside_;
  std::vector<double> source_law_;
  double source_entropy_ = 0.0;
  bool even_in_y_ = false;
};

}  // namespace olfsearch::inference
