// SPDX-License-Identifier: BSD-3-Clause
// Kill and resume: an olfsearch run killed with SIGKILL part-way, then started again with
// the same command and --checkpoint, ends with exactly the records and statistics of a
// run never interrupted.
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/cli/process.hpp"
#include "tests/cli/without_cost.hpp"

namespace olfsearch::test {
namespace {

const std::string kBinary = OLFSEARCH_BINARY;

// What depends on how a run went, and the provenance (command line and time) and notes
// for people, which carry durations too.
nlohmann::json comparable(const nlohmann::json& report) {
  return test::without_cost(report, {"notes", "preamble", "olfsearch_version", "commit", "command", "command_line",
                                     "created"});
}

std::vector<std::string> with_outputs(std::vector<std::string> argv, const ScratchDir& dir, const std::string& tag) {
  argv.insert(argv.end(), {"--json", (dir / (tag + ".json")).string(), "--csv", (dir / (tag + ".csv")).string()});
  return argv;
}

// Counts the lines of a growing file, reading only what was appended since last time.
class LineCounter {
 public:
  explicit LineCounter(std::filesystem::path path) : path_(std::move(path)) {}
  long count() {
    std::ifstream in(path_, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(offset_));
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
      const auto n = static_cast<std::size_t>(in.gcount());
      lines_ += std::count(buffer, buffer + n, '\n');
      offset_ += n;
    }
    return lines_;
  }

 private:
  std::filesystem::path path_;
  std::size_t offset_ = 0;
  long lines_ = 0;
};

// Starts `argv`, waits until its checkpoint holds at least `records` lines after its header
// (records and run declarations), kills it with SIGKILL, and returns how many it held then.
long kill_after(const std::vector<std::string>& argv, const std::filesystem::path& checkpoint, long records,
                const ScratchDir& dir) {
  Child child(argv, dir / "killed.out", dir / "killed.err");
  LineCounter lines(checkpoint);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (lines.count() < 1 + records) {
    if (!child.running() || std::chrono::steady_clock::now() > deadline) {
      ADD_FAILURE() << "the run ended (or stalled) before it could be killed: " << child.err();
      return 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_TRUE(child.running()) << "the run finished before the kill: make it longer";
  child.kill(SIGKILL);
  const int status = child.wait();
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  return count_lines(read_file(checkpoint)) - 1;
}

TEST(ResumedRun, AKilledEvaluationResumedWithTheSameCommandEqualsAnUninterruptedOne) {
  const ScratchDir dir;
  const std::string checkpoint = (dir / "run.ckpt").string();
  // Long enough (about a second of CPU) that the kill lands mid-way.
  const std::vector<std::string> command{kBinary,   "evaluate", "--policy",     "cone",    "--start",
                                         "2,50",    "--seed",   "4",            "--episodes", "100000",
                                         "--threads", "2",      "--checkpoint", checkpoint};
  const long stored = kill_after(command, checkpoint, 60, dir);
  ASSERT_GE(stored, 60);
  ASSERT_LT(stored, 100000);
  // As a crash in the middle of a write would leave it.
  write_file(checkpoint, read_file(checkpoint) + "0\t17\t12345");

  const Result resumed = run(with_outputs(command, dir, "resumed"), dir);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resuming from the checkpoint"), std::string::npos) << resumed.err;
  EXPECT_NE(resumed.err.find("a torn last line discarded"), std::string::npos) << resumed.err;
  EXPECT_EQ(count_lines(read_file(checkpoint)), 2 + 100000);  // the header, the run, its episodes

  std::vector<std::string> plain(command.begin(), command.end() - 2);
  const Result uninterrupted = run(with_outputs(plain, dir, "plain"), dir);
  ASSERT_EQ(uninterrupted.status, 0) << uninterrupted.err;
  EXPECT_EQ(read_file(dir / "resumed.csv"), read_file(dir / "plain.csv"));
  EXPECT_EQ(comparable(nlohmann::json::parse(read_file(dir / "resumed.json"))),
            comparable(nlohmann::json::parse(read_file(dir / "plain.json"))));

  // Run once more: the checkpoint is complete, so nothing runs and nothing is appended.
  const Result again = run(with_outputs(command, dir, "again"), dir);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(count_lines(read_file(checkpoint)), 2 + 100000);
  EXPECT_EQ(read_file(dir / "again.csv"), read_file(dir / "plain.csv"));
}

TEST(ResumedRun, AKilledComparisonResumesEveryPolicyFromOneCheckpoint) {
  const ScratchDir dir;
  const std::string checkpoint = (dir / "compare.ckpt").string();
  const std::vector<std::string> command{kBinary,   "compare", "--policies", "cone,pruned:p_c=0.05", "--start",
                                         "-1,50",   "--seed",  "9",          "--episodes",           "50000",
                                         "--threads", "2",     "--checkpoint", checkpoint};
  // The kill lands after the first policy finished, during the second.
  const long stored = kill_after(command, checkpoint, 50000 + 50, dir);
  ASSERT_GE(stored, 50050);
  ASSERT_LT(stored, 100000);

  const Result resumed = run(with_outputs(command, dir, "resumed"), dir);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  std::vector<std::string> plain(command.begin(), command.end() - 2);
  const Result uninterrupted = run(with_outputs(plain, dir, "plain"), dir);
  ASSERT_EQ(uninterrupted.status, 0) << uninterrupted.err;
  EXPECT_EQ(read_file(dir / "resumed.csv"), read_file(dir / "plain.csv"));
  EXPECT_EQ(comparable(nlohmann::json::parse(read_file(dir / "resumed.json"))),
            comparable(nlohmann::json::parse(read_file(dir / "plain.json"))));
}

// The tuner's runs are declared as it makes them; a resumed search reads the finished
// evaluations back, so NLopt sees the same values and asks for the same points.
TEST(ResumedRun, AKilledTuningResumedWithTheSameCommandEqualsAnUninterruptedOne) {
  const ScratchDir dir;
  const std::string checkpoint = (dir / "tune.ckpt").string();
  const std::vector<std::string> command{
      kBinary,      "tune",  "--policy",    "pruned", "--param",   "p_c=0.001:0.1:log", "--max-evals", "6",
      "--start",    "0,30",  "--episodes",  "40000",  "--threads", "2",                 "--seed",      "3",
      "--fresh-episodes", "2000", "--checkpoint", checkpoint};
  // Killed during its third evaluation.
  const long stored = kill_after(command, checkpoint, 2 * 40001 + 100, dir);
  ASSERT_GE(stored, 2 * 40001 + 100);

  const Result resumed = run(with_outputs(command, dir, "resumed"), dir);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resuming from the checkpoint"), std::string::npos) << resumed.err;
  std::vector<std::string> plain(command.begin(), command.end() - 2);
  const Result uninterrupted = run(with_outputs(plain, dir, "plain"), dir);
  ASSERT_EQ(uninterrupted.status, 0) << uninterrupted.err;
  EXPECT_EQ(comparable(nlohmann::json::parse(read_file(dir / "resumed.json"))),
            comparable(nlohmann::json::parse(read_file(dir / "plain.json"))));
}

TEST(ResumedRun, AKilledReproductionResumedWithTheSameCommandWritesTheSameData) {
  const ScratchDir dir;
  const std::string checkpoint = (dir / "reproduce.ckpt").string();
  const auto command = [&](const std::string& out, bool with_checkpoint) {
    std::vector<std::string> argv{kBinary, "reproduce", "--quick", "--out", (dir / out).string()};
    if (with_checkpoint) argv.insert(argv.end(), {"--checkpoint", checkpoint});
    return argv;
  };
  const long stored = kill_after(command("resumed", true), checkpoint, 3000, dir);
  ASSERT_GE(stored, 3000);
  const Result resumed = run(command("resumed", true), dir);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const Result uninterrupted = run(command("plain", false), dir);
  ASSERT_EQ(uninterrupted.status, 0) << uninterrupted.err;
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "plain")) {
    const std::string name = entry.path().filename().string();
    const std::filesystem::path other = dir / "resumed" / name;
    if (entry.path().extension() == ".csv") {
      EXPECT_EQ(read_file(other), read_file(entry.path())) << name;
      ++compared;
    } else if (entry.path().extension() == ".json") {
      EXPECT_EQ(comparable(nlohmann::json::parse(read_file(other))),
                comparable(nlohmann::json::parse(read_file(entry.path()))))
          << name;
      ++compared;
    }
  }
  EXPECT_GE(compared, 10);
}

// tune and reproduce record every evaluation they made as one experiment, which report lists.
TEST(RecordedRun, TuneAndReproduceAreRecordedAndListed) {
  const ScratchDir dir;
  const std::string db = (dir / "r.db").string();
  const Result tuned = run({kBinary, "tune", "--policy", "pruned", "--param", "p_c=0.001:0.1:log", "--max-evals", "3",
                            "--start", "0,20", "--episodes", "200", "--db", db},
                           dir);
  ASSERT_EQ(tuned.status, 0) << tuned.err;
  EXPECT_NE(tuned.out.find("recorded as experiment 1"), std::string::npos) << tuned.out;
  const Result reproduced = run({kBinary, "reproduce", "--quick", "--out", (dir / "out").string(), "--db", db}, dir);
  ASSERT_EQ(reproduced.status, 0) << reproduced.err;
  EXPECT_NE(reproduced.out.find("recorded as experiment 2"), std::string::npos) << reproduced.out;
  const Result listed = run({kBinary, "report", "--db", db}, dir);
  ASSERT_EQ(listed.status, 0) << listed.err;
  EXPECT_NE(listed.out.find("tune"), std::string::npos) << listed.out;
  EXPECT_NE(listed.out.find("reproduce"), std::string::npos) << listed.out;
}

}  // namespace
}  // namespace olfsearch::test
