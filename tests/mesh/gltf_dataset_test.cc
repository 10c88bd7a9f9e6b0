// SPDX-License-Identifier: Apache-2.0
// ReadGltfAnimation on the shared real files (../shared/datasets/gltf): Flamingo.glb (a
// Draco-compressed base mesh with 14 morph targets) and Fox.glb (a skinned, unwelded triangle
// soup), their attributes, and Fox through WriteGltfAnimation and back. Skips visibly when
// they are absent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "tests/mesh/mesh_test_util.h"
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
  // TEXCOORD_0 decoded from the Draco buffer; one material, one group.
  const MeshAttributes& m = a.attributes;
  EXPECT_EQ(m.texcoord_indices.size(), 3 * size_t{a.num_triangles()});
  EXPECT_FALSE(m.texcoords.empty());
  EXPECT_EQ(m.group_names, (std::vector<std::string>{"Mesh_0"}));
  EXPECT_EQ(m.material_names, (std::vector<std::string>{"Material_0"}));
  EXPECT_EQ(m.face_materials, std::vector<uint32_t>(a.num_triangles(), 0));
  EXPECT_TRUE(m.colors.empty());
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
  const MeshAttributes& m = result.animation.attributes;
  EXPECT_EQ(m.texcoord_indices.size(), 3 * 576u);
  EXPECT_GT(m.texcoords.size() / 2, 1u);
  for (float value : m.texcoords) ASSERT_TRUE(value >= -1 && value <= 2) << value;
  EXPECT_EQ(m.group_names, (std::vector<std::string>{"Mesh"}));
  EXPECT_EQ(m.material_names, (std::vector<std::string>{"fox_material"}));
  EXPECT_EQ(m.face_groups, std::vector<uint32_t>(576, 0));
}

// Fox -> .glb -> glTF: the welded vertices come back in order, the texture coordinates per
// corner and the labels exactly, the positions within the writer's one-ulp displacement
// rounding (animation_io.h).
TEST(GltfDataset, FoxRoundTripsThroughTheGlbWriterWithItsAttributes) {
  const std::string path = SharedGltf("Fox.glb");
  if (path.empty()) GTEST_SKIP() << "../shared/datasets/gltf/Fox.glb is absent";
  GltfReadOptions options;
  options.fps = 2;
  auto first = ReadGltfAnimation(path, options);
  ASSERT_TRUE(first.ok()) << first.status().message();
  const AnimatedMesh& a = first.value().animation;
  test::TempDir dir;
  ASSERT_TRUE(WriteGltfAnimation(a, dir.Sub("fox.glb")).ok());
  auto second = ReadGltfAnimation(dir.Sub("fox.glb"));
  ASSERT_TRUE(second.ok()) << second.status().message();
  const AnimatedMesh& b = second.value().animation;
  ASSERT_EQ(b.num_vertices, a.num_vertices);
  ASSERT_EQ(b.num_frames, a.num_frames);
  EXPECT_EQ(b.triangles, a.triangles);
  for (size_t i = 0; i < a.positions.size(); ++i) {
    ASSERT_NEAR(b.positions[i], a.positions[i], 1e-3) << "float " << i;
  }
  EXPECT_EQ(test::CornerTexcoords(b.attributes), test::CornerTexcoords(a.attributes));
  EXPECT_EQ(test::FaceNames(b.attributes.face_groups, b.attributes.group_names),
            test::FaceNames(a.attributes.face_groups, a.attributes.group_names));
  EXPECT_EQ(test::FaceNames(b.attributes.face_materials, b.attributes.material_names),
            test::FaceNames(a.attributes.face_materials, a.attributes.material_names));
}

}  // namespace
}  // namespace ddc::mesh
