// SPDX-License-Identifier: BSD-3-Clause
// `olfsearch scaling` and `olfsearch reproduce` as a user runs them: the scaling JSON carries
// the contract's `fit` and parses; bad input gets one line on stderr and exit status 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/cli/process.hpp"

namespace olfsearch::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kBinary = OLFSEARCH_BINARY;

TEST(ScalingCommand, WritesAListOfEvaluationsWithTheFitAndThePlotsTable) {
  const ScratchDir dir;
  const Result r = run({kBinary, "scaling", "--policy", "cone", "--y0", "10,20,40", "--episodes", "150", "--seed", "4",
                        "--threads", "2", "--json", (dir / "s.json").string(), "--csv", (dir / "s.csv").string()},
                       dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("fit of the median"));
  const nlohmann::json document = nlohmann::json::parse(read_file(dir / "s.json"));
  EXPECT_EQ(document["command"], "scaling");
  ASSERT_EQ(document["results"].size(), 1u) << "one study";
  const nlohmann::json& json = document["results"][0];
  EXPECT_EQ(json["policy"], "cone");
  ASSERT_EQ(json["runs"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const nlohmann::json& run = json["runs"][i];
    EXPECT_EQ(run["y0"], std::vector<int>({10, 20, 40})[i]);
    // Each is an evaluate-style object.
    for (const char* key : {"policy", "params", "start", "episodes", "seed", "max_steps", "found", "miss_rate",
                            "miss_rate_ci95", "search_time", "pdf", "wall_seconds", "episodes_per_second"}) {
      EXPECT_TRUE(run.contains(key)) << key;
    }
    EXPECT_EQ(run["episodes"], 150);
  }
  for (const char* key : {"exponent", "exponent_se", "prefactor"}) EXPECT_TRUE(json["fit"][key].is_number()) << key;
  EXPECT_EQ(json["fit"]["statistic"], "median");
  for (const char* statistic : {"median", "mean", "t_s"}) {
    EXPECT_TRUE(json["fits"][statistic]["exponent"].is_number()) << statistic;
  }
  const std::string csv = read_file(dir / "s.csv");
  EXPECT_THAT(csv, StartsWith("policy,y0,"));
  EXPECT_THAT(csv, HasSubstr("median_lo,median_hi,mean,mean_se,t_s,t_s_se"));
  EXPECT_EQ(count_lines(csv), 4);  // header and one row per y0
}

TEST(ScalingCommand, GivesTheSameNumbersWhateverTheThreadCount) {
  const ScratchDir dir;
  for (const char* threads : {"1", "2"}) {
    const Result r = run({kBinary, "scaling", "--policy", "pruned:p_c=0.05", "--y0", "8,16", "--episodes", "60",
                          "--threads", threads, "--csv", (dir / (std::string(threads) + ".csv")).string()},
                         dir);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  EXPECT_EQ(read_file(dir / "1.csv"), read_file(dir / "2.csv"));
}

// Every world `evaluate` takes, through the same options; the axis is one of its settings.
TEST(ScalingCommand, TakesEveryWorldOfEvaluateWithTheSettingItVaries) {
  const ScratchDir dir;
  struct World {
    std::vector<std::string> args;
    std::string axis;
  };
  const std::vector<World> worlds = {
      {{"--model", "isotropic", "--dims", "1", "--policy", "infotaxis", "--vary", "lambda", "--values", "1,2"}, "lambda"},
      {{"--model", "windy", "--policy", "infotaxis", "--vary", "r-bar", "--values", "1,2", "--max-steps", "300"}, "r-bar"},
      {{"--model", "filament", "--policy", "cast-and-surge", "--vary", "downwind", "--values", "1,2"}, "downwind"},
      {{"--policy", "infotaxis", "--vary", "prior-depth", "--values", "10,20", "--start", "0,5"}, "prior-depth"},
  };
  for (const World& w : worlds) {
    std::vector<std::string> argv = {kBinary, "scaling", "--episodes", "12", "--seed", "3", "--json",
                                     (dir / "w.json").string()};
    argv.insert(argv.end(), w.args.begin(), w.args.end());
    const Result r = run(argv, dir);
    ASSERT_EQ(r.status, 0) << w.axis << ": " << r.err;
    const nlohmann::json study = nlohmann::json::parse(read_file(dir / "w.json"))["results"][0];
    EXPECT_EQ(study["axis"], w.axis);
    ASSERT_EQ(study["runs"].size(), 2u) << w.axis;
    EXPECT_EQ(study["runs"][0]["episodes"], 12) << w.axis;
    // The two runs differ in the varied setting only, so their scenarios differ.
    EXPECT_NE(study["runs"][0]["scenario"], study["runs"][1]["scenario"]) << w.axis;
    EXPECT_THAT(r.out, HasSubstr("against " + w.axis));
  }
}

struct BadInput {
  std::string name;
  std::vector<std::string> args;
};

class RefusesBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(RefusesBadInput, WithOneLineAndStatusTwo) {
  const ScratchDir dir;
  std::vector<std::string> argv = {kBinary};
  for (const std::string& a : GetParam().args) argv.push_back(a == "DIR" ? dir.path().string() : a);
  const Result r = run(argv, dir);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_THAT(r.err, StartsWith("olfsearch"));
}

INSTANTIATE_TEST_SUITE_P(
    ScalingAndReproduce, RefusesBadInput,
    ::testing::Values(
        BadInput{"UnknownPolicy", {"scaling", "--policy", "nonesuch", "--y0", "10,20"}},
        BadInput{"UnknownParameter", {"scaling", "--policy", "cone:speed=2", "--y0", "10,20"}},
        BadInput{"ProbabilityOutOfRange", {"scaling", "--policy", "pruned:p_c=1.5", "--y0", "10,20"}},
        BadInput{"MissingY0", {"scaling", "--policy", "cone"}},
        BadInput{"EmptyY0Field", {"scaling", "--policy", "cone", "--y0", "10,,20"}},
        BadInput{"MalformedY0", {"scaling", "--policy", "cone", "--y0", "10,2x"}},
        BadInput{"Y0AtTheSource", {"scaling", "--policy", "cone", "--y0", "0,10"}},
        BadInput{"Y0Twice", {"scaling", "--policy", "cone", "--y0", "10,10"}},
        BadInput{"OffsetNoPatchReaches", {"scaling", "--policy", "cone", "--y0", "10,20", "--x0", "15"}},
        BadInput{"ZeroEpisodes", {"scaling", "--policy", "cone", "--y0", "10", "--episodes", "0"}},
        BadInput{"UnknownLikelihood", {"scaling", "--policy", "cone", "--y0", "10", "--likelihood", "magic"}},
        BadInput{"MalformedSeed", {"scaling", "--policy", "cone", "--y0", "10", "--seed", "-1"}},
        BadInput{"UnwritableJson", {"scaling", "--policy", "cone", "--y0", "10", "--json", "/nonexistent/dir/f.json"}},
        BadInput{"AxisTheWorldLacks", {"scaling", "--policy", "infotaxis", "--model", "isotropic", "--y0", "1,2"}},
        BadInput{"UnknownAxis", {"scaling", "--policy", "cone", "--vary", "colour", "--y0", "1,2"}},
        BadInput{"StartBesideTheAxis", {"scaling", "--policy", "cone", "--start", "0,4", "--y0", "10,20"}},
        BadInput{"OptionOfAnotherWorld", {"scaling", "--policy", "cone", "--y0", "10,20", "--lambda", "2"}},
        BadInput{"ExactOffTheLattice",
                 {"scaling", "--policy", "cone", "--model", "isotropic", "--vary", "lambda", "--y0", "1,2", "--exact"}},
        BadInput{"ReproduceMalformedThreads", {"reproduce", "--quick", "--out", "DIR", "--threads", "two"}},
        BadInput{"ReproduceMalformedSeed", {"reproduce", "--quick", "--out", "DIR", "--seed", "1.5"}},
        BadInput{"ReproduceUnwritableOut", {"reproduce", "--quick", "--out", "/proc/olfsearch-cannot-be-here"}},
        BadInput{"ReproduceUnknownOption", {"reproduce", "--fast"}},
        BadInput{"ReproduceUnknownExperiment", {"reproduce", "--quick", "--out", "DIR", "--only", "deep_prior,fig9"}}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

}  // namespace
}  // namespace olfsearch::test
