// SPDX-License-Identifier: Apache-2.0
// SearchStep, rate control's 1-D root finder, on synthetic functions: it converges within the
// tolerance the evaluator accepts, ends at a bound or at a floor when the goal is out of reach,
// survives plateaus, jumps, ties and functions that are not increasing, and never exceeds its
// evaluation budget.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "codec/step_search_encoder.h"

namespace ddc::codec {
namespace {

// The options rate control uses for the δ bits (codec/rate_control_encoder.cc).
StepSearchOptions DeltaBitsOptions() {
  StepSearchOptions o;
  o.start = 10;
  o.min_x = 0;
  o.max_x = 26;
  o.slope = 0.22;
  o.max_move = 4;
  o.max_evaluations = 8;
  return o;
}

// Evaluates g, accepting |g| <= tolerance (never, for a negative tolerance), and records
// every x asked for. After `budget` samples it declines.
struct Probe {
  std::function<double(double)> g;
  double tolerance = 1e-3;
  uint32_t budget = 1000;
  std::vector<double> xs;

  StepEvaluator Evaluator() {
    return [this](double x) -> Result<std::optional<StepSample>> {
      if (xs.size() >= budget) return std::optional<StepSample>();
      xs.push_back(x);
      StepSample s;
      s.g = g(x);
      s.accepted = std::abs(s.g) <= tolerance;
      return std::optional<StepSample>(s);
    };
  }
};

StepSearchResult Search(const StepSearchOptions& options, Probe* probe) {
  const Result<StepSearchResult> r = SearchStep(options, probe->Evaluator());
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r.value().evaluations, probe->xs.size());
  for (double x : probe->xs) {
    EXPECT_GE(x, options.min_x);
    EXPECT_LE(x, options.max_x);
  }
  return r.value();
}

TEST(RateControlStepSearchTest, ConvergesOnALinearFunctionAndLearnsItsSlope) {
  Probe p;
  p.g = [](double x) { return 0.5 * (x - 7.3); };
  const StepSearchResult r = Search(DeltaBitsOptions(), &p);
  EXPECT_EQ(r.end, StepSearchEnd::kAccepted);
  // 10, then a secant move held to 4 bits (6), then regula falsi lands on the root.
  ASSERT_EQ(p.xs.size(), 3u);
  EXPECT_EQ(p.xs[0], 10);
  EXPECT_EQ(p.xs[1], 6);
  EXPECT_NEAR(p.xs[2], 7.3, 2e-3);
  EXPECT_NEAR(r.slope, 0.5, 1e-12);
}

TEST(RateControlStepSearchTest, ConvergesOnCurvedMonotoneFunctions) {
  // ln-shaped (a rate) and exponential (a steep distortion): Illinois keeps regula falsi from
  // creeping from one side.
  const std::vector<std::function<double(double)>> functions = {
      [](double x) { return std::log((x + 1) / 13.5); },
      [](double x) { return std::exp(x - 17) - 1; },
      [](double x) { return std::tanh(x - 4.2); },
  };
  for (size_t i = 0; i < functions.size(); ++i) {
    Probe p;
    p.g = functions[i];
    StepSearchOptions o = DeltaBitsOptions();
    o.max_evaluations = 20;
    const StepSearchResult r = Search(o, &p);
    EXPECT_EQ(r.end, StepSearchEnd::kAccepted) << "function " << i;
    EXPECT_LE(std::abs(p.g(p.xs.back())), p.tolerance) << "function " << i;
  }
}

TEST(RateControlStepSearchTest, ATighterToleranceNeverTakesFewerEvaluations) {
  uint32_t previous = 0;
  for (double tolerance : {0.1, 0.01, 1e-3, 1e-5}) {
    Probe p;
    p.g = [](double x) { return std::log((x + 2) / 11.25); };
    p.tolerance = tolerance;
    StepSearchOptions o = DeltaBitsOptions();
    o.max_evaluations = 30;
    const StepSearchResult r = Search(o, &p);
    EXPECT_EQ(r.end, StepSearchEnd::kAccepted) << tolerance;
    EXPECT_LE(std::abs(p.g(p.xs.back())), tolerance);
    EXPECT_GE(r.evaluations, previous) << tolerance;
    previous = r.evaluations;
  }
}

TEST(RateControlStepSearchTest, AGoalAboveTheRangeEndsPinnedAtTheTopInMaxMoveSteps) {
  Probe p;
  p.g = [](double x) { return -2 + 0.05 * x; };  // below 0 on all of [0, 26]
  const StepSearchResult r = Search(DeltaBitsOptions(), &p);
  EXPECT_EQ(r.end, StepSearchEnd::kPinned);
  EXPECT_EQ(p.xs, (std::vector<double>{10, 14, 18, 22, 26}));
}

TEST(RateControlStepSearchTest, AGoalBelowTheRangeEndsPinnedAtTheBottom) {
  Probe p;
  p.g = [](double x) { return 0.5 + 0.3 * x; };  // above 0 on all of [0, 26]
  const StepSearchResult r = Search(DeltaBitsOptions(), &p);
  EXPECT_EQ(r.end, StepSearchEnd::kPinned);
  EXPECT_EQ(p.xs.back(), 0);
}

TEST(RateControlStepSearchTest, AFloorBelowTheGoalEndsTheSearchWhenAsked) {
  Probe p;
  p.g = [](double x) { return -1 + 0.01 * x; };  // rises by less than kStepSearchMinSlope
  StepSearchOptions o = DeltaBitsOptions();
  o.stop_at_floor = true;
  const StepSearchResult r = Search(o, &p);
  EXPECT_EQ(r.end, StepSearchEnd::kFloor);
  EXPECT_EQ(p.xs, (std::vector<double>{10, 14}));
  EXPECT_EQ(r.slope, o.slope);  // a slope this low is not learned

  Probe followed;
  followed.g = p.g;
  o.stop_at_floor = false;
  EXPECT_EQ(Search(o, &followed).end, StepSearchEnd::kPinned);
  EXPECT_EQ(followed.xs.back(), 26);
}

TEST(RateControlStepSearchTest, APlateauIsCrossedWithThePreviousSlope) {
  Probe p;
  p.g = [](double x) { return std::max(-0.3, 0.5 * (x - 14)); };  // flat up to 13.4
  const StepSearchResult r = Search(DeltaBitsOptions(), &p);
  EXPECT_EQ(r.end, StepSearchEnd::kAccepted);
  EXPECT_NEAR(p.xs.back(), 14, 2e-3);
  // On the plateau each secant step moves by 0.3 / 0.22.
  ASSERT_GE(p.xs.size(), 3u);
  EXPECT_NEAR(p.xs[1] - p.xs[0], 0.3 / 0.22, 1e-12);
  EXPECT_NEAR(p.xs[2] - p.xs[1], 0.3 / 0.22, 1e-12);
  EXPECT_GT(r.slope, 0.02);
}

TEST(RateControlStepSearchTest, APlateauBelowTheGoalCountsAsAFloor) {
  Probe p;
  p.g = [](double x) { return std::max(-0.3, 0.5 * (x - 14)); };
  StepSearchOptions o = DeltaBitsOptions();
  o.stop_at_floor = true;
  EXPECT_EQ(Search(o, &p).end, StepSearchEnd::kFloor);
  EXPECT_EQ(p.xs.size(), 2u);
}

TEST(RateControlStepSearchTest, AJumpAcrossTheGoalEndsWithACollapsedBracket) {
  Probe p;
  p.g = [](double x) { return x < 7.5 ? -0.2 : 0.2; };  // a rate that moves by a whole byte
  StepSearchOptions o = DeltaBitsOptions();
  o.max_evaluations = 40;
  const StepSearchResult r = Search(o, &p);
  EXPECT_EQ(r.end, StepSearchEnd::kBracketCollapsed);
  EXPECT_LT(r.evaluations, 40u);
  EXPECT_NEAR(p.xs.back(), 7.5, 0.002);
}

TEST(RateControlStepSearchTest, AnUnacceptedSampleAtTheGoalBoundsTheBracketFromAbove) {
  Probe p;
  p.g = [](double x) { return x - 8; };
  p.tolerance = -1;  // accept nothing, not even g = 0
  StepSearchOptions o = DeltaBitsOptions();
  o.slope = 0.5;
  o.max_evaluations = 4;
  Search(o, &p);
  ASSERT_EQ(p.xs.size(), 4u);
  EXPECT_EQ(p.xs[0], 10);
  EXPECT_EQ(p.xs[1], 6);
  EXPECT_EQ(p.xs[2], 8);  // regula falsi on [6, 10] hits the root exactly: g = 0, "above"
  // The bracket is now [6, 8]; its regula falsi point (8 again) is held 5 % inside.
  EXPECT_DOUBLE_EQ(p.xs[3], 7.9);
}

TEST(RateControlStepSearchTest, AnUnacceptedFirstSampleAtTheGoalCannotMove) {
  Probe p;
  p.g = [](double x) { return x - 10; };
  p.tolerance = -1;
  const StepSearchResult r = Search(DeltaBitsOptions(), &p);
  EXPECT_EQ(r.end, StepSearchEnd::kPinned);  // the secant step from g = 0 is no step
  EXPECT_EQ(r.evaluations, 1u);
}

TEST(RateControlStepSearchTest, EqualSamplesTeachNoSlope) {
  Probe p;
  p.g = [](double) { return -0.5; };
  p.tolerance = -1;
  StepSearchOptions o = DeltaBitsOptions();
  o.slope = 0.25;
  const StepSearchResult r = Search(o, &p);
  EXPECT_EQ(r.slope, 0.25);
  EXPECT_EQ(p.xs, (std::vector<double>{10, 12, 14, 16, 18, 20, 22, 24}));  // 0.5 / 0.25 each
  EXPECT_EQ(r.end, StepSearchEnd::kMaxEvaluations);
}

TEST(RateControlStepSearchTest, ADecreasingFunctionEndsAtABoundWithinTheBudget) {
  Probe p;
  p.g = [](double x) { return 0.5 * (8 - x); };  // the root is behind the start
  const StepSearchResult r = Search(DeltaBitsOptions(), &p);
  EXPECT_EQ(r.end, StepSearchEnd::kPinned);
  EXPECT_EQ(p.xs.back(), 26);
  EXPECT_EQ(r.slope, 0.22);  // negative slopes are not learned
}

TEST(RateControlStepSearchTest, ANonMonotoneFunctionEndsAtTheRootOfItsBracket) {
  // Two roots, 9 and 13, with a drop at 11 between them; every bracket keeps its low end left
  // of its high end, so the search settles on the root that its first bracket holds.
  for (double start : {10.0, 12.0}) {
    Probe p;
    p.g = [](double x) { return x < 11 ? 0.4 * (x - 9) : 0.4 * (x - 13); };
    StepSearchOptions o = DeltaBitsOptions();
    o.start = start;
    o.max_evaluations = 20;
    const StepSearchResult r = Search(o, &p);
    EXPECT_EQ(r.end, StepSearchEnd::kAccepted) << start;
    EXPECT_NEAR(p.xs.back(), start < 11 ? 9 : 13, 3e-3) << start;
  }
}

TEST(RateControlStepSearchTest, TheEvaluationBudgetIsNeverExceeded) {
  for (uint32_t max : {1u, 2u, 5u}) {
    Probe p;
    p.g = [](double x) { return std::exp(x - 20) - 1; };
    p.tolerance = -1;
    StepSearchOptions o = DeltaBitsOptions();
    o.max_evaluations = max;
    const StepSearchResult r = Search(o, &p);
    EXPECT_EQ(r.evaluations, max);
    EXPECT_EQ(r.end, StepSearchEnd::kMaxEvaluations);
  }
}

TEST(RateControlStepSearchTest, AnEvaluatorThatDeclinesEndsTheSearch) {
  for (uint32_t budget : {0u, 1u, 3u}) {
    Probe p;
    p.g = [](double x) { return std::exp(x - 20) - 1; };
    p.tolerance = -1;
    p.budget = budget;
    const StepSearchResult r = Search(DeltaBitsOptions(), &p);
    EXPECT_EQ(r.end, StepSearchEnd::kNoEvaluation);
    EXPECT_EQ(r.evaluations, budget);
  }
}

TEST(RateControlStepSearchTest, TheStartIsClampedIntoTheRange) {
  Probe p;
  p.g = [](double x) { return x - 20; };
  StepSearchOptions o = DeltaBitsOptions();
  o.start = 40;
  Search(o, &p);
  ASSERT_FALSE(p.xs.empty());
  EXPECT_EQ(p.xs[0], 26);
}

TEST(RateControlStepSearchTest, AnEvaluatorErrorIsReturned) {
  int calls = 0;
  const StepEvaluator failing = [&](double) -> Result<std::optional<StepSample>> {
    if (++calls == 2) return Status(StatusCode::kResourceExhausted, "out of memory");
    StepSample s;
    s.g = -1;
    return std::optional<StepSample>(s);
  };
  const Result<StepSearchResult> r = SearchStep(DeltaBitsOptions(), failing);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kResourceExhausted);
  EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace ddc::codec
