// SPDX-License-Identifier: Apache-2.0
// CompareAnimations(): KG, RMSE and maximum error on hand-computed cases, invariances, the
// per-frame series, determinism across thread counts, and every argument error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "ddcodec/metrics.h"
#include "tests/metrics/test_meshes.h"
#include "tests/support/test_meshes.h"

namespace ddc {
namespace {

using ddc::testing::GridWave;
using ddc::testing::WavingGrid;
using metrics::testing::Perturbed;
using metrics::testing::Triangle345;

QualityReport CompareOrDie(const AnimatedMesh& a, const AnimatedMesh& b,
                           const MetricOptions& options = {}) {
  Result<QualityReport> r = CompareAnimations(a, b, options);
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  return r.ok() ? std::move(r).value() : QualityReport{};
}

// Frame 0: (0,0,0), (2,0,0), (1,3,0); frame 1: the same moved by (5, 0, 0).
AnimatedMesh TwoFrameTriangle() {
  AnimatedMesh a;
  a.num_vertices = 3;
  a.num_frames = 2;
  a.triangles = {0, 1, 2};
  a.positions = {0, 0, 0, 2, 0, 0, 1, 3, 0, 5, 0, 0, 7, 0, 0, 6, 3, 0};
  return a;
}

TEST(CompareAnimationsTest, KgUsesEachFramesCentroid) {
  // Each frame's centroid is (1, 1, 0) + shift; |p - c|^2 = 2 + 2 + 4 = 8 per frame, 16 in
  // all. The distorted lifts v2 by 1 in frame 0 only: ||A - A'||^2 = 1, KG = 100 / 4.
  // (One centroid for all frames would give a far larger denominator.)
  const AnimatedMesh original = TwoFrameTriangle();
  AnimatedMesh distorted = original;
  distorted.frame(0)[8] = 1.0f;
  const QualityReport r = CompareOrDie(original, distorted);
  EXPECT_DOUBLE_EQ(r.kg, 25.0);
  ASSERT_EQ(r.frame_kg.size(), 2u);
  EXPECT_DOUBLE_EQ(r.frame_kg[0], 100.0 / std::sqrt(8.0));
  EXPECT_EQ(r.frame_kg[1], 0.0);
}

TEST(CompareAnimationsTest, RmseAndMaxErrorAreRelativeToTheFirstFramesDiagonal) {
  // Bounding box of frame 0: 2 x 3 x 0, diagonal sqrt(13). One vertex off by 1 in 6 vertex
  // positions: RMSE = sqrt(1/6) / sqrt(13), max = 1 / sqrt(13).
  const AnimatedMesh original = TwoFrameTriangle();
  AnimatedMesh distorted = original;
  distorted.frame(0)[8] = 1.0f;
  const QualityReport r = CompareOrDie(original, distorted);
  EXPECT_DOUBLE_EQ(r.bbox_diagonal, std::sqrt(13.0));
  EXPECT_DOUBLE_EQ(r.rmse, std::sqrt(1.0 / 6.0) / std::sqrt(13.0));
  EXPECT_DOUBLE_EQ(r.max_error, 1.0 / std::sqrt(13.0));
  EXPECT_DOUBLE_EQ(r.frame_rmse[0], std::sqrt(1.0 / 3.0) / std::sqrt(13.0));
  EXPECT_EQ(r.frame_rmse[1], 0.0);
  EXPECT_DOUBLE_EQ(r.frame_max_error[0], 1.0 / std::sqrt(13.0));
}

TEST(CompareAnimationsTest, IdenticalAnimationsGiveZeroEverywhere) {
  const AnimatedMesh a = WavingGrid(GridWave::kRipple, 10, 8, 9);
  const QualityReport r = CompareOrDie(a, a);
  EXPECT_EQ(r.kg, 0.0);
  EXPECT_EQ(r.sted, 0.0);
  EXPECT_EQ(r.sted_spatial, 0.0);
  EXPECT_EQ(r.sted_temporal, 0.0);
  EXPECT_EQ(r.rmse, 0.0);
  EXPECT_EQ(r.max_error, 0.0);
  for (uint32_t f = 0; f < a.num_frames; ++f) {
    EXPECT_EQ(r.frame_kg[f] + r.frame_rmse[f] + r.frame_max_error[f] + r.frame_sted_spatial[f] +
                  r.frame_sted_temporal[f],
              0.0)
        << f;
  }
  EXPECT_GT(r.diameter, 0.0);
  EXPECT_GT(r.bbox_diagonal, r.diameter * 0.99);
}

TEST(CompareAnimationsTest, TranslatedCopyHasKnownKgAndRmse) {
  // A' = A + t: ||A - A'||_F = |t| sqrt(VF), every vertex error |t|.
  const AnimatedMesh original = WavingGrid(GridWave::kRipple, 10, 8, 5);
  AnimatedMesh distorted = original;
  for (size_t i = 2; i < distorted.positions.size(); i += 3) distorted.positions[i] += 0.25f;
  const QualityReport r = CompareOrDie(original, distorted);
  double spread = 0.0;
  for (uint32_t f = 0; f < original.num_frames; ++f) {
    double c[3] = {0, 0, 0};
    for (uint32_t v = 0; v < original.num_vertices; ++v) {
      for (int k = 0; k < 3; ++k) c[k] += original.frame(f)[3 * v + k] / 80.0;
    }
    for (uint32_t v = 0; v < original.num_vertices; ++v) {
      for (int k = 0; k < 3; ++k) {
        spread += (original.frame(f)[3 * v + k] - c[k]) * (original.frame(f)[3 * v + k] - c[k]);
      }
    }
  }
  EXPECT_NEAR(r.kg, 100.0 * 0.25 * std::sqrt(400.0 / spread), 1e-4);
  EXPECT_NEAR(r.rmse * r.bbox_diagonal, 0.25, 1e-6);
  EXPECT_NEAR(r.max_error * r.bbox_diagonal, 0.25, 1e-6);
  EXPECT_LT(r.sted, 1e-5);
}

TEST(CompareAnimationsTest, RelativeMeasuresIgnoreCommonScale) {
  // Scaling both animations by 4 (exact in float) leaves every relative measure unchanged.
  const AnimatedMesh original = WavingGrid(GridWave::kRipple, 10, 8, 6);
  const AnimatedMesh distorted = Perturbed(original, 0.02f);
  AnimatedMesh original4 = original, distorted4 = distorted;
  for (float& p : original4.positions) p *= 4.0f;
  for (float& p : distorted4.positions) p *= 4.0f;
  const QualityReport r = CompareOrDie(original, distorted);
  const QualityReport r4 = CompareOrDie(original4, distorted4);
  EXPECT_NEAR(r4.kg, r.kg, 1e-12 * r.kg);
  EXPECT_NEAR(r4.rmse, r.rmse, 1e-12 * r.rmse);
  EXPECT_NEAR(r4.max_error, r.max_error, 1e-12 * r.max_error);
  EXPECT_NEAR(r4.sted_spatial, r.sted_spatial, 1e-12 * r.sted_spatial);
  EXPECT_NEAR(r4.sted_temporal, r.sted_temporal, 1e-12 * r.sted_temporal);
  EXPECT_DOUBLE_EQ(r4.diameter, 4 * r.diameter);
  EXPECT_GT(r.kg, 0.0);
  EXPECT_GT(r.sted_temporal, 0.0);
}

TEST(CompareAnimationsTest, KgGrowsLinearlyWithTheError) {
  const AnimatedMesh original = WavingGrid(GridWave::kRipple, 10, 8, 6);
  const AnimatedMesh small = Perturbed(original, 0.01f, 5);
  AnimatedMesh twice = original;
  for (size_t i = 0; i < twice.positions.size(); ++i) {
    twice.positions[i] += 2.0f * (small.positions[i] - original.positions[i]);
  }
  const double kg = CompareOrDie(original, small).kg;
  EXPECT_NEAR(CompareOrDie(original, twice).kg, 2.0 * kg, 1e-4 * kg);
}

TEST(CompareAnimationsTest, PerFrameSeriesAgreeWithTotals) {
  const AnimatedMesh original = WavingGrid(GridWave::kRipple, 12, 9, 11);
  const AnimatedMesh distorted = Perturbed(original, 0.02f);
  const QualityReport r = CompareOrDie(original, distorted);
  const uint32_t F = original.num_frames;
  ASSERT_EQ(r.frame_sted_spatial.size(), F);
  double spatial = 0, temporal = 0, squared = 0, max_error = 0;
  for (uint32_t f = 0; f < F; ++f) {
    spatial += r.frame_sted_spatial[f] / F;
    if (f > 0) temporal += r.frame_sted_temporal[f] / (F - 1);
    squared += r.frame_rmse[f] * r.frame_rmse[f] / F;
    max_error = std::max(max_error, r.frame_max_error[f]);
  }
  EXPECT_NEAR(spatial, r.sted_spatial, 1e-12 * spatial);
  EXPECT_NEAR(temporal, r.sted_temporal, 1e-12 * temporal);
  EXPECT_NEAR(std::sqrt(squared), r.rmse, 1e-12 * r.rmse);
  EXPECT_EQ(max_error, r.max_error);
}

TEST(CompareAnimationsTest, ResultsDoNotDependOnThreadCount) {
  // 1200 vertices: three temporal chunks, the last with a partial block.
  const AnimatedMesh original = WavingGrid(GridWave::kRipple, 40, 30, 14);
  const AnimatedMesh distorted = Perturbed(original, 0.02f);
  MetricOptions options;
  options.threads = 1;
  const QualityReport one = CompareOrDie(original, distorted, options);
  for (uint32_t threads : {2u, 3u, 0u}) {
    options.threads = threads;
    const QualityReport r = CompareOrDie(original, distorted, options);
    EXPECT_EQ(r.kg, one.kg) << threads;
    EXPECT_EQ(r.sted, one.sted) << threads;
    EXPECT_EQ(r.sted_temporal, one.sted_temporal) << threads;
    EXPECT_EQ(r.frame_sted_spatial, one.frame_sted_spatial) << threads;
    EXPECT_EQ(r.frame_sted_temporal, one.frame_sted_temporal) << threads;
  }
}

void ExpectInvalid(const Result<QualityReport>& r, const std::string& message) {
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(r.status().message(), message);
}

TEST(CompareAnimationsTest, NamesTheCountsThatDiffer) {
  const AnimatedMesh a = WavingGrid(GridWave::kRipple, 4, 3, 5);
  ExpectInvalid(CompareAnimations(a, WavingGrid(GridWave::kRipple, 4, 4, 5)),
                "vertex counts differ: original 12, distorted 16");
  ExpectInvalid(CompareAnimations(a, WavingGrid(GridWave::kRipple, 4, 3, 6)),
                "frame counts differ: original 5, distorted 6");
  AnimatedMesh fewer = a;
  fewer.triangles.resize(fewer.triangles.size() - 3);
  ExpectInvalid(CompareAnimations(a, fewer), "triangle counts differ: original 12, distorted 11");
  AnimatedMesh flipped = a;
  std::swap(flipped.triangles[3 * 2 + 1], flipped.triangles[3 * 2 + 2]);
  ExpectInvalid(CompareAnimations(a, flipped),
                "original triangle 2 (1, 2, 5) is not among the distorted triangles");
}

// The faces of an OrderMode::kVertices stream: another order, other first corners.
TEST(CompareAnimationsTest, AcceptsTheSameTrianglesInAnotherOrderAndRotation) {
  const AnimatedMesh a = WavingGrid(GridWave::kRipple, 4, 3, 5);
  AnimatedMesh b = a;
  std::reverse(b.triangles.begin(), b.triangles.end());  // reverses the order and each face
  for (size_t t = 0; t < b.num_triangles(); ++t) {
    std::swap(b.triangles[3 * t], b.triangles[3 * t + 2]);  // orientation back, rotation kept
    std::rotate(&b.triangles[3 * t], &b.triangles[3 * t] + t % 3, &b.triangles[3 * t] + 3);
  }
  ASSERT_NE(a.triangles, b.triangles);
  const Result<QualityReport> same = CompareAnimations(a, a);
  const Result<QualityReport> shuffled = CompareAnimations(a, b);
  ASSERT_TRUE(same.ok() && shuffled.ok()) << shuffled.status().ToString();
  EXPECT_EQ(shuffled.value().sted, same.value().sted);
  EXPECT_EQ(shuffled.value().kg, same.value().kg);
}

TEST(FindUnmatchedTriangleTest, ComparesMultisetsOfOrientedTriangles) {
  const std::vector<uint32_t> a = {0, 1, 2, 2, 1, 3, 0, 1, 2};
  const std::vector<uint32_t> rotated = {1, 3, 2, 0, 1, 2, 2, 0, 1};
  EXPECT_FALSE(FindUnmatchedTriangle(a.data(), 3, rotated.data(), 3).found);
  const std::vector<uint32_t> one_copy = {0, 1, 2, 2, 1, 3, 3, 2, 1};
  const TriangleMismatch m = FindUnmatchedTriangle(a.data(), 3, one_copy.data(), 3);
  ASSERT_TRUE(m.found);
  EXPECT_TRUE(m.in_first);  // the second copy of (0, 1, 2)
  EXPECT_EQ(m.corners[0], 0u);
  EXPECT_EQ(m.corners[1], 1u);
  EXPECT_EQ(m.corners[2], 2u);
  const std::vector<uint32_t> flipped = {0, 2, 1};
  const TriangleMismatch f = FindUnmatchedTriangle(a.data(), 1, flipped.data(), 1);
  ASSERT_TRUE(f.found);
  const TriangleMismatch fewer = FindUnmatchedTriangle(a.data(), 2, a.data(), 3);
  ASSERT_TRUE(fewer.found);
  EXPECT_FALSE(fewer.in_first);
  EXPECT_EQ(fewer.index, 2u);
}

TEST(CompareAnimationsTest, RejectsInvalidAnimationsNamingWhich) {
  const AnimatedMesh a = Triangle345(2);
  AnimatedMesh nan = a;
  nan.frame(1)[4] = std::numeric_limits<float>::quiet_NaN();
  ExpectInvalid(CompareAnimations(a, nan), "distorted: frame 1, vertex 1: coordinate is NaN");
  ExpectInvalid(CompareAnimations(nan, a), "original: frame 1, vertex 1: coordinate is NaN");
  AnimatedMesh point = a;
  std::fill(point.positions.begin(), point.positions.begin() + 9, 1.0f);
  const Result<QualityReport> r = CompareAnimations(point, a);
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("first frame are at one point"), std::string::npos);
}

TEST(CompareAnimationsTest, RejectsOptionsOutOfRange) {
  const AnimatedMesh a = Triangle345(2);
  auto with = [&](auto change) {
    MetricOptions o;
    change(o.sted);
    const Result<QualityReport> r = CompareAnimations(a, a, o);
    return r.ok() ? StatusCode::kOk : r.status().code();
  };
  EXPECT_EQ(with([](StedOptions& s) { s.dt = 0; }), StatusCode::kInvalidArgument);
  EXPECT_EQ(with([](StedOptions& s) { s.dt = std::nan(""); }), StatusCode::kInvalidArgument);
  EXPECT_EQ(with([](StedOptions& s) { s.c = -1; }), StatusCode::kInvalidArgument);
  EXPECT_EQ(with([](StedOptions& s) { s.temporal_window = 0; }), StatusCode::kInvalidArgument);
  EXPECT_EQ(with([](StedOptions& s) { s.spatial_width = 9; }), StatusCode::kInvalidArgument);
  EXPECT_EQ(with([](StedOptions& s) { s.diameter = -2; }), StatusCode::kInvalidArgument);
  EXPECT_EQ(with([](StedOptions& s) { s.diameter_tolerance = 0; }), StatusCode::kInvalidArgument);
  EXPECT_EQ(with([](StedOptions& s) { s.spatial_width = 8; }), StatusCode::kOk);
}

}  // namespace
}  // namespace ddc
