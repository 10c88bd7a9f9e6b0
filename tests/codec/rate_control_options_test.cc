// SPDX-License-Identifier: Apache-2.0
// ddcodec/rate_control.h's option helpers: the measure names both ways, which options need
// STED, and the one check of RateControlOptions (the first problem, and its Status).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "ddcodec/rate_control.h"

namespace ddc {
namespace {

TEST(RateMeasureNameTest, NamesAndParsesEveryMeasure) {
  for (RateMeasure m : {RateMeasure::kBpfv, RateMeasure::kKg, RateMeasure::kSted}) {
    const Result<RateMeasure> parsed = ParseRateMeasure(RateMeasureName(m));
    ASSERT_TRUE(parsed.ok()) << RateMeasureName(m);
    EXPECT_EQ(parsed.value(), m);
  }
  EXPECT_STREQ(RateMeasureName(RateMeasure::kBpfv), "bpfv");
  EXPECT_STREQ(RateMeasureName(RateMeasure::kKg), "kg");
  EXPECT_STREQ(RateMeasureName(RateMeasure::kSted), "sted");
  EXPECT_STREQ(RateMeasureName(static_cast<RateMeasure>(7)), "unknown");
}

TEST(RateMeasureNameTest, AnUnknownNameIsRefusedListingTheValidOnes) {
  for (const std::string name : {"KG", "", "rmse", "sted "}) {
    const Result<RateMeasure> parsed = ParseRateMeasure(name);
    ASSERT_FALSE(parsed.ok()) << name;
    EXPECT_EQ(parsed.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(parsed.status().message(),
              "unknown rate measure '" + name + "' (valid: bpfv, kg, sted)");
  }
}

RateControlOptions Options(RateMeasure target, RateMeasure minimize = RateMeasure::kKg) {
  RateControlOptions rc;
  rc.target = target;
  rc.minimize = minimize;
  return rc;
}

TEST(RateControlUsesStedTest, StedTargetsAndRateTargetsMinimizingSted) {
  EXPECT_FALSE(RateControlUsesSted(Options(RateMeasure::kBpfv)));
  EXPECT_TRUE(RateControlUsesSted(Options(RateMeasure::kBpfv, RateMeasure::kSted)));
  EXPECT_FALSE(RateControlUsesSted(Options(RateMeasure::kKg)));
  // A distortion target measures its own distortion: minimize does not apply.
  EXPECT_FALSE(RateControlUsesSted(Options(RateMeasure::kKg, RateMeasure::kSted)));
  EXPECT_TRUE(RateControlUsesSted(Options(RateMeasure::kSted)));
}

TEST(RateControlProblemTest, TheDefaultsAreValid) {
  EXPECT_EQ(FindRateControlProblem(RateControlOptions(), EncoderOptions()),
            RateControlProblem::kNone);
  EXPECT_TRUE(ValidateRateControlOptions(RateControlOptions(), EncoderOptions()).ok());
}

TEST(RateControlProblemTest, NamesEachFieldOutOfRange) {
  const EncoderOptions base;
  const auto problem = [&](auto change) {
    RateControlOptions rc;
    change(rc);
    return FindRateControlProblem(rc, base);
  };
  using P = RateControlProblem;
  EXPECT_EQ(problem([](auto& rc) { rc.target = static_cast<RateMeasure>(3); }), P::kUnknownTarget);
  EXPECT_EQ(problem([](auto& rc) { rc.minimize = RateMeasure::kBpfv; }), P::kBadMinimize);
  EXPECT_EQ(problem([](auto& rc) { rc.value = 0; }), P::kBadValue);
  EXPECT_EQ(problem([](auto& rc) { rc.value = -1; }), P::kBadValue);
  EXPECT_EQ(problem([](auto& rc) { rc.value = std::nan(""); }), P::kBadValue);
  EXPECT_EQ(problem([](auto& rc) { rc.value = std::numeric_limits<double>::infinity(); }),
            P::kBadValue);
  EXPECT_EQ(problem([](auto& rc) { rc.effort = 3; }), P::kBadEffort);
  EXPECT_EQ(problem([](auto& rc) { rc.effort = 2; }), P::kNone);
  EXPECT_EQ(problem([](auto& rc) { rc.tolerance = 0; }), P::kBadTolerance);
  EXPECT_EQ(problem([](auto& rc) { rc.tolerance = 0.51; }), P::kBadTolerance);
  EXPECT_EQ(problem([](auto& rc) { rc.tolerance = 0.5; }), P::kNone);
  EXPECT_EQ(problem([](auto& rc) { rc.max_trials = 3; }), P::kTooFewTrials);
  EXPECT_EQ(problem([](auto& rc) { rc.max_trials = 4; }), P::kNone);
}

TEST(RateControlProblemTest, StedNeedsTheVertexOrder) {
  EncoderOptions reorder;
  reorder.keep_order = OrderMode::kNone;
  EXPECT_EQ(FindRateControlProblem(Options(RateMeasure::kSted), reorder),
            RateControlProblem::kStedWithoutVertexOrder);
  EXPECT_EQ(FindRateControlProblem(Options(RateMeasure::kBpfv, RateMeasure::kSted), reorder),
            RateControlProblem::kStedWithoutVertexOrder);
  EXPECT_EQ(FindRateControlProblem(Options(RateMeasure::kKg), reorder), RateControlProblem::kNone);
  EXPECT_EQ(FindRateControlProblem(Options(RateMeasure::kBpfv), reorder),
            RateControlProblem::kNone);
}

TEST(RateControlProblemTest, ReportsTheFirstProblemInTheDocumentedOrder) {
  EncoderOptions reorder;
  reorder.keep_order = OrderMode::kNone;
  RateControlOptions rc = Options(RateMeasure::kSted, RateMeasure::kBpfv);
  rc.value = 0;
  rc.effort = 3;
  rc.tolerance = 1;
  rc.max_trials = 0;
  EXPECT_EQ(FindRateControlProblem(rc, reorder), RateControlProblem::kBadMinimize);
  rc.minimize = RateMeasure::kKg;
  EXPECT_EQ(FindRateControlProblem(rc, reorder), RateControlProblem::kBadValue);
  rc.value = 1;
  EXPECT_EQ(FindRateControlProblem(rc, reorder), RateControlProblem::kBadEffort);
  rc.effort = 0;
  EXPECT_EQ(FindRateControlProblem(rc, reorder), RateControlProblem::kBadTolerance);
  rc.tolerance = 0.1;
  EXPECT_EQ(FindRateControlProblem(rc, reorder), RateControlProblem::kTooFewTrials);
  rc.max_trials = 10;
  EXPECT_EQ(FindRateControlProblem(rc, reorder), RateControlProblem::kStedWithoutVertexOrder);
}

TEST(RateControlProblemTest, ValidateDescribesTheProblemAsInvalidArgument) {
  RateControlOptions rc;
  rc.effort = 5;
  const Status status = ValidateRateControlOptions(rc, EncoderOptions());
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(status.message(), "rate control: effort must be 0, 1 or 2");
  rc = Options(RateMeasure::kSted);
  EncoderOptions reorder;
  reorder.keep_order = OrderMode::kNone;
  EXPECT_NE(ValidateRateControlOptions(rc, reorder).message().find("vertex order"),
            std::string::npos);
}

}  // namespace
}  // namespace ddc
