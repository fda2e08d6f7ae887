#include "run/results_store.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "eval/episode.hpp"
#include "run/version.hpp"

namespace olfsearch::run {
namespace {

class ResultsStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("olfsearch-store-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    path_ = dir_ / "results.db";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static eval::Evaluation evaluation(const std::string& policy, std::uint64_t seed, std::uint64_t episodes) {
    eval::Evaluation e;
    e.config = {policy, {{"world", "lattice"}, {"start", {0, 50}}, {"likelihood", "gauss"}, {"max_steps", 100000}},
                seed, episodes};
    for (std::uint64_t i = 0; i < episodes; ++i) {
      eval::EpisodeRecord r;
      r.index = i;
      r.seed = eval::episode_seed(seed, i);
      r.steps = static_cast<long>(100 + 7 * i);
      r.status = i % 5 == 4 ? eval::EpisodeStatus::step_limit : eval::EpisodeStatus::found;
      r.hits = static_cast<long>(i % 3);
      e.records.push_back(r);
    }
    e.wall_seconds = 1.25;
    e.threads = 4;
    e.ranks = 2;
    return e;
  }

  // Runs one SQL statement on the store behind its back.
  void tamper(const std::string& sql) const {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_close(db);
  }

  std::filesystem::path dir_;
  std::filesystem::path path_;
};

TEST_F(ResultsStoreTest, AnExperimentComesBackAsItWasRecorded) {
  std::vector<eval::Evaluation> runs{evaluation("cone", 3, 20), evaluation("pruned:p_c=0.01", 3, 20)};
  runs[1].records[7].status = eval::EpisodeStatus::error;
  runs[1].records[7].error = "the policy threw: 'x', \"y\"";
  runs[0].records[2].seed = std::numeric_limits<std::uint64_t>::max();  // beyond SQLite's signed range
  std::int64_t id = 0;
  {
    ResultsStore store(path_, ResultsStore::Access::read_write);
    id = store.record(describe_experiment("compare", "olfsearch compare --policies cone,pruned"), runs);
  }
  const ResultsStore store(path_, ResultsStore::Access::read_only);
  const std::vector<eval::Evaluation> loaded = store.load(id);
  ASSERT_EQ(loaded.size(), 2U);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    EXPECT_EQ(loaded[k].config, runs[k].config);
    EXPECT_EQ(loaded[k].records, runs[k].records);
    EXPECT_EQ(loaded[k].wall_seconds, runs[k].wall_seconds);
    EXPECT_EQ(loaded[k].threads, runs[k].threads);
    EXPECT_EQ(loaded[k].ranks, runs[k].ranks);
  }
}

TEST_F(ResultsStoreTest, TheListingSaysWhatEachExperimentRan) {
  ResultsStore store(path_, ResultsStore::Access::read_write);
  const eval::Evaluation one = evaluation("cone", 1, 10);
  const eval::Evaluation two[] = {evaluation("passive", 2, 30), evaluation("cone", 2, 30)};
  const std::int64_t first = store.record(describe_experiment("evaluate", "a"), std::span(&one, 1));
  const std::int64_t second = store.record(describe_experiment("compare", "b"), two);
  const std::vector<ExperimentSummary> all = store.experiments();
  ASSERT_EQ(all.size(), 2U);
  EXPECT_EQ(all[0].id, first);
  EXPECT_EQ(all[1].id, second);
  EXPECT_EQ(all[0].info.command, "evaluate");
  EXPECT_EQ(all[0].info.version, olfsearch_version());
  EXPECT_FALSE(all[0].info.host.empty());
  EXPECT_EQ(all[0].info.date.size(), std::string("2026-12-14T16:40:00Z").size());
  EXPECT_EQ(all[1].policies, (std::vector<std::string>{"passive", "cone"}));
  EXPECT_EQ(all[1].episodes, 60U);
  EXPECT_EQ(all[1].seed, 2U);
  EXPECT_DOUBLE_EQ(all[1].wall_seconds, 2.5);
}

TEST_F(ResultsStoreTest, AFailedRecordingLeavesNoHalfExperiment) {
  ResultsStore store(path_, ResultsStore::Access::read_write);
  const eval::Evaluation good = evaluation("cone", 1, 10);
  store.record(describe_experiment("evaluate", "a"), std::span(&good, 1));
  // The second run's spec is malformed, so recording fails after the experiment row and
  // the first run's episodes were inserted: the transaction must take them back.
  const eval::Evaluation runs[] = {evaluation("cone", 2, 10), evaluation("cone:nonsense", 2, 10)};
  EXPECT_ANY_THROW(store.record(describe_experiment("compare", "b"), runs));
  EXPECT_EQ(store.experiments().size(), 1U);
  tamper("SELECT 1");  // the store is not left locked
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* count = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "SELECT count(*) FROM episodes", -1, &count, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(count), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int64(count, 0), 10);
  sqlite3_finalize(count);
  sqlite3_close(db);
}

TEST_F(ResultsStoreTest, AStoreOfAnotherSchemaVersionIsRefused) {
  { const ResultsStore store(path_, ResultsStore::Access::read_write); }
  tamper("PRAGMA user_version = 99");
  for (const auto access : {ResultsStore::Access::read_only, ResultsStore::Access::read_write}) {
    try {
      const ResultsStore store(path_, access);
      FAIL() << "a store of schema version 99 was opened";
    } catch (const ResultsStoreError& e) {
      EXPECT_NE(std::string(e.what()).find("schema version 99"), std::string::npos) << e.what();
    }
  }
}

TEST_F(ResultsStoreTest, ADatabaseOrFileThatIsNoStoreIsRefused) {
  tamper("CREATE TABLE something (x)");
  EXPECT_THROW(ResultsStore(path_, ResultsStore::Access::read_write), ResultsStoreError);
  std::filesystem::remove(path_);
  std::ofstream(path_) << "policy,index,seed,steps,status,hits,error\n";
  EXPECT_THROW(ResultsStore(path_, ResultsStore::Access::read_write), ResultsStoreError);
  EXPECT_THROW(ResultsStore(path_, ResultsStore::Access::read_only), ResultsStoreError);
}

TEST_F(ResultsStoreTest, AMissingStoreIsNotCreatedForReading) {
  EXPECT_THROW(ResultsStore(path_, ResultsStore::Access::read_only), ResultsStoreError);
  EXPECT_FALSE(std::filesystem::exists(path_));
}

TEST_F(ResultsStoreTest, AnUnwritablePathIsRefused) {
  EXPECT_THROW(ResultsStore(dir_ / "missing" / "results.db", ResultsStore::Access::read_write), ResultsStoreError);
}

TEST_F(ResultsStoreTest, AnUnknownExperimentIsAnError) {
  const ResultsStore store(path_, ResultsStore::Access::read_write);
  EXPECT_THROW(store.load(1), ResultsStoreError);
}

}  // namespace
}  // namespace olfsearch::run
