// SPDX-License-Identifier: Apache-2.0
// EncodeToTarget on procedural animations: rate targets land within the tolerance, distortion
// targets are never exceeded, the reported options reproduce the stream, fixed parameters
// stay fixed, and bad requests are refused.
#include "ddcodec/rate_control.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ddcodec/decoder.h"
#include "ddcodec/metrics.h"
#include "ddcodec/procedural.h"

namespace ddc {
namespace {

AnimatedMesh Tube(uint32_t frames = 40, uint32_t resolution = 12) {
  ProceduralOptions p;
  p.frames = frames;
  p.resolution = resolution;
  p.seed = 3;
  Result<AnimatedMesh> animation = MakeProceduralAnimation(ProceduralKind::kTube, p);
  EXPECT_TRUE(animation.ok());
  return std::move(animation).value();
}

RateControlOptions RateTarget(double bpfv, uint32_t effort = 1) {
  RateControlOptions rc;
  rc.target = RateMeasure::kBpfv;
  rc.value = bpfv;
  rc.effort = effort;
  return rc;
}

TEST(RateControlTest, RateTargetLandsWithinTolerance) {
  const AnimatedMesh tube = Tube();
  for (double target : {3.0, 4.0}) {
    for (uint32_t effort : {0u, 1u}) {
      const Result<RateControlResult> r =
          EncodeToTarget(tube, EncoderOptions(), RateTarget(target, effort));
      ASSERT_TRUE(r.ok()) << r.status().ToString();
      const RateControlResult& res = r.value();
      EXPECT_TRUE(res.target_met) << target << " effort " << effort;
      EXPECT_LE(std::abs(res.stream.stats.total_bpfv / target - 1), 0.03)
          << "target " << target << " reached " << res.stream.stats.total_bpfv;
      EXPECT_NEAR(res.stream.stats.total_bpfv,
                  8.0 * res.stream.bytes.size() / (40.0 * tube.num_vertices), 1e-12);
      ASSERT_TRUE(res.quality_measured);
      EXPECT_GT(res.quality.kg, 0);
      EXPECT_GT(res.quality.sted, 0);
      EXPECT_FALSE(res.trials.empty());
      EXPECT_LE(res.trials.size(), 40u);
      // The reported quality is that of the returned stream.
      const Result<AnimatedMesh> decoded = Decode(res.stream.bytes.data(), res.stream.bytes.size());
      ASSERT_TRUE(decoded.ok());
      const Result<QualityReport> q = CompareAnimations(tube, decoded.value());
      ASSERT_TRUE(q.ok());
      EXPECT_DOUBLE_EQ(q.value().kg, res.quality.kg);
      // The trials' KG is the encoder's own (double reconstruction), the report's that of the
      // decoded float positions: equal but for float rounding.
      EXPECT_NEAR(res.stream.stats.kg, res.quality.kg, 1e-4 * res.quality.kg);
    }
  }
}

TEST(RateControlTest, HigherEffortIsNeverWorseAtTheSameRate) {
  const AnimatedMesh tube = Tube();
  const Result<RateControlResult> fast = EncodeToTarget(tube, EncoderOptions(), RateTarget(3.5, 0));
  const Result<RateControlResult> thorough =
      EncodeToTarget(tube, EncoderOptions(), RateTarget(3.5, 2));
  ASSERT_TRUE(fast.ok() && thorough.ok());
  // Effort 2 explores a superset of effort 0's first shape; compare at equal rate (D ∝ 1/rate).
  const auto adjusted = [](const RateControlResult& r) {
    return r.quality.kg * r.stream.stats.total_bpfv;
  };
  EXPECT_LE(adjusted(thorough.value()), adjusted(fast.value()) * 1.005);
  EXPECT_GE(thorough.value().trials.size(), fast.value().trials.size());
}

TEST(RateControlTest, OptionsReproduceTheStreamAndTrialsAreDeterministic) {
  const AnimatedMesh tube = Tube(30, 8);
  const Result<RateControlResult> a = EncodeToTarget(tube, EncoderOptions(), RateTarget(4.0));
  const Result<RateControlResult> b = EncodeToTarget(tube, EncoderOptions(), RateTarget(4.0));
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.value().stream.bytes, b.value().stream.bytes);
  ASSERT_EQ(a.value().trials.size(), b.value().trials.size());
  for (size_t i = 0; i < a.value().trials.size(); ++i) {
    EXPECT_EQ(a.value().trials[i].bpfv, b.value().trials[i].bpfv) << i;
    EXPECT_EQ(a.value().trials[i].index, i);
  }
  const Result<EncodedStream> again = Encode(tube, a.value().options);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.value().bytes, a.value().stream.bytes);
}

TEST(RateControlTest, KgTargetIsNeverExceeded) {
  const AnimatedMesh tube = Tube();
  for (double kg : {1.0, 0.4}) {
    RateControlOptions rc;
    rc.target = RateMeasure::kKg;
    rc.value = kg;
    const Result<RateControlResult> r = EncodeToTarget(tube, EncoderOptions(), rc);
    ASSERT_TRUE(r.ok()) << r.status().ToString();
    EXPECT_TRUE(r.value().target_met);
    ASSERT_TRUE(r.value().quality_measured);
    EXPECT_LE(r.value().quality.kg, kg);
    EXPECT_GE(r.value().quality.kg, 0.8 * kg) << "needlessly far below the target";
  }
}

TEST(RateControlTest, StedTargetIsNeverExceeded) {
  const AnimatedMesh tube = Tube();
  RateControlOptions rc;
  rc.target = RateMeasure::kSted;
  rc.value = 0.02;
  rc.effort = 0;
  const Result<RateControlResult> r = EncodeToTarget(tube, EncoderOptions(), rc);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_TRUE(r.value().target_met);
  EXPECT_LE(r.value().quality.sted, 0.02);
}

TEST(RateControlTest, FixedParametersStayFixed) {
  const AnimatedMesh tube = Tube();
  EncoderOptions base;
  base.basis_size = 7;
  base.basis_bits = 15;
  base.anchor_count = 20;
  RateControlOptions rc = RateTarget(3.5, 2);
  rc.search_basis_size = false;
  rc.search_basis_bits = false;
  rc.search_anchors = false;
  const Result<RateControlResult> r = EncodeToTarget(tube, base, rc);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  for (const RateControlTrial& t : r.value().trials) {
    EXPECT_EQ(t.basis_size, 7u);
    EXPECT_EQ(t.basis_bits, 15u);
    EXPECT_EQ(t.anchor_count, 20u);
  }
  EXPECT_TRUE(r.value().target_met);
}

TEST(RateControlTest, UnreachableTargetsAreReportedNotMet) {
  const AnimatedMesh tube = Tube(20, 6);
  const Result<RateControlResult> low = EncodeToTarget(tube, EncoderOptions(), RateTarget(0.01, 0));
  ASSERT_TRUE(low.ok()) << low.status().ToString();
  EXPECT_FALSE(low.value().target_met);
  EXPECT_FALSE(low.value().stream.bytes.empty());  // the closest encoding is still returned

  RateControlOptions rc;
  rc.target = RateMeasure::kKg;
  rc.value = 1e-6;  // far below the float32 round-off of the positions
  rc.effort = 0;
  rc.max_trials = 12;
  const Result<RateControlResult> fine = EncodeToTarget(tube, EncoderOptions(), rc);
  ASSERT_TRUE(fine.ok()) << fine.status().ToString();
  EXPECT_FALSE(fine.value().target_met);
  EXPECT_LE(fine.value().trials.size(), 12u);
}

TEST(RateControlTest, TrialBudgetIsHonoured) {
  const AnimatedMesh tube = Tube();
  RateControlOptions rc = RateTarget(3.5, 2);
  rc.max_trials = 5;
  uint32_t calls = 0;
  rc.on_trial = [&](const RateControlTrial&) { ++calls; };
  const Result<RateControlResult> r = EncodeToTarget(tube, EncoderOptions(), rc);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_LE(r.value().trials.size(), 5u);
  EXPECT_GE(calls, r.value().trials.size());  // once per encode, again when measured
}

TEST(RateControlTest, ReorderedStreamsAreSearchedOnKgAlone) {
  const AnimatedMesh tube = Tube();
  EncoderOptions base;
  base.keep_order = OrderMode::kNone;
  const Result<RateControlResult> r = EncodeToTarget(tube, base, RateTarget(3.0));
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_TRUE(r.value().target_met);
  EXPECT_FALSE(r.value().quality_measured);  // no correspondence with the input: no STED
  EXPECT_GT(r.value().stream.stats.kg, 0);
  EXPECT_EQ(r.value().options.keep_order, OrderMode::kNone);
  EXPECT_GT(r.value().trials.size(), 4u);  // the shape search ran (KG needs no decode)
  RateControlOptions kg;
  kg.target = RateMeasure::kKg;
  kg.value = 0.8;
  const Result<RateControlResult> k = EncodeToTarget(tube, base, kg);
  ASSERT_TRUE(k.ok()) << k.status().ToString();
  EXPECT_TRUE(k.value().target_met);
  EXPECT_LE(k.value().stream.stats.kg, 0.8);
}

TEST(RateControlTest, RefusesBadRequests) {
  const AnimatedMesh tube = Tube(10, 4);
  const auto code = [&](const EncoderOptions& base, const RateControlOptions& rc) {
    return EncodeToTarget(tube, base, rc).status().code();
  };
  RateControlOptions rc = RateTarget(1.0);
  rc.value = 0;
  EXPECT_EQ(code({}, rc), StatusCode::kInvalidArgument);
  rc.value = std::nan("");
  EXPECT_EQ(code({}, rc), StatusCode::kInvalidArgument);
  rc = RateTarget(1.0);
  rc.effort = 3;
  EXPECT_EQ(code({}, rc), StatusCode::kInvalidArgument);
  rc = RateTarget(1.0);
  rc.tolerance = 0;
  EXPECT_EQ(code({}, rc), StatusCode::kInvalidArgument);
  rc = RateTarget(1.0);
  rc.max_trials = 3;
  EXPECT_EQ(code({}, rc), StatusCode::kInvalidArgument);
  rc = RateTarget(1.0);
  rc.minimize = RateMeasure::kBpfv;
  EXPECT_EQ(code({}, rc), StatusCode::kInvalidArgument);
  EncoderOptions reorder;
  reorder.keep_order = OrderMode::kNone;
  rc = RateTarget(1.0);
  rc.target = RateMeasure::kSted;
  EXPECT_EQ(code(reorder, rc), StatusCode::kInvalidArgument);
  rc = RateTarget(1.0);
  rc.minimize = RateMeasure::kSted;
  EXPECT_EQ(code(reorder, rc), StatusCode::kInvalidArgument);
  EncoderOptions bad;
  bad.basis_bits = 40;
  EXPECT_EQ(code(bad, RateTarget(1.0)), StatusCode::kInvalidArgument);
  AnimatedMesh broken = tube;
  broken.positions.pop_back();
  EXPECT_EQ(EncodeToTarget(broken, {}, RateTarget(1.0)).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_STREQ(RateMeasureName(RateMeasure::kSted), "sted");
}

}  // namespace
}  // namespace ddc
