// SPDX-License-Identifier: BSD-3-Clause
#include "testing/conformance.hpp"

#include <cstdlib>
#include <exception>

#include "eval/episode.hpp"
#include "eval/evaluator.hpp"
#include "eval/scenario.hpp"
#include "policies/world_needs.hpp"

namespace olfsearch::conformance {

namespace {

eval::Scenario lattice(plume::Site start, long max_steps) {
  eval::LatticeScenarioConfig config;
  config.start = start;
  config.max_steps = max_steps;
  return eval::make_lattice_scenario(config);
}

// Where two trajectories first part, or nothing when they agree.
std::string difference(const eval::Trajectory& a, const eval::Trajectory& b) {
  if (a.source != b.source) return "the sources differ: " + plume::to_string(a.source) + " and " + plume::to_string(b.source);
  if (a.points.size() != b.points.size()) {
    return "the lengths differ: " + std::to_string(a.points.size()) + " and " + std::to_string(b.points.size()) + " points";
  }
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    if (a.points[i].step != b.points[i].step || a.points[i].position != b.points[i].position ||
        a.points[i].observation != b.points[i].observation) {
      return "they part at point " + std::to_string(i) + ": " + plume::to_string(a.points[i].position) + " and " +
             plume::to_string(b.points[i].position);
    }
  }
  return {};
}

// Runs `check`, a thrown exception counting as one more failure.
template <class Check>
ClauseResult clause(std::string name, Check check) {
  ClauseResult result{std::move(name), {}};
  try {
    check(result.failures);
  } catch (const std::exception& e) {
    result.failures.push_back(std::string("threw: ") + e.what());
  }
  return result;
}

}  // namespace

ClauseResult check_refuses_exactly_the_worlds_it_declares(const policies::Registry& registry, const std::string& spec,
                                                          const eval::Scenario& scenario) {
  return clause("refuses a world exactly when its declared needs say it cannot run there", [&](auto& failures) {
    auto policy = registry.create(spec);
    const policies::WorldNeeds needs = policy->world_needs();
    const bool declared = policies::can_run_in(needs, *scenario.world);
    const std::string where = "world '" + scenario.world->name() + "' (needs: " + policies::describe(needs) + ")";
    try {
      const eval::Evaluator evaluator(scenario, *policy);
      if (!declared) {
        failures.push_back("accepted " + where);
        return;
      }
    } catch (const std::invalid_argument& e) {
      if (declared) failures.push_back("refused " + where + ": " + e.what());
      if (std::string(e.what()).find(policy->name()) == std::string::npos) {
        failures.push_back("the refusal does not name the policy: " + std::string(e.what()));
      }
      return;
    }
    for (std::uint64_t i = 0; i < 2; ++i) {
      const eval::EpisodeRecord r = eval::run_episode(scenario, *policy, 1, i);
      if (r.status == eval::EpisodeStatus::error) {
        failures.push_back("episode " + std::to_string(i) + " in " + where + " ended in an error: " + r.error);
      }
    }
  });
}

ClauseResult check_legal_lattice_moves(const policies::Registry& registry, const std::string& spec) {
  return clause("makes only lattice moves (never downwind) and no episode ends in an error", [&](auto& failures) {
    for (const plume::Site start : {plume::Site{0, 8}, plume::Site{3, 8}, plume::Site{-5, 8}}) {
      const eval::Scenario scenario = lattice(start, 2000);
      auto policy = registry.create(spec);
      for (std::uint64_t i = 0; i < 10; ++i) {
        eval::Trajectory t;
        const eval::EpisodeRecord r = eval::run_episode(scenario, *policy, 7, i, &t);
        const std::string where = "episode " + std::to_string(i) + " from " + plume::to_string(start);
        if (r.status == eval::EpisodeStatus::error) failures.push_back(where + " ended in an error: " + r.error);
        if (static_cast<long>(t.points.size()) != r.steps + 1) {
          failures.push_back(where + " recorded " + std::to_string(t.points.size()) + " points for " +
                             std::to_string(r.steps) + " steps");
        }
        for (std::size_t k = 1; k < t.points.size(); ++k) {
          const plume::Offset step = t.points[k].position - t.points[k - 1].position;
          if (!(std::abs(step.x) <= 1 && (step.y == 0 || step.y == -1) && step.z == 0)) {
            failures.push_back(where + ": step " + plume::to_string(step) + " at point " + std::to_string(k));
          }
        }
      }
    }
  });
}

ClauseResult check_reset_gives_a_fresh_episode(const policies::Registry& registry, const std::string& spec) {
  return clause("reset() and clone() give a fresh episode: the same seed, the same record and trajectory",
                [&](auto& failures) {
                  const eval::Scenario scenario = lattice({2, 10}, 5000);
                  auto fresh = registry.create(spec);
                  eval::Trajectory expected;
                  const eval::EpisodeRecord first = eval::run_episode(scenario, *fresh, 11, 5, &expected);
                  auto used = registry.create(spec);
                  for (std::uint64_t i = 0; i < 5; ++i) eval::run_episode(scenario, *used, 11, i);
                  eval::Trajectory again;
                  if (eval::run_episode(scenario, *used, 11, 5, &again) != first) {
                    failures.push_back("a used policy's episode 5 differs from a fresh one's");
                  }
                  if (const std::string d = difference(again, expected); !d.empty()) {
                    failures.push_back("after use: " + d);
                  }
                  auto cloned = used->clone();
                  eval::Trajectory from_clone;
                  if (eval::run_episode(scenario, *cloned, 11, 5, &from_clone) != first) {
                    failures.push_back("a clone's episode 5 differs from a fresh policy's");
                  }
                  if (const std::string d = difference(from_clone, expected); !d.empty()) {
                    failures.push_back("cloned: " + d);
                  }
                });
}

ClauseResult check_same_seed_same_trajectory(const policies::Registry& registry, const std::string& spec) {
  return clause("the same seed gives the same trajectory", [&](auto& failures) {
    const eval::Scenario scenario = lattice({-3, 12}, 5000);
    for (std::uint64_t i = 0; i < 3; ++i) {
      eval::Trajectory a;
      eval::Trajectory b;
      const auto ra = eval::run_episode(scenario, *registry.create(spec), 2024, i, &a);
      const auto rb = eval::run_episode(scenario, *registry.create(spec), 2024, i, &b);
      if (ra != rb) failures.push_back("episode " + std::to_string(i) + ": the records differ");
      if (const std::string d = difference(a, b); !d.empty()) {
        failures.push_back("episode " + std::to_string(i) + ": " + d);
      }
    }
  });
}

ClauseResult check_same_records_whatever_the_threads(const policies::Registry& registry, const std::string& spec) {
  return clause("the same records whatever the thread count", [&](auto& failures) {
    const eval::Scenario scenario = lattice({2, 10}, 5000);
    const auto policy = registry.create(spec);
    const auto one = eval::evaluate(scenario, *policy, 40, {.seed = 3, .threads = 1});
    const auto two = eval::evaluate(scenario, *policy, 40, {.seed = 3, .threads = 2});
    if (one.records != two.records) failures.push_back("40 episodes of seed 3 differ between 1 and 2 threads");
  });
}

std::vector<ClauseResult> check_lattice_conformance(const policies::Registry& registry, const std::string& spec) {
  return {check_legal_lattice_moves(registry, spec), check_reset_gives_a_fresh_episode(registry, spec),
          check_same_seed_same_trajectory(registry, spec), check_same_records_whatever_the_threads(registry, spec)};
}

}  // namespace olfsearch::conformance
