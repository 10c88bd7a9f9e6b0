// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>

#include "ddcodec/processing.h"
#include "tests/processing/processing_meshes.h"
#include "tests/support/test_meshes.h"

namespace ddc {
namespace {

using ddc::testing::GeodesicSphere;

using namespace processing::testing;  // NOLINT: test helpers

TEST(LeastSquaresMeshTest, ControlsAtOnePointGiveThatPoint) {
  // Constants are in every Laplacian's null space: the least-squares mesh of controls all
  // at p is every vertex at p.
  const TriangleMesh mesh = GeodesicSphere(4, 1.0);
  for (LaplacianKind kind : {LaplacianKind::kTutte, LaplacianKind::kCotan, LaplacianKind::kDd}) {
    LsMeshOptions o;
    o.laplacian.kind = kind;
    o.controls = {0, 50, 100};
    o.control_positions = {1, 2, 3, 1, 2, 3, 1, 2, 3};
    const auto ls = LeastSquaresMesh(mesh, o);
    ASSERT_TRUE(ls.ok()) << ls.status().ToString();
    for (uint32_t v = 0; v < mesh.num_vertices; ++v) {
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(ls.value().positions[3 * v + k], k + 1.0, 1e-9);
    }
  }
}

TEST(LeastSquaresMeshTest, MoreControlsApproximateTheReferenceBetter) {
  const TriangleMesh mesh = GeodesicSphere(6, 1.0);
  double previous = 1e9;
  for (uint32_t count : {10u, 40u, 160u}) {
    LsMeshOptions o;
    const auto controls = FarthestPointSamples(mesh, count);
    ASSERT_TRUE(controls.ok());
    o.controls = controls.value();
    const auto ls = LeastSquaresMesh(mesh, o);
    ASSERT_TRUE(ls.ok());
    const auto diff = CompareShapes(mesh, ls.value());
    ASSERT_TRUE(diff.ok());
    EXPECT_LT(diff.value().rms_distance, previous) << count;
    previous = diff.value().rms_distance;
  }
}

TEST(LeastSquaresMeshTest, HeavierWeightPullsAControlCloser) {
  const TriangleMesh mesh = GeodesicSphere(4, 1.0);
  LsMeshOptions o;
  o.controls = FarthestPointSamples(mesh, 12).value();
  auto error_at_first = [&](double weight) {
    o.control_weights.assign(o.controls.size(), 1.0);
    o.control_weights[0] = weight;
    const TriangleMesh ls = LeastSquaresMesh(mesh, o).value();
    const uint32_t c = o.controls[0];
    return std::hypot(ls.positions[3 * c] - mesh.positions[3 * c],
                      ls.positions[3 * c + 1] - mesh.positions[3 * c + 1],
                      ls.positions[3 * c + 2] - mesh.positions[3 * c + 2]);
  };
  EXPECT_LT(error_at_first(100.0), 0.2 * error_at_first(1.0));
}

TEST(LeastSquaresMeshTest, RejectsBadControls) {
  const TriangleMesh mesh = GeodesicSphere(2, 1.0);
  LsMeshOptions o;
  EXPECT_EQ(LeastSquaresMesh(mesh, o).status().code(), StatusCode::kInvalidArgument);
  o.controls = {1, 1};
  EXPECT_EQ(LeastSquaresMesh(mesh, o).status().code(), StatusCode::kInvalidArgument);
  o.controls = {1, 2};
  o.control_weights = {1.0, 0.0};
  EXPECT_EQ(LeastSquaresMesh(mesh, o).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ddc
