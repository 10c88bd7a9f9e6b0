// SPDX-License-Identifier: Apache-2.0
// Attributes through the OBJ, PLY and OFF readers: files written by hand here (known answers)
// and the errors.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "tests/mesh/mesh_test_util.h"

namespace ddc {
namespace {

using mesh::test::TempDir;
using mesh::test::WriteFile;

// Eight vertices: two quads (a texture seam between them at vertices 2 and 3), a triangle and
// a pentagon; groups "left" / "right", materials "red" / "blue", a material library.
std::string ObjFrame(int f) {
  const std::string z = std::to_string(f);
  return "# frame " + z +
         "\n"
         "mtllib scene.mtl\n"
         "v 0 0 " +
         z + "\nv 1 0 " + z + "\nv 1 1 " + z + "\nv 0 1 " + z + "\nv 2 0 " + z + "\nv 2 1 " + z +
         "\nv 3 0.5 " + z + "\nv 1.5 2 " + z +
         "\n"
         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0\nvt 0.5 1\nvt 0.25 0.5\nvt 0.75 0.75 0\n"
         "vn 0 0 1\n"
         "s off\n"
         "g left\n"
         "usemtl red\n"
         "f 1/1 2/2 3/3 4/4\n"
         "g right\n"
         "f 2/5/1 5/2/1 6/3/1 3/6/1\n"
         "usemtl blue\n"
         "f 5/2 7/7 6/3\n"
         "f 4/4 3/6 6/3 7/7 -1/-1\n";
}

TEST(AttributeIoTest, ObjFolderGivesPolygonsTexturesGroupsAndMaterials) {
  TempDir temp;
  for (int f = 0; f < 3; ++f) WriteFile(temp.Sub("in/" + std::to_string(f) + ".obj"), ObjFrame(f));
  const auto read = ReadAnimationFolder(temp.Sub("in"));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const AnimatedMesh& a = read.value().animation;
  EXPECT_EQ(a.triangles, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2,
                                                4, 6, 5, 3, 2, 5, 3, 5, 6, 3, 6, 7}));
  const MeshAttributes& at = a.attributes;
  EXPECT_EQ(at.polygon_sizes, (std::vector<uint32_t>{4, 4, 3, 5}));
  EXPECT_EQ(at.texcoords, (std::vector<float>{0, 0, 1, 0, 1, 1, 0, 1, 0.5f, 0, 0.5f, 1, 0.25f, 0.5f,
                                              0.75f, 0.75f}));
  EXPECT_EQ(at.texcoord_indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 4, 1, 2, 4, 2, 5,
                                                        1, 6, 2, 3, 5, 2, 3, 2, 6, 3, 6, 7}));
  EXPECT_EQ(at.group_names, (std::vector<std::string>{"left", "right"}));
  EXPECT_EQ(at.face_groups, (std::vector<uint32_t>{0, 0, 1, 1, 1, 1, 1, 1}));
  EXPECT_EQ(at.material_names, (std::vector<std::string>{"red", "blue"}));
  EXPECT_EQ(at.face_materials, (std::vector<uint32_t>{0, 0, 0, 0, 1, 1, 1, 1}));
  EXPECT_EQ(at.material_library, "scene.mtl");
  EXPECT_TRUE(at.colors.empty());
  EXPECT_TRUE(ValidateAnimation(a).ok());
}

TEST(AttributeIoTest, ObjGroupsComeFromObjectsWithoutGAndDefaultBeforeTheFirst) {
  TempDir temp;
  WriteFile(temp.Sub("o.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no body\nf 1 3 2\ng\nf 2 1 3\n");
  auto read = ReadMeshFile(temp.Sub("o.obj"));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  // A "g" line exists: groups come from g ("g" alone is "default"), the "o" is not used.
  EXPECT_EQ(read.value().animation.attributes.group_names, (std::vector<std::string>{"default"}));
  EXPECT_EQ(read.value().animation.attributes.face_groups, (std::vector<uint32_t>{0, 0, 0}));
  WriteFile(temp.Sub("o2.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no  body  part \nf 1 3 2\n");
  read = ReadMeshFile(temp.Sub("o2.obj"));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read.value().animation.attributes.group_names,
            (std::vector<std::string>{"default", "body part"}));
  EXPECT_EQ(read.value().animation.attributes.face_groups, (std::vector<uint32_t>{0, 1}));
  EXPECT_TRUE(read.value().animation.attributes.face_materials.empty());
}

TEST(AttributeIoTest, LaterFramesAttributesAreNotCompared) {
  TempDir temp;
  WriteFile(temp.Sub("in/0.obj"), ObjFrame(0));
  std::string other = ObjFrame(1);
  other.replace(other.find("g left"), 6, "g elsewhere");
  other.replace(other.find("vt 0.5 0\n"), 9, "vt 9 9\n");
  WriteFile(temp.Sub("in/1.obj"), other);
  const auto read = ReadAnimationFolder(temp.Sub("in"));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read.value().animation.attributes.group_names,
            (std::vector<std::string>{"left", "right"}));
  EXPECT_EQ(read.value().animation.attributes.texcoords[8], 0.5f);
}

// A quad and a triangle over 5 vertices with per-vertex "s t" and uchar RGBA colours.
std::string PlyVertexAttributes(int f) {
  const std::string z = std::to_string(f);
  return "ply\nformat ascii 1.0\nelement vertex 5\n"
         "property float x\nproperty float y\nproperty float z\n"
         "property float s\nproperty float t\nproperty float nx\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"
         "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 " +
         z +
         " 0 0 9 255 0 0 255\n"
         "1 0 " +
         z +
         " 1 0 9 0 255 0 128\n"
         "1 1 " +
         z +
         " 1 1 9 0 0 255 0\n"
         "0 1 " +
         z +
         " 0 1 9 10 20 30 40\n"
         "2 2 " +
         z +
         " 0.5 0.25 9 1 2 3 4\n"
         "4 0 1 2 3\n3 1 4 2\n";
}

TEST(AttributeIoTest, PlyVertexTexturesAndColours) {
  TempDir temp;
  for (int f = 0; f < 2; ++f) {
    WriteFile(temp.Sub("in/" + std::to_string(f) + ".ply"), PlyVertexAttributes(f));
  }
  const auto read = ReadAnimationFolder(temp.Sub("in"));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const MeshAttributes& at = read.value().animation.attributes;
  EXPECT_EQ(at.polygon_sizes, (std::vector<uint32_t>{4, 3}));
  EXPECT_EQ(at.texcoords, (std::vector<float>{0, 0, 1, 0, 1, 1, 0, 1, 0.5f, 0.25f}));
  EXPECT_EQ(at.texcoord_indices, read.value().animation.triangles);  // per vertex
  EXPECT_EQ(at.color_channels, 4u);
  ASSERT_EQ(at.colors.size(), 20u);
  EXPECT_EQ(at.colors[0], 1.0f);
  EXPECT_EQ(at.colors[7], 128.0f / 255.0f);
  EXPECT_EQ(at.colors[19], 4.0f / 255.0f);
}

// Per-corner "texcoord" lists (vertex 0 has two texture coordinates) and float colours.
const char kPlyFaceTexcoords[] =
    "ply\nformat ascii 1.0\nelement vertex 4\n"
    "property float x\nproperty float y\nproperty float z\n"
    "property float red\nproperty float green\nproperty double blue\n"
    "element face 2\nproperty list uchar int vertex_indices\n"
    "property list uchar float texcoord\nend_header\n"
    "0 0 0 0.3 0.5 1\n1 0 0 0 0 0\n1 1 0 1 1 1\n0 1 0 0.1 0.2 0.7\n"
    "4 0 1 2 3 8 0 0 1 0 1 1 0 1\n"
    "3 0 2 1 6 0.5 0.5 0.25 0.25 0 0\n";

TEST(AttributeIoTest, PlyFaceTexcoordsAndFloatColours) {
  TempDir temp;
  WriteFile(temp.Sub("in/0.ply"), kPlyFaceTexcoords);
  const auto read = ReadAnimationFolder(temp.Sub("in"));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const MeshAttributes& at = read.value().animation.attributes;
  EXPECT_EQ(at.polygon_sizes, (std::vector<uint32_t>{4, 3}));
  EXPECT_EQ(at.texcoords,
            (std::vector<float>{0, 0, 1, 0, 1, 1, 0, 1, 0.5f, 0.5f, 0.25f, 0.25f, 0, 0}));
  EXPECT_EQ(at.texcoord_indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 4, 5, 6}));
  EXPECT_EQ(at.color_channels, 3u);
  EXPECT_EQ(at.colors, (std::vector<float>{0.3f, 0.5f, 1, 0, 0, 0, 1, 1, 1, 0.1f, 0.2f, 0.7f}));
}

TEST(AttributeIoTest, OffPolygons) {
  TempDir temp;
  WriteFile(temp.Sub("in/0.off"),
            "OFF\n6 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n2 1 0\n4 0 1 2 3\n3 1 4 2\n"
            "5 0 1 4 5 2\n");
  const auto read = ReadAnimationFolder(temp.Sub("in"));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read.value().animation.attributes.polygon_sizes, (std::vector<uint32_t>{4, 3, 5}));
  // Without polygons there are no attributes.
  WriteFile(temp.Sub("tri/0.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const auto triangle = ReadAnimationFolder(temp.Sub("tri"));
  ASSERT_TRUE(triangle.ok()) << triangle.status().ToString();
  EXPECT_TRUE(triangle.value().animation.attributes.empty());
}

void ExpectReadError(const TempDir& temp, const std::string& name, const std::string& text,
                     const std::string& expected) {
  WriteFile(temp.Sub(name), text);
  const auto read = ReadMeshFile(temp.Sub(name));
  ASSERT_FALSE(read.ok()) << name;
  EXPECT_EQ(read.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(read.status().message().find(expected), std::string::npos)
      << read.status().message() << "\nexpected: " << expected;
}

TEST(AttributeIoTest, BadAttributesAreErrorsNamingFileAndLine) {
  TempDir temp;
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  ExpectReadError(temp, "range.obj", tri + "vt 0 0\nf 1/1 2/2 3/1\n",
                  "range.obj:5: texture coordinate index 2 out of range (1 texture coordinates");
  ExpectReadError(temp, "relative.obj", tri + "vt 0 0\nf 1/1 2/-2 3/1\n",
                  "relative.obj:5: texture coordinate index -2 out of range");
  ExpectReadError(temp, "zero.obj", tri + "vt 0 0\nf 1/0 2/1 3/1\n",
                  "zero.obj:5: texture coordinate index 0 out of range");
  ExpectReadError(temp, "mixed.obj", tri + "vt 0 0\nf 1/1 2 3/1\n",
                  "mixed.obj:5: face mixes corners with and without a texture coordinate");
  ExpectReadError(temp, "some.obj", tri + "vt 0 0\nf 1/1 2/1 3/1\nf 1 3 2\n",
                  "some.obj:6: face without texture coordinates, but the face on line 5 has them");
  ExpectReadError(temp, "vt.obj", tri + "vt 0 x\nf 1/1 2/1 3/1\n",
                  "vt.obj:4: texture expected a number, found 'x'");
  ExpectReadError(temp, "name.obj",
                  tri +
                      "g a\x01"
                      "b\nf 1 2 3\n",
                  "name.obj:4: name holds a control byte");
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nproperty float red\nproperty float green\nproperty float blue\n"
      "element face 1\nproperty list uchar int vertex_indices\n";
  ExpectReadError(temp, "colour.ply",
                  header + "end_header\n0 0 0 0 0 0\n1 0 0 0 1.5 0\n0 1 0 0 0 0\n3 0 1 2\n",
                  "colour.ply:14: vertex 1: colour 'green' is outside [0, 1]");
  std::string bytes_header = header;
  for (const char* channel : {"red", "green", "blue"}) {
    const std::string from = std::string("property float ") + channel;
    bytes_header.replace(bytes_header.find(from), from.size(),
                         std::string("property uchar ") + channel);
  }
  ExpectReadError(temp, "byte.ply",
                  bytes_header + "end_header\n0 0 0 0 0 0\n1 0 0 300 0 0\n0 1 0 0 0 0\n3 0 1 2\n",
                  "byte.ply:14: vertex 1: colour 'red' is outside [0, 1]");
  ExpectReadError(temp, "texcoord.ply",
                  header +
                      "property list uchar float texcoord\nend_header\n0 0 0 0 0 0\n"
                      "1 0 0 0 0 0\n0 1 0 0 0 0\n3 0 1 2 4 0 0 1 1\n",
                  "texcoord.ply:17: face 0 has 4 texcoord values for 3 corners");
}

}  // namespace
}  // namespace ddc
