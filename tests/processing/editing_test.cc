// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>

#include "ddcodec/processing.h"
#include "tests/processing/processing_meshes.h"
#include "tests/support/test_meshes.h"

namespace ddc {
namespace {

using ddc::testing::Grid;
using ddc::testing::GridDiagonal;

using namespace processing::testing;  // NOLINT: test helpers

TriangleMesh Surface() {
  TriangleMesh mesh = Grid(14, 12, GridDiagonal::kAlternating, 2.0, 1.5);
  AddNoise(&mesh, 0.01, 4, false);
  AddBumps(&mesh, 0.2);
  return mesh;
}

std::vector<double> PositionsOf(const TriangleMesh& mesh, const std::vector<uint32_t>& ids) {
  std::vector<double> out;
  for (uint32_t v : ids) {
    for (int k = 0; k < 3; ++k) out.push_back(mesh.positions[3 * v + k]);
  }
  return out;
}

TEST(EditingTest, UnmovedHandlesReturnTheInput) {
  const TriangleMesh mesh = Surface();
  for (LaplacianKind kind : kAllLaplacianKinds) {
    if (!IsProcessingLaplacian(kind)) continue;
    for (double handle_weight : {0.0, 1.0}) {
      EditOptions o;
      o.laplacian.kind = kind;
      o.handles = {100, 101, 115};
      o.handle_positions = PositionsOf(mesh, o.handles);
      o.handle_weight = handle_weight;
      o.fixed = {0, 1, 2, 14};
      o.soft_anchors = {194, 30};
      const Result<TriangleMesh> edited = EditMesh(mesh, o);
      ASSERT_TRUE(edited.ok()) << LaplacianKindName(kind) << ": " << edited.status().ToString();
      EXPECT_LT(MaxDifference(edited.value(), mesh), 1e-8) << LaplacianKindName(kind);
    }
  }
}

TEST(EditingTest, HardHandlesAndFixedVerticesLandExactly) {
  const TriangleMesh mesh = Surface();
  EditOptions o;
  o.laplacian.kind = LaplacianKind::kCotan;
  o.handles = {100};
  o.handle_positions = PositionsOf(mesh, o.handles);
  o.handle_positions[2] += 0.5;                             // lift the handle
  for (uint32_t i = 0; i <= 14; ++i) o.fixed.push_back(i);  // one edge of the grid stays
  const auto edited = EditMesh(mesh, o);
  ASSERT_TRUE(edited.ok()) << edited.status().ToString();
  const auto& p = edited.value().positions;
  EXPECT_NEAR(p[3 * 100 + 2], mesh.positions[3 * 100 + 2] + 0.5, 1e-12);
  for (uint32_t v : o.fixed) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(p[3 * v + k], mesh.positions[3 * v + k]);
  }
  // The handle's neighbourhood follows, a far vertex on the fixed side barely moves.
  EXPECT_GT(p[3 * 101 + 2] - mesh.positions[3 * 101 + 2], 0.2);
  EXPECT_LT(std::abs(p[3 * 20 + 2] - mesh.positions[3 * 20 + 2]), 0.1);
}

TEST(EditingTest, SoftHandleStopsShortOfItsTarget) {
  const TriangleMesh mesh = Surface();
  EditOptions o;
  o.handles = {100};
  o.handle_positions = PositionsOf(mesh, o.handles);
  o.handle_positions[2] += 0.5;
  o.handle_weight = 0.5;
  o.fixed = {0, 14};
  const auto edited = EditMesh(mesh, o);
  ASSERT_TRUE(edited.ok());
  const double lift = edited.value().positions[3 * 100 + 2] - mesh.positions[3 * 100 + 2];
  EXPECT_GT(lift, 0.01);
  EXPECT_LT(lift, 0.5);
}

TEST(EditingTest, RejectsInconsistentSets) {
  const TriangleMesh mesh = Surface();
  EditOptions o;
  o.handles = {5};
  o.handle_positions = PositionsOf(mesh, o.handles);
  o.fixed = {5};
  EXPECT_EQ(EditMesh(mesh, o).status().code(), StatusCode::kInvalidArgument);  // in two sets
  o.fixed = {mesh.num_vertices};
  EXPECT_EQ(EditMesh(mesh, o).status().code(), StatusCode::kInvalidArgument);  // out of range
  o.fixed = {};
  o.handle_positions.pop_back();
  EXPECT_EQ(EditMesh(mesh, o).status().code(), StatusCode::kInvalidArgument);  // sizes
  EXPECT_EQ(EditMesh(mesh, EditOptions{}).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ddc
