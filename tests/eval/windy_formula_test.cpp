// SPDX-License-Identifier: BSD-3-Clause
// The windy formula as the likelihood of the filament plume and of recorded movies
// (eval/windy_formula.hpp): its defaults are the world's own values, its outcomes the
// world's hit counts, its tables turn with the wind, bad values are refused with a message
// naming them, and a scenario built with it is written and read back.

#include "eval/windy_formula.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <unistd.h>

#include <boost/math/distributions/binomial.hpp>

#include "eval/evaluator.hpp"
#include "eval/filament_scenario.hpp"
#include "eval/movie_scenario.hpp"
#include "tests/eval/small_plumes.hpp"
#include "plume/filament_movie.hpp"
#include "plume/filament_world.hpp"
#include "plume/isotropic_model.hpp"
#include "plume/movie_file.hpp"
#include "plume/movie_world.hpp"
#include "policies/registry.hpp"

namespace olfsearch::eval {
namespace {

FilamentScenarioConfig small() {
  FilamentScenarioConfig c = small_filament();
  c.max_steps = 100;
  c.belief.windy = WindyFormula{};
  return c;
}

WindyFormula resolved_on(const plume::FilamentParams& p) {
  WindyFormula f;
  f.resolve(filament_windy_defaults(p));
  return f;
}

TEST(WindyFormula, TakesTheFilamentWorldsDeclaredTransportReleaseRateAndLifetimeByDefault) {
  const plume::FilamentParams p;
  const WindyValues v = resolved_on(p).used();
  EXPECT_DOUBLE_EQ(v.diffusivity, p.crosswind_diffusivity());
  EXPECT_DOUBLE_EQ(v.wind_speed, p.wind_speed);
  EXPECT_DOUBLE_EQ(v.emission, p.release_rate);
  EXPECT_DOUBLE_EQ(v.lifetime, p.puff_lifetime);
  EXPECT_DOUBLE_EQ(v.agent_size, p.cell_size / 2.0);
  // In cells and steps, V_bar = V / D is the world's declared transport's.
  const auto world = make_filament_world(small());
  const plume::Transport t = *world->transport();
  const plume::WindyParams w = resolved_on(p).params(filament_windy_frame(p), p.hit_levels);
  EXPECT_NEAR(w.v_bar, t.wind_speed / t.diffusivity, 1e-12);
  EXPECT_NEAR(w.tau_bar, t.wind_speed * t.wind_speed * (p.puff_lifetime / p.time_step()) / t.diffusivity, 1e-9);
  EXPECT_DOUBLE_EQ(w.r_bar, p.release_rate * p.time_step());
  EXPECT_DOUBLE_EQ(w.dx_over_a, 2.0);
  EXPECT_EQ(w.kernel, plume::WindyKernel::two_d);
}

TEST(WindyFormula, TheFactorsMultiplyTheResolvedValues) {
  const plume::FilamentParams p;
  WindyFormula f = resolved_on(p);
  f.factors = {.diffusivity = 4.0, .wind_speed = 0.5, .emission = 0.25};
  const WindyValues v = f.used();
  EXPECT_DOUBLE_EQ(v.diffusivity, 4.0 * p.crosswind_diffusivity());
  EXPECT_DOUBLE_EQ(v.wind_speed, 0.5 * p.wind_speed);
  EXPECT_DOUBLE_EQ(v.emission, 0.25 * p.release_rate);
  EXPECT_NE(f.name().find("R x 0.25"), std::string::npos) << f.name();
}

TEST(WindyFormula, RefusesAValueThatIsNotPositiveAndFiniteNamingIt) {
  const plume::FilamentParams p;
  const WindyFrame frame = filament_windy_frame(p);
  const auto message = [&](const WindyFormula& f) -> std::string {
    try {
      f.params(frame, 2);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
    WindyFormula d = resolved_on(p);
    d.diffusivity = bad;
    EXPECT_NE(message(d).find("diffusivity D"), std::string::npos) << bad;
    WindyFormula v = resolved_on(p);
    v.wind_speed = bad;
    EXPECT_NE(message(v).find("wind speed V"), std::string::npos) << bad;
    WindyFormula r = resolved_on(p);
    r.emission = bad;
    EXPECT_NE(message(r).find("emission rate R"), std::string::npos) << bad;
  }
  WindyFormula factor = resolved_on(p);
  factor.factors.diffusivity = 0.0;
  EXPECT_NE(message(factor).find("factor must lie in"), std::string::npos);
  EXPECT_NE(message(WindyFormula{}).find("is not set"), std::string::npos);
  // The 2d kernel divides by ln(lambda / a): a searcher as large as the plume's decay length is refused.
  WindyFormula huge = resolved_on(p);
  huge.agent_size = 10.0;
  EXPECT_NE(message(huge).find("lambda > a"), std::string::npos) << message(huge);
}

TEST(WindyFormula, ItsOutcomesAreTheWorldsHitCountsWithTheCappedPoissonLaw) {
  for (const int levels : {2, 3}) {
    FilamentScenarioConfig c = small();
    c.plume.hit_levels = levels;
    const Scenario s = make_filament_scenario(c);
    const plume::FilamentParams& p = c.plume;
    WindyFormula f = resolved_on(p);
    const auto& world = dynamic_cast<const plume::FilamentWorld&>(*s.world);
    const plume::Arena a = world.arena();
    const auto likelihood = windy_formula_likelihood(f, filament_windy_frame(p), {a.lo - a.hi, a.hi - a.lo}, levels);
    ASSERT_EQ(likelihood->outcome_count(), levels);
    for (int h = 0; h < levels; ++h) EXPECT_EQ(likelihood->outcome(h), plume::Observation::hit_count(h));
    const plume::WindyParams w = f.params(filament_windy_frame(p), levels);
    for (const plume::Offset d : {plume::Offset{0, 10, 0}, plume::Offset{3, -4, 0}, plume::Offset{-7, 25, 0}}) {
      const std::vector<double> law = plume::capped_poisson_law(plume::windy_mean_hits(w, d), levels);
      for (int h = 0; h < levels; ++h) EXPECT_DOUBLE_EQ(likelihood->probability_at_offset(h, d), law[h]);
      // No detection: exp(-mu).
      EXPECT_NEAR(likelihood->probability_at_offset(0, d), std::exp(-plume::windy_mean_hits(w, d)), 1e-15);
    }
    // Hits are likelier downwind of the source (d.y > 0) than as far upwind.
    EXPECT_GT(likelihood->probability_at_offset(levels - 1, {0, 10, 0}),
              likelihood->probability_at_offset(levels - 1, {0, -10, 0}));
    // The world's own contact is an outcome the likelihood knows.
    plume::Rng rng(4);
    EXPECT_NO_THROW(likelihood->outcome_index(world.first_contact(rng).contact));
  }
}

TEST(WindyFormula, ItsTablesTurnWithTheWind) {
  const plume::FilamentParams p;
  const WindyFormula f = resolved_on(p);
  WindyFrame along_y = filament_windy_frame(p);
  WindyFrame along_x = along_y;
  along_x.downwind = {1, 0, 0};
  WindyFrame against_y = along_y;
  against_y.downwind = {0, -1, 0};
  const inference::OffsetBox box{{-12, -12, 0}, {12, 12, 0}};
  const auto y = windy_formula_likelihood(f, along_y, box, 2);
  const auto x = windy_formula_likelihood(f, along_x, box, 2);
  const auto minus_y = windy_formula_likelihood(f, against_y, box, 2);
  for (int ex = -12; ex <= 12; ++ex) {
    for (int ey = -12; ey <= 12; ++ey) {
      EXPECT_DOUBLE_EQ(x->probability(1, {ey, ex, 0}), y->probability(1, {ex, ey, 0}));
      EXPECT_DOUBLE_EQ(minus_y->probability(1, {ex, -ey, 0}), y->probability(1, {ex, ey, 0}));
    }
  }
  WindyFrame diagonal = along_y;
  diagonal.downwind = {1, 1, 0};
  EXPECT_THROW(windy_formula_likelihood(f, diagonal, box, 2), std::invalid_argument);
}

TEST(WindyFormula, AFilamentScenarioWithItIsWrittenWithItsResolvedValuesAndReadBack) {
  FilamentScenarioConfig c = small();
  c.belief.windy->emission = 3.0;
  c.belief.windy->factors.wind_speed = 2.0;
  const Scenario s = make_filament_scenario(c);
  const nlohmann::json& windy = s.config.at("windy");
  EXPECT_EQ(s.config.at("likelihood"), "windy");
  EXPECT_DOUBLE_EQ(windy.at("D").get<double>(), c.plume.crosswind_diffusivity());
  EXPECT_DOUBLE_EQ(windy.at("R").get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(windy.at("factors").at("V").get<double>(), 2.0);
  const FilamentScenarioConfig back = filament_scenario_config(s.to_json());
  ASSERT_TRUE(back.belief.windy.has_value());
  EXPECT_TRUE(back.belief.windy->resolved());
  EXPECT_EQ(make_filament_scenario(back).belief->describe(), s.belief->describe());
  EXPECT_NE(s.belief->describe().find("windy formula"), std::string::npos) << s.belief->describe();
}

// The formula's wind points the posterior upwind: infotaxis on it finds the source of the
// small arena from 1 m downwind, where the isotropic formula (no wind) mostly does not.
TEST(WindyFormula, LetsInfotaxisFindTheFilamentSourceWhereTheIsotropicFormulaDoesNot) {
  // Measured: 0 misses in 400 episodes (seed 1, at most 300 steps; the isotropic formula
  // missed 98 of 100). The allowance is the one-sided Clopper-Pearson upper bound of 0 of
  // 400 at level 1e-4, 1 - 1e-4^(1/400) = 0.0228; 40 episodes of seed 5 may miss at most
  // the binomial quantile a policy missing at that rate exceeds with probability 1e-4.
  constexpr std::uint64_t kEpisodes = 40;
  const double allowance = 1.0 - std::pow(1e-4, 1.0 / 400.0);
  const boost::math::binomial_distribution<> law(kEpisodes, allowance);
  const double bound = boost::math::quantile(boost::math::complement(law, 1e-4));
  FilamentScenarioConfig windy = small();
  windy.max_steps = 300;
  FilamentScenarioConfig isotropic = windy;
  isotropic.belief.windy.reset();
  const auto misses = [&](const FilamentScenarioConfig& c) {
    EvaluatorOptions o;
    o.seed = 5;
    o.threads = 1;
    std::uint64_t missed = 0;
    const auto policy = policies::builtin_registry().create("infotaxis");
    for (const EpisodeRecord& r : evaluate(make_filament_scenario(c), *policy, kEpisodes, o).records) {
      EXPECT_NE(r.status, EpisodeStatus::error) << r.error;
      missed += r.found() ? 0 : 1;
    }
    return static_cast<double>(missed);
  };
  EXPECT_LE(misses(windy), bound);
  // The check can fail: the wrong-in-form formula misses far more than the bound allows.
  EXPECT_GT(misses(isotropic), bound);
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("olfsearch_windy_formula_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(WindyFormula, OnAMovieTakesTheMeasuredTransportAndCalibratesRToTheStartsDetections) {
  MovieScenarioConfig c = small_movie(small(), scratch("movie.h5"));
  const auto world = make_movie_world(c);
  const plume::Movie& m = world->movie();
  const plume::Transport t = *world->transport();
  const WindyDefaults d = movie_windy_defaults(*world, WindyFormula{});
  const double dx = m.grid_spacing;
  const double dt = m.frame_interval;
  EXPECT_DOUBLE_EQ(d.values.diffusivity, t.diffusivity * dx * dx / dt);
  EXPECT_DOUBLE_EQ(d.values.wind_speed, t.wind_speed * dx / dt);
  EXPECT_DOUBLE_EQ(d.values.lifetime, m.rows * dx / d.values.wind_speed);
  // The calibrated R makes the formula detect at the start with the movie's rate there.
  int detecting = 0;
  for (int frame = 0; frame < m.frames; ++frame) detecting += world->hits(frame, {0, 20, 0}) > 0 ? 1 : 0;
  WindyFormula formula;
  formula.resolve(d);
  const plume::WindyParams w = formula.params(movie_windy_frame(*world), 2);
  EXPECT_NEAR(1.0 - std::exp(-plume::windy_mean_hits(w, {0, 20, 0})), (detecting + 0.5) / (m.frames + 1.0), 1e-12);
  // A user's value stays; the others are still the movie's.
  WindyFormula given;
  given.diffusivity = 0.5;
  const WindyDefaults with_d = movie_windy_defaults(*world, given);
  EXPECT_DOUBLE_EQ(with_d.values.diffusivity, 0.5);
  EXPECT_DOUBLE_EQ(with_d.values.wind_speed, d.values.wind_speed);
  c.belief.windy = WindyFormula{};
  EXPECT_NE(make_movie_scenario(c).belief->describe().find("windy formula"), std::string::npos);
}

TEST(WindyFormula, IsRefusedOnAMovieWithoutWind) {
  const FilamentScenarioConfig f = small();
  plume::Rng rng(2);
  plume::Movie movie = plume::record_filament_movie(f.plume, f.arena(), 50, rng);
  movie.mean_wind = {0.0, 0.0};
  const auto path = scratch("still.h5");
  plume::write_movie(movie, path.string());
  MovieScenarioConfig c;
  c.movie = path.string();
  c.start = {0, 10, 0};
  c.belief.windy = WindyFormula{};
  try {
    make_movie_scenario(c);
    ADD_FAILURE() << "a movie without wind was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mean wind"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace olfsearch::eval
