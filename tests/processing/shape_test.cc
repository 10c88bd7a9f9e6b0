// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "ddcodec/processing.h"
#include "tests/processing/processing_meshes.h"
#include "tests/support/test_meshes.h"

namespace ddc {
namespace {

using ddc::testing::GeodesicSphere;

using namespace processing::testing;  // NOLINT: test helpers

TEST(ShapeTest, ScalingKeepsAnglesAndQuadruplesAreasAtTwice) {
  const TriangleMesh a = GeodesicSphere(3, 1.0);
  TriangleMesh b = a;
  for (double& x : b.positions) x *= 2.0;
  const auto same = CompareShapes(a, a);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same.value().mean_angle_difference, 0.0);
  EXPECT_EQ(same.value().rms_distance, 0.0);
  const auto d = CompareShapes(a, b);
  ASSERT_TRUE(d.ok());
  EXPECT_NEAR(d.value().max_angle_difference, 0.0, 1e-12);
  EXPECT_NEAR(d.value().mean_relative_area_difference, 3.0, 1e-12);
  EXPECT_FALSE(CompareShapes(a, GeodesicSphere(2, 1.0)).ok());
}

TEST(ShapeTest, FarthestPointSamplesCoverEveryComponent) {
  // Two spheres far apart: one sample each first, then alternating between them.
  TriangleMesh two = GeodesicSphere(2, 1.0);
  const TriangleMesh other = GeodesicSphere(2, 1.0);
  const uint32_t offset = two.num_vertices;
  for (size_t i = 0; i < other.positions.size(); ++i) {
    two.positions.push_back(other.positions[i] + (i % 3 == 0 ? 10.0 : 0.0));
  }
  for (uint32_t t : other.triangles) two.triangles.push_back(t + offset);
  two.num_vertices += other.num_vertices;
  const auto samples = FarthestPointSamples(two, 6);
  ASSERT_TRUE(samples.ok());
  ASSERT_EQ(samples.value().size(), 6u);
  EXPECT_EQ(samples.value()[0], 0u);
  EXPECT_EQ(samples.value()[1], offset);
  EXPECT_EQ(FarthestPointSamples(two, 6).value(), samples.value());  // deterministic
  EXPECT_EQ(FarthestPointSamples(two, 100000).value().size(), two.num_vertices);
}

}  // namespace
}  // namespace ddc
