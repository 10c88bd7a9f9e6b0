// SPDX-License-Identifier: Apache-2.0
// STED's terms on hand-computed cases, and against a literal transcription of the definition
// (issue 8) on random animations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "ddcodec/metrics.h"
#include "metrics/diameter.h"
#include "tests/metrics/test_meshes.h"
#include "tests/support/test_meshes.h"

namespace ddc::metrics {
namespace {

using ddc::testing::GridWave;
using ddc::testing::WavingGrid;
using testing::Perturbed;
using testing::Triangle345;

QualityReport CompareOrDie(const AnimatedMesh& a, const AnimatedMesh& b,
                           const MetricOptions& options = {}) {
  Result<QualityReport> r = CompareAnimations(a, b, options);
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  return r.ok() ? std::move(r).value() : QualityReport{};
}

TEST(StedSpatialTest, OneStretchedEdgeOfATriangle) {
  // Sides 3 (v0 v1), 4 (v0 v2), 5 (v1 v2). Turning v2 about v0 to (-4, 0, 0) keeps the
  // sides at v0 and stretches v1 v2 to 7: ed = (0, 0, (5 - 7) / 5 = -0.4), w = (3, 4, 5).
  // Width 1: every vertex sees all three edges. mean = 5 * -0.4 / 12 = -1/6,
  // dev^2 = (3/36 + 4/36 + 5 * (7/30)^2) / 12 = 7/180.
  const AnimatedMesh original = Triangle345();
  AnimatedMesh distorted = original;
  distorted.positions[6] = -4;
  distorted.positions[7] = 0;
  const QualityReport r = CompareOrDie(original, distorted);
  EXPECT_NEAR(r.sted_spatial, std::sqrt(7.0 / 180.0), 1e-12);
  EXPECT_EQ(r.sted_temporal, 0.0);  // one frame
  EXPECT_NEAR(r.sted, r.sted_spatial, 1e-15);
  ASSERT_EQ(r.frame_sted_spatial.size(), 1u);
  EXPECT_NEAR(r.frame_sted_spatial[0], std::sqrt(7.0 / 180.0), 1e-12);
}

TEST(StedSpatialTest, WidthZeroUsesOnlyIncidentEdges) {
  // Same distortion. v0: edges (3, ed 0), (4, ed 0) -> dev 0. v1: (3, 0), (5, -0.4):
  // mean -1/4, dev^2 = (3/16 + 5 * 0.0225) / 8 = 0.0375. v2: (4, 0), (5, -0.4): mean -2/9,
  // dev^2 = (16/81 + 5 * (8/45)^2) / 9 = 16/405.
  const AnimatedMesh original = Triangle345();
  AnimatedMesh distorted = original;
  distorted.positions[6] = -4;
  distorted.positions[7] = 0;
  MetricOptions options;
  options.sted.spatial_width = 0;
  const QualityReport r = CompareOrDie(original, distorted, options);
  EXPECT_NEAR(r.sted_spatial, (std::sqrt(0.0375) + std::sqrt(16.0 / 405.0)) / 3.0, 1e-12);
}

TEST(StedSpatialTest, IgnoresUniformScalingAndTranslation) {
  const AnimatedMesh original = WavingGrid(GridWave::kRipple, 8, 6, 4);
  AnimatedMesh distorted = original;
  for (size_t i = 0; i < distorted.positions.size(); ++i) {
    distorted.positions[i] = 1.75f * distorted.positions[i] + (i % 3 == 1 ? 3.0f : 0.0f);
  }
  const QualityReport r = CompareOrDie(original, distorted);
  EXPECT_LT(r.sted_spatial, 1e-5);  // float rounding of the scaled positions only
  EXPECT_GT(r.kg, 10.0);
}

TEST(StedTemporalTest, OneVertexMovingOnce) {
  // Original: static triangle, D = 5, tl = dt everywhere, so avg = dt. Distorted: v0 leaves
  // by 0.001125 = 5 * 0.75 dt along z at frame 1 and returns at frame 2: both temporal edges
  // of v0 have tl' = sqrt((0.75 dt)^2 + dt^2) = 1.25 dt, so two terms of 0.25 among
  // V (F - 1) = 6: STED_t = 1/12.
  const AnimatedMesh original = Triangle345(3);
  AnimatedMesh distorted = original;
  distorted.frame(1)[2] = 0.001125f;
  const QualityReport r = CompareOrDie(original, distorted);
  EXPECT_EQ(r.diameter, 5.0);
  EXPECT_TRUE(r.diameter_exact);
  EXPECT_NEAR(r.sted_temporal, 1.0 / 12.0, 1e-6);
  ASSERT_EQ(r.frame_sted_temporal.size(), 3u);
  EXPECT_EQ(r.frame_sted_temporal[0], 0.0);
  EXPECT_NEAR(r.frame_sted_temporal[1], 0.25 / 3.0, 1e-6);
  EXPECT_NEAR(r.frame_sted_temporal[2], 0.25 / 3.0, 1e-6);
  const double c = MetricOptions{}.sted.c;
  EXPECT_DOUBLE_EQ(r.sted, std::sqrt(r.sted_spatial * r.sted_spatial +
                                     c * c * r.sted_temporal * r.sted_temporal));
}

TEST(StedTemporalTest, AverageUsesTheFramesWhoseWindowContainsK) {
  // D = 1, dt = 1, h = 2, F = 6. Original v0 steps 0.75 at f = 1 and f = 5 (tl = 1.25) and
  // rests at f = 2..4 (tl = 1); the distorted v0 never moves (tl' = 1). The window of f,
  // [f-2, f+2), contains k for f in [k-1, k+2]:
  //   k = 1: f in {1, 2, 3}, avg = 3.25 / 3, term 0.25 / avg;
  //   k = 5: f in {4, 5},    avg = 2.25 / 2, term 0.25 / avg.
  // (Averaging over the window of k instead, f in [k-2, k+1], would give 2.25/2 and 3.25/3.)
  AnimatedMesh original = Triangle345(6);
  AnimatedMesh distorted = original;
  for (uint32_t f = 1; f < 6; ++f) original.frame(f)[0] = 0.75f;
  original.frame(5)[1] = 0.75f;
  MetricOptions options;
  options.sted.diameter = 1.0;
  options.sted.dt = 1.0;
  options.sted.temporal_window = 2;
  const QualityReport r = CompareOrDie(original, distorted, options);
  const double v0_sum = 0.25 / (3.25 / 3.0) + 0.25 / (2.25 / 2.0);
  EXPECT_NEAR(r.sted_temporal, v0_sum / 15.0, 1e-12);
  EXPECT_NEAR(r.frame_sted_temporal[1], 0.25 / (3.25 / 3.0) / 3.0, 1e-12);
  EXPECT_NEAR(r.frame_sted_temporal[5], 0.25 / (2.25 / 2.0) / 3.0, 1e-12);
  for (uint32_t f = 2; f <= 4; ++f) EXPECT_EQ(r.frame_sted_temporal[f], 0.0) << f;
}

TEST(StedTemporalTest, IgnoresTranslationOfTheDistorted) {
  const AnimatedMesh original = WavingGrid(GridWave::kRipple, 8, 6, 7);
  AnimatedMesh distorted = original;
  for (size_t i = 0; i < distorted.positions.size(); i += 3) distorted.positions[i] += 0.5f;
  const QualityReport r = CompareOrDie(original, distorted);
  EXPECT_LT(r.sted_temporal, 1e-3);  // float rounding of the moved positions only
  EXPECT_GT(r.kg, 1.0);
}

TEST(StedTest, DiameterGivenOrEstimated) {
  const AnimatedMesh original = WavingGrid(GridWave::kRipple, 30, 20, 3);
  const AnimatedMesh distorted = Perturbed(original, 0.01f);
  const double exact = ExactDiameter(original.frame(0), original.num_vertices).lower;

  MetricOptions options;
  options.sted.exact_diameter_max_vertices = 0;  // force the estimate
  const QualityReport estimated = CompareOrDie(original, distorted, options);
  EXPECT_FALSE(estimated.diameter_exact);
  EXPECT_LE(estimated.diameter, exact);
  EXPECT_GE(estimated.diameter_upper_bound, exact);
  EXPECT_LE(estimated.diameter_upper_bound, estimated.diameter * 1.001);

  const QualityReport computed = CompareOrDie(original, distorted);
  EXPECT_TRUE(computed.diameter_exact);
  EXPECT_EQ(computed.diameter, exact);

  options.sted.diameter = 2 * exact;  // halves every |dp| / D
  const QualityReport given = CompareOrDie(original, distorted, options);
  EXPECT_EQ(given.diameter, 2 * exact);
  EXPECT_EQ(given.sted_spatial, computed.sted_spatial);
  EXPECT_NE(given.sted_temporal, computed.sted_temporal);
}

// The definition of issue 8, transcribed loop by loop (O(V^2 F) and worse, for tiny meshes).
struct LiteralSted {
  double spatial = 0.0, temporal = 0.0;
};

LiteralSted ComputeLiterally(const AnimatedMesh& a, const AnimatedMesh& b, const StedOptions& o) {
  const uint32_t V = a.num_vertices, F = a.num_frames;
  std::set<std::pair<uint32_t, uint32_t>> edges;
  for (size_t t = 0; t < a.triangles.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t p = a.triangles[t + k], q = a.triangles[t + (k + 1) % 3];
      if (p != q) edges.insert({std::min(p, q), std::max(p, q)});
    }
  }
  auto dist = [](const float* x, uint32_t i, uint32_t j) {
    double s = 0;
    for (int k = 0; k < 3; ++k)
      s += (double{x[3 * i + k]} - x[3 * j + k]) * (double{x[3 * i + k]} - x[3 * j + k]);
    return std::sqrt(s);
  };
  LiteralSted out;
  size_t count = 0;
  for (uint32_t f = 0; f < F; ++f) {
    for (uint32_t v = 0; v < V; ++v) {
      std::set<uint32_t> near = {v};
      for (uint32_t d = 0; d < o.spatial_width; ++d) {
        std::set<uint32_t> next = near;
        for (const auto& e : edges) {
          if (near.count(e.first)) next.insert(e.second);
          if (near.count(e.second)) next.insert(e.first);
        }
        near = next;
      }
      std::vector<std::pair<double, double>> we;  // (w, ed)
      for (const auto& e : edges) {
        if (!near.count(e.first) && !near.count(e.second)) continue;
        const double l = dist(a.frame(f), e.first, e.second);
        const double l2 = dist(b.frame(f), e.first, e.second);
        we.push_back({l, l == 0 ? 0.0 : (l - l2) / l});
      }
      if (we.empty()) continue;
      double sw = 0, swe = 0;
      for (auto [w, ed] : we) sw += w, swe += w * ed;
      const double mean = swe / sw;
      double sdev = 0;
      for (auto [w, ed] : we) sdev += w * (ed - mean) * (ed - mean);
      out.spatial += std::sqrt(sdev / sw);
      ++count;
    }
  }
  out.spatial /= count;
  const double D = ExactDiameter(a.frame(0), V).lower;
  auto tl = [&](const AnimatedMesh& m, uint32_t v, uint32_t f) {
    double s = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = double{m.frame(f)[3 * v + k]} - m.frame(f - 1)[3 * v + k];
      s += d * d;
    }
    return std::sqrt(s / (D * D) + o.dt * o.dt);
  };
  const int64_t h = o.temporal_window;
  for (uint32_t v = 0; v < V; ++v) {
    for (uint32_t k = 1; k < F; ++k) {
      double sum = 0;
      int n = 0;
      for (uint32_t f = 1; f < F; ++f) {
        const int64_t lo = std::max<int64_t>(0, int64_t{f} - h);
        const int64_t hi = std::min<int64_t>(F, int64_t{f} + h);
        if (lo <= k && k < hi) sum += tl(a, v, f), ++n;
      }
      out.temporal += std::fabs(tl(b, v, k) - tl(a, v, k)) / (sum / n);
    }
  }
  out.temporal /= static_cast<double>(V) * (F - 1);
  return out;
}

TEST(StedTest, MatchesALiteralTranscriptionOfTheDefinition) {
  const AnimatedMesh original = WavingGrid(GridWave::kRipple, 6, 5, 13);
  const AnimatedMesh distorted = Perturbed(original, 0.03f);
  for (uint32_t width : {0u, 1u, 2u}) {
    for (uint32_t window : {1u, 3u, 5u, 20u}) {
      MetricOptions options;
      options.sted.spatial_width = width;
      options.sted.temporal_window = window;
      const QualityReport r = CompareOrDie(original, distorted, options);
      const LiteralSted expected = ComputeLiterally(original, distorted, options.sted);
      EXPECT_NEAR(r.sted_spatial, expected.spatial, 1e-12 * expected.spatial) << width;
      EXPECT_NEAR(r.sted_temporal, expected.temporal, 1e-11 * expected.temporal) << window;
      EXPECT_GT(expected.spatial, 0.0);
      EXPECT_GT(expected.temporal, 0.0);
    }
  }
}

}  // namespace
}  // namespace ddc::metrics
