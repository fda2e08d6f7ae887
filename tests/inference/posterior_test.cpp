// SPDX-License-Identifier: BSD-3-Clause
#include "inference/posterior.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "inference/isotropic_likelihood.hpp"
#include "inference/lattice_likelihood.hpp"
#include "plume/exact_sampler.hpp"
#include "plume/isotropic_world.hpp"
#include "plume/lattice_law.hpp"
#include "plume/move.hpp"
#include "plume/random.hpp"

namespace olfsearch::inference {
namespace {

using plume::Observation;
using plume::Offset;
using plume::Site;
using ::testing::HasSubstr;

// Posterior probabilities are products of a few dozen factors and one normalisation, each
// rounded once: a few dozen ulps. 1e-10 relative leaves five orders of magnitude of margin
// and still catches any misplaced factor, which changes a mass by a sizeable fraction.
constexpr double kRelative = 1e-10;

const std::vector<Observation>& lattice_outcomes() {
  static const std::vector<Observation> all{Observation::nothing(), Observation::lattice_hit(-1),
                                            Observation::lattice_hit(0),
                                            Observation::lattice_hit(1)};
  return all;
}

// --- The oracle: Bayes' rule by plain loops over every candidate source --------------------

// The observation model written from its definition (DESIGN §1-2), sharing no code with
// inference/: for d = searcher - source and row k = d.y >= 1,
//   exact:  P(hit dx) = p_dx P_{k-1}(d.x - dx)   (plume's LatticeLaw),
//   gauss:  P(hit dx) = G_k(d.x) p_dx G_{k-1}(d.x - dx) / sum_j p_j G_{k-1}(d.x - j),
//           G_k(x) = Eq1(x, k) / sum_{|x'| <= k} Eq1(x', k), G_0(x) = [x = 0]   (gaussian_eq1),
// each times (1 - q)^k, and nothing = 1 - the hits; no hit at d.y <= 0.
class OracleModel {
 public:
  OracleModel(std::string law, const plume::PlumeParams& params, int max_row)
      : law_(std::move(law)), params_(params), lattice_(params, max_row) {}

  double probability(Observation o, Offset d) const {
    double hits[3] = {0.0, 0.0, 0.0};
    if (d.y >= 1 && d.z == 0) {
      for (int dx = -1; dx <= 1; ++dx)
        hits[dx + 1] = hit(dx, d) * std::pow(1.0 - params_.decay, d.y);
    }
    if (o.is_hit()) return hits[o.dx + 1];
    return 1.0 - (hits[0] + hits[1] + hits[2]);
  }

 private:
  double gaussian(int k, int x) const {
    if (x < -k || x > k) return 0.0;
    if (k == 0) return 1.0;
    double sum = 0.0;
    for (int xp = -k; xp <= k; ++xp) sum += plume::gaussian_eq1(params_, xp, k);
    return plume::gaussian_eq1(params_, x, k) / sum;
  }
  double hit(int dx, Offset d) const {
    if (law_ == "exact") return params_.p(dx) * lattice_(d.y - 1, d.x - dx);
    double split = 0.0;
    for (int j = -1; j <= 1; ++j) split += params_.p(j) * gaussian(d.y - 1, d.x - j);
    if (split == 0.0) return 0.0;
    return gaussian(d.y, d.x) * params_.p(dx) * gaussian(d.y - 1, d.x - dx) / split;
  }

  std::string law_;
  plume::PlumeParams params_;
  plume::LatticeLaw lattice_;
};

// Any model the oracle can evaluate: P(outcome | d = searcher - source).
using ModelFn = std::function<double(Observation, Offset)>;

// The posterior by brute force: one weight per candidate source of a box, multiplied by
// the likelihood of each observation and renormalised.
class BruteForceBayes {
 public:
  BruteForceBayes(SiteBox box, ModelFn model) : box_(box), model_(std::move(model)) {
    for (int z = box.lo.z; z <= box.hi.z; ++z) {
      for (int y = box.lo.y; y <= box.hi.y; ++y) {
        for (int x = box.lo.x; x <= box.hi.x; ++x) {
          cells_.push_back({x, y, z});
          p_.push_back(1.0 / static_cast<double>(box.volume()));
        }
      }
    }
  }

  void observe(Site searcher, Observation o) {
    double sum = 0.0;
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      p_[i] = cells_[i] == searcher ? 0.0 : p_[i] * model_(o, searcher - cells_[i]);
      sum += p_[i];
    }
    for (double& p : p_) p /= sum;
  }

  double mass(Site s) const {
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      if (cells_[i] == s) return p_[i];
    }
    return 0.0;
  }
  // P(o at searcher, source not there) for each outcome, and the mass at the searcher.
  std::vector<double> predictive(Site searcher, const std::vector<Observation>& outcomes) const {
    std::vector<double> out(outcomes.size(), 0.0);
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      if (cells_[i] == searcher) continue;
      for (std::size_t k = 0; k < outcomes.size(); ++k)
        out[k] += p_[i] * model_(outcomes[k], searcher - cells_[i]);
    }
    return out;
  }
  double entropy() const {
    double h = 0.0;
    for (double p : p_) h -= p > 0.0 ? p * std::log(p) : 0.0;
    return h;
  }
  std::array<double, 3> mean() const {
    std::array<double, 3> m{0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      m[0] += p_[i] * cells_[i].x;
      m[1] += p_[i] * cells_[i].y;
      m[2] += p_[i] * cells_[i].z;
    }
    return m;
  }
  double largest() const { return *std::max_element(p_.begin(), p_.end()); }
  std::size_t live() const {
    return static_cast<std::size_t>(
        std::count_if(p_.begin(), p_.end(), [](double p) { return p > 0.0; }));
  }
  const std::vector<Site>& cells() const { return cells_; }
  // Draws a cell from the posterior by inversion.
  Site draw(plume::Rng& rng) const {
    double u = rng.uniform();
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      if (u < p_[i]) return cells_[i];
      u -= p_[i];
    }
    for (std::size_t i = cells_.size(); i-- > 0;) {
      if (p_[i] > 0.0) return cells_[i];
    }
    return cells_.front();
  }

 private:
  SiteBox box_;
  ModelFn model_;
  std::vector<Site> cells_;
  std::vector<double> p_;
};

// --- Checks -------------------------------------------------------------------------------

void expect_close(double actual, double expected, const std::string& what) {
  if (expected == 0.0) {
    EXPECT_EQ(actual, 0.0) << what;
  } else {
    EXPECT_NEAR(actual, expected, kRelative * std::abs(expected)) << what;
  }
}

// Every row's columns -margin .. width + margin - 1 of `cells` (the weights or their logs,
// laid out as Posterior::weights()), in storage order.
Eigen::ArrayXd rows_of(const Posterior& post, const double* cells, int margin = 0) {
  const int width = post.box().width();
  const auto n = static_cast<Eigen::Index>(width + 2 * margin);
  Eigen::ArrayXd out(static_cast<Eigen::Index>(post.segments().size()) * n);
  for (std::size_t r = 0; r < post.segments().size(); ++r) {
    const double* row = cells + static_cast<std::ptrdiff_t>(r) * post.row_stride();
    for (int i = -margin; i < width + margin; ++i) out[static_cast<Eigen::Index>(r) * n + i + margin] = row[i];
  }
  return out;
}

// The storage invariants of the header: weights finite and >= 0, exactly 0 outside each
// row's live segment (its zero margins included), whose ends hold positive weights; the
// total is 1.
void expect_invariants(const Posterior& post) {
  const int margin = post.row_margin();
  const Eigen::ArrayXd w = rows_of(post, post.weights(), margin);
  ASSERT_TRUE(w.isFinite().all());
  ASSERT_TRUE((w >= 0.0).all());
  const int width = post.box().width();
  const int n = width + 2 * margin;
  for (std::size_t r = 0; r < post.segments().size(); ++r) {
    const Posterior::Segment seg = post.segments()[r];
    const auto row = w.segment(static_cast<Eigen::Index>(r) * n + margin, width);
    for (int i = -margin; i < width + margin; ++i) {
      if (i < seg.lo || i > seg.hi) {
        ASSERT_EQ(row.data()[i], 0.0) << "row " << r << " column " << i;
      }
    }
    if (seg.lo <= seg.hi) {
      ASSERT_GT(row[seg.lo], 0.0);
      ASSERT_GT(row[seg.hi], 0.0);
    }
  }
  EXPECT_NEAR(post.total(), 1.0, 1e-12);
  EXPECT_TRUE(std::isfinite(post.scale()) && post.scale() > 0.0);
}

void expect_matches(const Posterior& post, const BruteForceBayes& oracle, Site searcher,
                    const std::vector<Observation>& outcomes, const std::string& where) {
  for (const Site s : oracle.cells())
    expect_close(post.mass(s), oracle.mass(s), where + " mass at " + to_string(s));
  EXPECT_EQ(post.live_cells(), oracle.live()) << where;
  const double h = post.entropy_nats();
  EXPECT_NEAR(h, oracle.entropy(), kRelative * std::max(1.0, oracle.entropy())) << where;
  EXPECT_GE(h, 0.0);
  EXPECT_LE(h, std::log(static_cast<double>(post.live_cells())));
  EXPECT_DOUBLE_EQ(post.entropy_bits(), h / std::log(2.0));
  const auto m = post.mean();
  const auto mo = oracle.mean();
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(m[a], mo[a], kRelative * std::max(1.0, std::abs(mo[a]))) << where;
  expect_close(post.mass(post.map_site()), oracle.largest(), where + " MAP mass");
  // The predictive at the searcher and at every site a move leads to.
  for (const plume::Move move : plume::lattice_moves()) {
    const Site r = searcher + move;
    const Predictive p = post.predictive(r);
    expect_close(p.found, oracle.mass(r), where + " found at " + to_string(r));
    const std::vector<double> po = oracle.predictive(r, outcomes);
    ASSERT_EQ(p.outcome.size(), po.size());
    double sum = p.found;
    for (std::size_t k = 0; k < po.size(); ++k) {
      expect_close(p.outcome[k], po[k],
                   where + " " + to_string(outcomes[k]) + " at " + to_string(r));
      sum += p.outcome[k];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << where;
  }
}

// Every live cell lies in the cone {s : s.y <= P.y, |s.x - P.x| <= P.y - s.y} of every hit.
void expect_in_cones(const Posterior& post, const std::vector<Site>& origins) {
  const SiteBox& box = post.box();
  for (int y = box.lo.y; y <= box.hi.y; ++y) {
    for (int x = box.lo.x; x <= box.hi.x; ++x) {
      if (post.mass({x, y}) == 0.0) continue;
      for (const Site p : origins) {
        ASSERT_LE(y, p.y) << Site{x, y} << " outside the cone of " << p;
        ASSERT_LE(std::abs(x - p.x), p.y - y) << Site{x, y} << " outside the cone of " << p;
      }
    }
  }
}

// The tracked log-posterior agrees with log w wherever w is a normal number. Each update
// adds one rounded log-table entry (error <= eps (|log w| + |log L|)), so after `steps`
// updates the drift is at most steps x eps x that magnitude; `magnitude` bounds it.
void expect_log_weights(const Posterior& post, long steps, double magnitude) {
  const Eigen::ArrayXd lw = rows_of(post, post.log_weights());
  const Eigen::ArrayXd w = rows_of(post, post.weights());
  ASSERT_TRUE(lw.isFinite().all());
  const double bound =
      static_cast<double>(std::max(1L, steps)) * std::numeric_limits<double>::epsilon() * magnitude;
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    if (w[i] >= std::numeric_limits<double>::min()) {
      ASSERT_NEAR(lw[i], std::log(w[i]), bound) << "cell " << i;
    }
  }
}

// --- Random episodes against the oracle ---------------------------------------------------

struct Scenario {
  std::string law;
  plume::PlumeParams params;
  Site start;
  int depth = 0;
  std::uint64_t seed = 0;
  // true: a hidden source drawn from the prior, observations from the exact sampler;
  // false: each observation chosen uniformly among those the oracle calls possible, so
  // that hits (and nested cones) are frequent.
  bool sampled = true;
};

std::string describe(const Scenario& s) {
  return s.law + (s.sampled ? " sampled" : " chosen") + " seed " + std::to_string(s.seed);
}

void run_against_oracle(const Scenario& sc, int steps) {
  plume::Rng rng(sc.seed);
  const OracleModel model(sc.law, sc.params, sc.depth + 4);
  const plume::ExactSampler sampler(sc.params, sc.depth + 4);
  const auto likelihood = make_lattice_likelihood(sc.law, sc.params, sc.depth + 1);
  const Observation contact = Observation::lattice_hit(static_cast<int>(rng.below(3)) - 1);
  Posterior post = lattice_prior(likelihood, sc.start, contact, sc.depth);

  const Site p0 = plume::patch_origin(sc.start, contact);
  BruteForceBayes oracle(SiteBox{{p0.x - sc.depth, p0.y - sc.depth}, {p0.x + sc.depth, p0.y}},
                         [&model](Observation o, Offset d) { return model.probability(o, d); });
  oracle.observe(sc.start, contact);
  const Site source = oracle.draw(rng);
  std::vector<Site> origins{p0};

  // Half the scenarios also keep the log-posterior, to check it and to show that keeping
  // it leaves the weights alone.
  const bool logs = sc.seed % 2 == 1;
  if (logs) expect_log_weights(post, 1, 64.0);

  Site r = sc.start;
  expect_invariants(post);
  expect_matches(post, oracle, r, lattice_outcomes(), describe(sc) + " prior");
  for (int step = 1; step <= steps; ++step) {
    const auto moves = plume::lattice_moves();
    r = r + moves[static_cast<std::size_t>(rng.below(moves.size()))];
    Observation o;
    if (sc.sampled) {
      if (r == source) break;  // found: the episode ends before observing
      o = sampler.observe(r - source, rng);
    } else {
      std::vector<Observation> possible;
      const auto pred = oracle.predictive(r, lattice_outcomes());
      for (std::size_t k = 0; k < pred.size(); ++k) {
        if (pred[k] > 0.0) possible.push_back(lattice_outcomes()[k]);
      }
      if (possible.empty()) break;  // all the mass sits at r
      o = possible[static_cast<std::size_t>(rng.below(possible.size()))];
    }
    post.update(r, o);
    oracle.observe(r, o);
    if (o.is_hit()) origins.push_back(plume::patch_origin(r, o));
    const std::string where = describe(sc) + " step " + std::to_string(step) + " (" + to_string(o) +
                              " at " + to_string(r) + ")";
    expect_invariants(post);
    // |log w| stays below 64 here: a few dozen factors, none below 1e-10 on this small grid.
    if (logs) expect_log_weights(post, step + 1, 64.0);
    expect_in_cones(post, origins);
    expect_matches(post, oracle, r, lattice_outcomes(), where);
    if (::testing::Test::HasFailure()) return;
  }
}

plume::PlumeParams biased_wind() {
  plume::PlumeParams p;
  p.p_left = 0.25;
  p.p_stay = 0.35;
  p.p_right = 0.4;
  return p;
}

TEST(Posterior, MatchesBruteForceBayesOverRandomEpisodesUnderBothLikelihoods) {
  for (const std::string& law : lattice_likelihood_names()) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      for (const bool sampled : {true, false}) {
        const plume::PlumeParams params = seed % 2 == 0 ? biased_wind() : plume::PlumeParams{};
        run_against_oracle({law, params, Site{static_cast<int>(seed) - 2, 12}, 10, seed, sampled},
                           40);
      }
    }
  }
}

TEST(Posterior, MatchesBruteForceBayesWithAFiniteLifetime) {
  plume::PlumeParams decaying;
  decaying.decay = 0.05;
  for (const std::string& law : lattice_likelihood_names()) {
    run_against_oracle({law, decaying, Site{1, 9}, 8, 11, false}, 30);
  }
}

// A world-agnostic check of the row plumbing: a random three-outcome model over a 3-D box
// of offsets with an outside law that is neither 0 nor 1, and searchers anywhere, inside
// the candidate box too, so that every kind of piece (table, outside, the searcher's hole
// inside a table run) occurs.
TEST(Posterior, MatchesBruteForceBayesForAnyTabulatedModelIn3D) {
  plume::Rng rng(2024);
  const OffsetBox tbox{{-2, -1, -1}, {1, 2, 0}};
  const std::vector<Observation> outcomes{Observation::hit_count(0), Observation::hit_count(1),
                                          Observation::hit_count(2)};
  std::vector<Eigen::ArrayXd> tables(3, Eigen::ArrayXd(static_cast<Eigen::Index>(tbox.volume())));
  for (Eigen::Index i = 0; i < tables[0].size(); ++i) {
    double a = rng.uniform();
    double b = rng.uniform();
    if (i % 7 == 0) b = 0.0;  // some impossible outcomes, so that segments shrink
    const double c = rng.uniform();
    const double sum = a + b + c;
    tables[0][i] = a / sum;
    tables[1][i] = b / sum;
    tables[2][i] = 1.0 - tables[0][i] - tables[1][i];
  }
  const auto likelihood = std::make_shared<const Likelihood>("random", outcomes, tbox, tables,
                                                             std::vector<double>{0.5, 0.3, 0.2});
  const SiteBox box{{-3, 0, 0}, {3, 3, 1}};
  Posterior post(likelihood, box);
  BruteForceBayes oracle(box, [&](Observation o, Offset d) {
    return likelihood->probability_at_offset(likelihood->outcome_index(o), d);
  });
  for (int step = 0; step < 60; ++step) {
    const Site r{static_cast<int>(rng.below(11)) - 5, static_cast<int>(rng.below(6)) - 1,
                 static_cast<int>(rng.below(4)) - 1};
    const auto pred = oracle.predictive(r, outcomes);
    std::vector<Observation> possible;
    for (std::size_t k = 0; k < pred.size(); ++k) {
      if (pred[k] > 0.0) possible.push_back(outcomes[k]);
    }
    if (possible.empty()) continue;
    const Observation o = possible[static_cast<std::size_t>(rng.below(possible.size()))];
    post.update(r, o);
    oracle.observe(r, o);
    const std::string where = "step " + std::to_string(step);
    expect_invariants(post);
    for (const Site s : oracle.cells())
      expect_close(post.mass(s), oracle.mass(s), where + " mass at " + to_string(s));
    // At the site just visited, and at a fresh one that may still hold mass.
    const Site fresh{static_cast<int>(rng.below(7)) - 3, static_cast<int>(rng.below(4)),
                     static_cast<int>(rng.below(2))};
    for (const Site q : {r, fresh}) {
      const Predictive p = post.predictive(q);
      expect_close(p.found, oracle.mass(q), where + " found");
      const auto po = oracle.predictive(q, outcomes);
      for (std::size_t k = 0; k < po.size(); ++k)
        expect_close(p.outcome[k], po[k], where + " predictive");
    }
    EXPECT_NEAR(post.entropy_nats(), oracle.entropy(), kRelative * std::max(1.0, oracle.entropy()));
    if (::testing::Test::HasFailure()) return;
  }
}

// --- The lattice prior --------------------------------------------------------------------

TEST(LatticePrior, SpansExactlyTheContactsConeDownToTheDepth) {
  for (const std::string& law : lattice_likelihood_names()) {
    const int depth = 20;
    const auto likelihood = make_lattice_likelihood(law, plume::PlumeParams{}, depth + 1);
    const Site searcher{4, 30};
    const Observation contact = Observation::lattice_hit(1);
    const Posterior post = lattice_prior(likelihood, searcher, contact, depth);
    const Site p{3, 29};  // P = r - (dx, 1)
    EXPECT_EQ(post.live_cells(), static_cast<std::size_t>((depth + 1) * (depth + 1))) << law;
    const SiteBox live = post.live_box();
    EXPECT_EQ(live.lo, (Site{p.x - depth, p.y - depth}));
    EXPECT_EQ(live.hi, (Site{p.x + depth, p.y}));
    expect_in_cones(post, {p});
    expect_invariants(post);
    // The apex is the most likely source: a hit from one row away is the likeliest.
    EXPECT_EQ(post.map_site(), p);
  }
}

TEST(LatticePrior, RefusesANegativeDepth) {
  const auto likelihood = make_lattice_likelihood("exact", plume::PlumeParams{}, 5);
  EXPECT_THROW(lattice_prior(likelihood, {0, 10}, Observation::lattice_hit(0), -1),
               std::invalid_argument);
}

TEST(LatticePrior, RefusesTablesTooShallowForTheDepthSayingWhatIsNeeded) {
  const auto likelihood = make_lattice_likelihood("gauss", plume::PlumeParams{}, 10);
  EXPECT_NO_THROW(lattice_prior(likelihood, {0, 20}, Observation::lattice_hit(0), 9));
  try {
    lattice_prior(likelihood, {0, 20}, Observation::lattice_hit(0), 10);
    FAIL() << "a likelihood of max_depth 10 was accepted for depth 10";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("max_depth >= 11"));
  }
}

TEST(LatticePrior, RefusesAContactThatIsNotALatticeHit) {
  const auto likelihood = make_lattice_likelihood("exact", plume::PlumeParams{}, 5);
  EXPECT_THROW(lattice_prior(likelihood, {0, 10}, Observation::nothing(), 3),
               std::invalid_argument);
  EXPECT_THROW(lattice_prior(likelihood, {0, 10}, Observation::hit_count(2), 3),
               std::invalid_argument);
  EXPECT_THROW(lattice_prior(nullptr, {0, 10}, Observation::lattice_hit(0), 3),
               std::invalid_argument);
}

TEST(LatticePrior, OfDepthZeroIsCertainOfThePatchOrigin) {
  const auto likelihood = make_lattice_likelihood("exact", plume::PlumeParams{}, 1);
  const Posterior post = lattice_prior(likelihood, {5, 7}, Observation::lattice_hit(-1), 0);
  EXPECT_EQ(post.live_cells(), 1u);
  EXPECT_DOUBLE_EQ(post.mass({6, 6}), 1.0);
  EXPECT_EQ(post.entropy_nats(), 0.0);
}

// --- Posterior operations -----------------------------------------------------------------

std::shared_ptr<const Likelihood> small_exact() {
  return make_lattice_likelihood("exact", plume::PlumeParams{}, 12);
}

TEST(Posterior, StartsUniformOverItsBox) {
  const SiteBox box{{-2, 1}, {3, 4}};
  const Posterior post(small_exact(), box);
  EXPECT_EQ(post.live_cells(), 24u);
  EXPECT_DOUBLE_EQ(post.mass({0, 2}), 1.0 / 24.0);
  EXPECT_EQ(post.mass({4, 2}), 0.0);
  EXPECT_NEAR(post.entropy_nats(), std::log(24.0), 1e-14);
  const auto m = post.mean();
  EXPECT_NEAR(m[0], 0.5, 1e-14);
  EXPECT_NEAR(m[1], 2.5, 1e-14);
  EXPECT_EQ(post.live_box().lo, box.lo);
  EXPECT_EQ(post.live_box().hi, box.hi);
  expect_invariants(post);
}

TEST(Posterior, MapBreaksTiesTowardTheLowestStorageOrder) {
  Posterior post(small_exact(), SiteBox{{-2, 1}, {3, 4}});
  EXPECT_EQ(post.map_site(), (Site{-2, 1}));  // all tied: the first row, its first column
  post.exclude({-2, 1});
  EXPECT_EQ(post.map_site(), (Site{-1, 1}));
  // With row y = 1 gone the tie is over the next row.
  for (int x = -2; x <= 3; ++x) post.exclude({x, 1});
  EXPECT_EQ(post.map_site(), (Site{-2, 2}));
}

TEST(Posterior, ExcludeZeroesTheSiteAndRenormalisesTheRest) {
  Posterior post(small_exact(), SiteBox{{0, 0}, {1, 1}});
  post.exclude({1, 1});
  EXPECT_EQ(post.mass({1, 1}), 0.0);
  EXPECT_DOUBLE_EQ(post.mass({0, 0}), 1.0 / 3.0);
  EXPECT_EQ(post.live_cells(), 3u);
  post.exclude({5, 5});  // outside the box: nothing to do
  EXPECT_EQ(post.live_cells(), 3u);
  expect_invariants(post);
}

TEST(Posterior, RefusesToExcludeItsOnlyLiveCellAndStaysUnchanged) {
  Posterior post(small_exact(), SiteBox{{0, 0}, {0, 1}});
  post.exclude({0, 0});
  const Eigen::ArrayXd before = rows_of(post, post.weights());
  EXPECT_THROW(post.exclude({0, 1}), std::domain_error);
  EXPECT_TRUE((rows_of(post, post.weights()) == before).all());
  EXPECT_DOUBLE_EQ(post.mass({0, 1}), 1.0);
  expect_invariants(post);
}

TEST(Posterior, TheVisitedSiteLosesItsMassOnEveryUpdate) {
  Posterior post(small_exact(), SiteBox{{-3, 0}, {3, 5}});
  post.update({0, 3}, Observation::nothing());
  EXPECT_EQ(post.mass({0, 3}), 0.0);
  expect_invariants(post);
}

TEST(Posterior, AHitSeenUpwindOfARowRulesTheWholeRowOut) {
  Posterior post(small_exact(), SiteBox{{-3, 0}, {3, 5}});
  post.update({0, 3}, Observation::lattice_hit(0));
  const SiteBox live = post.live_box();
  EXPECT_EQ(live.hi.y, 2);  // the cone of P = (0, 2)
  expect_in_cones(post, {{0, 2}});
  expect_invariants(post);
}

TEST(Posterior, AnImpossibleObservationThrowsAndLeavesThePosteriorUnchanged) {
  const auto likelihood = small_exact();
  Posterior post = lattice_prior(likelihood, {0, 8}, Observation::lattice_hit(0), 6);
  post.update({1, 8}, Observation::nothing());
  const Eigen::ArrayXd weights = rows_of(post, post.weights());
  const auto segments = post.segments();
  const double scale = post.scale();
  const auto expect_unchanged = [&] {
    EXPECT_TRUE((rows_of(post, post.weights()) == weights).all());
    EXPECT_EQ(post.scale(), scale);
    ASSERT_EQ(post.segments().size(), segments.size());
    for (std::size_t r = 0; r < segments.size(); ++r) {
      EXPECT_EQ(post.segments()[r].lo, segments[r].lo);
      EXPECT_EQ(post.segments()[r].hi, segments[r].hi);
    }
  };
  // Far crosswind every live cell lies outside the cone a hit there would need.
  try {
    post.update({30, 8}, Observation::lattice_hit(0));
    FAIL() << "an impossible hit was accepted";
  } catch (const std::domain_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("probability 0"));
  }
  expect_unchanged();
  // Upwind of every live cell no patch of theirs can be seen.
  EXPECT_THROW(post.update({0, 0}, Observation::lattice_hit(1)), std::domain_error);
  expect_unchanged();
  // An observation the lattice cannot produce at all.
  EXPECT_THROW(post.update({0, 8}, Observation::hit_count(3)), std::invalid_argument);
  expect_unchanged();
  expect_invariants(post);
}

TEST(Posterior, PredictiveAtTheOnlyLiveCellIsFoundForCertain) {
  const auto likelihood = make_lattice_likelihood("exact", plume::PlumeParams{}, 1);
  const Posterior post = lattice_prior(likelihood, {5, 7}, Observation::lattice_hit(0), 0);
  const Predictive p = post.predictive({5, 6});
  EXPECT_DOUBLE_EQ(p.found, 1.0);
  for (double q : p.outcome) EXPECT_EQ(q, 0.0);
  // One row below, the source's own patch is seen with the lattice's law of one step.
  const Predictive below = post.predictive({5, 7});
  EXPECT_EQ(below.found, 0.0);
  EXPECT_NEAR(below.outcome[2], 1.0 / 3.0, 1e-15);
  EXPECT_EQ(below.outcome[1], 0.0);
  EXPECT_NEAR(below.outcome[0], 2.0 / 3.0, 1e-15);
}

// --- A million misses -------------------------------------------------------------------

// After n misses the posterior is prior x prod_t P(nothing | r_t - s), which the test
// evaluates in log space (no under- or overflow). Each of the n multiplications rounds
// once (relative error <= eps / 2), so a weight drifts by at most n eps / 2 relative;
// the bound below is twice that. The raw total is only kept above 1e-200, so a cell whose
// mass is below ~1e-108 may be held as a subnormal (fewer digits) or have reached 0: an
// absolute 1e-100 covers those.
void run_million_misses(const std::vector<Site>& path, int repeats) {
  const auto likelihood = make_lattice_likelihood("gauss", plume::PlumeParams{}, 6);
  const Site start{0, 7};
  Posterior post = lattice_prior(likelihood, start, Observation::lattice_hit(0), 5);
  std::map<Site, double> log_w;
  for (int y = post.box().lo.y; y <= post.box().hi.y; ++y) {
    for (int x = post.box().lo.x; x <= post.box().hi.x; ++x) {
      const double m = post.mass({x, y});
      if (m > 0.0) log_w[{x, y}] = std::log(m);
    }
  }
  (void)post.log_weights();  // keep the log-posterior too, through every renormalisation
  long n = 0;
  for (int rep = 0; rep < repeats; ++rep) {
    for (const Site r : path) {
      post.update(r, Observation::nothing());
      ++n;
    }
  }
  for (auto& [s, lw] : log_w) {
    double per_pass = 0.0;
    for (const Site r : path) per_pass += std::log(likelihood->probability_at_offset(0, r - s));
    lw += repeats * per_pass;
  }
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& [s, lw] : log_w) top = std::max(top, lw);
  double sum = 0.0;
  for (const auto& [s, lw] : log_w) sum += std::exp(lw - top);
  const double bound = static_cast<double>(n) * std::numeric_limits<double>::epsilon();
  for (const auto& [s, lw] : log_w) {
    const double expected = std::exp(lw - top) / sum;
    EXPECT_NEAR(post.mass(s), expected, bound * expected + 1e-100) << s;
  }
  expect_invariants(post);
  // The raw total stays within [1e-200, 1e200], so every normal weight has |log w| < 710;
  // the drift bound of expect_log_weights with that magnitude is loose (the logs are
  // resynchronised at every renormalisation) but rigorous.
  expect_log_weights(post, n, 1000.0);
  const double h = post.entropy_nats();
  EXPECT_GE(h, 0.0);
  EXPECT_LE(h, std::log(static_cast<double>(post.live_cells())));
  // The raw weights are renormalised, never left to under- or overflow.
  const double raw = rows_of(post, post.weights()).sum();
  EXPECT_GE(raw, 1e-200);
  EXPECT_LE(raw, 1e200);
}

TEST(Posterior, AMillionMissesAtAFixedSiteLeaveItFiniteAndNormalised) {
  run_million_misses({{0, 7}}, 1'000'000);
}

TEST(Posterior, AMillionMissesAlongACrosswindSweepLeaveItFiniteAndNormalised) {
  run_million_misses({{-1, 7}, {0, 7}, {1, 7}, {2, 7}, {1, 7}, {0, 7}, {-1, 7}, {-2, 7}}, 125'000);
}

TEST(Posterior, RefusesAnEmptyBoxOrNoLikelihood) {
  EXPECT_THROW(Posterior(small_exact(), SiteBox{{1, 0}, {0, 3}}), std::invalid_argument);
  EXPECT_THROW(Posterior(nullptr, SiteBox{{0, 0}, {1, 1}}), std::invalid_argument);
}

// --- Rows stored with zero margins ---------------------------------------------------------

// Everything a posterior says, compared exactly: margins move rows in storage and keep
// every row at the same offset within a vector, so no value and no rounding may differ.
void expect_identical(const Posterior& a, const Posterior& b, Site searcher, const std::string& where) {
  ASSERT_EQ(a.segments().size(), b.segments().size()) << where;
  for (std::size_t r = 0; r < a.segments().size(); ++r) {
    EXPECT_EQ(a.segments()[r].lo, b.segments()[r].lo) << where << " row " << r;
    EXPECT_EQ(a.segments()[r].hi, b.segments()[r].hi) << where << " row " << r;
    EXPECT_EQ(a.row_sums()[r], b.row_sums()[r]) << where << " row " << r;
    EXPECT_EQ(a.row_w_log_w()[r], b.row_w_log_w()[r]) << where << " row " << r;
  }
  EXPECT_TRUE((rows_of(a, a.weights()) == rows_of(b, b.weights())).all()) << where;
  EXPECT_TRUE((rows_of(a, a.log_weights()) == rows_of(b, b.log_weights())).all()) << where;
  EXPECT_EQ(a.scale(), b.scale()) << where;
  EXPECT_EQ(a.entropy_nats(), b.entropy_nats()) << where;
  EXPECT_EQ(a.total(), b.total()) << where;
  EXPECT_EQ(a.map_site(), b.map_site()) << where;
  EXPECT_EQ(a.mean(), b.mean()) << where;
  EXPECT_EQ(a.live_cells(), b.live_cells()) << where;
  const Predictive pa = a.predictive(searcher);
  const Predictive pb = b.predictive(searcher);
  EXPECT_EQ(pa.found, pb.found) << where;
  EXPECT_EQ(pa.outcome, pb.outcome) << where;
}

TEST(Posterior, RowMarginsChangeNoValueAndNoSum) {
  {  // Isotropic: an odd width, so that the rows start at every offset within a vector.
    plume::IsotropicParams params;
    params.dims = 2;
    params.lambda = 1.0;
    params.intensity = 2.0;
    params.grid_size = 23;
    const plume::IsotropicWorld world(params);
    const auto likelihood = make_isotropic_likelihood(world.params());
    const SiteBox box = isotropic_grid_box(world.params());
    Posterior plain(likelihood, box);
    Posterior padded(likelihood, box, 16);
    EXPECT_EQ(padded.row_margin(), 16);
    EXPECT_EQ(padded.row_stride(), box.width() + 32);
    (void)plain.log_weights();
    (void)padded.log_weights();
    plume::Rng rng(21);
    Site r{(box.lo.x + box.hi.x) / 2, (box.lo.y + box.hi.y) / 2, 0};
    const plume::Site source{r.x + 3, r.y - 4, 0};
    for (int step = 0; step < 60; ++step) {
      const plume::Observation o = world.observe(source, r, rng);
      plain.update(r, o);
      padded.update(r, o);
      expect_invariants(padded);
      expect_identical(plain, padded, r, "isotropic step " + std::to_string(step));
      const auto moves = world.moves();
      Site next = world.apply(r, moves[static_cast<std::size_t>(step * 7 + 3) % moves.size()]);
      r = next == source ? r : next;
    }
  }
  {  // The lattice: rows ruled out whole, a scale-free row weighting, an exclusion.
    const auto likelihood = make_lattice_likelihood("gauss", plume::PlumeParams{}, 12);
    const Site start{0, 11};
    const Posterior seed = lattice_prior(likelihood, start, Observation::lattice_hit(0), 10);
    Posterior plain(likelihood, seed.box());
    Posterior padded(likelihood, seed.box(), 8);
    std::vector<double> factors;
    for (std::size_t row = 0; row < plain.segments().size(); ++row) factors.push_back(1.0 / (1.0 + row));
    plain.weight_rows(factors);
    padded.weight_rows(factors);
    (void)plain.log_weights();
    (void)padded.log_weights();
    const std::vector<std::pair<Site, Observation>> path{
        {start, Observation::lattice_hit(0)},      {{1, 11}, Observation::nothing()},
        {{1, 10}, Observation::nothing()},         {{0, 10}, Observation::lattice_hit(-1)},
        {{0, 9}, Observation::nothing()},          {{-1, 9}, Observation::nothing()}};
    for (std::size_t step = 0; step < path.size(); ++step) {
      plain.update(path[step].first, path[step].second);
      padded.update(path[step].first, path[step].second);
      expect_invariants(padded);
      expect_identical(plain, padded, path[step].first, "lattice step " + std::to_string(step));
    }
    const Site map = plain.map_site();
    plain.exclude(map);
    padded.exclude(map);
    expect_invariants(padded);
    expect_identical(plain, padded, map, "after excluding " + plume::to_string(map));
  }
}

TEST(Posterior, RefusesAMarginThatIsNegativeOrNotAWholeNumberOfVectors) {
  EXPECT_THROW(Posterior(small_exact(), SiteBox{{0, 0}, {3, 3}}, -8), std::invalid_argument);
  EXPECT_THROW(Posterior(small_exact(), SiteBox{{0, 0}, {3, 3}}, 5), std::invalid_argument);
  EXPECT_NO_THROW(Posterior(small_exact(), SiteBox{{0, 0}, {3, 3}}, Posterior::kMarginMultiple));
}

TEST(Posterior, RowIndexFollowsStorageOrder) {
  const Posterior post(small_exact(), SiteBox{{0, 2, -1}, {3, 4, 0}});
  EXPECT_EQ(post.row_index(2, -1), 0u);
  EXPECT_EQ(post.row_index(4, -1), 2u);
  EXPECT_EQ(post.row_index(2, 0), 3u);
  EXPECT_THROW(post.row_index(5, 0), std::out_of_range);
}

}  // namespace
}  // namespace olfsearch::inference
