// SPDX-License-Identifier: BSD-3-Clause
// The reproduction's files are the plotting script's input: a tiny run of every experiment
// must draw every figure without a complaint (docs/plots/README.md's formats).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "reproduce/reproduction.hpp"

namespace olfsearch::reproduce {
namespace {

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool python_with_matplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") == 0;
}

TEST(ReproductionPlots, TheScriptDrawsEveryFigureFromATinyRun) {
  // scripts/install-deps installs matplotlib with the rest, so its absence is a broken
  // install, not a reason to skip the figures.
  ASSERT_TRUE(python_with_matplotlib()) << "/usr/bin/python3 cannot import matplotlib and numpy: run scripts/install-deps";
  ExperimentContext context;
  context.out = std::filesystem::temp_directory_path() / ("olfsearch-plots-" + std::to_string(::getpid()));
  std::filesystem::remove_all(context.out);
  context.seed = 5;
  context.threads = 2;

  ReproductionPlan plan = ReproductionPlan::quick();
  plan.plume = {.rows = 30, .profile_steps = 1000};
  plan.cone.depth = 8;
  plan.trajectories = {.start = {6, 30}, .policies = {"cone", "pruned"}, .batch = 3, .max_steps = 100000};
  plan.histograms = {.starts = {{0, 15}, {4, 15}}, .policies = {"passive", "cone"}, .episodes = 200,
                     .max_steps = 1000000, .tail_fraction = 0.05};
  plan.x0 = {.y0 = 15, .x0 = {0, 4, 8}, .policies = {"passive", "cone"}, .episodes = 50, .max_steps = 1000000};
  plan.tradeoff = {.start = {0, 20}, .p_c = {0.01, 0.1}, .episodes = 50, .max_steps = 100000};
  for (PolicyScaling& s : plan.scaling.studies) {
    s.options.y0 = {5, 10};
    s.options.episodes = 5;
    s.options.episodes_per_y0.clear();
    s.options.max_steps = 300;
  }
  plan.exact.histograms = plan.histograms;
  plan.exact.tradeoff = plan.tradeoff;
  plan.exact.y0 = {5, 10, 20};
  plan.exact.scaling_episodes = 20;
  plan.filament.episodes = 10;
  plan.filament.max_steps = 300;
  plan.deep_prior = {.starts = {{0, 10}, {2, 10}}, .policies = {"cone", "pruned", "robust-infotaxis"},
                     .prior_depths = {40, 0}, .episodes = 20, .max_steps = 20000};
  const auto results = reproduce(plan, context);
  // The paper's seven, the exact laws, counterturning's claims on the windy benchmark and the
  // filament plume, and Fig. 4 on a deep prior.
  ASSERT_EQ(results.size(), 11u);
  for (const ExperimentResult& r : results) EXPECT_FALSE(r.files.empty()) << r.name << " failed: " << r.notes.back();

  const std::string script = OLFSEARCH_PLOTS_SCRIPT;
  const std::string command = "/usr/bin/python3 " + quoted(script) + " " + quoted(context.out.string()) +
                              " > " + quoted((context.out / "plots.log").string()) + " 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << "see " << (context.out / "plots.log");
  for (const char* figure :
       {"fig1_plume", "fig2_cone", "fig3_trajectories", "fig4_histograms", "scaling", "x0_dependence",
        "pruned_tradeoff", "exact_exponents", "deep_prior_histograms"}) {
    EXPECT_TRUE(std::filesystem::exists(context.out / "figures" / (std::string(figure) + ".png"))) << figure;
    EXPECT_TRUE(std::filesystem::exists(context.out / "figures" / (std::string(figure) + ".svg"))) << figure;
  }
  if (!HasFailure()) std::filesystem::remove_all(context.out);
}

}  // namespace
}  // namespace olfsearch::reproduce
