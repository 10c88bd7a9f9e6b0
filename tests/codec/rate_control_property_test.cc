// SPDX-License-Identifier: Apache-2.0
// A property of EncodeToTarget over the whole range a user may ask for: on every procedural
// kind (two seeds, two resolutions), every rate target from 0.3 to 3.0 bpfv and a grid of KG
// and STED targets ends in a stream, met or not (ddenc: exit 0, or 5 with the closest rate);
// never in an error (ddenc's exit 7 "rate control ran no trial" was one, on small meshes whose
// first shape was the probe's). A met rate lands within the tolerance; a met distortion target
// is not exceeded; a missed one returns the closest candidate found.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "ddcodec/procedural.h"
#include "ddcodec/rate_control.h"

namespace ddc {
namespace {

struct Case {
  ProceduralKind kind;
  uint64_t seed;
  uint32_t resolution;  // 0: the kind's default (ddgen's)
};

// Names the case in test listings (ctest shows the parameter).
void PrintTo(const Case& c, std::ostream* os) {
  *os << ProceduralKindName(c.kind) << " seed " << c.seed << " resolution " << c.resolution;
}

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  std::string kind = ProceduralKindName(info.param.kind);
  for (char& c : kind) {
    if (c == '-') c = '_';
  }
  return kind + "_seed" + std::to_string(info.param.seed) + "_res" +
         std::to_string(info.param.resolution);
}

class RateControlPropertyTest : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    ProceduralOptions p;
    p.seed = GetParam().seed;
    p.resolution = GetParam().resolution;
    p.frames = 30;  // half of ddgen's default, to keep the sweep short
    Result<AnimatedMesh> made = MakeProceduralAnimation(GetParam().kind, p);
    ASSERT_TRUE(made.ok()) << made.status().ToString();
    animation_ = std::move(made).value();
  }

  // Runs one target; checks that it ends in a stream, and the stream is what `met` says.
  void Check(RateMeasure target, double value) {
    RateControlOptions rc;
    rc.target = target;
    rc.value = value;
    const Result<RateControlResult> r = EncodeToTarget(animation_, EncoderOptions(), rc);
    ASSERT_TRUE(r.ok()) << RateMeasureName(target) << " " << value << ": " << r.status().ToString();
    const RateControlResult& result = r.value();
    ASSERT_FALSE(result.stream.bytes.empty());
    ASSERT_FALSE(result.trials.empty());
    EXPECT_LE(result.trials.size(), rc.max_trials);
    const double bpfv = result.stream.stats.total_bpfv;
    if (target == RateMeasure::kBpfv) {
      EXPECT_EQ(result.target_met, std::abs(bpfv / value - 1) <= rc.tolerance)
          << "target " << value << " bpfv, reached " << bpfv;
      // Missed: the result is the closest rate of all trials (what exit 5 reports), but for
      // the 0.5 % a shape must gain to replace the best one.
      if (!result.target_met) {
        double closest = INFINITY;
        for (const RateControlTrial& t : result.trials)
          closest = std::min(closest, std::abs(std::log(t.bpfv / value)));
        EXPECT_LE(std::abs(std::log(bpfv / value)), closest / (1 - 0.005) + 1e-12)
            << "a trial came closer to " << value << " bpfv than the result " << bpfv;
      }
      (result.target_met ? met_ : missed_).push_back(value);
    } else {
      ASSERT_TRUE(result.quality_measured);
      const double d = target == RateMeasure::kKg ? result.quality.kg : result.quality.sted;
      if (result.target_met) {
        EXPECT_LE(d, value) << RateMeasureName(target) << " target " << value;
      }
      (result.target_met ? met_ : missed_).push_back(value);
    }
  }

  AnimatedMesh animation_;
  std::vector<double> met_, missed_;  // target values
};

TEST_P(RateControlPropertyTest, EveryRateTargetEndsInAStream) {
  for (int tenths = 3; tenths <= 30; ++tenths) Check(RateMeasure::kBpfv, tenths / 10.0);
  // The reachable rates form one range (the step moves the rate continuously, but for small
  // jumps): a target between two that were met is reachable, so it must be met too. Below
  // the range lie the fixed costs (connectivity, container) of tiny meshes.
  ASSERT_FALSE(met_.empty()) << "no rate target between 0.3 and 3.0 bpfv was met";
  const double lowest = *std::min_element(met_.begin(), met_.end());
  const double highest = *std::max_element(met_.begin(), met_.end());
  for (double target : missed_) {
    EXPECT_FALSE(target > lowest && target < highest)
        << "missed " << target << " bpfv between met targets " << lowest << " and " << highest;
  }
}

TEST_P(RateControlPropertyTest, EveryDistortionTargetEndsInAStream) {
  for (double kg : {0.1, 0.3, 1.0, 3.0, 10.0}) Check(RateMeasure::kKg, kg);
  for (double sted : {0.002, 0.01, 0.05, 0.2}) Check(RateMeasure::kSted, sted);
  EXPECT_FALSE(met_.empty()) << "no distortion target was met";
}

std::vector<Case> AllCases() {
  std::vector<Case> cases;
  for (ProceduralKind kind : {ProceduralKind::kTube, ProceduralKind::kCloth,
                              ProceduralKind::kTwoComponent, ProceduralKind::kSphere}) {
    for (uint64_t seed : {1u, 2u}) {
      // The kind's default (what ddgen writes) and a coarse one, where the rule's first basis
      // size is the probe's.
      const uint32_t coarse = kind == ProceduralKind::kSphere ? 4 : 12;
      for (uint32_t resolution : {0u, coarse}) cases.push_back({kind, seed, resolution});
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(ProceduralKinds, RateControlPropertyTest, ::testing::ValuesIn(AllCases()),
                         CaseName);

}  // namespace
}  // namespace ddc
