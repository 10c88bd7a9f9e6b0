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

LaplacianOptions Kind(LaplacianKind kind) {
  LaplacianOptions o;
  o.kind = kind;
  return o;
}

// A bumpy, non-planar disk: the jittered grid lifted by a height field.
TriangleMesh BumpyDisk() {
  TriangleMesh mesh = Grid(16, 14, GridDiagonal::kAlternating, 2.0, 1.7);
  AddNoise(&mesh, 0.02, 9, false);
  AddBumps(&mesh, 0.4);
  return mesh;
}

// The upper part of a sphere: a curved disk whose 3D boundary is not convex in any plane.
TriangleMesh SphereCap() {
  const TriangleMesh sphere = GeodesicSphere(12, 1.0);
  std::vector<bool> keep(sphere.num_vertices);
  for (uint32_t v = 0; v < sphere.num_vertices; ++v) keep[v] = sphere.positions[3 * v + 2] > -0.2;
  return Submesh(sphere, keep);
}

TEST(ParameterizationTest, TutteAndMeanValueFlipNoTriangleOfADisk) {
  for (const TriangleMesh& disk : {BumpyDisk(), SphereCap()}) {
    for (LaplacianKind kind : {LaplacianKind::kTutte, LaplacianKind::kMeanValue}) {
      const Result<Parameterization> p = ParameterizeDisk(disk, Kind(kind));
      ASSERT_TRUE(p.ok()) << p.status().ToString();
      EXPECT_EQ(p.value().flipped_triangles, 0u) << LaplacianKindName(kind);
      EXPECT_GT(p.value().angle_distortion.mean, 0.0);
      EXPECT_LE(p.value().angle_distortion.mean, p.value().angle_distortion.max);
    }
  }
}

TEST(ParameterizationTest, BoundaryLiesOnTheUnitCircleByArcLength) {
  const TriangleMesh disk = BumpyDisk();
  const auto p = ParameterizeDisk(disk, Kind(LaplacianKind::kTutte));
  ASSERT_TRUE(p.ok());
  const auto& loop = p.value().boundary_loop;
  ASSERT_EQ(loop.size(), 2u * (16 + 14));
  double total = 0.0;
  std::vector<double> chord(loop.size());
  for (size_t i = 0; i < loop.size(); ++i) {
    const uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
    chord[i] = std::hypot(disk.positions[3 * a] - disk.positions[3 * b],
                          disk.positions[3 * a + 1] - disk.positions[3 * b + 1],
                          disk.positions[3 * a + 2] - disk.positions[3 * b + 2]);
    total += chord[i];
  }
  const auto& uv = p.value().uv;
  for (size_t i = 0; i < loop.size(); ++i) {
    const uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
    EXPECT_NEAR(std::hypot(uv[2 * a], uv[2 * a + 1]), 1.0, 1e-12);
    // Angular step between consecutive boundary vertices = 2 pi chord / total.
    double step = std::atan2(uv[2 * b + 1], uv[2 * b]) - std::atan2(uv[2 * a + 1], uv[2 * a]);
    if (step < 0) step += 2 * M_PI;
    EXPECT_NEAR(step, 2 * M_PI * chord[i] / total, 1e-9);
  }
}

TEST(ParameterizationTest, LinearPrecisionReproducesAPlanarCircularDisk) {
  // The boundary is a regular polygon on the unit circle, so arc-length placement puts it
  // back on itself up to a rotation; operators with linear precision then reproduce every
  // interior vertex (angle distortion ~0), Tutte does not.
  const TriangleMesh disk = PolarDisk(8, 24);
  for (LaplacianKind kind : {LaplacianKind::kCotan, LaplacianKind::kCotanArea,
                             LaplacianKind::kSymCotan, LaplacianKind::kMeanValue}) {
    const auto p = ParameterizeDisk(disk, Kind(kind));
    ASSERT_TRUE(p.ok()) << p.status().ToString();
    EXPECT_LT(p.value().angle_distortion.max, 1e-9) << LaplacianKindName(kind);
    EXPECT_EQ(p.value().flipped_triangles, 0u);
  }
  const auto tutte = ParameterizeDisk(disk, Kind(LaplacianKind::kTutte));
  ASSERT_TRUE(tutte.ok());
  EXPECT_GT(tutte.value().angle_distortion.max, 1e-3);
}

TEST(ParameterizationTest, EveryKindMapsTheDisk) {
  const TriangleMesh disk = BumpyDisk();
  for (LaplacianKind kind : kAllLaplacianKinds) {
    if (!IsProcessingLaplacian(kind)) continue;
    const auto p = ParameterizeDisk(disk, Kind(kind));
    ASSERT_TRUE(p.ok()) << LaplacianKindName(kind) << ": " << p.status().ToString();
    for (double value : p.value().uv) ASSERT_TRUE(std::isfinite(value));
  }
}

TEST(ParameterizationTest, RejectsMeshesThatAreNotDisks) {
  const auto closed = ParameterizeDisk(GeodesicSphere(3, 1.0), {});
  EXPECT_EQ(closed.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(closed.status().message().find("not a topological disk"), std::string::npos);
  // An annulus: the polar disk without its centre fan.
  const TriangleMesh disk = PolarDisk(5, 12);
  std::vector<bool> keep(disk.num_vertices, true);
  keep[0] = false;
  EXPECT_EQ(ParameterizeDisk(Submesh(disk, keep), {}).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(ParameterizationTest, MeasureCountsFlippedTriangles) {
  const TriangleMesh disk = PolarDisk(3, 8);
  std::vector<double> uv;
  for (uint32_t v = 0; v < disk.num_vertices; ++v) {
    uv.push_back(disk.positions[3 * v]);
    uv.push_back(-disk.positions[3 * v + 1]);  // mirrored: every triangle flips
  }
  const auto m = MeasureParameterization(disk, uv);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m.value().flipped_triangles, disk.num_triangles());
  EXPECT_NEAR(m.value().angle_distortion.max, 0.0, 1e-12);  // mirroring keeps angles
}

}  // namespace
}  // namespace ddc
