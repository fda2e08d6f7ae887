// SPDX-License-Identifier: BSD-3-Clause
// A scenario rebuilt from its stored values is the same scenario: the same values, and the
// same episodes, in every world.
#include "eval/stored_scenario.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "eval/evaluator.hpp"
#include "eval/filament_scenario.hpp"
#include "eval/isotropic_scenario.hpp"
#include "eval/movie_scenario.hpp"
#include "eval/windy_scenario.hpp"
#include "policies/registry.hpp"
#include "tests/eval/small_plumes.hpp"

namespace olfsearch::eval {
namespace {

// The rebuilt scenario states the same values and runs the same episodes: 6 of
// max-likelihood (a policy of every world), compared record by record.
void expect_rebuilt_alike(const Scenario& original) {
  const Scenario rebuilt = rebuild_scenario(original.to_json());
  EXPECT_EQ(rebuilt.to_json(), original.to_json());
  const auto policy = policies::builtin_registry().create("max-likelihood");
  EvaluatorOptions o;
  o.seed = 21;
  o.threads = 1;
  const Evaluation a = evaluate(original, *policy, 6, o);
  const Evaluation b = evaluate(rebuilt, *policy, 6, o);
  EXPECT_EQ(a.records, b.records) << original.describe();
  for (const EpisodeRecord& r : a.records) EXPECT_NE(r.status, EpisodeStatus::error) << r.error;
}

TEST(RebuildScenario, RebuildsALatticeScenarioWithItsPrior) {
  LatticeScenarioConfig c;
  c.start = {3, 12};
  c.prior_depth = 40;
  c.source = SourceProtocol::prior;
  c.max_steps = 3000;
  expect_rebuilt_alike(make_lattice_scenario(c));
}

TEST(RebuildScenario, RebuildsAnIsotropicScenario) {
  IsotropicScenarioConfig c;
  c.max_steps = 400;
  expect_rebuilt_alike(make_isotropic_scenario(c));
}

TEST(RebuildScenario, RebuildsAWindyScenario) {
  WindyScenarioConfig c;
  c.model.cells_per_lambda = 2.0;
  c.max_steps = 400;
  expect_rebuilt_alike(make_windy_scenario(c));
}

TEST(RebuildScenario, RebuildsAFilamentScenario) { expect_rebuilt_alike(make_filament_scenario(small_filament())); }

TEST(RebuildScenario, RebuildsAMovieScenario) {
  const auto path = std::filesystem::temp_directory_path() / ("olfsearch_stored_movie_" + std::to_string(::getpid()) + ".h5");
  MovieScenarioConfig c = small_movie(small_filament(), path);
  c.max_steps = 150;
  expect_rebuilt_alike(make_movie_scenario(c));
  std::filesystem::remove(path);
}

TEST(RebuildScenario, RefusesAValueThatNamesNoWorldItKnows) {
  EXPECT_THROW(rebuild_scenario(nlohmann::json::array()), std::invalid_argument);
  EXPECT_THROW(rebuild_scenario({{"max_steps", 10}}), std::invalid_argument);
  try {
    rebuild_scenario({{"world", "ocean"}});
    FAIL() << "an unknown world was rebuilt";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'ocean'"), std::string::npos) << e.what();
  }
  // A known world with a value missing is refused by its own reader.
  nlohmann::json lattice = make_lattice_scenario(LatticeScenarioConfig{}).to_json();
  lattice.erase("max_steps");
  EXPECT_THROW(rebuild_scenario(lattice), std::invalid_argument);
}

}  // namespace
}  // namespace olfsearch::eval
