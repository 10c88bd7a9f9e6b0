// SPDX-License-Identifier: Apache-2.0
// ReadGltfAnimation on the shared real files (../shared/datasets/gltf): Flamingo.glb (a
// Draco-compressed base mesh with 14 morph targets) and Fox.glb (a skinned, unwelded triangle
// soup). Skips visibly when they are absent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "ddcodec/animation_io.h"
#include "tests/support/test_paths.h"

namespace ddc::mesh {
namespace {

std::string SharedGltf(const std::string& name) {
  const auto dir = ddc::testing::SharedDatasetsDir();
  if (!dir) return "";
  const std::string path = *dir + "/gltf/" + name;
  return std::filesystem::exists(path) ? path : "";
}

// Every coordinate finite and within a box of the given half size around the origin.
void ExpectSane(const AnimatedMesh& a, double half_size) {
  for (float value : a.positions) {
    ASSERT_TRUE(std::isfinite(value));
    ASSERT_LT(std::fabs(value), half_size);
  }
}

TEST(GltfDataset, FlamingoDecodesItsDracoMeshAndMorphs) {
  const std::string path = SharedGltf("Flamingo.glb");
  if (path.empty()) GTEST_SKIP() << "../shared/datasets/gltf/Flamingo.glb is absent";
  auto r = ReadGltfAnimation(path);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const AnimationReadResult& result = r.value();
  EXPECT_EQ(result.welded_vertex_of_input.size(), 715u);  // the Draco primitive's points
  EXPECT_EQ(result.animation.num_triangles(), 542u);
  EXPECT_LE(result.animation.num_vertices, 715u);
  EXPECT_GT(result.animation.num_frames, 10u);
  ExpectSane(result.animation, 1000);
  // The wings move: frame 0 and a middle frame differ.
  const AnimatedMesh& a = result.animation;
  double moved = 0;
  for (size_t i = 0; i < size_t{a.num_vertices} * 3; ++i) {
    moved = std::max(moved, double{std::fabs(a.frame(0)[i] - a.frame(a.num_frames / 2)[i])});
  }
  EXPECT_GT(moved, 1.0);
}

TEST(GltfDataset, FoxIsSkinnedAndWelded) {
  const std::string path = SharedGltf("Fox.glb");
  if (path.empty()) GTEST_SKIP() << "../shared/datasets/gltf/Fox.glb is absent";
  GltfReadOptions options;
  options.fps = 10;
  auto r = ReadGltfAnimation(path, options);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const AnimationReadResult& result = r.value();
  EXPECT_EQ(result.welded_vertex_of_input.size(), 1728u);
  EXPECT_LT(result.animation.num_vertices, 1728u);
  EXPECT_EQ(result.animation.num_triangles(), 576u);
  EXPECT_GT(result.animation.num_frames, 100u);  // a 16 s animation at 10 fps
  ExpectSane(result.animation, 10000);
  EXPECT_LT(result.report.num_components, 576u);  // welding connected the soup
}

}  // namespace
}  // namespace ddc::mesh
