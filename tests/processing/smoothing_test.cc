// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>

#include "ddcodec/processing.h"
#include "tests/processing/processing_meshes.h"
#include "tests/support/test_meshes.h"

namespace ddc {
namespace {

using ddc::testing::GeodesicSphere;
using ddc::testing::Grid;
using ddc::testing::GridDiagonal;

using namespace processing::testing;  // NOLINT: test helpers

constexpr LaplacianKind kAllKinds[] = {LaplacianKind::kKirchhoff, LaplacianKind::kTutte,
                                       LaplacianKind::kCotan,     LaplacianKind::kCotanArea,
                                       LaplacianKind::kSymCotan,  LaplacianKind::kMeanValue,
                                       LaplacianKind::kDd,        LaplacianKind::kDdAsymmetric};

TEST(SmoothingTest, ImplicitFairingLowersHeightVarianceOfNoisyPlane) {
  TriangleMesh plane = Grid(20, 20, GridDiagonal::kAlternating, 1.0, 1.0);
  AddNoise(&plane, 0.02, 3, /*z_only=*/true);
  const double before = HeightVariance(plane);
  for (LaplacianKind kind : kAllKinds) {
    SmoothingOptions o;
    o.method = SmoothingMethod::kImplicit;
    o.laplacian.kind = kind;
    o.lambda = 1.0;
    o.time_step = 1.0;
    o.iterations = 3;
    const Result<TriangleMesh> smoothed = SmoothMesh(plane, o);
    ASSERT_TRUE(smoothed.ok()) << LaplacianKindName(kind) << ": " << smoothed.status().ToString();
    const double after = HeightVariance(smoothed.value());
    EXPECT_LT(after, 0.5 * before) << LaplacianKindName(kind);
  }
}

TEST(SmoothingTest, TaubinKeepsVolumeWithinOnePercentWhereIterativeShrinks) {
  TriangleMesh sphere = GeodesicSphere(10, 1.0);
  AddNoise(&sphere, 0.01, 11, false);
  const double volume = Volume(sphere);
  SmoothingOptions taubin;
  taubin.method = SmoothingMethod::kTaubin;
  taubin.iterations = 10;
  const auto t = SmoothMesh(sphere, taubin);
  ASSERT_TRUE(t.ok()) << t.status().ToString();
  EXPECT_LT(std::abs(Volume(t.value()) / volume - 1.0), 0.01);
  SmoothingOptions plain = taubin;
  plain.method = SmoothingMethod::kIterative;
  const auto p = SmoothMesh(sphere, plain);
  ASSERT_TRUE(p.ok());
  EXPECT_LT(Volume(p.value()) / volume, 0.97);  // the shrinkage Taubin's mu step undoes
  // And Taubin did smooth: the noise (distance spread from the centre) went down.
  auto spread = [](const TriangleMesh& m) {
    double s = 0.0, s2 = 0.0;
    for (uint32_t v = 0; v < m.num_vertices; ++v) {
      const double r =
          std::hypot(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);
      s += r;
      s2 += r * r;
    }
    return s2 / m.num_vertices - (s / m.num_vertices) * (s / m.num_vertices);
  };
  EXPECT_LT(spread(t.value()), 0.5 * spread(sphere));
}

TEST(SmoothingTest, RescalingMakesKirchhoffStepsComparableToTutte) {
  TriangleMesh plane = Grid(10, 10, GridDiagonal::kAlternating, 1.0, 1.0);
  AddNoise(&plane, 0.02, 5, true);
  SmoothingOptions o;
  o.method = SmoothingMethod::kIterative;
  o.iterations = 5;
  o.laplacian.kind = LaplacianKind::kKirchhoff;
  const auto k = SmoothMesh(plane, o);
  ASSERT_TRUE(k.ok());
  EXPECT_TRUE(std::isfinite(HeightVariance(k.value())));
  EXPECT_LT(HeightVariance(k.value()), HeightVariance(plane));
  o.rescale = false;  // lambda = 0.5 with diagonal ~6: the explicit step diverges
  const auto raw = SmoothMesh(plane, o);
  ASSERT_TRUE(raw.ok());
  EXPECT_GT(HeightVariance(raw.value()), HeightVariance(plane));
}

TEST(SmoothingTest, AnimationFramesShareOneOperator) {
  TriangleMesh base = GeodesicSphere(4, 1.0);
  AddNoise(&base, 0.02, 1, false);
  TriangleMesh second = base;
  for (double& x : second.positions) x *= 1.5;
  AnimatedMesh animation = AnimationFromMesh(base);
  const AnimatedMesh other = AnimationFromMesh(second);
  animation.num_frames = 2;
  animation.positions.insert(animation.positions.end(), other.positions.begin(),
                             other.positions.end());
  for (LaplacianKind kind : {LaplacianKind::kCotan, LaplacianKind::kDd}) {
    SmoothingOptions o;
    o.method = SmoothingMethod::kImplicit;
    o.laplacian.kind = kind;
    const auto smoothed = SmoothAnimation(animation, o);
    ASSERT_TRUE(smoothed.ok()) << smoothed.status().ToString();
    ASSERT_EQ(smoothed.value().num_frames, 2u);
    // One linear operator: frame 1 = 1.5 x frame 0 stays so (up to float rounding).
    for (size_t i = 0; i < size_t{animation.num_vertices} * 3; ++i) {
      ASSERT_NEAR(smoothed.value().frame(1)[i], 1.5 * smoothed.value().frame(0)[i], 1e-5);
    }
    // The same as smoothing frame 0 alone with the operator built on frame 0 (geometric)
    // or fitted on both frames (DD).
    SmoothingOptions single = o;
    if (kind == LaplacianKind::kDd) {
      for (uint32_t f = 0; f < 2; ++f) {
        const TriangleMesh frame = MeshFromFrame(animation, f);
        single.laplacian.dd_training_frames.insert(single.laplacian.dd_training_frames.end(),
                                                   frame.positions.begin(), frame.positions.end());
      }
    }
    const auto alone = SmoothMesh(MeshFromFrame(animation, 0), single);
    ASSERT_TRUE(alone.ok());
    for (size_t i = 0; i < alone.value().positions.size(); ++i) {
      ASSERT_NEAR(smoothed.value().frame(0)[i], alone.value().positions[i], 1e-5);
    }
  }
}

TEST(SmoothingTest, RejectsBadOptions) {
  const TriangleMesh mesh = GeodesicSphere(2, 1.0);
  SmoothingOptions o;
  o.lambda = -1.0;
  EXPECT_EQ(SmoothMesh(mesh, o).status().code(), StatusCode::kInvalidArgument);
  o = {};
  o.mu = -0.1;  // |mu| < lambda
  EXPECT_EQ(SmoothMesh(mesh, o).status().code(), StatusCode::kInvalidArgument);
  o = {};
  o.iterations = 0;
  EXPECT_EQ(SmoothMesh(mesh, o).status().code(), StatusCode::kInvalidArgument);
  o = {};
  o.method = SmoothingMethod::kImplicit;
  o.time_step = 0.0;
  EXPECT_EQ(SmoothMesh(mesh, o).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(ParseSmoothingMethod("taubin").value(), SmoothingMethod::kTaubin);
  EXPECT_FALSE(ParseSmoothingMethod("gauss").ok());
}

}  // namespace
}  // namespace ddc
