// SPDX-License-Identifier: BSD-3-Clause
// `mpirun -n 2 olfsearch evaluate|compare|tune|scaling|reproduce ...` on one machine gives
// every record and every statistic of a single process with the same seed; only rank 0
// writes; a checkpoint resumes under another rank count; an error on a rank ends the job
// with status 2.
#include <filesystem>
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

std::vector<std::string> single(std::vector<std::string> args) {
  args.insert(args.begin(), kBinary);
  return args;
}

std::vector<std::string> mpirun(int ranks, std::vector<std::string> args) {
  allow_mpirun_here();
  args.insert(args.begin(), {kMpiexec, "-n", std::to_string(ranks), "--oversubscribe", kBinary});
  return args;
}

std::vector<std::string> outputs(const ScratchDir& dir, const std::string& tag) {
  return {"--json", (dir / (tag + ".json")).string(), "--csv", (dir / (tag + ".csv")).string()};
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// A CSV without its last column, when that is the run's wall time (a tune trace's).
std::string without_wall_time(const std::string& csv) {
  if (csv.substr(0, csv.find('\n')).ends_with(",wall_seconds")) {
    std::string out;
    std::size_t begin = 0;
    while (begin < csv.size()) {
      const std::size_t end = csv.find('\n', begin);
      const std::string line = csv.substr(begin, end - begin);
      out += line.substr(0, line.rfind(',')) + '\n';
      if (end == std::string::npos) break;
      begin = end + 1;
    }
    return out;
  }
  return csv;
}

void expect_same_results(const ScratchDir& dir, const std::string& a, const std::string& b) {
  const std::string csv = read_file(dir / (a + ".csv"));
  EXPECT_GT(count_lines(csv), 1);
  EXPECT_EQ(without_wall_time(csv), without_wall_time(read_file(dir / (b + ".csv"))));
  EXPECT_EQ(without_cost(nlohmann::json::parse(read_file(dir / (a + ".json")))),
            without_cost(nlohmann::json::parse(read_file(dir / (b + ".json")))));
}

TEST(DistributedRun, TwoRanksGiveTheRecordsAndStatisticsOfOneProcess) {
  const ScratchDir dir;
  const std::vector<std::string> run_args{"evaluate", "--policy", "pruned:p_c=0.05", "--start", "3,25",
                                          "--episodes", "3000", "--seed", "7"};
  const Result one = run(single(run_args + outputs(dir, "one") + std::vector<std::string>{"--threads", "2"}), dir);
  ASSERT_EQ(one.status, 0) << one.err;
  const Result two = run(mpirun(2, run_args + outputs(dir, "two") + std::vector<std::string>{"--threads", "1"}), dir);
  ASSERT_EQ(two.status, 0) << two.err;
  expect_same_results(dir, "one", "two");
  // Only rank 0 speaks: one description line, one table.
  EXPECT_EQ(count_lines(two.out), count_lines(one.out)) << two.out;
  EXPECT_EQ(two.out.substr(0, two.out.find('\n')), one.out.substr(0, one.out.find('\n')));
  const auto json = nlohmann::json::parse(read_file(dir / "two.json"))["results"][0];
  EXPECT_EQ(json["threads"], 2);
}

TEST(DistributedRun, ACompareOverTwoRanksOfTwoThreadsMatchesOneProcessForEveryPolicy) {
  const ScratchDir dir;
  const std::vector<std::string> run_args{"compare", "--policies", "passive,cone,max-likelihood", "--start", "-2,15",
                                          "--episodes", "300", "--seed", "3", "--threads", "2",
                                          "--max-steps", "2000"};
  const Result one = run(single(run_args + outputs(dir, "one")), dir);
  ASSERT_EQ(one.status, 0) << one.err;
  const Result two = run(mpirun(2, run_args + outputs(dir, "two")), dir);
  ASSERT_EQ(two.status, 0) << two.err;
  expect_same_results(dir, "one", "two");
}

// Every rank runs the same NLopt search on the same records, so the trace, the optimum and
// its fresh re-evaluation are those of one process.
TEST(DistributedRun, ATuneOverTwoRanksFollowsTheTraceOfOneProcess) {
  const ScratchDir dir;
  const std::vector<std::string> run_args{"tune", "--policy", "pruned", "--param", "p_c=0.001:0.1", "--max-evals",
                                          "5", "--max-miss", "0.05", "--start", "0,20", "--episodes", "300",
                                          "--seed", "4", "--threads", "1"};
  const Result one = run(single(run_args + outputs(dir, "one")), dir);
  ASSERT_EQ(one.status, 0) << one.err;
  const Result two = run(mpirun(2, run_args + outputs(dir, "two")), dir);
  ASSERT_EQ(two.status, 0) << two.err;
  expect_same_results(dir, "one", "two");
  EXPECT_EQ(nlohmann::json::parse(read_file(dir / "two.json"))["results"][0]["trace"].size(), 5U);
}

TEST(DistributedRun, AScalingStudyOverTwoRanksMatchesOneProcess) {
  const ScratchDir dir;
  const std::vector<std::string> run_args{"scaling", "--policy", "cone", "--y0", "10,20,40", "--episodes", "400",
                                          "--seed", "5", "--threads", "1"};
  const Result one = run(single(run_args + outputs(dir, "one")), dir);
  ASSERT_EQ(one.status, 0) << one.err;
  const Result two = run(mpirun(2, run_args + outputs(dir, "two")), dir);
  ASSERT_EQ(two.status, 0) << two.err;
  expect_same_results(dir, "one", "two");
}

// reproduce runs its experiments on rank 0, which announces each run to the other rank
// (run/announced_runs.hpp); rank 0 alone writes, the data of one process.
TEST(DistributedRun, AQuickReproductionOverTwoRanksWritesTheDataOfOneProcess) {
  const ScratchDir dir;
  const std::vector<std::string> run_args{"reproduce", "--quick", "--threads", "1"};
  const Result one = run(single(run_args + std::vector<std::string>{"--out", (dir / "one").string()}), dir);
  ASSERT_EQ(one.status, 0) << one.err;
  const Result two = run(mpirun(2, run_args + std::vector<std::string>{"--out", (dir / "two").string()}), dir);
  ASSERT_EQ(two.status, 0) << two.err;
  // Every data file of every experiment, Fig. 3's drawn trajectory included (rank 0 picks
  // it from records only it holds); run_info.csv names the process count.
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "one")) {
    const std::string data = entry.path().filename().string();
    if (entry.path().extension() != ".csv" || data == "run_info.csv") continue;
    const std::string expected = read_file(entry.path());
    EXPECT_GT(count_lines(expected), 1) << data;
    EXPECT_EQ(read_file(dir / "two" / data), expected) << data;
    ++compared;
  }
  EXPECT_GE(compared, 20);
}

// A checkpoint holds records, not ranks: one written by a single process (cut short here
// to its first 700 records, as a kill would leave it) resumes over two ranks.
TEST(DistributedRun, ACheckpointOfOneProcessResumesOverTwoRanks) {
  const ScratchDir dir;
  const std::string checkpoint = (dir / "run.ckpt").string();
  const std::vector<std::string> run_args{"evaluate", "--policy", "cone", "--start", "0,20",
                                          "--episodes", "2000", "--seed", "12", "--threads", "1"};
  ASSERT_EQ(run(single(run_args + outputs(dir, "one") + std::vector<std::string>{"--checkpoint", checkpoint}), dir)
                .status,
            0);
  std::string text = read_file(checkpoint);
  std::size_t end = 0;
  // The header, the run's declaration, then 700 episodes.
  for (int line = 0; line < 2 + 700; ++line) end = text.find('\n', end) + 1;
  write_file(checkpoint, text.substr(0, end));

  const Result two = run(mpirun(2, run_args + outputs(dir, "two") + std::vector<std::string>{"--checkpoint", checkpoint}),
                         dir);
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_NE(two.err.find("700 of 2000 episodes"), std::string::npos) << two.err;
  expect_same_results(dir, "one", "two");
  EXPECT_EQ(count_lines(read_file(checkpoint)), 2 + 2000);
}

TEST(DistributedRun, AnErrorOnRankZeroEndsTheJobWithStatus2) {
  const ScratchDir dir;
  write_file(dir / "bad.ckpt", "not a checkpoint\n");
  const Result r = run(mpirun(2, {"evaluate", "--policy", "cone", "--start", "0,20", "--episodes", "100000",
                                  "--checkpoint", (dir / "bad.ckpt").string()}),
                       dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("olfsearch (rank 0): error: --checkpoint:"), std::string::npos) << r.err;
}

TEST(DistributedRun, BadArgumentsUnderMpirunAreOneLineAndStatus2) {
  const ScratchDir dir;
  const Result r = run(mpirun(2, {"evaluate", "--policy", "cone", "--start", "0,20", "--episodes", "x"}), dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--episodes: expects a whole number"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace olfsearch::test
