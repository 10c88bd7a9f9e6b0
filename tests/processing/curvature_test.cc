// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ddcodec/processing.h"
#include "tests/processing/processing_meshes.h"
#include "tests/support/test_meshes.h"

namespace ddc {
namespace {

using ddc::testing::GeodesicSphere;
using ddc::testing::Grid;
using ddc::testing::GridDiagonal;

LaplacianOptions Kind(LaplacianKind kind) {
  LaplacianOptions o;
  o.kind = kind;
  return o;
}

TEST(CurvatureTest, CotanAreaOnFineSphereIsWithinTwoPercentOfInverseRadius) {
  constexpr double kRadius = 2.0;
  const TriangleMesh sphere = GeodesicSphere(16, kRadius);  // 2562 vertices
  const Result<std::vector<double>> h =
      EstimateMeanCurvature(sphere, Kind(LaplacianKind::kCotanArea));
  ASSERT_TRUE(h.ok()) << h.status().ToString();
  ASSERT_EQ(h.value().size(), sphere.num_vertices);
  double worst = 0.0;
  for (double value : h.value()) worst = std::max(worst, std::abs(value * kRadius - 1.0));
  EXPECT_LT(worst, 0.02) << "largest relative error of H against 1/R";
}

TEST(CurvatureTest, CotanAreaStaysNearInverseRadiusOnAnIrregularSphere) {
  // Vertices moved at random and put back on the sphere: irregular (partly obtuse) triangles.
  constexpr double kRadius = 2.0;
  for (double amplitude : {0.01, 0.02}) {
    TriangleMesh sphere = GeodesicSphere(16, kRadius);
    processing::testing::AddNoise(&sphere, amplitude, 3, false);
    for (uint32_t v = 0; v < sphere.num_vertices; ++v) {
      double* p = &sphere.positions[3 * v];
      const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      for (int k = 0; k < 3; ++k) p[k] *= kRadius / r;
    }
    const auto h = EstimateMeanCurvature(sphere, Kind(LaplacianKind::kCotanArea));
    ASSERT_TRUE(h.ok());
    double worst = 0.0, mean = 0.0;
    for (double value : h.value()) {
      worst = std::max(worst, std::abs(value * kRadius - 1.0));
      mean += value * kRadius / sphere.num_vertices;
    }
    EXPECT_NEAR(mean, 1.0, 0.001) << amplitude;
    if (amplitude <= 0.01) {
      EXPECT_LT(worst, 0.02);  // measured 4e-5 (at 0.02: up to 8 %)
    }
  }
}

TEST(CurvatureTest, SignFollowsTheOrientation) {
  const TriangleMesh sphere = GeodesicSphere(8, 1.0);
  const TriangleMesh inside_out = processing::testing::Flipped(sphere);
  const auto out = EstimateMeanCurvature(sphere, Kind(LaplacianKind::kCotanArea));
  const auto in = EstimateMeanCurvature(inside_out, Kind(LaplacianKind::kCotanArea));
  ASSERT_TRUE(out.ok() && in.ok());
  for (uint32_t v = 0; v < sphere.num_vertices; ++v) {
    ASSERT_GT(out.value()[v], 0.0) << v;
    ASSERT_NEAR(in.value()[v], -out.value()[v], 1e-12) << v;
  }
}

TEST(CurvatureTest, GeometricKindsAgreeOnAFineSphere) {
  // Every geometric operator's normalized delta approximates 2H on a near-regular mesh
  // (exactly on a regular equilateral one).
  const TriangleMesh sphere = GeodesicSphere(16, 1.0);
  for (LaplacianKind kind :
       {LaplacianKind::kKirchhoff, LaplacianKind::kTutte, LaplacianKind::kCotan,
        LaplacianKind::kSymCotan, LaplacianKind::kMeanValue}) {
    const auto h = EstimateMeanCurvature(sphere, Kind(kind));
    ASSERT_TRUE(h.ok()) << LaplacianKindName(kind);
    double mean = 0.0;
    for (double value : h.value()) mean += value;
    mean /= sphere.num_vertices;
    // The combinatorial kinds do not see the icosphere's unequal edge lengths: ~19 % high.
    const bool combinatorial = kind == LaplacianKind::kKirchhoff || kind == LaplacianKind::kTutte;
    EXPECT_NEAR(mean, 1.0, combinatorial ? 0.25 : 0.05) << LaplacianKindName(kind);
  }
}

TEST(CurvatureTest, PlaneHasZeroCurvatureInsideForLinearPrecisionKinds) {
  TriangleMesh plane = Grid(12, 10, GridDiagonal::kAlternating, 3.0, 2.0);
  processing::testing::AddNoise(&plane, 0.05, 7, false);
  for (uint32_t v = 0; v < plane.num_vertices; ++v) plane.positions[3 * v + 2] = 0.0;
  for (LaplacianKind kind : {LaplacianKind::kCotanArea, LaplacianKind::kMeanValue}) {
    const auto h = EstimateMeanCurvature(plane, Kind(kind));
    ASSERT_TRUE(h.ok());
    for (uint32_t j = 1; j < 10; ++j) {
      for (uint32_t i = 1; i < 12; ++i) {
        EXPECT_NEAR(h.value()[j * 13 + i], 0.0, 1e-9) << LaplacianKindName(kind);
      }
    }
  }
}

TEST(CurvatureTest, DdKindsGiveFiniteValues) {
  const TriangleMesh sphere = GeodesicSphere(6, 1.0);
  for (LaplacianKind kind : {LaplacianKind::kDd, LaplacianKind::kDdAsymmetric}) {
    const auto h = EstimateMeanCurvature(sphere, Kind(kind));
    ASSERT_TRUE(h.ok()) << h.status().ToString();
    for (double value : h.value()) ASSERT_TRUE(std::isfinite(value));
  }
}

TEST(CurvatureTest, RejectsInvalidMeshes) {
  TriangleMesh mesh = GeodesicSphere(2, 1.0);
  mesh.triangles[4] = mesh.num_vertices;
  EXPECT_EQ(EstimateMeanCurvature(mesh, {}).status().code(), StatusCode::kInvalidArgument);
  mesh = GeodesicSphere(2, 1.0);
  mesh.positions[5] = std::nan("");
  EXPECT_EQ(EstimateMeanCurvature(mesh, {}).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(EstimateMeanCurvature(GeodesicSphere(2, 1.0), Kind(static_cast<LaplacianKind>(42)))
                .status()
                .code(),
            StatusCode::kInvalidArgument);
  LaplacianOptions negative_ridge = Kind(LaplacianKind::kDd);
  negative_ridge.dd_ridge = -1.0;
  EXPECT_EQ(EstimateMeanCurvature(GeodesicSphere(2, 1.0), negative_ridge).status().code(),
            StatusCode::kInvalidArgument);
  LaplacianOptions bad = Kind(LaplacianKind::kDd);
  bad.dd_training_frames = {1.0, 2.0};
  EXPECT_EQ(EstimateMeanCurvature(GeodesicSphere(2, 1.0), bad).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(CurvatureTest, AcceptsEveryKindButTheStreamAverages) {
  int accepted = 0;
  for (LaplacianKind kind : kAllLaplacianKinds) {
    const bool stream_average =
        kind == LaplacianKind::kMeanValueAverage || kind == LaplacianKind::kCotanAverage;
    EXPECT_EQ(IsProcessingLaplacian(kind), !stream_average) << LaplacianKindName(kind);
    accepted += IsProcessingLaplacian(kind) ? 1 : 0;
  }
  EXPECT_EQ(accepted, 8);
  EXPECT_FALSE(IsProcessingLaplacian(static_cast<LaplacianKind>(42)));
  const auto refused =
      EstimateMeanCurvature(GeodesicSphere(2, 1.0), Kind(LaplacianKind::kMeanValueAverage));
  ASSERT_EQ(refused.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(refused.status().message().find(LaplacianKindNames(IsProcessingLaplacian)),
            std::string::npos)
      << refused.status().message();
  EXPECT_EQ(LaplacianKindNames(IsProcessingLaplacian),
            "dd, dd-asym, tutte, kirchhoff, cotan, cotan-area, sym-cotan, mean-value");
}

}  // namespace
}  // namespace ddc
