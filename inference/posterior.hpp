// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The posterior over the source position on a box of candidate sites (DESIGN §2): the
// updater of the POMDP vocabulary. World-agnostic: it sees the world only through a
// Likelihood, so the lattice and the isotropic world share it.
//
// Storage: unnormalised weights in one Eigen array (x fastest, then y, then z), a scale
// that normalises them, and per row (y, z) the live segment [lo, hi] outside which every
// weight is exactly 0. Every pass runs over live segments only, so its cost follows the
// live support, which shrinks as the cones of successive hits nest. Each row may be
// stored with a margin of zero cells on either side (the row's columns -margin .. -1 and
// width .. width + margin - 1), so that a pass reading a window around a site near the
// box's edge needs no padded copy of the rows (inference/folded_look.hpp); a margin changes
// where a row lies in storage, never a value or the order of a sum.
//
// Invariants, after every operation: weights finite and >= 0, no NaN; the probabilities
// sum to 1 within 1e-12 relative (renormalised physically whenever the raw total leaves
// [1e-200, 1e200], so a million consecutive misses keep it valid).

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "inference/likelihood.hpp"
#include "plume/observation.hpp"
#include "plume/site.hpp"

namespace olfsearch::inference {

// A box of sites, bounds inclusive.
struct SiteBox {
  plume::Site lo;
  plume::Site hi;

  bool contains(plume::Site s) const {
    return s.x >= lo.x && s.x <= hi.x && s.y >= lo.y && s.y <= hi.y && s.z >= lo.z && s.z <= hi.z;
  }
  int width() const { return hi.x - lo.x + 1; }
  int rows() const { return hi.y - lo.y + 1; }
  int layers() const { return hi.z - lo.z + 1; }
  std::size_t volume() const {
    return static_cast<std::size_t>(width()) * static_cast<std::size_t>(rows()) *
           static_cast<std::size_t>(layers());
  }
};

// The predictive law of the next step at a site: the source is found there, or outcome k
// of the likelihood is observed. found + sum(outcome) = 1.
struct Predictive {
  double found = 0.0;
  std::vector<double> outcome;
};

class Posterior {
 public:
  // Uniform over `box`, each row stored with `row_margin` zero cells on either side. The
  // caller applies the first contact with update(), which also confines the support to
  // that contact's cone. Throws std::invalid_argument for a margin that is negative or not
  // a multiple of kMarginMultiple.
  Posterior(std::shared_ptr<const Likelihood> likelihood, SiteBox box, int row_margin = 0);
  // Margins come in multiples of 8 doubles (64 bytes), so that every row starts at the
  // same offset within a vector as without them: vectorised sums, which peel to an aligned
  // start, then add in the same order.
  static constexpr int kMarginMultiple = 8;

  // Bayes' rule for observing `o` at `searcher`, which is not the source: the mass at
  // `searcher` becomes 0, every other weight is multiplied by P(o | source).
  // Throws std::domain_error if the observation is impossible under the posterior
  // (total mass 0), leaving the posterior unchanged.
  void update(plume::Site searcher, plume::Observation o);
  // Only the visit: the source is not at `site` (used by policies that plan).
  void exclude(plume::Site site);
  // Multiplies every weight of row r (storage order: y fastest, then z) by factors[r]: a
  // prior that is not uniform over the box but varies by row (the scale-free lattice
  // prior). Throws std::invalid_argument for a count other than one per row, a factor
  // that is negative or not finite, or factors that leave no mass; the posterior is then
  // unchanged.
  void weight_rows(const std::vector<double>& factors);

  Predictive predictive(plume::Site searcher) const;

  double entropy_nats() const;
  double entropy_bits() const;
  // Posterior mass of the source being at `s` (0 outside the box).
  double mass(plume::Site s) const;
  // The most probable site; ties go to the lowest (z, y, x) in storage order.
  plume::Site map_site() const;
  // Posterior mean of the source position.
  std::array<double, 3> mean() const;
  // Number of cells with positive mass.
  std::size_t live_cells() const;
  // The smallest box holding every live cell.
  SiteBox live_box() const;
  // Sum of the probabilities (1 within the tolerance above); for tests and diagnostics.
  double total() const;

  const SiteBox& box() const { return box_; }
  const Likelihood& likelihood() const { return *likelihood_; }
  const std::shared_ptr<const Likelihood>& shared_likelihood() const { return likelihood_; }

  // Read access for planners that run their own fused passes (infotaxis): the raw
  // weights, the factor that turns them into probabilities, and the live segment of each
  // row. Row r covers sites (box.lo.x + i, box.lo.y + r % rows, box.lo.z + r / rows), and
  // its column i is weights()[r * row_stride() + i], for -row_margin() <= i < width +
  // row_margin() (0 outside the box).
  struct Segment {
    int lo = 0;  // first live column index, inclusive
    int hi = -1;  // last live column index, inclusive; hi < lo for an empty row
  };
  const double* weights() const { return weights_.data() + margin_; }
  std::ptrdiff_t row_stride() const { return stride_; }
  int row_margin() const { return margin_; }
  // log w of the raw weights, laid out as weights(), for planners that need the
  // log-posterior without a logarithm per cell per step: log w where w > 0, some finite
  // value where w = 0. The first call computes it (one vectorised pass); from then on
  // every update keeps it current by adding log-likelihood table entries, and it is
  // recomputed exactly whenever the weights are renormalised physically. A posterior never
  // asked pays nothing. The first call mutates a cache: do not make it concurrently with
  // other calls.
  const double* log_weights() const;
  double scale() const { return scale_; }
  const std::vector<Segment>& segments() const { return segments_; }
  // Per row, the sum of its raw weights (0 for an empty row), kept current by every
  // operation: what a planner sums by row (stranded mass, distances) without reading cells.
  const std::vector<double>& row_sums() const { return row_sums_; }
  // Per row, the sum of w log w over its raw weights, kept current by every update once
  // log_weights() has been asked for (empty before): with row_sums() it gives the belief's
  // totals without a pass over the cells. The update forms it from the weights and logs it
  // has just written, while they are in cache.
  const std::vector<double>& row_w_log_w() const { return row_w_log_w_; }
  std::size_t row_index(int y, int z) const;

 private:
  std::shared_ptr<const Likelihood> likelihood_;
  SiteBox box_;
  int margin_ = 0;
  Eigen::Index stride_ = 0;  // width + 2 margin_
  Eigen::ArrayXd weights_;  // rows of stride_ cells, column 0 of row r at r stride_ + margin_
  double scale_ = 1.0;
  std::vector<Segment> segments_;
  // The raw weight sum of each row, kept current by every operation, so that rows an
  // observation leaves unchanged are never read.
  std::vector<double> row_sums_;
  Eigen::ArrayXd columns_;  // the x coordinate of each column, for mean()
  mutable Eigen::ArrayXd log_weights_;
  mutable std::vector<double> row_w_log_w_;
  mutable bool log_tracked_ = false;

  Eigen::Index row_offset(std::size_t r) const { return static_cast<Eigen::Index>(r) * stride_ + margin_; }
  void compute_log_weights() const;
  // Row r's sum of w log w from its weights and logs (log-tracked posteriors only).
  void refresh_row_w_log_w(std::size_t r) const;

  bool is_possible(plume::Site searcher, int outcome) const;
  // Trims zeros off both ends of row r's segment (its sum is unchanged).
  void trim_row(std::size_t r);
  // Recomputes row r's sum from its weights and trims its segment.
  void refresh_row(std::size_t r);
  // Sums the rows, renormalising the weights physically when the total leaves
  // [1e-200, 1e200], and sets scale_.
  void refresh_total();
};

// How the lattice prior spreads the source over the rows upwind of the searcher before
// the first contact: uniformly (every site of the box alike), or scale-free, the weight of
// a site d rows upwind of the searcher proportional to d^-exponent, for a search that
// knows no distance to the source (with exponent 1, every octave of distance holds the
// same mass). The contact's likelihood then multiplies either.
enum class RowPriorShape { uniform, scale_free };

struct RowPrior {
  RowPriorShape shape = RowPriorShape::uniform;
  double exponent = 1.0;  // scale_free only; in (0, kMaxPriorExponent]

  // The weight of a site `distance` >= 1 rows upwind of the searcher (1 for uniform).
  double weight(int distance) const;
  // Throws std::invalid_argument for an exponent outside (0, kMaxPriorExponent] (or not
  // finite) under scale_free.
  void validate() const;
};
// Beyond this a scale-free prior puts all but 2^-exponent of the mass on the nearest row:
// no longer a search for an unknown distance.
inline constexpr double kMaxPriorExponent = 10.0;

std::string_view to_string(RowPriorShape shape);
// "uniform" or "scale-free"; throws std::invalid_argument listing them.
RowPriorShape parse_row_prior_shape(std::string_view name);

// The prior of the lattice search after its first contact (DESIGN §2): the contact's cone
// from the patch's origin P up to `depth` rows upwind of P, weighted by `rows` and the
// contact's likelihood. The scenario's default depth is twice the start's distance
// downwind of the source, which the searcher is then assumed to know; a depth fixed for a
// whole study (the same for every start) assumes no such knowledge.
Posterior lattice_prior(std::shared_ptr<const Likelihood> likelihood, plume::Site searcher,
                        plume::Observation contact, int depth, const RowPrior& rows = {});

}  // namespace olfsearch::inference
