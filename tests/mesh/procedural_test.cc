// SPDX-License-Identifier: Apache-2.0
#include "ddcodec/procedural.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "ddcodec/animation_io.h"
#include "tests/mesh/mesh_test_util.h"
#include "tests/support/procedural_fixture.h"

namespace ddc {
namespace {

constexpr ProceduralKind kKinds[] = {ProceduralKind::kTube, ProceduralKind::kCloth,
                                     ProceduralKind::kTwoComponent, ProceduralKind::kSphere};

AnimatedMesh Make(ProceduralKind kind, uint32_t frames = 8, uint64_t seed = 1,
                  uint32_t resolution = 0) {
  return ddc::testing::Procedural(kind, frames, resolution, seed);
}

// Signed volume of frame f (divergence theorem), > 0 for a closed surface oriented outward.
double SignedVolume(const AnimatedMesh& a, uint32_t f, uint32_t first_triangle,
                    uint32_t end_triangle) {
  double volume = 0;
  const float* p = a.frame(f);
  for (uint32_t t = first_triangle; t < end_triangle; ++t) {
    const float* v0 = p + 3 * a.triangles[3 * t];
    const float* v1 = p + 3 * a.triangles[3 * t + 1];
    const float* v2 = p + 3 * a.triangles[3 * t + 2];
    volume += (double{v0[0]} * (double{v1[1]} * v2[2] - double{v1[2]} * v2[1]) -
               double{v0[1]} * (double{v1[0]} * v2[2] - double{v1[2]} * v2[0]) +
               double{v0[2]} * (double{v1[0]} * v2[1] - double{v1[1]} * v2[0])) /
              6.0;
  }
  return volume;
}

// Every directed edge appears at most once: the orientation is consistent.
bool ConsistentlyOriented(const AnimatedMesh& a) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (size_t i = 0; i < a.triangles.size(); i += 3) {
    for (int k = 0; k < 3; ++k) {
      if (++directed[{a.triangles[i + k], a.triangles[i + (k + 1) % 3]}] > 1) return false;
    }
  }
  return true;
}

TEST(ProceduralTest, EveryKindIsValidSmallAndMoving) {
  for (ProceduralKind kind : kKinds) {
    SCOPED_TRACE(ProceduralKindName(kind));
    const AnimatedMesh a = Make(kind);
    ASSERT_TRUE(ValidateAnimation(a).ok()) << ValidateAnimation(a).ToString();
    EXPECT_EQ(a.num_frames, 8u);
    EXPECT_GE(a.num_vertices, 300u);
    EXPECT_LE(a.num_vertices, 5000u);
    EXPECT_TRUE(a.frame_names.empty());
    EXPECT_TRUE(ConsistentlyOriented(a));
    EXPECT_NE(std::memcmp(a.frame(0), a.frame(7), size_t{a.num_vertices} * 3 * sizeof(float)), 0);
    for (float x : a.positions) ASSERT_LT(std::fabs(x), 4.0f);
    const Result<MeshReport> report = AnalyzeAnimation(a);
    ASSERT_TRUE(report.ok());
    EXPECT_EQ(report.value().num_degenerate_triangles, 0u);
    EXPECT_EQ(report.value().num_unreferenced_vertices, 0u);
    EXPECT_EQ(report.value().num_non_manifold_edges, 0u);
  }
}

TEST(ProceduralTest, HasTheAdvertisedTopology) {
  const MeshReport tube = AnalyzeAnimation(Make(ProceduralKind::kTube)).value();
  EXPECT_EQ(tube.num_vertices, 24u * 49u + 2u);
  EXPECT_EQ(tube.num_components, 1u);
  EXPECT_EQ(tube.num_boundary_edges, 0u);
  EXPECT_EQ(int64_t{tube.num_vertices} - int64_t(tube.num_edges) + int64_t(tube.num_triangles), 2);

  const MeshReport cloth = AnalyzeAnimation(Make(ProceduralKind::kCloth)).value();
  EXPECT_EQ(cloth.num_vertices, 33u * 33u);
  EXPECT_EQ(cloth.num_components, 1u);
  EXPECT_EQ(cloth.num_boundary_edges, 4u * 32u);

  const MeshReport two = AnalyzeAnimation(Make(ProceduralKind::kTwoComponent)).value();
  EXPECT_EQ(two.num_components, 2u);
  EXPECT_EQ(two.num_boundary_edges, 0u);
  // Torus (genus 1, chi 0) plus sphere (chi 2).
  EXPECT_EQ(int64_t{two.num_vertices} - int64_t(two.num_edges) + int64_t(two.num_triangles), 2);

  const MeshReport sphere = AnalyzeAnimation(Make(ProceduralKind::kSphere)).value();
  EXPECT_EQ(sphere.num_vertices, 642u);
  EXPECT_EQ(sphere.num_triangles, 1280u);
  EXPECT_EQ(sphere.num_boundary_edges, 0u);
}

TEST(ProceduralTest, ClosedKindsAreOrientedOutward) {
  for (ProceduralKind kind : {ProceduralKind::kTube, ProceduralKind::kSphere}) {
    const AnimatedMesh a = Make(kind);
    for (uint32_t f = 0; f < a.num_frames; ++f) {
      EXPECT_GT(SignedVolume(a, f, 0, static_cast<uint32_t>(a.num_triangles())), 0.01)
          << ProceduralKindName(kind) << " frame " << f;
    }
  }
  // Each body of the two-component object on its own: torus triangles come first.
  const AnimatedMesh two = Make(ProceduralKind::kTwoComponent);
  const uint32_t torus_triangles = 2 * 24 * 12;
  EXPECT_GT(SignedVolume(two, 3, 0, torus_triangles), 0.01);
  EXPECT_GT(SignedVolume(two, 3, torus_triangles, static_cast<uint32_t>(two.num_triangles())),
            0.01);
}

TEST(ProceduralTest, SphereBreathes) {
  const AnimatedMesh a = Make(ProceduralKind::kSphere, 60);
  double lo = 1e9;
  double hi = 0;
  for (uint32_t f = 0; f < a.num_frames; ++f) {
    const double v = SignedVolume(a, f, 0, static_cast<uint32_t>(a.num_triangles()));
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_GT(hi / lo, 1.5);  // radius +-15 %: volume varies by about (1.15 / 0.85)^3
}

TEST(ProceduralTest, IsDeterministicAndSeeded) {
  for (ProceduralKind kind : kKinds) {
    const AnimatedMesh a = Make(kind, 5, 42);
    const AnimatedMesh b = Make(kind, 5, 42);
    const AnimatedMesh c = Make(kind, 5, 43);
    std::string why;
    EXPECT_TRUE(mesh::test::SameAnimation(a, b, &why)) << ProceduralKindName(kind) << ": " << why;
    EXPECT_EQ(a.triangles, c.triangles);
    EXPECT_NE(a.positions, c.positions) << ProceduralKindName(kind) << ": the seed changes nothing";
    // More frames extend the animation: the first frames are unchanged.
    const AnimatedMesh longer = Make(kind, 9, 42);
    EXPECT_EQ(std::memcmp(a.positions.data(), longer.positions.data(),
                          a.positions.size() * sizeof(float)),
              0);
  }
}

TEST(ProceduralTest, ResolutionScalesTheMesh) {
  EXPECT_EQ(Make(ProceduralKind::kCloth, 1, 1, 5).num_vertices, 36u);
  EXPECT_EQ(Make(ProceduralKind::kSphere, 1, 1, 3).num_vertices, 92u);
  EXPECT_EQ(Make(ProceduralKind::kTube, 1, 1, 3).num_vertices, 3u * 7u + 2u);
  EXPECT_EQ(AnalyzeAnimation(Make(ProceduralKind::kTwoComponent, 1, 1, 3)).value().num_components,
            2u);
}

TEST(ProceduralTest, RejectsBadOptions) {
  ProceduralOptions options;
  options.frames = 0;
  EXPECT_EQ(MakeProceduralAnimation(ProceduralKind::kTube, options).status().code(),
            StatusCode::kInvalidArgument);
  options.frames = 10;
  options.resolution = 2;
  EXPECT_EQ(MakeProceduralAnimation(ProceduralKind::kTube, options).status().code(),
            StatusCode::kInvalidArgument);
  options.resolution = 513;
  EXPECT_EQ(MakeProceduralAnimation(ProceduralKind::kSphere, options).status().code(),
            StatusCode::kInvalidArgument);
  options.resolution = 2000;
  options.frames = 100000;
  const auto huge = MakeProceduralAnimation(ProceduralKind::kCloth, options);
  EXPECT_EQ(huge.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(huge.status().message().find("too large"), std::string::npos);
  EXPECT_EQ(MakeProceduralAnimation(static_cast<ProceduralKind>(99), {}).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(ProceduralTest, KindNamesRoundTrip) {
  for (ProceduralKind kind : kKinds) {
    const Result<ProceduralKind> parsed = ParseProceduralKind(ProceduralKindName(kind));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(parsed.value(), kind);
  }
  EXPECT_FALSE(ParseProceduralKind("cube").ok());
  for (const char* name : {"obj", "ply", "ply-ascii", "ply-be", "off"}) {
    const Result<MeshFormat> format = ParseMeshFormat(name);
    ASSERT_TRUE(format.ok()) << name;
    EXPECT_EQ(std::string(MeshFormatName(format.value())), name);
  }
  EXPECT_FALSE(ParseMeshFormat("stl").ok());
}

}  // namespace
}  // namespace ddc
