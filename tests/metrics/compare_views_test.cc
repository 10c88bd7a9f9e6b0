// SPDX-License-Identifier: Apache-2.0
// CompareAnimations on views: the report of the AnimatedMesh overload, also for views into
// part of a larger caller buffer; errors keep their "original: " / "distorted: " prefixes.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "ddcodec/metrics.h"
#include "tests/support/test_meshes.h"

namespace ddc {
namespace {

using ddc::testing::GridWave;
using ddc::testing::WavingGrid;

void ExpectSameReport(const QualityReport& a, const QualityReport& b) {
  EXPECT_EQ(a.kg, b.kg);
  EXPECT_EQ(a.sted, b.sted);
  EXPECT_EQ(a.sted_spatial, b.sted_spatial);
  EXPECT_EQ(a.sted_temporal, b.sted_temporal);
  EXPECT_EQ(a.rmse, b.rmse);
  EXPECT_EQ(a.max_error, b.max_error);
  EXPECT_EQ(a.bbox_diagonal, b.bbox_diagonal);
  EXPECT_EQ(a.diameter, b.diameter);
  EXPECT_EQ(a.frame_kg, b.frame_kg);
  EXPECT_EQ(a.frame_sted_spatial, b.frame_sted_spatial);
  EXPECT_EQ(a.frame_sted_temporal, b.frame_sted_temporal);
}

QualityReport ReportOrDie(Result<QualityReport> r) {
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  return r.ok() ? std::move(r).value() : QualityReport{};
}

TEST(CompareViewsTest, SameReportAsTheMeshes) {
  const AnimatedMesh original = WavingGrid(GridWave::kTwisting, 9, 7, 12);
  const AnimatedMesh distorted = WavingGrid(GridWave::kTwisting, 9, 7, 12, /*seed=*/8);
  ExpectSameReport(ReportOrDie(CompareAnimations(ViewOf(original), ViewOf(distorted))),
                   ReportOrDie(CompareAnimations(original, distorted)));
}

TEST(CompareViewsTest, ViewsIntoLargerBuffers) {
  const AnimatedMesh original = WavingGrid(GridWave::kRipple, 8, 6, 30);
  const AnimatedMesh distorted = WavingGrid(GridWave::kRipple, 8, 6, 30, /*seed=*/9);
  auto frames_10_to_19 = [](const AnimatedMesh& whole) {
    AnimatedMesh part = whole;
    part.num_frames = 10;
    part.positions.assign(whole.frame(10), whole.frame(20));
    return part;
  };
  AnimationView original_view = ViewOf(original);
  AnimationView distorted_view = ViewOf(distorted);
  original_view.num_frames = distorted_view.num_frames = 10;
  original_view.positions = original.frame(10);
  distorted_view.positions = distorted.frame(10);
  ExpectSameReport(
      ReportOrDie(CompareAnimations(original_view, distorted_view)),
      ReportOrDie(CompareAnimations(frames_10_to_19(original), frames_10_to_19(distorted))));
}

TEST(CompareViewsTest, ErrorsNameTheAnimation) {
  const AnimatedMesh a = WavingGrid(GridWave::kRipple, 4, 4, 3);
  AnimationView broken = ViewOf(a);
  broken.triangles = nullptr;
  EXPECT_EQ(CompareAnimations(broken, ViewOf(a)).status().message(),
            "original: triangles is null for 18 triangles");
  AnimationView fewer = ViewOf(a);
  fewer.num_triangles -= 1;
  EXPECT_EQ(CompareAnimations(ViewOf(a), fewer).status().message(),
            "triangle counts differ: original 18, distorted 17");
}

}  // namespace
}  // namespace ddc
