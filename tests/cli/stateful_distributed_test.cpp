// SPDX-License-Identifier: BSD-3-Clause
// The worlds whose plume has a state (the filament plume, a recorded movie) give every
// record and every statistic of a run alike with 1 thread, 2 threads and 2 MPI ranks: an
// episode's plume is drawn from the episode's own stream, so how episodes are spread over
// threads and processes cannot change them.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/cli/process.hpp"
#include "tests/cli/without_cost.hpp"

namespace olfsearch::test {
namespace {

const std::string kBinary = OLFSEARCH_BINARY;
const std::string kMpiexec = OLFSEARCH_MPIEXEC;

using Args = std::vector<std::string>;

Args operator+(Args a, const Args& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Args outputs(const ScratchDir& dir, const std::string& tag) {
  return {"--json", (dir / (tag + ".json")).string(), "--csv", (dir / (tag + ".csv")).string()};
}

// Runs `args` with one thread, with two, and over two ranks of one thread each; every
// record (the CSV) and every statistic (the JSON without its costs) must agree.
void expect_alike_however_spread(const ScratchDir& dir, const Args& args) {
  const Result one = run(Args{kBinary} + args + outputs(dir, "one") + Args{"--threads", "1"}, dir);
  ASSERT_EQ(one.status, 0) << one.err;
  const Result two = run(Args{kBinary} + args + outputs(dir, "two") + Args{"--threads", "2"}, dir);
  ASSERT_EQ(two.status, 0) << two.err;
  allow_mpirun_here();
  const Result ranks = run(Args{kMpiexec, "-n", "2", "--oversubscribe", kBinary} + args + outputs(dir, "ranks") +
                               Args{"--threads", "1"},
                           dir);
  ASSERT_EQ(ranks.status, 0) << ranks.err;

  const std::string csv = read_file(dir / "one.csv");
  // A header and one row per episode of each policy: records to compare, none of them errors.
  EXPECT_GT(count_lines(csv), 4);
  EXPECT_EQ(csv.find(",error,"), std::string::npos) << csv;
  const auto reference = without_cost(nlohmann::json::parse(read_file(dir / "one.json")));
  for (const std::string tag : {"two", "ranks"}) {
    EXPECT_EQ(read_file(dir / (tag + ".csv")), csv) << tag;
    EXPECT_EQ(without_cost(nlohmann::json::parse(read_file(dir / (tag + ".json")))), reference) << tag;
  }
}

// A small arena (1 m to either side, 0.5 m upwind, 2 m downwind of the source) keeps each
// episode to a few hundred looks.
const Args kSmallArena{"--arena", "1,0.5,2"};

TEST(StatefulDistributedRun, FilamentEpisodesAreAlikeWithOneAndTwoThreadsAndTwoRanks) {
  const ScratchDir dir;
  expect_alike_however_spread(dir, Args{"compare", "--model", "filament", "--policies",
                                        "infotaxis,counterturning,cone", "--downwind", "1", "--episodes", "6",
                                        "--seed", "5", "--max-steps", "300"} +
                                       kSmallArena);
}

TEST(StatefulDistributedRun, MovieEpisodesAreAlikeWithOneAndTwoThreadsAndTwoRanks) {
  const ScratchDir dir;
  const std::string movie = (dir / "movie.h5").string();
  const Result recorded = run(Args{kBinary, "plume", "--model", "filament", "--movie", movie, "--frames", "200",
                                   "--seed", "3"} +
                                  kSmallArena,
                              dir);
  ASSERT_EQ(recorded.status, 0) << recorded.err;
  expect_alike_however_spread(dir, Args{"compare", "--model", "movie", "--movie", movie, "--movie-start", "0,20",
                                        "--policies", "max-likelihood,counterturning", "--episodes", "6", "--seed",
                                        "9", "--max-steps", "300"});
}

}  // namespace
}  // namespace olfsearch::test
