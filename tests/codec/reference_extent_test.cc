// SPDX-License-Identifier: Apache-2.0
// Precision is relative to the animation's extent, not to its position or to vertices no face
// uses: a copy translated 6000 diagonals away encodes as well as the original (issue 16), and
// a stray unreferenced vertex far away leaves the steps as they were.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "ddcodec/metrics.h"
#include "ddcodec/procedural.h"
#include "ddcodec/rate_control.h"

namespace ddc {
namespace {

AnimatedMesh Procedural(ProceduralKind kind, uint32_t resolution = 16) {
  ProceduralOptions p;
  p.frames = 30;
  p.resolution = resolution;
  Result<AnimatedMesh> made = MakeProceduralAnimation(kind, p);
  EXPECT_TRUE(made.ok()) << made.status().ToString();
  return std::move(made).value();
}

double FirstFrameDiagonal(const AnimatedMesh& a) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    double lo = a.positions[k], hi = lo;
    for (uint32_t v = 0; v < a.num_vertices; ++v) {
      lo = std::min<double>(lo, a.positions[size_t{v} * 3 + k]);
      hi = std::max<double>(hi, a.positions[size_t{v} * 3 + k]);
    }
    d2 += (hi - lo) * (hi - lo);
  }
  return std::sqrt(d2);
}

AnimatedMesh Translated(AnimatedMesh a, double offset) {
  for (size_t i = 0; i < a.positions.size(); ++i) {
    a.positions[i] = static_cast<float>(a.positions[i] + offset * (i % 3 == 0   ? 1.0
                                                                   : i % 3 == 1 ? -0.5
                                                                                : 0.25));
  }
  return a;
}

QualityReport EncodeDecodeCompare(const AnimatedMesh& animation, const EncoderOptions& options,
                                  EncodeStats* stats = nullptr) {
  const Result<EncodedStream> stream = Encode(animation, options);
  EXPECT_TRUE(stream.ok()) << stream.status().ToString();
  if (!stream.ok()) return {};
  if (stats != nullptr) *stats = stream.value().stats;
  const Result<AnimatedMesh> decoded =
      Decode(stream.value().bytes.data(), stream.value().bytes.size());
  EXPECT_TRUE(decoded.ok()) << decoded.status().ToString();
  if (!decoded.ok()) return {};
  const Result<QualityReport> q = CompareAnimations(animation, decoded.value());
  EXPECT_TRUE(q.ok());
  return q.ok() ? q.value() : QualityReport();
}

class FarFromOriginTest : public ::testing::TestWithParam<LaplacianKind> {};

TEST_P(FarFromOriginTest, TranslatedBy6000DiagonalsEncodesAsWellAsTheOriginal) {
  const AnimatedMesh original = Procedural(ProceduralKind::kTube);
  const double diagonal = FirstFrameDiagonal(original);
  const AnimatedMesh far = Translated(original, 6000 * diagonal);
  EncoderOptions options;
  options.laplacian = GetParam();
  EncodeStats near_stats, far_stats;
  const QualityReport near_q = EncodeDecodeCompare(original, options, &near_stats);
  const QualityReport far_q = EncodeDecodeCompare(far, options, &far_stats);
  ASSERT_GT(near_q.kg, 0);
  // The rest is the float32 rounding of the translated input itself.
  EXPECT_NEAR(far_q.kg, near_q.kg, 0.1 * near_q.kg)
      << "near KG " << near_q.kg << ", far KG " << far_q.kg;
  EXPECT_NEAR(far_stats.reference_diagonal, near_stats.reference_diagonal, 1e-3 * diagonal);
  // The mean is coded around its centroid: its size does not grow with the distance.
  const auto mean_bytes = [](const EncodeStats& s) {
    for (const SectionSize& section : s.sections) {
      if (section.id == StreamSection::kMean) return section.bytes;
    }
    return uint64_t{0};
  };
  EXPECT_LE(mean_bytes(far_stats), mean_bytes(near_stats) + 16);
}

INSTANTIATE_TEST_SUITE_P(Laplacians, FarFromOriginTest,
                         ::testing::Values(LaplacianKind::kDd, LaplacianKind::kMeanValueAverage,
                                           LaplacianKind::kTutte));

TEST(FarFromOriginTest, RateControlReachesATargetFarFromTheOrigin) {
  const AnimatedMesh far = Translated(Procedural(ProceduralKind::kCloth), 1e4);
  RateControlOptions rc;
  rc.target = RateMeasure::kBpfv;
  rc.value = 2.0;
  const Result<RateControlResult> r = EncodeToTarget(far, EncoderOptions(), rc);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_TRUE(r.value().target_met) << r.value().stream.stats.total_bpfv;
}

// A vertex no triangle uses, far from the mesh (exporters leave such points behind).
AnimatedMesh WithStrayVertex(const AnimatedMesh& a, float distance) {
  AnimatedMesh out = a;
  out.num_vertices = a.num_vertices + 1;
  out.positions.clear();
  for (uint32_t f = 0; f < a.num_frames; ++f) {
    out.positions.insert(out.positions.end(), a.frame(f), a.frame(f) + size_t{a.num_vertices} * 3);
    out.positions.insert(out.positions.end(), {distance, distance, distance});
  }
  return out;
}

TEST(StrayVertexTest, AnUnreferencedFarVertexLeavesTheStepsAsTheyWere) {
  const AnimatedMesh mesh = Procedural(ProceduralKind::kTube, 24);
  const AnimatedMesh stray =
      WithStrayVertex(mesh, static_cast<float>(100 * FirstFrameDiagonal(mesh)));
  EncodeStats plain_stats, stray_stats;
  const QualityReport plain = EncodeDecodeCompare(mesh, EncoderOptions(), &plain_stats);
  const QualityReport with_stray = EncodeDecodeCompare(stray, EncoderOptions(), &stray_stats);
  EXPECT_EQ(plain_stats.unreferenced_vertices, 0u);
  EXPECT_EQ(stray_stats.unreferenced_vertices, 1u);
  EXPECT_DOUBLE_EQ(stray_stats.reference_diagonal, plain_stats.reference_diagonal);
  EXPECT_DOUBLE_EQ(stray_stats.delta_step, plain_stats.delta_step);
  // Errors relative to the whole box (the metrics' unit) shrink with the stray point in it;
  // in the mesh's own units they stay what they were.
  const double plain_diagonal = FirstFrameDiagonal(mesh),
               stray_diagonal = FirstFrameDiagonal(stray);
  EXPECT_LE(with_stray.rmse * stray_diagonal, 1.2 * plain.rmse * plain_diagonal);
}

}  // namespace
}  // namespace ddc
