// SPDX-License-Identifier: BSD-3-Clause
#include "reproduce/reproduction_deep_prior.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "reproduce/reproduction.hpp"
#include "stats/statistics.hpp"

namespace olfsearch::reproduce {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::IsSupersetOf;

// A CSV file (no quoted cells) as rows of cells by column name.
std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path << " was not written";
  const auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream text(line);
    std::string cell;
    while (std::getline(text, cell, ',')) cells.push_back(cell);
    return cells;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const auto cells = split(line);
    EXPECT_EQ(cells.size(), header.size()) << path << ": " << line;
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < cells.size() && i < header.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

// policy, start x, start y, prior kind: one cell of the experiment.
using Key = std::tuple<std::string, std::string, std::string, std::string>;
Key key_of(const std::map<std::string, std::string>& row) {
  return {row.at("policy"), row.at("start_x"), row.at("start_y"), row.at("prior")};
}

class DeepPriorFigureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    context_.out = std::filesystem::temp_directory_path() /
                   ("olfsearch-deep-prior-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(context_.out);
    context_.seed = 13;
    context_.threads = 2;
  }
  void TearDown() override { std::filesystem::remove_all(context_.out); }

  // Small enough for a test: 10 rows downwind, a fixed prior of 40 rows against 2 y0 = 20.
  static DeepPriorFigureOptions tiny() {
    return {.starts = {{0, 10}, {2, 10}},
            .policies = {"cone", "pruned", "robust-infotaxis"},
            .prior_depths = {40, 0},
            .episodes = 12,
            .max_steps = 20000};
  }

  ExperimentContext context_;
};

TEST_F(DeepPriorFigureTest, EveryPolicyRunsTheSameEpisodesFromEveryStartUnderEveryPrior) {
  const DeepPriorFigureOptions options = tiny();
  const ExperimentResult r = deep_prior_figure(options, context_);
  EXPECT_EQ(r.name, "deep_prior");
  EXPECT_THAT(r.files, IsSupersetOf({"deep_prior_histograms.csv", "deep_prior_summary.csv", "deep_prior_episodes.csv",
                                     "deep_prior.json"}));

  // Every (policy, start, prior) has one summary row, with the prior's resolved depth.
  const auto summary = read_csv(context_.out / "deep_prior_summary.csv");
  ASSERT_EQ(summary.size(), 3u * 2u * 2u);
  std::set<Key> cells;
  for (const auto& row : summary) {
    cells.insert(key_of(row));
    EXPECT_EQ(row.at("prior_depth"), row.at("prior") == "fixed" ? "40" : "20") << row.at("prior");
  }
  for (const char* policy : {"cone", "pruned", "robust-infotaxis"}) {
    for (const char* x : {"0", "2"}) {
      for (const char* prior : {"fixed", "2y0"}) {
        EXPECT_TRUE(cells.count({policy, x, "10", prior})) << policy << " from x = " << x << ", prior " << prior;
      }
    }
  }

  // The records: episodes 0..11 for every cell, episode i drawn from the same stream
  // everywhere (the same first contact), and the summary's counts are the records' counts.
  std::map<Key, std::vector<std::map<std::string, std::string>>> records;
  for (const auto& row : read_csv(context_.out / "deep_prior_episodes.csv")) records[key_of(row)].push_back(row);
  ASSERT_EQ(records.size(), cells.size());
  const auto& reference = records.begin()->second;
  for (const auto& row : summary) {
    const Key key = key_of(row);
    SCOPED_TRACE(std::get<0>(key) + " from x = " + std::get<1>(key) + ", prior " + std::get<3>(key));
    const auto& episodes = records.at(key);
    ASSERT_EQ(episodes.size(), options.episodes);
    EXPECT_EQ(row.at("episodes"), std::to_string(options.episodes));
    std::map<std::string, std::uint64_t> by_status;
    double found_steps = 0.0;
    for (std::size_t i = 0; i < episodes.size(); ++i) {
      EXPECT_EQ(episodes[i].at("index"), std::to_string(i));
      EXPECT_EQ(episodes[i].at("seed"), reference[i].at("seed"));
      ++by_status[episodes[i].at("status")];
      if (episodes[i].at("status") == "found") found_steps += std::stod(episodes[i].at("steps"));
    }
    const std::uint64_t found = by_status["found"];
    const std::uint64_t misses = options.episodes - found;
    EXPECT_EQ(row.at("found"), std::to_string(found));
    EXPECT_EQ(row.at("stranded"), std::to_string(by_status["stranded"]));
    EXPECT_EQ(row.at("step_limit"), std::to_string(by_status["step_limit"]));
    EXPECT_EQ(row.at("gave_up"), std::to_string(by_status["gave_up"]));
    EXPECT_EQ(row.at("error"), "0");
    EXPECT_DOUBLE_EQ(std::stod(row.at("miss_rate")), static_cast<double>(misses) / options.episodes);
    const stats::Interval ci = stats::clopper_pearson(misses, options.episodes);
    EXPECT_DOUBLE_EQ(std::stod(row.at("miss_lo")), ci.lo);
    EXPECT_DOUBLE_EQ(std::stod(row.at("miss_hi")), ci.hi);
    ASSERT_GT(found, 0u);
    EXPECT_NEAR(std::stod(row.at("mean")), found_steps / static_cast<double>(found), 1e-9 * found_steps);
  }

  // The histograms hold every found episode once, and only those.
  std::map<Key, double> binned;
  for (const auto& row : read_csv(context_.out / "deep_prior_histograms.csv")) {
    EXPECT_GT(std::stod(row.at("bin_lo")), 0.0);  // a log time axis
    binned[key_of(row)] += std::stod(row.at("count"));
  }
  for (const auto& row : summary) EXPECT_EQ(binned[key_of(row)], std::stod(row.at("found")));

  // cone and pruned read only the contact, so the prior cannot change their records.
  for (const char* policy : {"cone", "pruned"}) {
    for (const char* x : {"0", "2"}) {
      const auto& deep = records.at({policy, x, "10", "fixed"});
      const auto& known = records.at({policy, x, "10", "2y0"});
      for (std::size_t i = 0; i < deep.size(); ++i) {
        EXPECT_EQ(deep[i].at("steps"), known[i].at("steps")) << policy << " episode " << i;
        EXPECT_EQ(deep[i].at("status"), known[i].at("status")) << policy << " episode " << i;
      }
    }
  }

  // The JSON records each run's prior as the scenario ran it.
  std::ifstream in(context_.out / "deep_prior.json");
  const nlohmann::json json = nlohmann::json::parse(in);
  ASSERT_EQ(json["runs"].size(), cells.size());
  for (const nlohmann::json& run : json["runs"]) {
    EXPECT_EQ(run["prior_depth"], run["scenario"]["prior_depth"]);
    EXPECT_EQ(run["episodes"], options.episodes);
  }
  EXPECT_EQ(json["prior_depths"], nlohmann::json({40, 0}));
}

TEST_F(DeepPriorFigureTest, TheReportNamesThePriorBesideEveryNumber) {
  const ExperimentResult r = deep_prior_figure(tiny(), context_);
  // One finding per cell, one per policy against cone per start and prior, one per policy
  // and start for the known distance.
  ASSERT_EQ(r.findings.size(), 12u + 8u + 6u);
  for (const Finding& f : r.findings) {
    EXPECT_THAT(f.claim, HasSubstr("prior")) << f.claim;
    EXPECT_THAT(f.claim, ::testing::AnyOf(HasSubstr("40 rows"), HasSubstr("2 y0 = 20 rows"), HasSubstr("40-row")))
        << f.claim;
  }
  // The contact-only policies' check is a measurement that could fail, not a given.
  int checked = 0;
  for (const Finding& f : r.findings) {
    if (f.claim.find("reads only the contact") == std::string::npos) continue;
    ++checked;
    EXPECT_EQ(f.verdict, "yes") << f.claim << ": " << f.measured;
  }
  EXPECT_EQ(checked, 4);
  // The notes name the policies' parameter values (their registry defaults) and the size.
  EXPECT_THAT(r.notes, Contains(HasSubstr("robust-infotaxis:")));
  EXPECT_THAT(r.notes, Contains(HasSubstr("12 episodes per policy, start and prior")));
}

TEST_F(DeepPriorFigureTest, RefusesOptionsThatMeasureNothingBeforeAnyEpisode) {
  DeepPriorFigureOptions o = tiny();
  o.starts.clear();
  EXPECT_THROW(deep_prior_figure(o, context_), std::invalid_argument);
  o = tiny();
  o.prior_depths = {800, -1};
  EXPECT_THROW(deep_prior_figure(o, context_), std::invalid_argument);
  o.prior_depths = {800, 800};
  EXPECT_THROW(deep_prior_figure(o, context_), std::invalid_argument);
  o = tiny();
  o.episodes = 0;
  EXPECT_THROW(deep_prior_figure(o, context_), std::invalid_argument);
  o = tiny();
  o.policies = {"cone", "no-such-policy"};
  EXPECT_THROW(deep_prior_figure(o, context_), std::invalid_argument);
  o = tiny();
  o.starts = {{0, 10}, {0, 0}};  // at the source
  EXPECT_THROW(deep_prior_figure(o, context_), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(context_.out / "deep_prior_summary.csv"));
}

TEST_F(DeepPriorFigureTest, ThePlanRunsOnlyTheExperimentsItNames) {
  ReproductionPlan plan = ReproductionPlan::quick();
  plan.deep_prior = tiny();
  plan.deep_prior.episodes = 2;
  plan.only = {"deep_prior"};
  const std::vector<ExperimentResult> results = reproduce(plan, context_);
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].name, "deep_prior");
  EXPECT_FALSE(results[0].files.empty()) << results[0].notes.back();
  EXPECT_FALSE(std::filesystem::exists(context_.out / "fig1_plume.json"));
  EXPECT_TRUE(std::filesystem::exists(context_.out / "report.md"));

  std::filesystem::remove_all(context_.out);
  plan.only = {"deep_prior", "no-such-experiment"};
  EXPECT_THROW(reproduce(plan, context_), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(context_.out / "run_info.csv")) << "refused before anything ran";
}

TEST(DeepPriorPlan, BothPlansCompareTheThreePoliciesFromFig4sStartsOnAFixedAndTheKnownDistancePrior) {
  const ReproductionPlan quick = ReproductionPlan::quick();
  const ReproductionPlan full = ReproductionPlan::full();
  EXPECT_LT(quick.deep_prior.episodes, full.deep_prior.episodes);
  for (const ReproductionPlan* plan : {&quick, &full}) {
    EXPECT_NO_THROW(plan->deep_prior.validate());
    EXPECT_EQ(plan->deep_prior.starts, (std::vector<plume::Site>{{0, 50}, {10, 50}}));
    EXPECT_EQ(plan->deep_prior.policies, (std::vector<std::string>{"cone", "pruned", "robust-infotaxis"}));
    EXPECT_EQ(plan->deep_prior.prior_depths, (std::vector<int>{800, 0}));
  }
  EXPECT_THAT(ReproductionPlan::experiment_names(), Contains("deep_prior"));
}

}  // namespace
}  // namespace olfsearch::reproduce
