// SPDX-License-Identifier: BSD-3-Clause
#include "eval/filament_scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "eval/evaluator.hpp"
#include "eval/movie_scenario.hpp"
#include "tests/eval/small_plumes.hpp"
#include "inference/measured_likelihood.hpp"
#include "policies/registry.hpp"
#include "plume/world.hpp"

namespace olfsearch::eval {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("olfsearch_filament_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::string measured_table(const FilamentScenarioConfig& c) {
  const auto world = make_filament_world(c);
  inference::MeasureOptions o;
  o.box = {plume::Site{} - world->arena().hi, plume::Site{} - world->arena().lo};
  o.hit_levels = c.plume.hit_levels;
  o.episodes = 4;
  o.looks = 5;
  const auto path = scratch("filament_table.txt");
  inference::write_likelihood_table(inference::measure_likelihood(*world, o), path.string());
  return path.string();
}

TEST(FilamentScenarioConfig, WritesItsValuesAndReadsThemBack) {
  FilamentScenarioConfig c = small_filament();
  c.plume.meander_amplitude = 0.2;
  c.belief.isotropic_lambda = 7.0;
  const FilamentScenarioConfig back = filament_scenario_config(to_json(c));
  EXPECT_EQ(to_json(back), to_json(c));
  EXPECT_EQ(back.start(), (plume::Site{0, 20, 0}));
  c.belief.table = "t.txt";
  EXPECT_EQ(filament_scenario_config(to_json(c)).belief.table, "t.txt");
  EXPECT_THROW(filament_scenario_config({{"world", "lattice"}}), std::invalid_argument);
  c.start_downwind = 50.0;  // outside the arena
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(FilamentScenario, GivesTheSameRecordsWithOneAndTwoThreads) {
  const Scenario s = make_filament_scenario(small_filament());
  const auto policy = policies::builtin_registry().create("infotaxis");
  EvaluatorOptions one;
  one.seed = 5;
  one.threads = 1;
  EvaluatorOptions two = one;
  two.threads = 2;
  const Evaluation a = evaluate(s, *policy, 6, one);
  const Evaluation b = evaluate(s, *policy, 6, two);
  EXPECT_EQ(a.records, b.records);
  for (const EpisodeRecord& r : a.records) EXPECT_NE(r.status, EpisodeStatus::error) << r.error;
}

TEST(MovieScenario, GivesTheSameRecordsWithOneAndTwoThreads) {
  MovieScenarioConfig c = small_movie(small_filament(), scratch("movie.h5"));
  c.max_steps = 150;
  const Scenario s = make_movie_scenario(c);
  const auto policy = policies::builtin_registry().create("max-likelihood");
  EvaluatorOptions one;
  one.seed = 9;
  one.threads = 1;
  EvaluatorOptions two = one;
  two.threads = 2;
  const Evaluation a = evaluate(s, *policy, 8, one);
  const Evaluation b = evaluate(s, *policy, 8, two);
  EXPECT_EQ(a.records, b.records);
  for (const EpisodeRecord& r : a.records) EXPECT_NE(r.status, EpisodeStatus::error) << r.error;
  EXPECT_EQ(movie_scenario_config(s.to_json()).movie, c.movie);
}

TEST(FilamentScenario, EveryPosteriorPolicyRunsWithTheMeasuredTableAndWithTheIsotropicAndWindyFormulas) {
  FilamentScenarioConfig measured = small_filament();
  measured.max_steps = 40;
  measured.belief.table = measured_table(measured);
  FilamentScenarioConfig formula = small_filament();
  formula.max_steps = 40;
  FilamentScenarioConfig windy = formula;
  windy.belief.windy = WindyFormula{};
  const policies::Registry registry = policies::builtin_registry();
  int posterior_policies = 0;
  for (const FilamentScenarioConfig& c : {measured, formula, windy}) {
    const Scenario s = make_filament_scenario(c);
    const char* kind = c.belief.measured() ? "measured table" : c.belief.windy ? "windy formula" : "isotropic formula";
    EXPECT_NE(s.belief->describe().find(kind), std::string::npos) << s.belief->describe();
    for (const std::string& name : registry.names()) {
      const auto policy = registry.create(name);
      if (policy->needs() != policies::BeliefNeed::posterior) continue;
      ++posterior_policies;
      EvaluatorOptions o;
      o.seed = 3;
      o.threads = 1;
      const Evaluation e = evaluate(s, *policy, 2, o);
      for (const EpisodeRecord& r : e.records) {
        EXPECT_NE(r.status, EpisodeStatus::error) << name << " with " << c.belief.name() << ": " << r.error;
      }
    }
  }
  EXPECT_GE(posterior_policies, 15);
}

// A movie's posterior on the windy formula at its measured transport and calibrated R.
TEST(MovieScenario, EveryPosteriorPolicyRunsWithTheWindyFormula) {
  MovieScenarioConfig c = small_movie(small_filament(), scratch("windy_movie.h5"));
  c.max_steps = 40;
  c.belief.windy = WindyFormula{};
  const Scenario s = make_movie_scenario(c);
  EXPECT_NE(s.belief->describe().find("windy formula"), std::string::npos) << s.belief->describe();
  const policies::Registry registry = policies::builtin_registry();
  int posterior_policies = 0;
  for (const std::string& name : registry.names()) {
    const auto policy = registry.create(name);
    if (policy->needs() != policies::BeliefNeed::posterior) continue;
    ++posterior_policies;
    EvaluatorOptions o;
    o.seed = 3;
    o.threads = 1;
    for (const EpisodeRecord& r : evaluate(s, *policy, 2, o).records) {
      EXPECT_NE(r.status, EpisodeStatus::error) << name << ": " << r.error;
    }
  }
  EXPECT_GE(posterior_policies, 5);
}

}  // namespace
}  // namespace olfsearch::eval

namespace olfsearch::eval {
namespace {

// The wind-steered policies read the wind and the transport both worlds declare, so each
// runs there (its episodes end found, given up or at the step limit, never in an error),
// and passive, which needs the lattice plume's hit directions, refuses them with a message.
TEST(StatefulWorlds, RunEveryWindSteeredPolicyAndRefusePassive) {
  const FilamentScenarioConfig f = small_filament();
  MovieScenarioConfig m = small_movie(f, scratch("wind_movie.h5"));
  m.max_steps = 150;
  const policies::Registry registry = policies::builtin_registry();
  for (const Scenario& s : {make_filament_scenario(f), make_movie_scenario(m)}) {
    ASSERT_TRUE(s.world->transport().has_value()) << s.world->name();
    EXPECT_GT(s.world->transport()->diffusion_length(), 0.0) << s.world->name();
    for (const char* name : {"cone", "pruned", "counterturning", "cast-and-surge"}) {
      const auto policy = registry.create(name);
      EvaluatorOptions o;
      o.seed = 4;
      o.threads = 1;
      const Evaluation e = evaluate(s, *policy, 5, o);
      for (const EpisodeRecord& r : e.records) {
        EXPECT_NE(r.status, EpisodeStatus::error) << name << " on " << s.world->name() << ": " << r.error;
      }
    }
    const auto passive = registry.create("passive");
    EvaluatorOptions o;
    o.threads = 1;
    try {
      evaluate(s, *passive, 1, o);
      ADD_FAILURE() << "passive ran on " << s.world->name();
    } catch (const std::invalid_argument& refused) {
      EXPECT_NE(std::string(refused.what()).find("lattice plume"), std::string::npos) << refused.what();
    }
  }
}

}  // namespace
}  // namespace olfsearch::eval
