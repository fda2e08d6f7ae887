// SPDX-License-Identifier: BSD-3-Clause
// The command line as users meet it: the built binary, run through the shell. Bad input
// of every kind gets exit status 2 and exactly one line on stderr; good input writes
// reports that programs can read.

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/cli/process.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using olfsearch::test::read_file;
using olfsearch::test::Result;
using olfsearch::test::ScratchDir;

std::string slurp(const std::string& path) { return read_file(path); }

// `arguments` split at blanks (none of these tests needs a blank inside one).
Result run(const std::string& arguments, const ScratchDir& dir) {
  std::vector<std::string> argv{OLFSEARCH_BINARY};
  std::istringstream words(arguments);
  for (std::string w; words >> w;) argv.push_back(w);
  return olfsearch::test::run(argv, dir);
}

// Exit status 2, one line on stderr that names the problem, nothing on stdout.
void expect_refused(const std::string& arguments, const std::string& reason) {
  const ScratchDir dir;
  const Result r = run(arguments, dir);
  EXPECT_EQ(r.status, 2) << arguments;
  EXPECT_THAT(r.err, StartsWith("olfsearch: ")) << arguments;
  EXPECT_THAT(r.err, HasSubstr(reason)) << arguments;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << arguments << "\n" << r.err;
  EXPECT_EQ(r.out, "") << arguments;
}

TEST(CommandLine, RefusesAnUnknownPolicyOrParameter) {
  expect_refused("evaluate --policy conne --start 0,50", "unknown policy 'conne'");
  expect_refused("evaluate --policy pruned:pc=0.1 --start 0,50", "unknown parameter 'pc'");
  expect_refused("evaluate --policy pruned:p_c=x --start 0,50", "needs a finite number");
  expect_refused("compare --policies cone,conne --start 0,50", "unknown policy 'conne'");
  expect_refused("trajectory --policy conne --start 0,50 --seed 1", "unknown policy 'conne'");
}

TEST(CommandLine, RefusesAProbabilityOutsideTheUnitInterval) {
  expect_refused("evaluate --policy pruned:p_c=1.5 --start 0,50", "[0, 1]");
  expect_refused("evaluate --policy cone --start 0,50 --wind 1.2,0,-0.2", "[0, 1]");
  expect_refused("evaluate --policy cone --start 0,50 --wind 0.5,0.5,0.5", "sum to 1");
}

TEST(CommandLine, RefusesAnExactPmfTrimOutsideTheUnitInterval) {
  expect_refused("exact --policy cone --start 0,10 --pmf-trim 1.5", "--pmf-trim");
  expect_refused("exact --policy cone --start 0,10 --pmf-trim -1e-3", "--pmf-trim");
  expect_refused("exact --policy cone --start 0,10 --pmf-trim x", "--pmf-trim");
}

TEST(CommandLine, RefusesAnUnknownExactMethod) {
  expect_refused("exact --policy cone --start 0,10 --method fft", "--method");
  expect_refused("scaling --exact --policy cone --y0 10,20 --method fft", "--method");
}

TEST(CommandLine, RefusesAStartAtOrUpwindOfTheSource) {
  expect_refused("evaluate --policy cone --start 0,0", "downwind of the source");
  expect_refused("evaluate --policy cone --start 3,-5", "downwind of the source");
  expect_refused("compare --policies cone,passive --start 0,0", "downwind of the source");
  expect_refused("evaluate --policy cone --start 60,50", "no patch can reach");
}

TEST(CommandLine, RefusesMalformedNumbers) {
  expect_refused("evaluate --policy cone --start 1,x", "--start: expects two whole numbers");
  expect_refused("evaluate --policy cone --start 1", "--start: expects two whole numbers");
  expect_refused("evaluate --policy cone --start 0,50 --episodes abc", "--episodes");
  expect_refused("evaluate --policy cone --start 0,50 --episodes -3", "--episodes");
  expect_refused("evaluate --policy cone --start 0,50 --seed 1e3", "--seed");
  expect_refused("evaluate --policy cone --start 0,50 --max-steps 0", "--max-steps");
  expect_refused("evaluate --policy cone --start 0,50 --threads two", "--threads");
  expect_refused("trajectory --policy cone --start 0,50 --seed x", "--seed");
}

TEST(CommandLine, RefusesZeroEpisodesAnUnknownLikelihoodAndUnwritableFiles) {
  expect_refused("evaluate --policy cone --start 0,50 --episodes 0", "--episodes: must be at least 1");
  expect_refused("evaluate --policy cone --start 0,50 --likelihood poisson", "--likelihood: poisson not in {gauss,exact}");
  expect_refused("evaluate --policy cone --start 0,50 --json /nonexistent-dir/report.json", "cannot write");
  expect_refused("compare --policies cone --start 0,50 --csv /nonexistent-dir/r.csv", "cannot write");
  expect_refused("evaluate --start 0,50", "--policy");
  expect_refused("evaluate --policy cone --start 0,50 --no-such-option 3", "no-such-option");
}

TEST(CommandLine, RefusesModelFactorsOutsideTheirRangeOrOutsideTheWindyModel) {
  expect_refused("evaluate --model windy --policy infotaxis --model-d-factor 0", "--model-d-factor must lie in");
  expect_refused("evaluate --model windy --policy infotaxis --model-v-factor 2000", "--model-v-factor must lie in");
  expect_refused("evaluate --model windy --policy infotaxis --model-r-factor -1", "--model-r-factor must lie in");
  expect_refused("evaluate --model windy --policy infotaxis --model-r-factor x", "--model-r-factor");
  expect_refused("evaluate --policy cone --start 0,50 --model-d-factor 2", "--model-d-factor does not apply");
}

// The windy formula of the filament plume and movies (--formula windy): its values must be
// positive, its options go with it alone, and a searcher as large as the plume's decay
// length is refused by the 2d kernel.
TEST(CommandLine, RefusesInconsistentSettingsOfTheWindyFormula) {
  const std::string f = "evaluate --model filament --policy infotaxis --episodes 1 ";
  expect_refused(f + "--formula windy --windy-d 0", "--windy-d must be positive");
  expect_refused(f + "--formula windy --windy-v -1", "--windy-v must be positive");
  expect_refused(f + "--formula windy --windy-r x", "--windy-r");
  expect_refused(f + "--windy-d 0.2", "add --formula windy");
  expect_refused(f + "--model-r-factor 2", "add --formula windy");
  expect_refused(f + "--formula windy --iso-lambda 3", "not --formula windy");
  expect_refused(f + "--formula windy --table t.txt", "with --table the posterior uses the measured table");
  expect_refused(f + "--formula windy --model-d-factor 0", "--model-d-factor must lie in");
  expect_refused(f + "--formula windy --windy-size 10", "lambda > a");
  expect_refused(f + "--formula gusty", "--formula");
  expect_refused(f + "--formula windy --v-bar 2", "--v-bar does not apply to --model filament");
  expect_refused("evaluate --model windy --policy infotaxis --formula windy", "--formula does not apply to --model windy");
  expect_refused("likelihood --model filament --formula windy --out t.txt", "the likelihood command measures one");
  expect_refused("plume --model filament --movie m.h5 --windy-d 0.1", "the plume command has none");
}

TEST(CommandLine, EvaluateWritesAJsonReportWithEveryKeyAndOneCsvRowPerEpisode) {
  const ScratchDir dir;
  const std::string json = (dir / "evaluate.json").string();
  const std::string csv = (dir / "evaluate.csv").string();
  const Result r = run("evaluate --policy pruned:p_c=0.02 --start 2,20 --episodes 40 --seed 5 --threads 2 --json " +
                       json + " --csv " + csv, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("miss rate [95% CI]"));
  const nlohmann::json document = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(document["command"], "evaluate");
  ASSERT_EQ(document["results"].size(), 1U) << "one policy, one result";
  const nlohmann::json& j = document["results"][0];
  for (const char* key : {"policy", "params", "start", "episodes", "seed", "max_steps", "found", "miss_rate",
                          "miss_rate_ci95", "search_time", "pdf", "wall_seconds", "episodes_per_second"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"mean", "mean_ci95", "median", "p10", "p90", "std"}) {
    EXPECT_TRUE(j["search_time"].contains(key)) << key;
  }
  for (const char* key : {"bin_edges", "counts", "density"}) EXPECT_TRUE(j["pdf"].contains(key)) << key;
  EXPECT_EQ(j["policy"], "pruned");
  EXPECT_EQ(j["params"]["p_c"], 0.02);
  EXPECT_EQ(j["start"], nlohmann::json({2, 20}));
  EXPECT_EQ(j["episodes"], 40);
  EXPECT_EQ(j["seed"], 5);
  const std::string rows = slurp(csv);
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 41) << "a header and one row per episode";
}

TEST(CommandLine, CompareWritesOneObjectPerPolicyAndATable) {
  const ScratchDir dir;
  const std::string json = (dir / "compare.json").string();
  const Result r = run("compare --policies passive,cone,pruned:p_c=0.02,max-likelihood --start 0,12 --episodes 20 --json " + json, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"passive", "cone", "pruned:p_c=0.02", "max-likelihood"}) EXPECT_THAT(r.out, HasSubstr(name));
  const nlohmann::json list = nlohmann::json::parse(slurp(json))["results"];
  ASSERT_TRUE(list.is_array());
  ASSERT_EQ(list.size(), 4U);
  EXPECT_EQ(list[2]["policy"], "pruned");
  EXPECT_EQ(list[3]["policy"], "max-likelihood");
}

TEST(CommandLine, TrajectoryListsTheVisitedSitesAsATableOrCsv) {
  const ScratchDir dir;
  const Result table = run("trajectory --policy cone --start 0,10 --seed 3", dir);
  ASSERT_EQ(table.status, 0) << table.err;
  EXPECT_THAT(table.out, HasSubstr("found after"));
  EXPECT_THAT(table.out, HasSubstr("     0      0     10  hit"));
  const std::string csv = (dir / "trajectory.csv").string();
  const Result written = run("trajectory --policy cone --start 0,10 --seed 3 --csv " + csv, dir);
  ASSERT_EQ(written.status, 0) << written.err;
  const std::string rows = slurp(csv);
  EXPECT_THAT(rows, StartsWith("step,x,y,hits,dx\n0,0,10,1,"));
  // The same episode as evaluate's episode 0 of seed 3.
  const std::string records = (dir / "records.csv").string();
  ASSERT_EQ(run("evaluate --policy cone --start 0,10 --seed 3 --episodes 1 --csv " + records, dir).status, 0);
  const std::string steps = table.out.substr(table.out.find("found after ") + 12);
  EXPECT_THAT(slurp(records), HasSubstr(",found,")) << "episode 0 is found in both";
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), std::stol(steps) + 2) << "header, start and one row per step";
}

TEST(CommandLine, PoliciesListsEveryPolicyWithItsParameters) {
  const ScratchDir dir;
  const Result r = run("policies", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"passive", "max-likelihood", "cone", "pruned"}) EXPECT_THAT(r.out, HasSubstr(name));
  EXPECT_THAT(r.out, HasSubstr("p_c = 0.01 in [0, 1]"));
}

}  // namespace
