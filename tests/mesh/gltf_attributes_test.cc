// SPDX-License-Identifier: Apache-2.0
// MeshAttributes through glTF: ReadGltfAnimation's texture coordinates (per corner, across
// welded seams), colours, groups and materials from files built in the test, known answers;
// WriteGltfAnimation's split vertices, primitives and materials, read back by hand and by
// ReadGltfAnimation (glTF -> .glb -> glTF round trip); the written files checked by the
// Khronos glTF-Validator when it is installed (skipped visibly otherwise).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "tests/mesh/gltf_test_builder.h"
#include "tests/mesh/mesh_test_util.h"

namespace ddc::mesh {
namespace {

using nlohmann::json;
using test::GltfBuilder;

using test::CornerTexcoords;
using test::FaceNames;

// Two triangles stored unwelded in two primitives of the mesh "body": p0 p1 p2 | p2 p1 p3,
// p1 and p2 in both. Primitive 0: float TEXCOORD_0 and RGBA COLOR_0, material "skin";
// primitive 1: normalized unsigned byte TEXCOORD_0 and RGB COLOR_0, the unnamed material 1.
// Node 0 moves by +1 z between t = 0 and 1.
GltfBuilder TwoPrimitives() {
  GltfBuilder b;
  const int p0 = b.AddFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int p1 = b.AddFloats({0, 1, 0, 1, 0, 0, 1, 1, 0}, "VEC3");
  const int uv0 = b.AddFloats({0, 0, 1, 0, 0, 1}, "VEC2");
  const int uv1 = b.AddNormalizedUint8({255, 0, 0, 255, 255, 255}, "VEC2");
  const int rgba = b.AddFloats({1, 0, 0, 1, 0, 1, 0, 0.5f, 0, 0, 1, 1}, "VEC4");
  const int rgb = b.AddNormalizedUint8({255, 255, 255, 0, 0, 0, 255, 0, 255}, "VEC3");
  const int input = b.AddFloats({0, 1}, "SCALAR");
  const int output = b.AddFloats({0, 0, 0, 0, 0, 1}, "VEC3");
  json& j = b.json();
  j["meshes"] = {{{"name", "body"},
                  {"primitives",
                   {{{"attributes", {{"POSITION", p0}, {"TEXCOORD_0", uv0}, {"COLOR_0", rgba}}},
                     {"material", 0}},
                    {{"attributes", {{"POSITION", p1}, {"TEXCOORD_0", uv1}, {"COLOR_0", rgb}}},
                     {"material", 1}}}}}};
  j["materials"] = {{{"name", "skin"}}, json::object()};
  j["nodes"] = {{{"mesh", 0}}};
  j["animations"] = {
      {{"samplers", {{{"input", input}, {"output", output}}}},
       {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}}};
  return b;
}

Result<AnimationReadResult> ReadBuilt(const test::TempDir& dir, const std::string& name,
                                      const GltfBuilder& b) {
  test::WriteFile(dir.Sub(name), b.Glb());
  return ReadGltfAnimation(dir.Sub(name));
}

TEST(GltfAttributes, TwoPrimitivesGiveTexcoordsColoursGroupsAndMaterials) {
  test::TempDir dir;
  auto r = ReadBuilt(dir, "two.glb", TwoPrimitives());
  ASSERT_TRUE(r.ok()) << r.status().message();
  const AnimatedMesh& a = r.value().animation;
  ASSERT_EQ(a.num_vertices, 4u);
  EXPECT_EQ(a.triangles, (std::vector<uint32_t>{0, 1, 2, 2, 1, 3}));
  const MeshAttributes& m = a.attributes;
  // glTF (u, v) -> (u, 1 - v). Primitive 0: (0, 0) (1, 0) (0, 1) -> (0, 1) (1, 1) (0, 0);
  // primitive 1: (1, 0) (0, 1) (1, 1) -> (1, 1) (0, 0) (1, 0): vertex 1 has (1, 1) then
  // (0, 0), vertex 2 (0, 0) then (1, 1): the welded seam keeps each corner's own.
  EXPECT_EQ(m.texcoords, (std::vector<float>{0, 1, 1, 1, 0, 0, 1, 0}));
  EXPECT_EQ(m.texcoord_indices, (std::vector<uint32_t>{0, 1, 2, 1, 2, 3}));
  // RGBA because primitive 0 has it; vertices 1 and 2 keep primitive 0's colours (first wins);
  // vertex 3 is RGB magenta with alpha 1.
  EXPECT_EQ(m.color_channels, 4u);
  EXPECT_EQ(m.colors, (std::vector<float>{1, 0, 0, 1, 0, 1, 0, 0.5f, 0, 0, 1, 1, 1, 0, 1, 1}));
  EXPECT_EQ(m.face_groups, (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(m.group_names, (std::vector<std::string>{"body/0", "body/1"}));
  EXPECT_EQ(m.face_materials, (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(m.material_names, (std::vector<std::string>{"skin", "material1"}));
  EXPECT_TRUE(m.polygon_sizes.empty());
  EXPECT_TRUE(m.material_library.empty());
}

TEST(GltfAttributes, MissingOnesGetDefaultsAndGroupExtrasJoinPrimitives) {
  GltfBuilder b = TwoPrimitives();
  json& j = b.json();
  // Primitive 1 without TEXCOORD_0, COLOR_0 and material, in the group "body/0" by its extras;
  // primitive 0's material unnamed; a control byte in the mesh name.
  j["meshes"][0]["primitives"][1]["attributes"].erase("TEXCOORD_0");
  j["meshes"][0]["primitives"][1]["attributes"].erase("COLOR_0");
  j["meshes"][0]["primitives"][1].erase("material");
  j["meshes"][0]["primitives"][1]["extras"] = {{"ddcodec_group", "body\n/0"}};
  j["meshes"][0]["name"] = "body\n";
  j["materials"][0].erase("name");
  test::TempDir dir;
  auto r = ReadBuilt(dir, "mixed.glb", b);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const MeshAttributes& m = r.value().animation.attributes;
  EXPECT_EQ(CornerTexcoords(m), (std::vector<float>{0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(m.colors, (std::vector<float>{1, 0, 0, 1, 0, 1, 0, 0.5f, 0, 0, 1, 1, 1, 1, 1, 1}));
  EXPECT_EQ(m.face_groups, (std::vector<uint32_t>{0, 0}));
  EXPECT_EQ(m.group_names, (std::vector<std::string>{"body_/0"}));
  EXPECT_EQ(FaceNames(m.face_materials, m.material_names),
            (std::vector<std::string>{"material0", ""}));
}

TEST(GltfAttributes, BadAttributeAccessorsNameThePrimitive) {
  test::TempDir dir;
  GltfBuilder vec3_uv = TwoPrimitives();
  vec3_uv.json()["meshes"][0]["primitives"][1]["attributes"]["TEXCOORD_0"] =
      vec3_uv.AddFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  GltfBuilder short_colors = TwoPrimitives();
  short_colors.json()["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] =
      short_colors.AddFloats({0, 0, 1, 0}, "VEC2");
  GltfBuilder few_uvs = TwoPrimitives();
  few_uvs.json()["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] =
      few_uvs.AddFloats({0, 0, 1, 0}, "VEC2");
  GltfBuilder no_material = TwoPrimitives();
  no_material.json()["meshes"][0]["primitives"][1]["material"] = 7;
  const std::vector<std::pair<const GltfBuilder*, std::string>> cases = {
      {&vec3_uv, "mesh 0 primitive 1 TEXCOORD_0: not a VEC2"},
      {&short_colors, "mesh 0 primitive 0 COLOR_0: not a VEC3 or VEC4"},
      {&few_uvs, "mesh 0 primitive 0 TEXCOORD_0: 2 values for 3 vertices"},
      {&no_material, "mesh 0 primitive 1: material 7 does not exist"}};
  for (const auto& [builder, words] : cases) {
    auto r = ReadBuilt(dir, "bad.glb", *builder);
    ASSERT_FALSE(r.ok()) << words;
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(r.status().message().find("bad.glb: " + words), std::string::npos)
        << r.status().message();
  }
}

// A strip of two triangles (0 1 2), (2 1 3) over 3 frames, with a texture seam at vertex 2
// (texture coordinates 2 and 3), RGB colours, the groups "left" / "right" and the materials
// "red" / "" (none), and unreferenced vertex 4.
AnimatedMesh AttributedStrip() {
  AnimatedMesh a;
  a.num_vertices = 5;
  a.num_frames = 3;
  a.triangles = {0, 1, 2, 2, 1, 3};
  for (uint32_t f = 0; f < 3; ++f) {
    const float z = 0.25f * f;
    a.positions.insert(a.positions.end(), {0, 0, z, 1, 0, z, 0, 1, -z, 1, 1, z, 5, 5, 5});
  }
  a.frame_times = {0.0, 0.5, 1.0};
  MeshAttributes& m = a.attributes;
  m.texcoords = {0, 0, 0.5f, 0, 0, 0.5f, 1, 0.5f, 1, 1};
  m.texcoord_indices = {0, 1, 2, 3, 1, 4};
  m.color_channels = 3;
  m.colors = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 0.25f, 0.25f, 0.25f};
  m.face_groups = {0, 1};
  m.group_names = {"left", "ri\"ght\xe9"};  // a quote and a Latin-1 byte
  m.face_materials = {1, 0};
  m.material_names = {"", "red"};
  return a;
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

json GlbJson(const std::string& bytes) {
  const auto word = [&](size_t at) {
    uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(bytes.at(at + i));
    return v;
  };
  return json::parse(bytes.substr(20, word(12)));
}

void ExpectSameAttributes(const AnimatedMesh& a, const AnimatedMesh& b) {
  EXPECT_EQ(b.num_vertices, a.num_vertices);
  EXPECT_EQ(b.positions, a.positions);
  EXPECT_EQ(b.triangles, a.triangles);
  EXPECT_EQ(CornerTexcoords(b.attributes), CornerTexcoords(a.attributes));
  EXPECT_EQ(b.attributes.color_channels, a.attributes.color_channels);
  EXPECT_EQ(b.attributes.colors, a.attributes.colors);
  EXPECT_EQ(FaceNames(b.attributes.face_groups, b.attributes.group_names),
            FaceNames(a.attributes.face_groups, a.attributes.group_names));
  EXPECT_EQ(FaceNames(b.attributes.face_materials, b.attributes.material_names),
            FaceNames(a.attributes.face_materials, a.attributes.material_names));
}

TEST(GltfAttributes, WriterSplitsSeamsAndWritesOnePrimitivePerGroupAndMaterial) {
  test::TempDir dir;
  const AnimatedMesh a = AttributedStrip();
  ASSERT_TRUE(WriteGltfAnimation(a, dir.Sub("strip.glb")).ok());
  const json gltf = GlbJson(ReadBytes(dir.Sub("strip.glb")));
  const json& primitives = gltf["meshes"][0]["primitives"];
  ASSERT_EQ(primitives.size(), 2u);
  // Vertex 2 has two texture coordinates: 6 glTF vertices (vertex 4 unreferenced, kept).
  const int position = primitives[0]["attributes"]["POSITION"];
  EXPECT_EQ(gltf["accessors"][position]["count"], 6);
  EXPECT_EQ(primitives[1]["attributes"], primitives[0]["attributes"]);
  EXPECT_EQ(primitives[0]["extras"]["ddcodec_group"], "left");
  EXPECT_EQ(primitives[1]["extras"]["ddcodec_group"], "ri\"ght\xc3\xa9");
  EXPECT_EQ(primitives[0]["material"], 0);
  EXPECT_FALSE(primitives[1].contains("material"));  // the name "" is no material
  ASSERT_EQ(gltf["materials"].size(), 1u);
  EXPECT_EQ(gltf["materials"][0]["name"], "red");
  EXPECT_EQ(primitives[0]["targets"].size(), 2u);
  EXPECT_EQ(gltf["accessors"][primitives[0]["attributes"]["TEXCOORD_0"].get<int>()]["type"],
            "VEC2");
  EXPECT_EQ(gltf["accessors"][primitives[0]["attributes"]["COLOR_0"].get<int>()]["type"], "VEC3");

  // Read back: the same vertices in order, triangles, corners, colours and labels (the
  // Latin-1 byte now UTF-8).
  auto r = ReadGltfAnimation(dir.Sub("strip.glb"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  // The second primitive draws the first one's vertices: read once, not once per primitive.
  EXPECT_EQ(r.value().welded_vertex_of_input.size(), 6u);
  AnimatedMesh expected = a;
  expected.attributes.group_names[1] = "ri\"ght\xc3\xa9";
  ExpectSameAttributes(expected, r.value().animation);
}

TEST(GltfAttributes, GltfToGlbToGltfKeepsPositionsAttributesAndGroups) {
  test::TempDir dir;
  auto first = ReadBuilt(dir, "two.glb", TwoPrimitives());
  ASSERT_TRUE(first.ok()) << first.status().message();
  ASSERT_TRUE(WriteGltfAnimation(first.value().animation, dir.Sub("again.glb")).ok());
  auto second = ReadGltfAnimation(dir.Sub("again.glb"));
  ASSERT_TRUE(second.ok()) << second.status().message();
  ExpectSameAttributes(first.value().animation, second.value().animation);
  // And once more: a written file reads back to itself exactly, tables included.
  ASSERT_TRUE(WriteGltfAnimation(second.value().animation, dir.Sub("third.glb")).ok());
  auto third = ReadGltfAnimation(dir.Sub("third.glb"));
  ASSERT_TRUE(third.ok()) << third.status().message();
  EXPECT_EQ(third.value().animation.attributes.texcoords,
            second.value().animation.attributes.texcoords);
  EXPECT_EQ(third.value().animation.attributes.group_names,
            second.value().animation.attributes.group_names);
}

TEST(GltfAttributes, ProducerOverloadChecksTheAttributes) {
  test::TempDir dir;
  const AnimatedMesh a = AttributedStrip();
  MeshAttributes bad = a.attributes;
  bad.face_groups = {0, 2};  // group 2 of 2 names
  const FrameProducer never = [](uint32_t, float*) {
    ADD_FAILURE() << "produced";
    return OkStatus();
  };
  const Status s =
      WriteGltfAnimation(a.num_vertices, a.num_frames, a.triangles, bad, never, dir.Sub("bad.glb"));
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("attributes: triangle 1: group 2 out of range"), std::string::npos)
      << s.message();
  EXPECT_FALSE(test::Exists(dir.Sub("bad.glb")));
}

// The Khronos glTF-Validator (npm gltf-validator, installed into the build folder by the
// gltf_output_cli test) on the file: "" when it reports no error, else its report (printed
// either way, warnings included).
bool ValidatorAvailable() {
  return std::filesystem::exists(std::string(DDC_GLTF_VALIDATOR_DIR) +
                                 "/node_modules/gltf-validator") &&
         std::system("node --version > /dev/null 2>&1") == 0;
}

std::string ValidatorErrors(const std::string& path) {
  const std::string command = "NODE_PATH='" + std::string(DDC_GLTF_VALIDATOR_DIR) +
                              "/node_modules' node '" + DDC_VALIDATE_GLTF_JS + "' '" + path +
                              "' 2>&1";
  std::string report;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return "cannot run node";
  std::array<char, 4096> chunk;
  size_t n;
  while ((n = std::fread(chunk.data(), 1, chunk.size(), pipe)) > 0) report.append(chunk.data(), n);
  std::cout << report;
  return ::pclose(pipe) == 0 ? "" : report;
}

TEST(GltfAttributes, WrittenFilesPassTheKhronosValidator) {
  if (!ValidatorAvailable()) {
    GTEST_SKIP() << "glTF-Validator not installed in " << DDC_GLTF_VALIDATOR_DIR
                 << " (the gltf_output_cli test installs it with npm)";
  }
  test::TempDir dir;
  const AnimatedMesh strip = AttributedStrip();
  ASSERT_TRUE(WriteGltfAnimation(strip, dir.Sub("strip.glb")).ok());
  EXPECT_EQ(ValidatorErrors(dir.Sub("strip.glb")), "");
  AnimatedMesh still = strip;  // one frame: no targets, no animation
  still.num_frames = 1;
  still.positions.resize(size_t{still.num_vertices} * 3);
  still.frame_times = {0.0};
  ASSERT_TRUE(WriteGltfAnimation(still, dir.Sub("still.glb")).ok());
  EXPECT_EQ(ValidatorErrors(dir.Sub("still.glb")), "");
  auto two = ReadBuilt(dir, "two.glb", TwoPrimitives());
  ASSERT_TRUE(two.ok()) << two.status().message();
  ASSERT_TRUE(WriteGltfAnimation(two.value().animation, dir.Sub("rgba.glb")).ok());
  EXPECT_EQ(ValidatorErrors(dir.Sub("rgba.glb")), "");
}

}  // namespace
}  // namespace ddc::mesh
