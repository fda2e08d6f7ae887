// SPDX-License-Identifier: BSD-3-Clause
#include "inference/likelihood.hpp"

#include <algorithm>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace olfsearch::inference {

namespace {

// Outcomes' probabilities must sum to 1 this closely at every offset (the header's contract).
constexpr double kSumTolerance = 1e-12;

bool is_probability(double p) {
  return std::isfinite(p) && p >= 0.0 && p <= 1.0;
}

// log p with the convention 0 log 0 = 0: the log entry of an impossible outcome is 0.
double safe_log(double p) {
  return p > 0.0 ? std::log(p) : 0.0;
}

// Enough digits to show how far from 1 a sum is.
std::string number(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

// The offset of entry i of a table over `box` (x fastest, then y, then z).
plume::Offset offset_at(const OffsetBox& box, Eigen::Index i) {
  const Eigen::Index w = box.width();
  const Eigen::Index r = box.rows();
  return {box.lo.x + static_cast<int>(i % w), box.lo.y + static_cast<int>((i / w) % r),
          box.lo.z + static_cast<int>(i / (w * r))};
}

}  // namespace

Likelihood::Likelihood(std::string name, std::vector<plume::Observation> outcomes, OffsetBox box,
                       std::vector<Eigen::ArrayXd> tables, std::vector<double> outside)
    : name_(std::move(name)),
      outcomes_(std::move(outcomes)),
      box_(box),
      tables_(std::move(tables)),
      outside_(std::move(outside)) {
  const std::string where = "likelihood '" + name_ + "': ";
  if (outcomes_.empty()) throw std::invalid_argument(where + "needs at least one outcome");
  for (std::size_t k = 0; k < outcomes_.size(); ++k) {
    for (std::size_t j = 0; j < k; ++j) {
      if (outcomes_[j] == outcomes_[k]) {
        throw std::invalid_argument(where + "outcome '" + plume::to_string(outcomes_[k]) +
                                    "' is listed twice");
      }
    }
  }
  if (box_.hi.x < box_.lo.x || box_.hi.y < box_.lo.y || box_.hi.z < box_.lo.z) {
    throw std::invalid_argument(where + "the offset box " + plume::to_string(box_.lo) + " .. " +
                                plume::to_string(box_.hi) + " is empty");
  }
  if (tables_.size() != outcomes_.size() || outside_.size() != outcomes_.size()) {
    throw std::invalid_argument(where + std::to_string(outcomes_.size()) + " outcomes but " +
                                std::to_string(tables_.size()) + " tables and " +
                                std::to_string(outside_.size()) + " outside values");
  }
  const auto volume = static_cast<Eigen::Index>(box_.volume());
  for (std::size_t k = 0; k < tables_.size(); ++k) {
    if (tables_[k].size() != volume) {
      throw std::invalid_argument(where + "table " + std::to_string(k) + " has " +
                                  std::to_string(tables_[k].size()) + " entries, the box has " +
                                  std::to_string(volume));
    }
    if (!is_probability(outside_[k])) {
      throw std::invalid_argument(where + "outside value of outcome '" +
                                  plume::to_string(outcomes_[k]) + "' is not in [0, 1]");
    }
  }

  Eigen::ArrayXd sums = Eigen::ArrayXd::Zero(volume);
  for (std::size_t k = 0; k < tables_.size(); ++k) {
    const Eigen::ArrayXd& t = tables_[k];
    // One vectorised test per table; only on failure do we look for the offending entry.
    if (!(t.isFinite().all() && (t >= 0.0).all() && (t <= 1.0).all())) {
      for (Eigen::Index i = 0; i < volume; ++i) {
        if (!is_probability(t[i])) {
          throw std::invalid_argument(
              where + "P(" + plume::to_string(outcomes_[k]) + ") = " + number(t[i]) +
              " at e = " + plume::to_string(offset_at(box_, i)) + " is not a probability");
        }
      }
    }
    sums += t;
  }
  const Eigen::Index worst = [&] {
    Eigen::Index i = 0;
    (sums - 1.0).abs().maxCoeff(&i);
    return i;
  }();
  if (std::abs(sums[worst] - 1.0) > kSumTolerance) {
    throw std::invalid_argument(where + "the outcomes' probabilities sum to " +
                                number(sums[worst]) +
                                " at e = " + plume::to_string(offset_at(box_, worst)) + ", not 1");
  }
  double outside_sum = 0.0;
  for (double p : outside_) outside_sum += p;
  if (std::abs(outside_sum - 1.0) > kSumTolerance) {
    throw std::invalid_argument(where + "the outside values sum to " + number(outside_sum) +
                                ", not 1");
  }

  log_tables_.reserve(tables_.size());
  plogp_tables_.reserve(tables_.size());
  for (const Eigen::ArrayXd& t : tables_) {
    log_tables_.push_back((t > 0.0).select(t.log(), 0.0));
    plogp_tables_.push_back(t * log_tables_.back());
  }
  outcome_entropy_ = Eigen::ArrayXd::Zero(volume);
  for (const Eigen::ArrayXd& plogp : plogp_tables_) outcome_entropy_ -= plogp;
  for (double q : outside_) outside_entropy_ -= q * safe_log(q);

  const auto width = static_cast<Eigen::Index>(box_.width());
  const std::size_t rows = box_.volume() / static_cast<std::size_t>(box_.width());
  supports_.assign(rows, Columns{});
  for (std::size_t r = 0; r < rows; ++r) {
    const auto at = static_cast<Eigen::Index>(r) * width;
    Columns& c = supports_[r];
    for (Eigen::Index i = 0; i < width; ++i) {
      bool differs = false;
      for (std::size_t k = 0; k < tables_.size() && !differs; ++k) differs = tables_[k][at + i] != outside_[k];
      if (!differs) continue;
      if (c.hi < c.lo) c.lo = static_cast<int>(i);
      c.hi = static_cast<int>(i);
    }
  }
  even_in_y_ = tables_are_even_in_y();
  for (int k = 0; k < outcome_count(); ++k) {
    const double p = probability(k, {0, 0, 0});
    source_law_.push_back(p);
    if (p > 0.0) source_entropy_ -= p * std::log(p);
  }
}

bool Likelihood::tables_are_even_in_y() const {
  if (box_.lo.y != -box_.hi.y) return false;
  const auto width = static_cast<std::size_t>(box_.width());
  for (std::size_t k = 0; k < tables_.size(); ++k) {
    for (int ez = box_.lo.z; ez <= box_.hi.z; ++ez) {
      for (int ey = 1; ey <= box_.hi.y; ++ey) {
        const double* up = row(static_cast<int>(k), ey, ez);
        if (!std::equal(up, up + width, row(static_cast<int>(k), -ey, ez))) return false;
      }
    }
  }
  return true;
}

int Likelihood::outcome_index(plume::Observation o) const {
  for (std::size_t k = 0; k < outcomes_.size(); ++k) {
    if (outcomes_[k] == o) return static_cast<int>(k);
  }
  std::string known;
  for (const plume::Observation& c : outcomes_) {
    known += (known.empty() ? "" : ", ") + plume::to_string(c);
  }
  throw std::invalid_argument("likelihood '" + name_ + "' cannot produce the observation '" +
                              plume::to_string(o) + "' (its outcomes: " + known + ")");
}

double Likelihood::probability(int k, plume::Offset e) const {
  if (!box_.contains(e)) return outside(k);
  return tables_[static_cast<std::size_t>(k)][static_cast<Eigen::Index>(
      index(e.y, e.z) + static_cast<std::size_t>(e.x - box_.lo.x))];
}

void Likelihood::throw_outside_rows(int ey, int ez) const {
  throw std::out_of_range("row_support: row (" + std::to_string(ey) + ", " + std::to_string(ez) +
                          ") lies outside the likelihood's box");
}

double Likelihood::log_outside(int k) const {
  return safe_log(outside(k));
}

}  // namespace olfsearch::inference
