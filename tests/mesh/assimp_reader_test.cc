// SPDX-License-Identifier: Apache-2.0
// ReadAssimpAnimation (built with DDC_WITH_ASSIMP only):
//   - a known answer: an aiScene built here (a two-bone skin, an unskinned mesh under an
//     animated node) exported to Collada with Assimp::Exporter, read back and compared with
//     positions computed by hand from the evaluation rules;
//   - a cross-check against ReadGltfAnimation on a glTF built here (skin + morph targets) and
//     on the shared Fox.glb (skips visibly when absent);
//   - bad input and the extensions routed to Assimp.
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ddcodec/animation_io.h"
#include "mesh/assimp_extensions.h"
#include "tests/mesh/gltf_test_builder.h"
#include "tests/mesh/mesh_test_util.h"
#include "tests/support/test_paths.h"

namespace ddc::mesh {
namespace {

using nlohmann::json;

aiMatrix4x4 Translation(float x, float y, float z) {
  aiMatrix4x4 m;
  aiMatrix4x4::Translation(aiVector3D(x, y, z), m);
  return m;
}

aiNode* NewNode(const char* name, const aiMatrix4x4& transform) {
  auto* node = new aiNode(name);
  node->mTransformation = transform;
  return node;
}

void SetChildren(aiNode* parent, const std::vector<aiNode*>& children) {
  parent->mNumChildren = static_cast<unsigned>(children.size());
  parent->mChildren = new aiNode*[children.size()];
  for (size_t i = 0; i < children.size(); ++i) {
    parent->mChildren[i] = children[i];
    children[i]->mParent = parent;
  }
}

// Two triangles over 4 vertices (the skin's and the rigid mesh's rest shape).
constexpr float kQuad[4][3] = {{1, 0, 0}, {1.5f, 0.5f, 0}, {1, 1, 0}, {1.5f, 1.5f, 0}};

aiMesh* NewQuad(const char* name) {
  auto* mesh = new aiMesh;
  mesh->mName = name;
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mNumVertices = 4;
  mesh->mVertices = new aiVector3D[4];
  for (int v = 0; v < 4; ++v)
    mesh->mVertices[v] = aiVector3D(kQuad[v][0], kQuad[v][1], kQuad[v][2]);
  mesh->mNumFaces = 2;
  mesh->mFaces = new aiFace[2];
  const unsigned corners[2][3] = {{0, 1, 2}, {2, 1, 3}};
  for (int f = 0; f < 2; ++f) {
    mesh->mFaces[f].mNumIndices = 3;
    mesh->mFaces[f].mIndices = new unsigned[3]{corners[f][0], corners[f][1], corners[f][2]};
  }
  return mesh;
}

// Skin weights: vertex v weighs kWeight0[v] on Bone0 and 1 - kWeight0[v] on Bone1.
constexpr float kWeight0[4] = {1, 0.75f, 0.5f, 0};
constexpr double kTurn = 0.6;  // Bone1's rotation about z at key k is k * kTurn radians

// The scene (ticks per second 10):
//   Root
//     Skinned (translation 0, 0, 2; draws SkinMesh, skinned by Bone0 and Bone1)
//     Bone0 (translation 1, 0, 0)
//       Bone1 (translation 0, 1, 0; rotation about z: 0, 0.6, 1.2 rad at ticks 0, 10, 20)
//     Rigid (translation 5, 0, 0 -> 5, 3, 0 at ticks 0, 15; draws RigidMesh)
// Offset matrices are the bones' inverse bind-pose globals: T(-1, 0, 0) and T(-1, -1, 0).
// Assimp's Collada exporter writes only channels with as many position, rotation and
// scaling keys (the key times are the position keys'), so every channel has all three.
std::unique_ptr<aiScene> KnownScene() {
  auto scene = std::make_unique<aiScene>();
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial* [1] { new aiMaterial };
  scene->mRootNode = NewNode("Root", aiMatrix4x4());
  aiNode* skinned = NewNode("Skinned", Translation(0, 0, 2));
  aiNode* bone0 = NewNode("Bone0", Translation(1, 0, 0));
  aiNode* bone1 = NewNode("Bone1", Translation(0, 1, 0));
  aiNode* rigid = NewNode("Rigid", Translation(5, 0, 0));
  SetChildren(scene->mRootNode, {skinned, bone0, rigid});
  SetChildren(bone0, {bone1});
  skinned->mNumMeshes = 1;
  skinned->mMeshes = new unsigned[1]{0};
  rigid->mNumMeshes = 1;
  rigid->mMeshes = new unsigned[1]{1};
  scene->mNumMeshes = 2;
  scene->mMeshes = new aiMesh* [2] { NewQuad("SkinMesh"), NewQuad("RigidMesh") };

  aiMesh* skin = scene->mMeshes[0];
  skin->mNumBones = 2;
  skin->mBones = new aiBone*[2];
  for (int b = 0; b < 2; ++b) {
    auto* bone = new aiBone;
    bone->mName = b == 0 ? "Bone0" : "Bone1";
    bone->mOffsetMatrix = b == 0 ? Translation(-1, 0, 0) : Translation(-1, -1, 0);
    std::vector<aiVertexWeight> weights;
    for (unsigned v = 0; v < 4; ++v) {
      const float w = b == 0 ? kWeight0[v] : 1 - kWeight0[v];
      if (w > 0) weights.emplace_back(v, w);
    }
    bone->mNumWeights = static_cast<unsigned>(weights.size());
    bone->mWeights = new aiVertexWeight[weights.size()];
    std::copy(weights.begin(), weights.end(), bone->mWeights);
    skin->mBones[b] = bone;
  }

  auto* animation = new aiAnimation;
  animation->mName = "Wave";
  animation->mTicksPerSecond = 10;
  animation->mDuration = 20;
  animation->mNumChannels = 2;
  animation->mChannels = new aiNodeAnim*[2];
  auto* bend = new aiNodeAnim;
  bend->mNodeName = "Bone1";
  bend->mNumPositionKeys = bend->mNumRotationKeys = bend->mNumScalingKeys = 3;
  bend->mPositionKeys = new aiVectorKey[3];
  bend->mRotationKeys = new aiQuatKey[3];
  bend->mScalingKeys = new aiVectorKey[3];
  for (int k = 0; k < 3; ++k) {
    bend->mPositionKeys[k] = aiVectorKey(10.0 * k, aiVector3D(0, 1, 0));
    bend->mRotationKeys[k] =
        aiQuatKey(10.0 * k, aiQuaternion(aiVector3D(0, 0, 1), static_cast<float>(k * kTurn)));
    bend->mScalingKeys[k] = aiVectorKey(10.0 * k, aiVector3D(1, 1, 1));
  }
  auto* slide = new aiNodeAnim;
  slide->mNodeName = "Rigid";
  slide->mNumPositionKeys = slide->mNumRotationKeys = slide->mNumScalingKeys = 2;
  slide->mPositionKeys = new aiVectorKey[2]{{0, {5, 0, 0}}, {15, {5, 3, 0}}};
  slide->mRotationKeys = new aiQuatKey[2]{{0, aiQuaternion()}, {15, aiQuaternion()}};
  slide->mScalingKeys = new aiVectorKey[2]{{0, {1, 1, 1}}, {15, {1, 1, 1}}};
  animation->mChannels[0] = bend;
  animation->mChannels[1] = slide;
  scene->mNumAnimations = 1;
  scene->mAnimations = new aiAnimation* [1] { animation };
  return scene;
}

// Hand-computed positions of KnownScene at `key` (time in the exported file's units, see
// below): the 4 skinned vertices, then the 4 rigid ones.
std::vector<double> ExpectedKnown(double key) {
  // Bone1's angle: slerp between keys of rotations about one axis = linear angle, clamped.
  const double angle = std::min(key, 20.0) / 10.0 * kTurn;
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<double> out;
  for (int v = 0; v < 4; ++v) {
    const double x = kQuad[v][0], y = kQuad[v][1];
    // Bone0: global T(1, 0, 0) * offset T(-1, 0, 0) = identity.
    const double p0[2] = {x, y};
    // Bone1: global T(1, 0, 0) T(0, 1, 0) R(angle) * offset T(-1, -1, 0).
    const double lx = x - 1, ly = y - 1;
    const double p1[2] = {1 + c * lx - s * ly, 1 + s * lx + c * ly};
    const double w0 = kWeight0[v], w1 = 1.0 - kWeight0[v];
    // The mesh node's translation (0, 0, 2) is not applied: the skin is in scene space.
    out.insert(out.end(), {w0 * p0[0] + w1 * p1[0], w0 * p0[1] + w1 * p1[1], 0.0});
  }
  const double slide = 3 * std::min(key, 15.0) / 15.0;
  for (int v = 0; v < 4; ++v) out.insert(out.end(), {5 + kQuad[v][0], slide + kQuad[v][1], 0.0});
  return out;
}

double BoxDiagonal(const AnimatedMesh& a) {
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (size_t i = 0; i < a.positions.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], double{a.positions[i]});
    hi[i % 3] = std::max(hi[i % 3], double{a.positions[i]});
  }
  return std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

// Writes KnownScene as Collada into dir; returns the path.
std::string ExportKnownScene(const test::TempDir& dir) {
  const std::string path = dir.Sub("known.dae");
  Assimp::Exporter exporter;
  const std::unique_ptr<aiScene> scene = KnownScene();
  EXPECT_EQ(exporter.Export(scene.get(), "collada", path), AI_SUCCESS) << exporter.GetErrorString();
  return path;
}

TEST(AssimpReader, ColladaSkinAndNodeAnimationMatchHandComputedPositions) {
  ASSERT_TRUE(HasAssimpSupport());
  test::TempDir dir;
  const std::string path = ExportKnownScene(dir);
  for (const double fps : {0.0, 4.0}) {
    AssimpReadOptions options;
    options.fps = fps;
    auto r = ReadAssimpAnimation(path, options);
    ASSERT_TRUE(r.ok()) << r.status().message();
    const AnimatedMesh& a = r.value().animation;
    // Assimp's Collada exporter writes the key times as they are in ticks, in seconds (it
    // ignores mTicksPerSecond), so the keys 0, 10, 20 (Bone1) and 0, 15 (Rigid) are seconds
    // in the file; its importer reads them back as milliseconds at 1000 ticks per second.
    std::vector<double> times;
    if (fps == 0) {
      times = {0, 10, 15, 20};
    } else {
      for (int k = 0; k <= 80; ++k) times.push_back(k / fps);
    }
    ASSERT_EQ(a.num_frames, times.size());
    ASSERT_EQ(a.frame_times.size(), times.size());
    // The importer unwelds each quad into 6 vertices; welding gives back 4 per mesh.
    ASSERT_EQ(a.num_vertices, 8u);
    ASSERT_EQ(a.num_triangles(), 4u);
    EXPECT_EQ(a.attributes.face_groups, (std::vector<uint32_t>{0, 0, 1, 1}));
    EXPECT_EQ(a.attributes.group_names.size(), 2u);
    EXPECT_EQ(r.value().welded_vertex_of_input.size(), 12u);
    const double tolerance = 1e-5 * BoxDiagonal(a);
    for (uint32_t f = 0; f < a.num_frames; ++f) {
      EXPECT_NEAR(a.frame_times[f], times[f], 1e-9) << "frame " << f;
      const std::vector<double> expected = ExpectedKnown(times[f]);
      for (int v = 0; v < 8; ++v) {
        for (int c = 0; c < 3; ++c) {
          EXPECT_NEAR(a.frame(f)[v * 3 + c], expected[v * 3 + c], tolerance)
              << "fps " << fps << " frame " << f << " vertex " << v << " coordinate " << c;
        }
      }
    }
  }
}

// Assimp's FBX importer folds the skinned mesh node's bind transform into the offset
// matrices (offset = inverse(TransformLink) * Transform): KnownScene's Skinned node
// translation (0, 0, 2) comes back inside them. Applying the mesh node's transform on top would
// count it twice. Its ASCII FBX exporter keeps one key per channel (the first), so only the
// rest pose is compared; its binary FBX output does not import back here (Assimp 5.2.5:
// "FBX-Tokenize ... block offset is out of range").
TEST(AssimpReader, FbxSkinIsInSceneSpaceWithTheMeshNodeBindTransformOnce) {
  test::TempDir dir;
  const std::string path = dir.Sub("known.fbx");
  Assimp::Exporter exporter;
  const std::unique_ptr<aiScene> scene = KnownScene();
  ASSERT_EQ(exporter.Export(scene.get(), "fbxa", path), AI_SUCCESS) << exporter.GetErrorString();
  auto r = ReadAssimpAnimation(path);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const AnimatedMesh& a = r.value().animation;
  ASSERT_EQ(a.num_frames, 1u);
  ASSERT_EQ(a.num_vertices, 8u);
  const std::vector<double> expected = ExpectedKnown(0);
  for (int v = 0; v < 8; ++v) {
    for (int c = 0; c < 3; ++c) {
      const double lift = v < 4 && c == 2 ? 2 : 0;  // the Skinned node's bind translation
      EXPECT_NEAR(a.frame(0)[v * 3 + c], expected[v * 3 + c] + lift, 1e-5)
          << "vertex " << v << " coordinate " << c;
    }
  }
}

// One Importer per call and no logger: concurrent reads give what a lone read gives.
TEST(AssimpReader, ConcurrentReadsAgree) {
  test::TempDir dir;
  const std::string path = ExportKnownScene(dir);
  auto alone = ReadAssimpAnimation(path);
  ASSERT_TRUE(alone.ok()) << alone.status().message();
  std::vector<std::vector<float>> positions(4);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < positions.size(); ++i) {
    threads.emplace_back([&path, &positions, i] {
      for (int repeat = 0; repeat < 5; ++repeat) {
        auto r = ReadAssimpAnimation(path);
        if (r.ok()) positions[i] = r.value().animation.positions;
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (const std::vector<float>& p : positions) EXPECT_EQ(p, alone.value().animation.positions);
}

TEST(AssimpReader, AnimationChosenByNameOrIndex) {
  test::TempDir dir;
  const std::string path = ExportKnownScene(dir);
  AssimpReadOptions options;
  options.animation = "0";
  EXPECT_TRUE(ReadAssimpAnimation(path, options).ok());
  options.animation = "nope";
  auto r = ReadAssimpAnimation(path, options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("known.dae: no animation named or numbered 'nope'"),
            std::string::npos)
      << r.status().message();
}

// A glTF with a two-bone skin (as tests/mesh/gltf_reader_test.cc's) plus a morphed triangle
// on its own node, LINEAR samplers only (Assimp's glTF importer drops CUBICSPLINE tangents).
std::string SkinAndMorphGlb() {
  test::GltfBuilder b;
  const int position = b.AddFloats({0, 0, 0, 0, 2, 0, 1, 1, 0}, "VEC3");
  const int joints = b.AddUint16({0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0}, "VEC4");
  const int weights = b.AddFloats({1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0}, "VEC4");
  const int inverse_bind = b.AddFloats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,  0, 1,  //
                                        1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1},
                                       "MAT4");
  const int morph_position = b.AddFloats({3, 0, 0, 4, 0, 0, 3, 1, 0}, "VEC3");
  const int target0 = b.AddFloats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int target1 = b.AddFloats({0.5f, 0, 0, 0, 0, 0, 0, 0.5f, 0}, "VEC3");
  const int times = b.AddFloats({0, 0.5f, 1.25f}, "SCALAR");
  const float h = static_cast<float>(std::sqrt(0.5));
  const int rotation = b.AddFloats({0, 0, 0, 1, 0, 0, h, h, 0, 0, 1, 0}, "VEC4");
  const int morph_weights = b.AddFloats({0, 0, 1, 0.25f, 0.5f, 1}, "SCALAR");
  json& j = b.json();
  j["meshes"] = {
      {{"primitives",
        {{{"attributes", {{"POSITION", position}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}},
          {"indices", b.AddUint16({0, 1, 2}, "SCALAR")}}}}},
      {{"primitives",
        {{{"attributes", {{"POSITION", morph_position}}},
          {"targets", {{{"POSITION", target0}}, {{"POSITION", target1}}}}}}},
       {"weights", {0, 0}}}};
  // The skinned node's translation must be ignored (glTF 2.0 3.7.3); Assimp's offsets are the
  // inverse bind matrices alone.
  j["nodes"] = {{{"name", "skinned"}, {"mesh", 0}, {"skin", 0}, {"translation", {5, 0, 0}}},
                {{"name", "root_joint"}, {"children", {2}}},
                {{"name", "tip_joint"}, {"translation", {0, 1, 0}}},
                {{"name", "morphed"}, {"mesh", 1}, {"translation", {0, 0, 1}}}};
  j["skins"] = {{{"joints", {1, 2}}, {"inverseBindMatrices", inverse_bind}}};
  j["scenes"] = {{{"nodes", {0, 1, 3}}}};
  j["scene"] = 0;
  j["animations"] = {
      {{"name", "bend"},
       {"samplers",
        {{{"input", times}, {"output", rotation}}, {{"input", times}, {"output", morph_weights}}}},
       {"channels",
        {{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}},
         {{"sampler", 1}, {"target", {{"node", 3}, {"path", "weights"}}}}}}}};
  return b.Glb();
}

// The two readers agree on F, the times, the welded vertex count and the positions.
// ReadGltfAnimation leaves frame_times empty: expected_times, when given, are the glTF times.
void ExpectSameAsGltf(const std::string& path, double fps,
                      const std::vector<double>& expected_times = {}) {
  GltfReadOptions gltf_options;
  gltf_options.fps = fps;
  AssimpReadOptions assimp_options;
  assimp_options.fps = fps;
  auto gltf = ReadGltfAnimation(path, gltf_options);
  ASSERT_TRUE(gltf.ok()) << gltf.status().message();
  auto assimp = ReadAssimpAnimation(path, assimp_options);
  ASSERT_TRUE(assimp.ok()) << assimp.status().message();
  const AnimatedMesh& g = gltf.value().animation;
  const AnimatedMesh& a = assimp.value().animation;
  ASSERT_EQ(a.num_frames, g.num_frames);
  ASSERT_EQ(a.num_vertices, g.num_vertices);
  ASSERT_EQ(a.num_triangles(), g.num_triangles());
  // glTF key times are float32 seconds; Assimp's importer stores float(t * 1000) ms.
  const std::vector<double>& gltf_times = g.frame_times.empty() ? expected_times : g.frame_times;
  if (!gltf_times.empty()) {
    ASSERT_EQ(gltf_times.size(), a.num_frames);
  }
  ASSERT_EQ(a.frame_times.size(), a.num_frames);
  const double diagonal = BoxDiagonal(g);
  double worst = 0;
  for (uint32_t f = 0; f < a.num_frames; ++f) {
    if (!gltf_times.empty()) {
      EXPECT_NEAR(a.frame_times[f], gltf_times[f], 1e-6) << "frame " << f;
    }
    for (size_t i = 0; i < size_t{a.num_vertices} * 3; ++i) {
      worst = std::max(worst, std::fabs(double{a.frame(f)[i]} - g.frame(f)[i]));
    }
  }
  EXPECT_LE(worst, 1e-4 * diagonal) << path << ": largest difference " << worst;
}

TEST(AssimpReader, AgreesWithTheGltfReaderOnASkinAndMorphTargets) {
  test::TempDir dir;
  test::WriteFile(dir.Sub("skin_morph.glb"), SkinAndMorphGlb());
  ExpectSameAsGltf(dir.Sub("skin_morph.glb"), 0, {0, 0.5, 1.25});
  std::vector<double> at_10_fps;
  for (int k = 0; k <= 12; ++k) at_10_fps.push_back(k / 10.0);
  ExpectSameAsGltf(dir.Sub("skin_morph.glb"), 10, at_10_fps);
}

TEST(AssimpReader, AgreesWithTheGltfReaderOnFox) {
  const auto shared = ddc::testing::SharedDatasetsDir();
  const std::string path = shared ? *shared + "/gltf/Fox.glb" : "";
  if (path.empty() || !std::filesystem::exists(path)) {
    GTEST_SKIP() << "../shared/datasets/gltf/Fox.glb is absent";
  }
  ExpectSameAsGltf(path, 0);
}

// A strip of two triangles over 2 frames with a texture seam at vertex 2, RGBA colours, two
// groups and two materials, written by WriteGltfAnimation: Assimp's glTF importer and
// ReadGltfAnimation read the same texture coordinates (both with OBJ's bottom-left origin),
// colours and materials.
TEST(AssimpReader, AgreesWithTheGltfReaderOnAttributes) {
  AnimatedMesh strip;
  strip.num_vertices = 4;
  strip.num_frames = 2;
  strip.triangles = {0, 1, 2, 2, 1, 3};
  strip.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 2, 1, 1, 1};
  strip.frame_times = {0, 1};
  MeshAttributes& m = strip.attributes;
  m.texcoords = {0, 0, 0.5f, 0, 0, 0.5f, 1, 0.5f, 1, 1};
  m.texcoord_indices = {0, 1, 2, 3, 1, 4};
  m.color_channels = 4;
  m.colors = {1, 0, 0, 1, 0, 1, 0, 0.5f, 0, 0, 1, 1, 0.25f, 0.5f, 0.75f, 1};
  m.face_groups = {0, 1};
  m.group_names = {"left", "right"};
  m.face_materials = {0, 1};
  m.material_names = {"red", "blue"};
  test::TempDir dir;
  ASSERT_TRUE(WriteGltfAnimation(strip, dir.Sub("strip.glb")).ok());
  auto gltf = ReadGltfAnimation(dir.Sub("strip.glb"));
  ASSERT_TRUE(gltf.ok()) << gltf.status().message();
  auto assimp = ReadAssimpAnimation(dir.Sub("strip.glb"));
  ASSERT_TRUE(assimp.ok()) << assimp.status().message();
  const MeshAttributes& g = gltf.value().animation.attributes;
  const MeshAttributes& a = assimp.value().animation.attributes;
  EXPECT_EQ(assimp.value().animation.triangles, gltf.value().animation.triangles);
  EXPECT_EQ(test::CornerTexcoords(a), test::CornerTexcoords(g));
  EXPECT_EQ(test::CornerTexcoords(a), test::CornerTexcoords(m));
  EXPECT_EQ(a.color_channels, 4u);
  EXPECT_EQ(a.colors, m.colors);
  EXPECT_EQ(test::FaceNames(a.face_materials, a.material_names),
            (std::vector<std::string>{"red", "blue"}));
  // Groups: one per aiMesh (one per primitive here), named as Assimp names them.
  ASSERT_EQ(a.face_groups.size(), 2u);
  EXPECT_NE(a.face_groups[0], a.face_groups[1]);
}

TEST(AssimpReader, BadInputNamesTheFile) {
  test::TempDir dir;
  test::WriteFile(dir.Sub("x.fbx"), std::string("\x01\x02garbage, not a scene\xff\xfe", 24));
  auto r = ReadAssimpAnimation(dir.Sub("x.fbx"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("x.fbx: Assimp cannot read it"), std::string::npos)
      << r.status().message();

  auto missing = ReadAssimpAnimation(dir.Sub("absent.dae"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kIoError);

  // A static scene: Collada without animation.
  Assimp::Exporter exporter;
  std::unique_ptr<aiScene> still = std::make_unique<aiScene>();
  still->mNumMaterials = 1;
  still->mMaterials = new aiMaterial* [1] { new aiMaterial };
  still->mRootNode = NewNode("Root", aiMatrix4x4());
  still->mRootNode->mNumMeshes = 1;
  still->mRootNode->mMeshes = new unsigned[1]{0};
  still->mNumMeshes = 1;
  still->mMeshes = new aiMesh* [1] { NewQuad("Still") };
  ASSERT_EQ(exporter.Export(still.get(), "collada", dir.Sub("still.dae")), AI_SUCCESS);
  auto none = ReadAssimpAnimation(dir.Sub("still.dae"));
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(none.status().message().find("still.dae: no animation"), std::string::npos)
      << none.status().message();

  AssimpReadOptions negative;
  negative.fps = -1;
  EXPECT_EQ(ReadAssimpAnimation(dir.Sub("still.dae"), negative).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(AssimpReader, RoutesOnlyExtensionsAssimpImportsAndWeDoNotReadOurselves) {
  Assimp::Importer importer;
  for (const char* const* e = kAssimpExtensions; *e != nullptr; ++e) {
    EXPECT_TRUE(importer.IsExtensionSupported(*e)) << *e;
    EXPECT_TRUE(IsAssimpPath(std::string("dir/scene") + *e)) << *e;
  }
  for (const char* name : {"a.FBX", "b.Dae", "c.x", "d.ms3d", "e.smd", "f.md2", "g.md3",
                           "h.md5mesh", "i.3ds", "j.blend"}) {
    EXPECT_TRUE(IsAssimpPath(name)) << name;
  }
  for (const char* name : {"a.obj", "b.ply", "c.off", "d.glb", "e.gltf", "f.pc2", "g.mdd", "h.stl",
                           "fbx", "dir/.fbx", "a.fbx/"}) {
    EXPECT_FALSE(IsAssimpPath(name)) << name;
  }
}

}  // namespace
}  // namespace ddc::mesh
