// The casting policy, registered beside the library's own and evaluated with the library's
// evaluator (docs/adding-a-policy.md). Run: casting_example [EPISODES]. Exit status 0 when
// the policy passes the checks below and its evaluation ran, 1 otherwise.
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "casting_policy.hpp"
#include "eval/episode.hpp"
#include "eval/evaluator.hpp"
#include "stats/report.hpp"
#include "eval/scenario.hpp"
#include "policies/registry.hpp"

namespace {

olfsearch::eval::Scenario lattice(olfsearch::plume::Site start, long max_steps) {
  olfsearch::eval::LatticeScenarioConfig config;
  config.start = start;
  config.max_steps = max_steps;
  return olfsearch::eval::make_lattice_scenario(config);
}

int failures = 0;
void check(bool ok, const std::string& what) {
  std::cout << (ok ? "  ok    " : "  FAIL  ") << what << "\n";
  failures += ok ? 0 : 1;
}

// The library's conformance contract (tests/policies/conformance_test.cpp), in brief.
void conformance(const olfsearch::policies::Registry& registry) {
  using namespace olfsearch;
  std::cout << "conformance of 'casting':\n";
  bool legal = true;
  bool no_error = true;
  for (const plume::Site start : {plume::Site{0, 8}, plume::Site{3, 8}, plume::Site{-5, 8}}) {
    const eval::Scenario scenario = lattice(start, 2000);
    auto policy = registry.create("casting");
    for (std::uint64_t i = 0; i < 10; ++i) {
      eval::Trajectory t;
      const eval::EpisodeRecord r = eval::run_episode(scenario, *policy, 7, i, &t);
      no_error = no_error && r.status != eval::EpisodeStatus::error;
      for (std::size_t k = 1; k < t.points.size(); ++k) {
        const plume::Offset step = t.points[k].position - t.points[k - 1].position;
        legal = legal && std::abs(step.x) <= 1 && (step.y == 0 || step.y == -1) && step.z == 0;
      }
    }
  }
  check(legal, "makes only lattice moves (never downwind)");
  check(no_error, "no episode ends in an error");

  const eval::Scenario scenario = lattice({2, 10}, 5000);
  auto fresh = registry.create("casting");
  const eval::EpisodeRecord first = eval::run_episode(scenario, *fresh, 11, 5);
  auto used = registry.create("casting");
  for (std::uint64_t i = 0; i < 5; ++i) eval::run_episode(scenario, *used, 11, i);
  auto cloned = used->clone();
  check(eval::run_episode(scenario, *used, 11, 5) == first && eval::run_episode(scenario, *cloned, 11, 5) == first,
        "reset() and clone() give a fresh episode: the same seed, the same record");

  bool refused_unknown = false;
  bool refused_bounds = false;
  try {
    registry.create("casting:speed=2");
  } catch (const std::invalid_argument&) {
    refused_unknown = true;
  }
  try {
    registry.create("casting:max_rows=2.5");
  } catch (const std::invalid_argument&) {
    refused_bounds = true;
  }
  check(refused_unknown && refused_bounds, "an unknown parameter and a fractional max_rows are refused");

  const auto policy = registry.create("casting");
  const auto one = eval::evaluate(scenario, *policy, 40, {.seed = 3, .threads = 1});
  const auto two = eval::evaluate(scenario, *policy, 40, {.seed = 3, .threads = 2});
  check(one.records == two.records, "the same records whatever the thread count");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace olfsearch;
  const long episodes = argc > 1 ? std::atol(argv[1]) : 500;
  if (episodes < 1) {
    std::cerr << "usage: casting_example [EPISODES >= 1]\n";
    return 2;
  }
  try {
    // A copy of the library's registry, with one line more.
    policies::Registry registry = policies::builtin_registry();
    registry.add<casting::CastingPolicy>();
    conformance(registry);

    // Casting against the paper's cone search, on the same first contacts (one seed).
    const eval::Scenario scenario = lattice({0, 50}, eval::kDefaultMaxSteps);
    std::vector<stats::Report> reports;
    for (const char* spec : {"cone", "casting", "casting:gain=3"}) {
      const auto policy = registry.create(spec);
      reports.push_back(stats::make_report(eval::evaluate(scenario, *policy, static_cast<std::uint64_t>(episodes),
                                                         {.seed = 1, .threads = 0})));
    }
    std::cout << "\n" << scenario.describe() << "\n";
    stats::print_table(std::cout, reports);
  } catch (const std::exception& e) {
    std::cerr << "casting_example: " << e.what() << "\n";
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
