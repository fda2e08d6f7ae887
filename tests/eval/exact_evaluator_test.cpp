// SPDX-License-Identifier: BSD-3-Clause
// The exact evaluator against two independent oracles.
//
// Brute force: for tiny starts (y0 <= 6) every contact pattern is enumerated, running the
// policy objects themselves (cloned at every branch) through the episode loop's order
// (act, move, found / stranded, observe), each branch weighted by the exact sampler's
// probabilities. The law it adds up is the law of the episode by definition; the exact
// evaluator must give the same pmf, P(found) and P(miss) to rounding (1e-12).
//
// Monte Carlo: the evaluator's episodes from several starts. Their mean over n found
// episodes must lie within 3 standard errors sigma / sqrt(n) of the exact mean, with
// sigma the exact standard deviation (the brief's criterion; a correct evaluator fails one
// such check with probability 0.27%). The empirical CDF must pass the Kolmogorov-Smirnov
// test against the exact CDF at significance 1e-3: sqrt(n) D below 1.949, the
// Kolmogorov distribution's 0.999 quantile (for a discrete law the test is conservative,
// so a correct evaluator fails it with probability below 1e-3). The miss count must lie
// within z(1e-3) binomial standard errors of n P(miss).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "eval/evaluator.hpp"
#include "eval/exact_evaluator.hpp"
#include "eval/scenario.hpp"
#include "plume/lattice_world.hpp"
#include "policies/registry.hpp"
#include "tests/support/statistics.hpp"

namespace olfsearch::eval {
namespace {

struct Enumerated {
  std::vector<long double> pmf;
  long double found = 0;
  long double missed = 0;
  long double beyond = 0;  // still searching at tmax
};

class Enumeration {
 public:
  Enumeration(const plume::LatticeWorld& world, long tmax) : world_(world), tmax_(tmax) {
    out_.pmf.assign(static_cast<std::size_t>(tmax) + 1, 0.0L);
  }

  Enumerated run(const policies::Policy& prototype) {
    const plume::Site r0 = world_.start();
    for (int dx = -1; dx <= 1; ++dx) {
      const long double p = world_.sampler().direction_probability(r0 - plume::Site{}, dx);
      if (p == 0) continue;
      auto policy = prototype.clone();
      const plume::Observation contact = plume::Observation::lattice_hit(dx);
      policy->reset({&world_, r0, contact, 0});
      branch(*policy, r0, contact, 0, p);
    }
    return out_;
  }

 private:
  void branch(const policies::Policy& state, plume::Site position, plume::Observation seen, long step, long double p) {
    const auto policy = state.clone();
    policies::Knowledge k;
    k.world = &world_;
    k.position = position;
    k.observation = seen;
    k.step = step;
    const policies::Decision d = policy->act(k);
    if (d.give_up) {
      out_.missed += p;
      return;
    }
    const plume::Site next = world_.apply(position, d.move);
    ++step;
    if (next == plume::Site{}) {
      out_.pmf[static_cast<std::size_t>(step)] += p;
      out_.found += p;
      return;
    }
    if (!world_.can_reach({}, next)) {
      out_.missed += p;
      return;
    }
    if (step >= tmax_) {
      out_.beyond += p;
      return;
    }
    const plume::Offset d_source = next - plume::Site{};
    const long double h = world_.sampler().hit_probability(d_source);
    if (h < 1) branch(*policy, next, plume::Observation::nothing(), step, p * (1 - h));
    if (h == 0) return;
    for (int dx = -1; dx <= 1; ++dx) {
      const long double q = h * world_.sampler().direction_probability(d_source, dx);
      if (q > 0) branch(*policy, next, plume::Observation::lattice_hit(dx), step, p * q);
    }
  }

  const plume::LatticeWorld& world_;
  long tmax_;
  Enumerated out_;
};

plume::PlumeParams wind(double pl, double p0, double pr, double decay = 0.0) {
  plume::PlumeParams w;
  w.p_left = pl;
  w.p_stay = p0;
  w.p_right = pr;
  w.decay = decay;
  return w;
}

// Returns the number of distinct search times the enumeration found, so that a caller can
// check that its case is not trivial.
long expect_enumeration_agrees(const std::string& spec, const plume::PlumeParams& w, plume::Site start, long tmax) {
  const plume::LatticeWorld world(w, start);
  const auto policy = policies::builtin_registry().create(spec);
  const Enumerated brute = Enumeration(world, tmax).run(*policy);
  // Both recursions of the sweeps (passive has one): each must give the enumeration's law.
  for (const ExactMethod method : {ExactMethod::row_sweep, ExactMethod::per_contact}) {
    ExactOptions options;
    options.tmax = tmax;
    options.cut = 0;
    options.hit_floor = 0;
    options.method = method;
    const ExactLaw exact = exact_law(*policy, world, options);
    const std::string where = spec + " from " + plume::to_string(start) + " (" + to_string(method) + ")";
    // The enumeration itself: its branches carry all the probability.
    EXPECT_NEAR(static_cast<double>(brute.found + brute.missed + brute.beyond), 1.0, 1e-12) << where;
    EXPECT_EQ(exact.pmf.size(), brute.pmf.size()) << where;
    if (exact.pmf.size() != brute.pmf.size()) return 0;
    // The row sweep's rounding bound must lie below the 1e-12 this comparison allows.
    EXPECT_LT(static_cast<double>(exact.rounding), 1e-13) << where;
    for (std::size_t t = 0; t < brute.pmf.size(); ++t) {
      EXPECT_NEAR(exact.pmf[t], static_cast<double>(brute.pmf[t]), 1e-12) << where << ", t = " << t;
    }
    EXPECT_EQ(exact.unresolved, 0.0L) << where;
    if (brute.beyond == 0) {
      // Every episode ended by tmax: the totals and moments are complete in the enumeration.
      long double sum = 0;
      long double square = 0;
      for (std::size_t t = 0; t < brute.pmf.size(); ++t) {
        sum += t * brute.pmf[t];
        square += static_cast<long double>(t) * t * brute.pmf[t];
      }
      EXPECT_NEAR(static_cast<double>(exact.found), static_cast<double>(brute.found), 1e-12) << where;
      EXPECT_NEAR(static_cast<double>(exact.missed), static_cast<double>(brute.missed), 1e-12) << where;
      EXPECT_NEAR(static_cast<double>(exact.time_sum), static_cast<double>(sum), 1e-10) << where;
      EXPECT_NEAR(static_cast<double>(exact.time_square_sum), static_cast<double>(square), 1e-8) << where;
    } else {
      // Passive may wait past any horizon: what the enumeration left open is what the exact
      // law puts beyond tmax (passive never gives up; with decay it can wait forever).
      EXPECT_NEAR(static_cast<double>(exact.beyond_tmax() + exact.missed),
                  static_cast<double>(brute.beyond + brute.missed), 1e-12)
          << where;
    }
  }
  return std::count_if(brute.pmf.begin(), brute.pmf.end(), [](long double p) { return p > 0; });
}

TEST(ExactEvaluator, ConeMatchesEveryContactPatternEnumerated) {
  for (const plume::Site start : {plume::Site{0, 1}, plume::Site{1, 2}, plume::Site{0, 3}, plume::Site{-2, 4},
                                  plume::Site{0, 5}, plume::Site{3, 5}, plume::Site{0, 6},
                                  plume::Site{-4, 6}}) {
    expect_enumeration_agrees("cone", {}, start, 60);
  }
  EXPECT_GT(expect_enumeration_agrees("cone", {}, {1, 6}, 60), 15) << "the enumeration must span many times";
}

TEST(ExactEvaluator, PrunedMatchesEveryContactPatternEnumeratedWithBothSweepDirections) {
  // Starts left and right of the axis make the first rows sweep in both directions.
  for (const char* spec : {"pruned:p_c=0.1", "pruned:p_c=0.2", "pruned:p_c=0.3"}) {
    for (const plume::Site start : {plume::Site{0, 4}, plume::Site{2, 5}, plume::Site{-2, 5}, plume::Site{1, 6}}) {
      expect_enumeration_agrees(spec, {}, start, 80);
    }
  }
  EXPECT_GT(expect_enumeration_agrees("pruned:p_c=0.1", {}, {-1, 6}, 80), 5) << "the enumeration must span many times";
}

TEST(ExactEvaluator, SweepsMatchTheEnumerationUnderDriftAndDecay) {
  const plume::PlumeParams drifting = wind(0.15, 0.35, 0.5, 0.05);
  for (const char* spec : {"cone", "pruned:p_c=0.15"}) {
    for (const plume::Site start : {plume::Site{1, 4}, plume::Site{3, 5}, plume::Site{-1, 5}}) {
      expect_enumeration_agrees(spec, drifting, start, 80);
    }
  }
}

TEST(ExactEvaluator, PassiveMatchesEveryContactPatternUpToTheHorizon) {
  for (const plume::Site start : {plume::Site{0, 2}, plume::Site{1, 3}, plume::Site{-2, 3}}) {
    expect_enumeration_agrees("passive", {}, start, 16);
  }
  expect_enumeration_agrees("passive", wind(0.2, 0.3, 0.5, 0.1), {1, 3}, 16);
}

TEST(ExactEvaluator, MassIsConservedAndTheCutBoundsEveryNumber) {
  const auto policy = policies::builtin_registry().create("cone");
  ExactOptions exact_options;
  exact_options.tmax = 2000;
  exact_options.cut = 0;
  exact_options.hit_floor = 0;
  ExactOptions cut_options = exact_options;
  cut_options.cut = 1e-6L;
  const plume::Site start{4, 40};
  const ExactLaw exact = exact_law(*policy, plume::PlumeParams{}, start, exact_options);
  const ExactLaw cut = exact_law(*policy, plume::PlumeParams{}, start, cut_options);
  EXPECT_NEAR(static_cast<double>(exact.found + exact.missed + exact.unresolved), 1.0, 1e-14);
  EXPECT_NEAR(static_cast<double>(cut.found + cut.missed + cut.unresolved), 1.0, 1e-14);
  EXPECT_NEAR(static_cast<double>(exact.found), 1.0, 1e-14) << "cone never misses";
  ASSERT_GT(cut.unresolved, 0.0L) << "a cut of 1e-6 must drop something here, or this test checks nothing";
  EXPECT_LT(cut.cost.contact_sites, exact.cost.contact_sites);
  const long double u = cut.unresolved;
  EXPECT_LE(cut.found, exact.found + 1e-15L);
  EXPECT_GE(cut.found + u, exact.found - 1e-15L);
  for (std::size_t t = 0; t < exact.pmf.size(); ++t) {
    ASSERT_LE(cut.pmf[t], exact.pmf[t] + 1e-15) << t;
    ASSERT_GE(cut.pmf[t] + static_cast<double>(cut.pmf_unresolved), exact.pmf[t] - 1e-15) << t;
  }
  EXPECT_LE(cut.mean_lower(), exact.mean() + 1e-9);
  EXPECT_GE(cut.mean_upper(), exact.mean() - 1e-9);
  EXPECT_LE(cut.time_sum, exact.time_sum + 1e-12L);
  EXPECT_GE(cut.time_sum + u * cut.time_bound, exact.time_sum);
}

TEST(ExactEvaluator, TheHitFloorBoundsWhatItIgnoresOnBothSides) {
  const auto policy = policies::builtin_registry().create("pruned:p_c=0.01");
  ExactOptions exact_options;
  exact_options.tmax = 3000;
  exact_options.cut = 0;
  exact_options.hit_floor = 0;
  ExactOptions floor_options = exact_options;
  floor_options.hit_floor = 1e-4;
  const plume::Site start{-7, 45};
  const ExactLaw exact = exact_law(*policy, plume::PlumeParams{}, start, exact_options);
  const ExactLaw floored = exact_law(*policy, plume::PlumeParams{}, start, floor_options);
  EXPECT_EQ(exact.skipped, 0.0L);
  const long double s = floored.skipped;
  ASSERT_GT(s, 0.0L) << "a floor of 1e-4 must pass some possible contacts here";
  ASSERT_GT(std::abs(static_cast<double>(floored.found - exact.found)), 0.0) << "the floor changes nothing here";
  EXPECT_LE(std::abs(static_cast<double>(floored.found - exact.found)), static_cast<double>(s));
  EXPECT_LE(std::abs(static_cast<double>(floored.missed - exact.missed)), static_cast<double>(s));
  EXPECT_LE(std::abs(static_cast<double>(floored.time_sum - exact.time_sum)), static_cast<double>(s * floored.time_bound));
  for (std::size_t t = 0; t < exact.pmf.size(); ++t) {
    ASSERT_LE(std::abs(floored.pmf[t] - exact.pmf[t]), static_cast<double>(s) + 1e-15) << t;
  }
  EXPECT_LE(floored.mean_lower(), exact.mean() + 1e-9);
  EXPECT_GE(floored.mean_upper(), exact.mean() - 1e-9);
}

// The trim drops the thin tails of every vertex's arrival-time pmf; each dropped piece
// only removes nonnegative terms from the pmf of T, and the pieces are counted once in
// pmf_unresolved, so the trimmed pmf must lie below the untrimmed one and within
// pmf_unresolved of it at every t (and so must P(T <= t, found)); the moments and
// P(found), P(miss) must not move at all (the trim touches only the pmf).
void expect_trim_within_its_bound(const std::string& spec, plume::Site start, long double trim, long tmax) {
  const auto policy = policies::builtin_registry().create(spec);
  ExactOptions full_options;
  full_options.tmax = tmax;
  full_options.pmf_trim = 0;
  ExactOptions trim_options = full_options;
  trim_options.pmf_trim = trim;
  const ExactLaw full = exact_law(*policy, plume::PlumeParams{}, start, full_options);
  const ExactLaw trimmed = exact_law(*policy, plume::PlumeParams{}, start, trim_options);
  const std::string where = spec + " from " + plume::to_string(start) + ", trim " + std::to_string(double(trim));
  ASSERT_GT(trimmed.cost.trimmed_entries, 0) << where << ": the trim must drop something, or this checks nothing";
  const long double bound = trimmed.pmf_unresolved - full.pmf_unresolved;
  ASSERT_GT(bound, 0.0L) << where;
  EXPECT_EQ(trimmed.found, full.found) << where;
  EXPECT_EQ(trimmed.missed, full.missed) << where;
  EXPECT_EQ(trimmed.time_sum, full.time_sum) << where;
  EXPECT_EQ(trimmed.time_square_sum, full.time_square_sum) << where;
  ASSERT_EQ(trimmed.pmf.size(), full.pmf.size()) << where;
  long double full_cdf = 0;
  long double trimmed_cdf = 0;
  double largest = 0;
  for (std::size_t t = 0; t < full.pmf.size(); ++t) {
    // 1e-15: the double rounding of the pmf's own sums (entries below 1).
    ASSERT_LE(trimmed.pmf[t], full.pmf[t] + 1e-15) << where << ", t = " << t;
    ASSERT_GE(trimmed.pmf[t] + static_cast<double>(bound), full.pmf[t] - 1e-15) << where << ", t = " << t;
    full_cdf += full.pmf[t];
    trimmed_cdf += trimmed.pmf[t];
    ASSERT_LE(trimmed_cdf, full_cdf + 1e-13L) << where << ", t = " << t;
    ASSERT_GE(trimmed_cdf + bound, full_cdf - 1e-13L) << where << ", t = " << t;
    largest = std::max(largest, std::abs(trimmed.pmf[t] - full.pmf[t]));
  }
  EXPECT_GT(largest, 0.0) << where << ": the trimmed pmf must differ somewhere";
  for (const double q : {0.1, 0.5, 0.9}) {
    if (trimmed.quantile_is_exact(q)) {
      EXPECT_EQ(trimmed.quantile(q), full.quantile(q)) << where << ", q = " << q;
    }
  }
  EXPECT_TRUE(trimmed.quantile_is_exact(0.5)) << where << ": a trim this small must leave the median exact";
}

TEST(ExactEvaluator, TheTrimmedPmfLiesWithinItsBoundOfTheUntrimmedOne) {
  // A coarse trim (1e-6) so that the difference is visible, and the default one.
  for (const long double trim : {1e-6L, ExactOptions{}.pmf_trim}) {
    expect_trim_within_its_bound("cone", {0, 30}, trim, 600);
    expect_trim_within_its_bound("cone", {6, 30}, trim, 700);
    expect_trim_within_its_bound("pruned:p_c=0.03", {-4, 30}, trim, 600);
    expect_trim_within_its_bound("passive", {1, 12}, trim, 3000);
  }
}

TEST(ExactEvaluator, TheDefaultTrimCostsLessThanTheFullSupport) {
  // What the trim is for: fewer pmf entries carried per contact at the same horizon.
  const auto policy = policies::builtin_registry().create("cone");
  ExactOptions full_options;
  full_options.tmax = 900;
  full_options.pmf_trim = 0;
  const ExactLaw full = exact_law(*policy, plume::PlumeParams{}, {0, 40}, full_options);
  const ExactLaw trimmed = exact_law(*policy, plume::PlumeParams{}, {0, 40}, ExactOptions{.tmax = 900});
  EXPECT_LT(trimmed.cost.peak_megabytes, full.cost.peak_megabytes);
  EXPECT_LT(static_cast<double>(trimmed.pmf_unresolved), 1e-9);
  EXPECT_EQ(trimmed.median(), full.median());
}

TEST(ExactEvaluator, RefusesATrimOutsideTheUnitInterval) {
  for (const long double trim : {-1e-3L, 1.0L, 2.0L}) {
    ExactOptions o;
    o.pmf_trim = trim;
    EXPECT_THROW(o.validate(), std::invalid_argument);
  }
}

struct MonteCarloCase {
  std::string spec;
  plume::PlumeParams wind;
  plume::Site start;
};

void expect_monte_carlo_agrees(const MonteCarloCase& c, std::uint64_t episodes) {
  const auto policy = policies::builtin_registry().create(c.spec);
  ExactOptions options;
  options.cut = 0;
  ExactLaw law = exact_law(*policy, c.wind, c.start, options);
  options.tmax = default_tmax(law);
  law = exact_law(*policy, c.wind, c.start, options);
  const std::string where = c.spec + " from " + plume::to_string(c.start);

  LatticeScenarioConfig config;
  config.wind = c.wind;
  config.start = c.start;
  config.max_steps = 100 * options.tmax;
  EvaluatorOptions eo;
  eo.seed = 20261218;
  eo.threads = 2;
  const Evaluation e = evaluate(make_lattice_scenario(config), *policy, episodes, eo);
  std::vector<long> times;
  std::uint64_t misses = 0;
  for (const EpisodeRecord& r : e.records) {
    if (r.found()) {
      times.push_back(r.steps);
    } else {
      ++misses;
    }
  }
  const double n = static_cast<double>(episodes);
  const double p_miss = law.miss_rate();
  const double z = testing::z_quantile(1e-3);
  EXPECT_LE(std::abs(static_cast<double>(misses) - n * p_miss), z * std::sqrt(n * p_miss * (1 - p_miss)) + 1e-9)
      << where << ": " << misses << " misses, exact P(miss) = " << p_miss;
  ASSERT_GT(times.size(), 100u) << where;
  const double found = static_cast<double>(times.size());
  double mean = 0;
  for (const long t : times) mean += static_cast<double>(t);
  mean /= found;
  EXPECT_LE(std::abs(mean - law.mean()), 3.0 * law.std() / std::sqrt(found))
      << where << ": Monte Carlo mean " << mean << ", exact " << law.mean();
  // Kolmogorov-Smirnov distance between the found times' empirical CDF and the exact one.
  std::vector<double> counts(law.pmf.size() + 1, 0.0);
  long beyond = 0;
  for (const long t : times) {
    if (t < static_cast<long>(law.pmf.size())) {
      counts[static_cast<std::size_t>(t)] += 1;
    } else {
      ++beyond;
    }
  }
  double empirical = 0;
  double distance = 0;
  for (std::size_t t = 0; t < law.pmf.size(); ++t) {
    empirical += counts[t] / found;
    distance = std::max(distance, std::abs(empirical - law.cdf(static_cast<long>(t))));
  }
  EXPECT_LT(std::sqrt(found) * distance, 1.949) << where << ": KS distance " << distance << " over " << found;
  EXPECT_LE(static_cast<double>(beyond), 0.01 * found) << where << ": the pmf's horizon must hold the law";
}

TEST(ExactEvaluator, AgreesWithMonteCarloOfTheEvaluatorAtSeveralStarts) {
  const plume::PlumeParams drifting = wind(0.25, 0.35, 0.4, 0.01);
  for (const MonteCarloCase& c : {MonteCarloCase{"cone", {}, {0, 40}}, MonteCarloCase{"cone", {}, {10, 40}},
                                  MonteCarloCase{"pruned:p_c=0.03", {}, {0, 60}},
                                  MonteCarloCase{"pruned:p_c=0.01", {}, {-6, 50}},
                                  MonteCarloCase{"pruned:p_c=0.02", drifting, {5, 40}},
                                  MonteCarloCase{"passive", {}, {0, 20}}, MonteCarloCase{"passive", {}, {4, 20}}}) {
    expect_monte_carlo_agrees(c, 4000);
  }
}

}  // namespace
}  // namespace olfsearch::eval
