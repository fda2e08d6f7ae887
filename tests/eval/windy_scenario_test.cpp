#include "eval/windy_scenario.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "plume/windy_world.hpp"

namespace olfsearch::eval {
namespace {

TEST(WindyScenario, ItsConfigRebuildsTheSameWorldEvenWhenRefined) {
  WindyScenarioConfig config;
  config.model.cells_per_lambda = 2.0;
  config.max_steps = 500;
  const Scenario scenario = make_windy_scenario(config);
  ASSERT_TRUE(scenario.belief && scenario.belief->exact());
  const WindyScenarioConfig back = windy_scenario_config(scenario.to_json());
  const Scenario again = make_windy_scenario(back);
  const auto& a = dynamic_cast<const plume::WindyWorld&>(*scenario.world).params();
  const auto& b = dynamic_cast<const plume::WindyWorld&>(*again.world).params();
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(a.start, b.start);
  EXPECT_DOUBLE_EQ(a.v_bar, b.v_bar);
  EXPECT_DOUBLE_EQ(a.step_duration, b.step_duration);
  EXPECT_LT(a.step_duration, 1.0);
  EXPECT_EQ(back.max_steps, 500);
}

TEST(WindyScenario, RefusesAConfigOfAnotherWorldOrWithMissingKeys) {
  EXPECT_THROW(windy_scenario_config({{"world", "isotropic"}}), std::invalid_argument);
  nlohmann::json j = make_windy_scenario(WindyScenarioConfig{}).to_json();
  j.erase("tau_bar");
  EXPECT_THROW(windy_scenario_config(j), std::invalid_argument);
}

}  // namespace
}  // namespace olfsearch::eval
