// SPDX-License-Identifier: BSD-3-Clause
// evaluate_across_ranks inside an MPI job (ctest runs this binary under `mpirun -n 2`):
// rank 0 gets the records of one process, bit for bit; every other rank holds no more
// than one chunk of records at a time and returns none; what rank 0 shares, every rank
// receives; the runs rank 0 announces, the others serve. Each rank runs every test, in the same order, since the calls are collective.
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "eval/scenario.hpp"
#include "policies/registry.hpp"
#include "eval/isotropic_scenario.hpp"
#include "run/announced_runs.hpp"
#include "run/batch_runner.hpp"
#include "run/distributed.hpp"

namespace olfsearch::run {
namespace {

struct Fixture {
  eval::Scenario scenario = eval::make_lattice_scenario({.wind = {}, .start = {2, 15}});
  std::unique_ptr<policies::Policy> policy = policies::builtin_registry().create("pruned:p_c=0.05");
  eval::EvaluatorOptions options{.seed = 33, .threads = 1};
};

// Small chunks, so that the other ranks run many and a chunk is far below the run.
constexpr std::uint64_t kChunk = 25;
constexpr std::uint64_t kEpisodes = 3000;

TEST(EvaluateOverTwoRanks, TheJobHasTwoRanks) { ASSERT_EQ(process_count(), 2); }

// A run of the fixture spread over the ranks, with this rank's load and what the other
// rank ran (rank 0 knows what it ran itself, and tells it).
struct SpreadRun {
  eval::Evaluation evaluation;
  RankLoad load;
  std::uint64_t ran_elsewhere = 0;  // episodes the rank other than 0 ran
};

// Which rank runs which chunk depends on timing: on a loaded machine rank 0's own worker
// can finish a short run before the other rank's first request arrives. The tests that
// need both ranks to work repeat the run (its records are the same every time) until the
// other rank ran at least two chunks, a few times at most; a dealer that never gives the
// other rank work fails them.
SpreadRun run_shared(const Fixture& f, std::uint64_t episodes, std::uint64_t max_chunk) {
  constexpr int kAttempts = 8;
  SpreadRun r;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    r.load = {};
    r.evaluation = evaluate_across_ranks(f.scenario, *f.policy, episodes, f.options, {}, {.max_chunk = max_chunk, .load = &r.load});
    r.ran_elsewhere = from_output_process(process_rank() == 0 ? episodes - r.load.episodes : 0);
    if (r.ran_elsewhere >= 2 * max_chunk) break;
  }
  return r;
}

TEST(EvaluateOverTwoRanks, RankZeroGetsTheRecordsOfOneProcess) {
  const Fixture f;
  const SpreadRun run = run_shared(f, kEpisodes, kChunk);
  const eval::Evaluation& spread = run.evaluation;
  const RankLoad& load = run.load;
  EXPECT_EQ(spread.ranks, 2U);
  EXPECT_EQ(spread.threads, 2U);
  if (process_rank() == 0) {
    // One process, here, with another thread count: episode i is the same.
    const eval::Evaluation one = eval::evaluate(f.scenario, *f.policy, kEpisodes, {.seed = 33, .threads = 2});
    EXPECT_EQ(spread.config, one.config);
    EXPECT_EQ(spread.records, one.records);
    EXPECT_EQ(load.most_records_held, kEpisodes);
  } else {
    EXPECT_TRUE(spread.records.empty());
  }
  // The other rank ran a share of the episodes, and rank 0 the rest.
  EXPECT_GE(run.ran_elsewhere, 2 * kChunk);
  if (process_rank() == 0) {
    EXPECT_EQ(load.episodes + run.ran_elsewhere, kEpisodes);
  }
}

TEST(EvaluateOverTwoRanks, ARankOtherThanZeroHoldsAtMostOneChunk) {
  const Fixture f;
  const SpreadRun run = run_shared(f, kEpisodes, kChunk);
  const eval::Evaluation& spread = run.evaluation;
  const RankLoad& load = run.load;
  ASSERT_GE(run.ran_elsewhere, 2 * kChunk) << "the other rank was given no work in 8 runs";
  if (process_rank() != 0) {
    EXPECT_GT(load.chunks, 1U);
    EXPECT_LE(load.most_records_held, kChunk);
    EXPECT_GT(load.most_records_held, 0U);
    EXPECT_TRUE(spread.records.empty());
  }
  // Together the ranks ran every episode once: rank 0 tells the others how many it ran.
  const std::uint64_t ran_on_zero = from_output_process(process_rank() == 0 ? load.episodes : 0);
  if (process_rank() != 0) {
    EXPECT_EQ(ran_on_zero + load.episodes, kEpisodes);
  }
}

TEST(EvaluateOverTwoRanks, AResumedRunKeepsTheFinishedRecordsOnRankZero) {
  const Fixture f;
  const eval::Evaluation one = eval::evaluate(f.scenario, *f.policy, 400, f.options);
  RunJournal journal;
  std::vector<std::uint64_t> ran;
  if (process_rank() == 0) {
    for (std::uint64_t i = 0; i < 400; i += 2) journal.finished.push_back(one.records[i]);
    journal.sink = [&](const eval::EpisodeRecord& r) { ran.push_back(r.index); };
  }
  const eval::Evaluation resumed =
      evaluate_across_ranks(f.scenario, *f.policy, 400, f.options, std::move(journal), {.max_chunk = 10});
  if (process_rank() == 0) {
    EXPECT_EQ(resumed.records, one.records);
    EXPECT_EQ(ran.size(), 200U);  // the sink sees every record run now, wherever it ran
    for (const std::uint64_t i : ran) EXPECT_EQ(i % 2, 1U) << i;
  }
}

// Rank 0 announces three runs, the second one a policy its world refuses (an error met on
// every rank alike); rank 1 serves them all and ends with the announcement of the end.
TEST(EvaluateOverTwoRanks, TheOtherRanksServeTheRunsRankZeroAnnounces) {
  const Fixture f;
  BatchRunner runner({.command = "test"});
  const eval::Scenario isotropic = eval::make_isotropic_scenario({});
  const auto passive = policies::builtin_registry().create("passive");  // the lattice's alone
  if (process_rank() == 0) {
    const eval::Evaluation first = evaluate_announced(runner, f.scenario, *f.policy, 700, f.options);
    EXPECT_EQ(first.records, eval::evaluate(f.scenario, *f.policy, 700, f.options).records);
    EXPECT_THROW(evaluate_announced(runner, isotropic, *passive, 10, f.options), std::invalid_argument);
    const auto cone = policies::builtin_registry().create("cone");
    const eval::Evaluation third = evaluate_announced(runner, f.scenario, *cone, 300, {.seed = 8, .threads = 1});
    EXPECT_EQ(third.records, eval::evaluate(f.scenario, *cone, 300, {.seed = 8, .threads = 1}).records);
    EXPECT_EQ(third.ranks, 2U);
    announce_end_of_runs();
    EXPECT_EQ(serve_announced_runs(runner, policies::builtin_registry(), 1), 0U);  // rank 0 serves none
  } else {
    EXPECT_EQ(serve_announced_runs(runner, policies::builtin_registry(), 1), 3U);
  }
}

TEST(EvaluateOverTwoRanks, WhatRankZeroSharesEveryRankReceives) {
  const std::string text = from_output_process(process_rank() == 0 ? std::string("rank zero's words") : std::string());
  EXPECT_EQ(text, "rank zero's words");
  const double value = from_output_process(process_rank() == 0 ? 0.1 + 0.2 : -1.0);
  EXPECT_EQ(value, 0.1 + 0.2);
}

}  // namespace
}  // namespace olfsearch::run

int main(int argc, char** argv) {
  const olfsearch::run::MpiSession mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
