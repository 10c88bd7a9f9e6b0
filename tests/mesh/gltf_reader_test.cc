// SPDX-License-Identifier: Apache-2.0
// ReadGltfAnimation on glTF files built in the test: morph targets under LINEAR, STEP and
// CUBICSPLINE samplers, a sparse and a normalized target, a two-bone skin, node animation,
// a welded triangle soup, and bad files. Expected positions are computed by hand here.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "tests/mesh/gltf_test_builder.h"
#include "tests/mesh/mesh_test_util.h"

namespace ddc::mesh {
namespace {

using nlohmann::json;
using test::GltfBuilder;

constexpr double kTolerance = 1e-6;

// One triangle (0,0,0), (1,0,0), (0,1,0) with targets T0 = +x on every vertex and T1 = +2z on
// every vertex, on node 0, animated by one weights channel.
GltfBuilder MorphTriangle(const std::string& interpolation, const std::vector<float>& times,
                          const std::vector<float>& weights) {
  GltfBuilder b;
  const int position = b.AddFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int t0 = b.AddFloats({1, 0, 0, 1, 0, 0, 1, 0, 0}, "VEC3");
  const int t1 = b.AddFloats({0, 0, 2, 0, 0, 2, 0, 0, 2}, "VEC3");
  const int input = b.AddFloats(times, "SCALAR");
  const int output = b.AddFloats(weights, "SCALAR");
  json& j = b.json();
  j["meshes"] = {{{"primitives",
                   {{{"attributes", {{"POSITION", position}}},
                     {"targets", {{{"POSITION", t0}}, {{"POSITION", t1}}}}}}}}};
  j["nodes"] = {{{"mesh", 0}}};
  j["scenes"] = {{{"nodes", {0}}}};
  j["scene"] = 0;
  j["animations"] = {
      {{"name", "morph"},
       {"samplers", {{{"input", input}, {"output", output}, {"interpolation", interpolation}}}},
       {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}}};
  return b;
}

// Checks frame f of a morph triangle against weights (w0, w1).
void ExpectMorphed(const AnimatedMesh& a, uint32_t f, double w0, double w1) {
  const double base[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  ASSERT_LT(f, a.num_frames);
  for (int v = 0; v < 3; ++v) {
    EXPECT_NEAR(a.frame(f)[v * 3 + 0], base[v][0] + w0, kTolerance) << "frame " << f;
    EXPECT_NEAR(a.frame(f)[v * 3 + 1], base[v][1], kTolerance) << "frame " << f;
    EXPECT_NEAR(a.frame(f)[v * 3 + 2], base[v][2] + 2 * w1, kTolerance) << "frame " << f;
  }
}

Result<AnimationReadResult> ReadText(const test::TempDir& dir, const std::string& name,
                                     const std::string& text, const GltfReadOptions& o = {}) {
  test::WriteFile(dir.Sub(name), text);
  return ReadGltfAnimation(dir.Sub(name), o);
}

TEST(GltfReader, LinearWeightsAtKeysAndBetween) {
  test::TempDir dir;
  const GltfBuilder b = MorphTriangle("LINEAR", {0, 1, 2}, {0, 0, 1, 0, 0.5f, 1});
  auto keys = ReadText(dir, "m.gltf", b.Gltf());
  ASSERT_TRUE(keys.ok()) << keys.status().message();
  const AnimatedMesh& a = keys.value().animation;
  EXPECT_EQ(a.num_frames, 3u);
  EXPECT_EQ(a.num_vertices, 3u);
  EXPECT_TRUE(a.frame_names.empty());
  EXPECT_EQ(a.frame_times, (std::vector<double>{0, 1, 2}));  // the key times
  EXPECT_EQ(a.triangles, (std::vector<uint32_t>{0, 1, 2}));
  ExpectMorphed(a, 0, 0, 0);
  ExpectMorphed(a, 1, 1, 0);
  ExpectMorphed(a, 2, 0.5, 1);
  GltfReadOptions fps;
  fps.fps = 4;  // t = 0, 0.25, ..., 2
  auto sampled = ReadText(dir, "m.glb", b.Glb(), fps);
  ASSERT_TRUE(sampled.ok()) << sampled.status().message();
  ASSERT_EQ(sampled.value().animation.num_frames, 9u);
  for (uint32_t f = 0; f < 9; ++f) EXPECT_EQ(sampled.value().animation.frame_times[f], f / 4.0);
  ExpectMorphed(sampled.value().animation, 1, 0.25, 0);
  ExpectMorphed(sampled.value().animation, 6, 1 - 0.5 * 0.5, 0.5);  // t = 1.5
}

TEST(GltfReader, StepWeightsHoldUntilTheNextKey) {
  test::TempDir dir;
  GltfReadOptions fps;
  fps.fps = 4;
  auto r = ReadText(dir, "s.gltf", MorphTriangle("STEP", {0, 1}, {0.25f, 0.5f, 1, 0}).Gltf(), fps);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r.value().animation.num_frames, 5u);
  ExpectMorphed(r.value().animation, 3, 0.25, 0.5);  // t = 0.75
  ExpectMorphed(r.value().animation, 4, 1, 0);
}

TEST(GltfReader, CubicSplineWeightsUseTheTangents) {
  test::TempDir dir;
  // Key 0: in (0, 0), value (0, 0), out (1, 0). Key 1: in (0, 2), value (1, 1), out (0, 0).
  // At s = 0.5 (td = 1): h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125, so
  // w0 = 0.125 * 1 + 0.5 * 1 = 0.625 and w1 = 0.5 * 1 - 0.125 * 2 = 0.25.
  GltfReadOptions fps;
  fps.fps = 2;
  auto r = ReadText(
      dir, "c.gltf",
      MorphTriangle("CUBICSPLINE", {0, 1}, {0, 0, 0, 0, 1, 0, 0, 2, 1, 1, 0, 0}).Gltf(), fps);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r.value().animation.num_frames, 3u);
  ExpectMorphed(r.value().animation, 0, 0, 0);
  ExpectMorphed(r.value().animation, 1, 0.625, 0.25);
  ExpectMorphed(r.value().animation, 2, 1, 1);
}

// An animation list holding one LINEAR sampler driving node 0's `path`.
json OneChannel(int input, int output, const std::string& path) {
  return {{{"samplers", {{{"input", input}, {"output", output}}}},
           {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", path}}}}}}}};
}

TEST(GltfReader, SparseAndNormalizedTargets) {
  GltfBuilder b;
  const int position = b.AddFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int sparse = b.AddSparseVec3(3, {1}, {0, 0, 3});  // only vertex 1 moves, by +3z
  // Normalized shorts: 32767 -> 1, -16384 -> -16384 / 32767.
  const int normalized = b.AddNormalizedShortVec3({0, 32767, 0, 0, 0, 0, -16384, 0, 0});
  const int input = b.AddFloats({0, 1}, "SCALAR");
  const int output = b.AddFloats({0, 0, 1, 1}, "SCALAR");
  json& j = b.json();
  j["meshes"] = {{{"primitives",
                   {{{"attributes", {{"POSITION", position}}},
                     {"targets", {{{"POSITION", sparse}}, {{"POSITION", normalized}}}}}}}}};
  j["nodes"] = {{{"mesh", 0}}};
  j["animations"] = OneChannel(input, output, "weights");
  test::TempDir dir;
  auto r = ReadText(dir, "sparse.glb", b.Glb());
  ASSERT_TRUE(r.ok()) << r.status().message();
  const float* f1 = r.value().animation.frame(1);
  EXPECT_NEAR(f1[0], 0, kTolerance);
  EXPECT_NEAR(f1[1], 1, kTolerance);
  EXPECT_NEAR(f1[3 + 2], 3, kTolerance);
  EXPECT_NEAR(f1[3 + 0], 1, kTolerance);
  EXPECT_NEAR(f1[6 + 0], -16384.0 / 32767.0, kTolerance);
  EXPECT_NEAR(f1[6 + 1], 1, kTolerance);
}

// Joint 0 (node 1) at the origin; joint 1 (node 2) its child at (0, 1, 0), rotated about z
// from 0 to 90 degrees over one second. Vertex 0 (0, 0, 0) follows joint 0, vertex 1
// (0, 2, 0) joint 1, vertex 2 (1, 1, 0) both at 0.5. The mesh node's own translation
// (5, 0, 0) must be ignored (the mesh is skinned).
GltfBuilder TwoBoneSkin() {
  GltfBuilder b;
  const int position = b.AddFloats({0, 0, 0, 0, 2, 0, 1, 1, 0}, "VEC3");
  const int joints = b.AddUint16({0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0}, "VEC4");
  const int weights = b.AddFloats({1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0}, "VEC4");
  const int inverse_bind = b.AddFloats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,  0, 1,  //
                                        1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1},
                                       "MAT4");
  const int input = b.AddFloats({0, 1}, "SCALAR");
  const float h = static_cast<float>(std::sqrt(0.5));
  const int output = b.AddFloats({0, 0, 0, 1, 0, 0, h, h}, "VEC4");
  json& j = b.json();
  j["meshes"] = {
      {{"primitives",
        {{{"attributes", {{"POSITION", position}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}},
          {"indices", b.AddUint16({0, 1, 2}, "SCALAR")}}}}}};
  j["nodes"] = {{{"mesh", 0}, {"skin", 0}, {"translation", {5, 0, 0}}},
                {{"children", {2}}},
                {{"translation", {0, 1, 0}}}};
  j["skins"] = {{{"joints", {1, 2}}, {"inverseBindMatrices", inverse_bind}}};
  j["scenes"] = {{{"nodes", {0, 1}}}};
  j["animations"] = {
      {{"name", "bend"},
       {"samplers", {{{"input", input}, {"output", output}}}},
       {"channels", {{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}}}}}};
  return b;
}

TEST(GltfReader, TwoBoneSkinMatchesHandComputedPositions) {
  test::TempDir dir;
  GltfReadOptions fps;
  fps.fps = 2;  // t = 0, 0.5 (45 degrees, slerp), 1 (90 degrees)
  auto r = ReadText(dir, "skin.gltf", TwoBoneSkin().Gltf(), fps);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const AnimatedMesh& a = r.value().animation;
  ASSERT_EQ(a.num_frames, 3u);
  ASSERT_EQ(a.num_vertices, 3u);
  const double s = std::sqrt(0.5);
  const double expected[3][9] = {{0, 0, 0, 0, 2, 0, 1, 1, 0},
                                 // joint 1 at 45 degrees: (0, 1) rotated -> (-s, s), plus (0, 1);
                                 // vertex 2 averages (1, 1) and (1, 0) rotated (s, s) + (0, 1).
                                 {0, 0, 0, -s, 1 + s, 0, (1 + s) / 2, (1 + 1 + s) / 2, 0},
                                 {0, 0, 0, -1, 1, 0, 0.5, 1.5, 0}};
  for (uint32_t f = 0; f < 3; ++f) {
    for (int i = 0; i < 9; ++i) {
      EXPECT_NEAR(a.frame(f)[i], expected[f][i], kTolerance) << "frame " << f << " value " << i;
    }
  }
}

TEST(GltfReader, NodeTranslationMovesAnUnskinnedMesh) {
  GltfBuilder b = MorphTriangle("LINEAR", {0, 1}, {0, 0, 0, 0});
  const int input = b.AddFloats({0, 2}, "SCALAR");
  const int output = b.AddFloats({0, 0, 0, 4, 0, 0}, "VEC3");
  json& j = b.json();
  j["nodes"] = {{{"children", {1}}, {"scale", {1, 2, 1}}}, {{"mesh", 0}}};
  j["animations"][0]["samplers"].push_back({{"input", input}, {"output", output}});
  j["animations"][0]["channels"] = {
      {{"sampler", 1}, {"target", {{"node", 1}, {"path", "translation"}}}}};
  test::TempDir dir;
  auto r = ReadText(dir, "node.gltf", b.Gltf());
  ASSERT_TRUE(r.ok()) << r.status().message();
  const AnimatedMesh& a = r.value().animation;
  ASSERT_EQ(a.num_frames, 2u);
  // Frame 1 (t = 2): vertex 2 (0, 1, 0) translated by (4, 0, 0), then scaled by the parent.
  EXPECT_NEAR(a.frame(1)[6], 4, kTolerance);
  EXPECT_NEAR(a.frame(1)[7], 2, kTolerance);
}

TEST(GltfReader, TriangleSoupIsWeldedWithAMapBack) {
  GltfBuilder b;
  // Two triangles sharing the edge p1-p2, stored unwelded: p0 p1 p2 | p2 p1 p3.
  const int position = b.AddFloats({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0}, "VEC3");
  const int input = b.AddFloats({0, 1}, "SCALAR");
  const int output = b.AddFloats({0, 0, 0, 0, 0, 1}, "VEC3");
  json& j = b.json();
  j["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", position}}}}}}}};
  j["nodes"] = {{{"mesh", 0}}};
  j["animations"] = OneChannel(input, output, "translation");
  test::TempDir dir;
  auto r = ReadText(dir, "soup.glb", b.Glb());
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r.value().animation.num_vertices, 4u);
  EXPECT_EQ(r.value().welded_vertex_of_input, (std::vector<uint32_t>{0, 1, 2, 2, 1, 3}));
  EXPECT_EQ(r.value().animation.triangles, (std::vector<uint32_t>{0, 1, 2, 2, 1, 3}));
  // One unnamed mesh of one primitive, no material, no TEXCOORD_0 or COLOR_0.
  const MeshAttributes& attributes = r.value().animation.attributes;
  EXPECT_EQ(attributes.face_groups, (std::vector<uint32_t>{0, 0}));
  EXPECT_EQ(attributes.group_names, (std::vector<std::string>{"mesh0"}));
  EXPECT_TRUE(attributes.face_materials.empty());
  EXPECT_TRUE(attributes.texcoord_indices.empty());
  EXPECT_TRUE(attributes.colors.empty());
  EXPECT_EQ(r.value().report.num_components, 1u);
  EXPECT_NEAR(r.value().animation.frame(1)[3 * 3 + 2], 1, kTolerance);
}

void ExpectError(const Result<AnimationReadResult>& r, StatusCode code,
                 const std::vector<std::string>& words) {
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), code) << r.status().message();
  for (const std::string& word : words) {
    EXPECT_NE(r.status().message().find(word), std::string::npos)
        << "'" << word << "' not in: " << r.status().message();
  }
}

TEST(GltfReader, BadInputsNameTheFileAndTheElement) {
  test::TempDir dir;
  GltfBuilder none = MorphTriangle("LINEAR", {0, 1}, {0, 0, 1, 1});
  none.json().erase("animations");
  ExpectError(ReadText(dir, "none.gltf", none.Gltf()), StatusCode::kInvalidArgument,
              {"none.gltf", "no animation"});

  GltfReadOptions walk;
  walk.animation = "walk";
  ExpectError(
      ReadText(dir, "walk.gltf", MorphTriangle("LINEAR", {0, 1}, {0, 0, 1, 1}).Gltf(), walk),
      StatusCode::kInvalidArgument, {"walk.gltf", "animation 'walk'", "'morph'"});

  GltfBuilder mismatch = MorphTriangle("LINEAR", {0, 1}, {0, 0, 1, 1});
  json primitive = mismatch.json()["meshes"][0]["primitives"][0];
  primitive["targets"].erase(1);
  mismatch.json()["meshes"][0]["primitives"].push_back(primitive);
  ExpectError(ReadText(dir, "mismatch.gltf", mismatch.Gltf()), StatusCode::kInvalidArgument,
              {"mismatch.gltf", "mesh 0 primitive 1", "morph targets"});

  json missing = json::parse(MorphTriangle("LINEAR", {0, 1}, {0, 0, 1, 1}).Gltf());
  missing["buffers"][0]["uri"] = "missing.bin";
  ExpectError(ReadText(dir, "missing.gltf", missing.dump()), StatusCode::kIoError,
              {"missing.gltf", "missing.bin"});

  const std::string glb = MorphTriangle("LINEAR", {0, 1}, {0, 0, 1, 1}).Glb();
  ExpectError(ReadText(dir, "truncated.glb", glb.substr(0, glb.size() - 7)),
              StatusCode::kInvalidArgument, {"truncated.glb", "truncated"});

  GltfBuilder lines = MorphTriangle("LINEAR", {0, 1}, {0, 0, 1, 1});
  lines.json()["meshes"][0]["primitives"][0]["mode"] = 1;
  ExpectError(ReadText(dir, "lines.gltf", lines.Gltf()), StatusCode::kInvalidArgument,
              {"lines.gltf", "mesh 0 primitive 0", "mode 1"});

  ExpectError(ReadGltfAnimation(dir.Sub("absent.glb")), StatusCode::kIoError, {"absent.glb"});
}

TEST(GltfReader, AnimationChosenByIndex) {
  GltfBuilder b = MorphTriangle("LINEAR", {0, 1}, {0, 0, 1, 1});
  json second = b.json()["animations"][0];
  second["name"] = "other";
  second["samplers"][0]["interpolation"] = "STEP";
  b.json()["animations"].push_back(second);
  test::TempDir dir;
  GltfReadOptions by_index;
  by_index.animation = "1";
  by_index.fps = 2;
  auto r = ReadText(dir, "two.gltf", b.Gltf(), by_index);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ExpectMorphed(r.value().animation, 1, 0, 0);  // STEP at t = 0.5 holds key 0
}

}  // namespace
}  // namespace ddc::mesh
