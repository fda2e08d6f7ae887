// SPDX-License-Identifier: BSD-3-Clause
// `olfsearch solve` and the solution's use by `compare`, as a user runs them: a solution
// written, resumed from its checkpoint, and refused with one line and status 2 by a run
// of another scenario; perseus without a solution refused likewise.
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/cli/process.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using olfsearch::test::Result;
using olfsearch::test::ScratchDir;

Result run(const std::string& arguments, const ScratchDir& dir) {
  std::vector<std::string> argv{OLFSEARCH_BINARY};
  std::istringstream words(arguments);
  for (std::string w; words >> w;) argv.push_back(w);
  return olfsearch::test::run(argv, dir);
}

// The 5-cell 1-D world with two hit levels: solved in well under a second.
const std::string kTiny = " --model isotropic --dims 1 --lambda 1 --intensity 1 --grid 5 --hit-levels 2";

void expect_one_line_refusal(const Result& r, const std::string& reason) {
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr(reason));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(SolveCommand, WritesASolutionThatCompareRunsAndPrintsTheBoundsPerIteration) {
  const ScratchDir dir;
  const std::string sol = (dir / "tiny.bin").string();
  const Result solved = run("solve" + kTiny + " --beliefs 200 --iterations 20 --out " + sol, dir);
  ASSERT_EQ(solved.status, 0) << solved.err;
  EXPECT_THAT(solved.err, HasSubstr("iteration 1: "));
  EXPECT_THAT(solved.out, HasSubstr("optimal mean cost from the first contact in ["));
  const Result compared = run("compare --policies perseus,qmdp,space-aware-infotaxis --solution " + sol + kTiny +
                                  " --episodes 50 --rollouts 0",
                              dir);
  ASSERT_EQ(compared.status, 0) << compared.err;
  EXPECT_THAT(compared.out, HasSubstr("perseus"));
  EXPECT_THAT(compared.out, HasSubstr("qmdp"));
}

// The tiny world's optimum is reached by a lookahead of 4 steps (tests/solve/
// lookahead_bound_test.cpp): one Perseus iteration leaves the sawtooth far below it, and
// --lower-depth 6 lifts the stated lower bound to it, printed on its own line.
TEST(SolveCommand, LowerDepthBoundsTheOptimumByALookaheadAndRefusesADepthOutOfRange) {
  const ScratchDir dir;
  const std::string base = "solve" + kTiny + " --beliefs 50 --iterations 1 --out " + (dir / "tiny.bin").string();
  const Result plain = run(base, dir);
  ASSERT_EQ(plain.status, 0) << plain.err;
  const Result deep = run(base + " --lower-depth 6", dir);
  ASSERT_EQ(deep.status, 0) << deep.err;
  EXPECT_THAT(deep.err, HasSubstr("lower bound of a 6-step lookahead over the belief tree: 2.95513 at the starts"));
  EXPECT_THAT(plain.out, Not(HasSubstr("[2.95513,")));
  EXPECT_THAT(deep.out, HasSubstr("optimal mean cost from the first contact in [2.95513,"));
  expect_one_line_refusal(run(base + " --lower-depth 31", dir), "--lower-depth must lie in [0, 30], got 31");
  expect_one_line_refusal(run(base + " --lower-depth two", dir), "--lower-depth expects a whole number");
}

// The sweep bound of the lattice at (0, 3) (tests/solve/sweep_relaxation_test.cpp holds
// its values against the relaxation spelled out) needs no solution file; it is refused
// where its rule does not hold.
TEST(SolveCommand, SweepBoundPrintsTheBoundAndTheConesCostAndIsRefusedWhereItsRuleDoesNotHold) {
  const ScratchDir dir;
  const Result bound = run("solve --start 0,3 --sweep-bound", dir);
  ASSERT_EQ(bound.status, 0) << bound.err;
  EXPECT_THAT(bound.out, HasSubstr("lower bound that charges the sweeps (the unclamped lattice, stranding forbidden): 6.03165"));
  EXPECT_THAT(bound.out, HasSubstr("the cone's cost in the same model 7.74613, x1.284 the bound"));
  EXPECT_THAT(bound.out, HasSubstr("with the source fixed at the origin, from (0,3): lower bound 3.67045, the cone's "
                                   "cost 4.52376, x1.232 the bound"));
  expect_one_line_refusal(run("solve" + kTiny + " --sweep-bound", dir), "--sweep-bound needs the lattice world");
  expect_one_line_refusal(run("solve --start 0,3 --sweep-bound --stranded-cost 50", dir),
                          "--sweep-bound needs stranding forbidden");
  expect_one_line_refusal(run("solve --start 0,3 --sweep-bound --sweep-margin -2", dir),
                          "--sweep-margin must lie in [-1, 10000], got -2");
  expect_one_line_refusal(run("solve --start 0,3", dir), "solve needs --out FILE, --export-pomdp FILE or --sweep-bound");
  expect_one_line_refusal(run("solve --start 0,3 --sweep-margin 4 --out " + (dir / "l.bin").string(), dir),
                          "--sweep-margin needs --sweep-bound");

  // Only the bound at the source: the same line, with what it cost, and no prior-averaged one.
  const Result at_source = run("solve --start 0,3 --sweep-bound --sweep-at-source", dir);
  ASSERT_EQ(at_source.status, 0) << at_source.err;
  EXPECT_THAT(at_source.out, HasSubstr("with the source fixed at the origin, from (0,3): lower bound 3.67045, the "
                                       "cone's cost 4.52376, x1.232 the bound ("));
  EXPECT_THAT(at_source.out, Not(HasSubstr("at the starts")));
  expect_one_line_refusal(run("solve --start 0,3 --sweep-at-source --out " + (dir / "l.bin").string(), dir),
                          "--sweep-at-source needs --sweep-bound");
}

TEST(SolveCommand, ResumesFromItsCheckpointToTheSameSolution) {
  const ScratchDir dir;
  const std::string ckpt = (dir / "run.ckpt").string();
  const std::string base = "solve" + kTiny + " --beliefs 200 --target-gap 0 ";
  ASSERT_EQ(run(base + "--iterations 6 --out " + (dir / "whole.bin").string(), dir).status, 0);
  ASSERT_EQ(run(base + "--iterations 3 --checkpoint " + ckpt + " --out " + (dir / "part.bin").string(), dir).status, 0);
  const Result resumed = run(base + "--iterations 6 --checkpoint " + ckpt + " --out " + (dir / "resumed.bin").string(), dir);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_THAT(resumed.err, HasSubstr("resumed from iteration 3"));
  EXPECT_EQ(olfsearch::test::read_file(dir / "resumed.bin"), olfsearch::test::read_file(dir / "whole.bin"));
}

TEST(SolveCommand, CompareRefusesASolutionOfAnotherScenarioOrAMissingOne) {
  const ScratchDir dir;
  const std::string sol = (dir / "tiny.bin").string();
  ASSERT_EQ(run("solve" + kTiny + " --beliefs 100 --iterations 2 --out " + sol, dir).status, 0);
  expect_one_line_refusal(
      run("compare --policies perseus --solution " + sol + " --model isotropic --dims 1 --episodes 5", dir),
      "was made for");
  expect_one_line_refusal(run("compare --policies perseus --model isotropic --dims 1 --episodes 5", dir),
                          "pass --solution FILE");
  expect_one_line_refusal(run("compare --policies qmdp --solution " + (dir / "none.bin").string() + kTiny, dir),
                          "cannot open the solution file");
  expect_one_line_refusal(run("solve" + kTiny + " --out /nonexistent-dir/s.bin", dir), "cannot write");
  expect_one_line_refusal(run("solve --start 0,5 --stranded-cost -1 --out " + sol, dir), "--stranded-cost");
}

TEST(SolveCommand, SeedsTheLatticeWithTheConesPolicyGraphAndRefusesItElsewhere) {
  const ScratchDir dir;
  const std::string sol = (dir / "lattice.bin").string();
  const Result seeded =
      run("solve --start 0,3 --first-vectors cone --beliefs 100 --lower-points 20 --iterations 2 --out " + sol, dir);
  ASSERT_EQ(seeded.status, 0) << seeded.err;
  EXPECT_THAT(seeded.err, HasSubstr("first vectors: the policy graph of cone"));
  EXPECT_THAT(seeded.err, HasSubstr("before the first iteration"));
  expect_one_line_refusal(run("solve" + kTiny + " --first-vectors cone --out " + (dir / "x.bin").string(), dir),
                          "needs the lattice world");
  const Result unknown = run("solve --start 0,3 --first-vectors spiral --out " + (dir / "y.bin").string(), dir);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_THAT(unknown.err, HasSubstr("--first-vectors"));
}

}  // namespace
