// SPDX-License-Identifier: Apache-2.0
#include "mesh/topology_report.h"

#include <gtest/gtest.h>

#include <vector>

#include "ddcodec/animation_io.h"
#include "tests/mesh/mesh_test_util.h"

namespace ddc::mesh {
namespace {

TEST(TopologyReportTest, CountsBoundaryOfASquare) {
  const AnimatedMesh a = test::TwoTriangleAnimation();
  MeshReport r;
  AnalyzeTopology(a.num_vertices, a.triangles.data(), a.num_triangles(), a.frame(0), &r);
  EXPECT_EQ(r.num_components, 1u);
  EXPECT_EQ(r.num_edges, 5u);
  EXPECT_EQ(r.num_boundary_edges, 4u);
  EXPECT_EQ(r.num_non_manifold_edges, 0u);
  EXPECT_EQ(r.num_degenerate_triangles, 0u);
  EXPECT_EQ(r.num_unreferenced_vertices, 0u);
}

TEST(TopologyReportTest, CountsComponentsNonManifoldEdgesAndDefects) {
  // Three triangles on edge (0, 1) (a "book"), a separate triangle, a zero-area one, one with
  // a repeated vertex (its side (11, 12) counts twice), and two vertices no triangle uses.
  const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1,  // 0..4
                                        5, 5, 5, 6, 5, 5, 5, 6, 5,                     // 5..7
                                        9, 0, 0, 9, 1, 0, 9, 2, 0,  // 8..10 collinear
                                        3, 3, 3, 4, 4, 4,           // 11, 12
                                        7, 7, 7, 8, 8, 8};          // 13, 14 unused
  const std::vector<uint32_t> triangles = {0, 1, 2, 1, 0, 3,  0,  1,  4,
                                           5, 6, 7, 8, 9, 10, 11, 11, 12};
  MeshReport r;
  AnalyzeTopology(15, triangles.data(), triangles.size() / 3, positions.data(), &r);
  EXPECT_EQ(r.num_vertices, 15u);
  EXPECT_EQ(r.num_triangles, 6u);
  EXPECT_EQ(r.num_components, 4u);  // {0..4}, {5, 6, 7}, {8, 9, 10}, {11, 12}
  EXPECT_EQ(r.num_unreferenced_vertices, 2u);
  EXPECT_EQ(r.num_non_manifold_edges, 1u);        // (0, 1)
  EXPECT_EQ(r.num_degenerate_triangles, 2u);      // zero area (8, 9, 10), repeated (11, 11, 12)
  EXPECT_EQ(r.num_edges, 14u);                    // book 7 + 3 + 3 + (11, 12)
  EXPECT_EQ(r.num_boundary_edges, 6u + 3u + 3u);  // book rim, triangle, collinear
}

TEST(TopologyReportTest, AnalyzeAnimationValidatesItsInput) {
  AnimatedMesh a = test::TwoTriangleAnimation();
  const Result<MeshReport> good = AnalyzeAnimation(a);
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(good.value().num_frames, 2u);
  EXPECT_EQ(good.value().num_triangles, 2u);
  a.triangles[4] = 17;
  EXPECT_EQ(AnalyzeAnimation(a).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ddc::mesh
