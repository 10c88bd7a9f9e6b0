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

// Source: a bumpy strip; target: the strip bent into a half cylinder (same connectivity).
void Pair(TriangleMesh* source, TriangleMesh* target) {
  *source = Grid(24, 6, GridDiagonal::kAlternating, 3.0, 0.8);
  AddBumps(source, 0.05);
  *target = *source;
  for (uint32_t v = 0; v < target->num_vertices; ++v) {
    double* p = &target->positions[3 * v];
    const double angle = p[0] / 3.0 * M_PI, r = 1.0 + p[2];
    p[0] = r * std::sin(angle);
    p[2] = r * (1.0 - std::cos(angle));
  }
}

TEST(MorphingTest, EndpointsReturnTheInputs) {
  TriangleMesh source, target;
  Pair(&source, &target);
  for (LaplacianKind kind :
       {LaplacianKind::kTutte, LaplacianKind::kCotan, LaplacianKind::kMeanValue, LaplacianKind::kDd,
        LaplacianKind::kDdAsymmetric}) {
    for (DeltaInterpolation interpolation :
         {DeltaInterpolation::kLinear, DeltaInterpolation::kRotation}) {
      MorphOptions o;
      o.laplacian.kind = kind;
      o.interpolation = interpolation;
      const auto at0 = Morph(source, target, 0.0, o);
      const auto at1 = Morph(source, target, 1.0, o);
      ASSERT_TRUE(at0.ok() && at1.ok()) << LaplacianKindName(kind) << at0.status().ToString();
      EXPECT_LT(MaxDifference(at0.value(), source), 1e-8) << LaplacianKindName(kind);
      EXPECT_LT(MaxDifference(at1.value(), target), 1e-8) << LaplacianKindName(kind);
    }
  }
}

TEST(MorphingTest, PartialMorphFollowsPerVertexT) {
  TriangleMesh source, target;
  Pair(&source, &target);
  MorphOptions o;
  o.vertex_t.assign(source.num_vertices, 0.0);
  const auto zero = Morph(source, target, 0.7, o);  // t is ignored
  ASSERT_TRUE(zero.ok());
  EXPECT_LT(MaxDifference(zero.value(), source), 1e-8);
  // Only the right half morphs: the left end stays, the right end reaches the target.
  for (uint32_t v = 0; v < source.num_vertices; ++v) {
    o.vertex_t[v] = source.positions[3 * v] > 1.5 ? 1.0 : 0.0;
  }
  o.anchors = {0, 24};  // both ends of the first grid row
  const auto half = Morph(source, target, 0.0, o);
  ASSERT_TRUE(half.ok()) << half.status().ToString();
  const auto& p = half.value().positions;
  EXPECT_NEAR(p[0], source.positions[0], 1e-3);
  EXPECT_NEAR(p[3 * 24 + 2], target.positions[3 * 24 + 2], 1e-2);
}

TEST(MorphingTest, RotationKeepsARigidlyTurnedShapeItsSize) {
  // Target = source turned 90 degrees about z. Halfway, linear interpolation of delta
  // coordinates shrinks them (|cos 45| = 0.71); rotating them keeps their length.
  const TriangleMesh source = GeodesicSphere(4, 1.0);
  TriangleMesh target = source;
  for (uint32_t v = 0; v < target.num_vertices; ++v) {
    double* p = &target.positions[3 * v];
    const double x = p[0];
    p[0] = -p[1];
    p[1] = x;
  }
  MorphOptions o;
  o.laplacian.kind = LaplacianKind::kTutte;
  o.anchors = {0};
  auto radius = [](const TriangleMesh& m) {
    double c[3] = {0, 0, 0};
    for (uint32_t v = 0; v < m.num_vertices; ++v) {
      for (int k = 0; k < 3; ++k) c[k] += m.positions[3 * v + k] / m.num_vertices;
    }
    double r = 0.0;
    for (uint32_t v = 0; v < m.num_vertices; ++v) {
      r += std::hypot(m.positions[3 * v] - c[0], m.positions[3 * v + 1] - c[1],
                      m.positions[3 * v + 2] - c[2]);
    }
    return r / m.num_vertices;
  };
  o.interpolation = DeltaInterpolation::kRotation;
  const auto rotated = Morph(source, target, 0.5, o);
  o.interpolation = DeltaInterpolation::kLinear;
  const auto linear = Morph(source, target, 0.5, o);
  ASSERT_TRUE(rotated.ok() && linear.ok());
  EXPECT_NEAR(radius(rotated.value()), 1.0, 0.05);
  EXPECT_LT(radius(linear.value()), 0.9);
}

TEST(MorphingTest, RejectsMismatchedInputs) {
  TriangleMesh source, target;
  Pair(&source, &target);
  EXPECT_EQ(Morph(source, target, 1.5, {}).status().code(), StatusCode::kInvalidArgument);
  MorphOptions o;
  o.vertex_t = {0.5};
  EXPECT_EQ(Morph(source, target, 0.5, o).status().code(), StatusCode::kInvalidArgument);
  TriangleMesh other = Grid(24, 7, GridDiagonal::kAlternating, 3.0, 0.8);
  EXPECT_EQ(Morph(source, other, 0.5, {}).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(ParseDeltaInterpolation("rotation").value(), DeltaInterpolation::kRotation);
}

}  // namespace
}  // namespace ddc
