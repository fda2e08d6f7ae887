// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The contract every policy keeps on the lattice (docs/adding-a-policy.md), as checks a
// project that writes its own policy runs from its own tests: legal moves only and no
// episode ending in an error, reset() and clone() giving a fresh episode, the same seed
// giving the same trajectory, and the same records whatever the thread count. The
// library's own suite (tests/policies/conformance_test.cpp) runs the same checks on
// every built-in policy.
//
//   auto registry = olfsearch::policies::builtin_registry();
//   registry.add<MyPolicy>();
//   for (const auto& clause : olfsearch::conformance::check_lattice_conformance(registry, "my-policy"))
//     EXPECT_TRUE(olfsearch::conformance::holds(clause));  // testing/gtest.hpp
//
// The library is the CMake target olfsearch::testing, its namespace olfsearch::conformance
// (apart from GoogleTest's ::testing). The checks know nothing of GoogleTest: each returns what it found, and
// testing/gtest.hpp turns that into assertions.

#include <string>
#include <vector>

#include "eval/scenario.hpp"
#include "policies/registry.hpp"

namespace olfsearch::conformance {

// One clause of the contract and what broke it (nothing: it holds).
struct ClauseResult {
  std::string clause;
  std::vector<std::string> failures;
  bool passed() const { return failures.empty(); }
};

// Every move is one site crosswind or one row upwind (or none), never downwind, and no
// episode ends in an error: 10 episodes of seed 7 from (0,8), (3,8) and (-5,8).
ClauseResult check_legal_lattice_moves(const policies::Registry& registry, const std::string& spec);
// Episode 5 of seed 11 from (2,10) is the same for a fresh policy, one that lived through
// episodes 0..4, and a clone of the latter.
ClauseResult check_reset_gives_a_fresh_episode(const policies::Registry& registry, const std::string& spec);
// Episodes 0..2 of seed 2024 from (-3,12), run twice by fresh policies, agree step by step.
ClauseResult check_same_seed_same_trajectory(const policies::Registry& registry, const std::string& spec);
// 40 episodes of seed 3 from (2,10) give the same records on 1 and on 2 threads.
ClauseResult check_same_records_whatever_the_threads(const policies::Registry& registry, const std::string& spec);

// The policy refuses `scenario`'s world (building its evaluator throws
// std::invalid_argument naming the policy) exactly when its declared WorldNeeds
// (policies/world_needs.hpp: the lattice plume, a wind, the transport D and V, downwind
// moves) say it cannot run there; where it runs, episodes 0 and 1 of seed 1 end without
// an error. Any world: the lattice, the Poisson worlds, the stateful ones, a project's own.
ClauseResult check_refuses_exactly_the_worlds_it_declares(const policies::Registry& registry, const std::string& spec,
                                                          const eval::Scenario& scenario);

// All four lattice clauses above, in that order.
std::vector<ClauseResult> check_lattice_conformance(const policies::Registry& registry, const std::string& spec);

}  // namespace olfsearch::conformance
