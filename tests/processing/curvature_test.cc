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

LaplacianOptions Kind(OperatorKind kind) {
  LaplacianOptions o;
  o.kind = kind;
  return o;
}

TEST(CurvatureTest, CotanAreaOnFineSphereIsWithinTwoPercentOfInverseRadius) {
  constexpr double kRadius = 2.0;
  const TriangleMesh sphere = GeodesicSphere(16, kRadius);  // 2562 vertices
  const Result<std::vector<double>> h =
      EstimateMeanCurvature(sphere, Kind(OperatorKind::kCotanArea));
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
    const auto h = EstimateMeanCurvature(sphere, Kind(OperatorKind::kCotanArea));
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
  const auto out = EstimateMeanCurvature(sphere, Kind(OperatorKind::kCotanArea));
  const auto in = EstimateMeanCurvature(inside_out, Kind(OperatorKind::kCotanArea));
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
  for (OperatorKind kind :
       {OperatorKind::kKirchhoff, OperatorKind::kTutte, OperatorKind::kCotan,
        OperatorKind::kSymCotan, OperatorKind::kMeanValue}) {
    const auto h = EstimateMeanCurvature(sphere, Kind(kind));
    ASSERT_TRUE(h.ok()) << OperatorKindName(kind);
    double mean = 0.0;
    for (double value : h.value()) mean += value;
    mean /= sphere.num_vertices;
    // The combinatorial kinds do not see the icosphere's unequal edge lengths: ~19 % high.
    const bool combinatorial = kind == OperatorKind::kKirchhoff || kind == OperatorKind::kTutte;
    EXPECT_NEAR(mean, 1.0, combinatorial ? 0.25 : 0.05) << OperatorKindName(kind);
  }
}

TEST(CurvatureTest, PlaneHasZeroCurvatureInsideForLinearPrecisionKinds) {
  TriangleMesh plane = Grid(12, 10, GridDiagonal::kAlternating, 3.0, 2.0);
  processing::testing::AddNoise(&plane, 0.05, 7, false);
  for (uint32_t v = 0; v < plane.num_vertices; ++v) plane.positions[3 * v + 2] = 0.0;
  for (OperatorKind kind : {OperatorKind::kCotanArea, OperatorKind::kMeanValue}) {
    const auto h = EstimateMeanCurvature(plane, Kind(kind));
    ASSERT_TRUE(h.ok());
    for (uint32_t j = 1; j < 10; ++j) {
      for (uint32_t i = 1; i < 12; ++i) {
        EXPECT_NEAR(h.value()[j * 13 + i], 0.0, 1e-9) << OperatorKindName(kind);
      }
    }
  }
}

TEST(CurvatureTest, DdKindsGiveFiniteValues) {
  const TriangleMesh sphere = GeodesicSphere(6, 1.0);
  for (OperatorKind kind : {OperatorKind::kDd, OperatorKind::kDdAsymmetric}) {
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
  EXPECT_EQ(EstimateMeanCurvature(GeodesicSphere(2, 1.0), Kind(static_cast<OperatorKind>(42)))
                .status()
                .code(),
            StatusCode::kInvalidArgument);
  LaplacianOptions negative_ridge = Kind(OperatorKind::kDd);
  negative_ridge.dd_ridge = -1.0;
  EXPECT_EQ(EstimateMeanCurvature(GeodesicSphere(2, 1.0), negative_ridge).status().code(),
            StatusCode::kInvalidArgument);
  LaplacianOptions bad = Kind(OperatorKind::kDd);
  bad.dd_training_frames = {1.0, 2.0};
  EXPECT_EQ(EstimateMeanCurvature(GeodesicSphere(2, 1.0), bad).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(CurvatureTest, KindNamesRoundTrip) {
  for (int i = 0; i < 8; ++i) {
    const auto kind = static_cast<OperatorKind>(i);
    const auto parsed = ParseOperatorKind(OperatorKindName(kind));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(parsed.value(), kind);
  }
  EXPECT_EQ(ParseOperatorKind("dd-asymmetric").value(), OperatorKind::kDdAsymmetric);
  EXPECT_FALSE(ParseOperatorKind("umbrella").ok());
}

}  // namespace
}  // namespace ddc
