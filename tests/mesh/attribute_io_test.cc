// SPDX-License-Identifier: Apache-2.0
// Attributes through the OBJ, PLY and OFF readers and writers: files written by hand here (known
// answers), folders read, written and read again (every attribute equal), and the errors.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "tests/mesh/mesh_test_util.h"

namespace ddc {
namespace {

using mesh::test::Exists;
using mesh::test::TempDir;
using mesh::test::WriteFile;

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void ExpectSameAttributes(const MeshAttributes& a, const MeshAttributes& b) {
  EXPECT_EQ(a.polygon_sizes, b.polygon_sizes);
  EXPECT_EQ(a.texcoords, b.texcoords);
  EXPECT_EQ(a.texcoord_indices, b.texcoord_indices);
  EXPECT_EQ(a.color_channels, b.color_channels);
  EXPECT_EQ(a.colors, b.colors);
  EXPECT_EQ(a.face_groups, b.face_groups);
  EXPECT_EQ(a.group_names, b.group_names);
  EXPECT_EQ(a.face_materials, b.face_materials);
  EXPECT_EQ(a.material_names, b.material_names);
  EXPECT_EQ(a.material_library, b.material_library);
}

// Reads `dir`, writes it as `format`, reads the result: everything must come back.
void ExpectFolderRoundTrip(const TempDir& temp, const std::string& dir, MeshFormat format,
                           const std::string& out_name) {
  const auto first = ReadAnimationFolder(dir);
  ASSERT_TRUE(first.ok()) << first.status().ToString();
  const std::string out = temp.Sub(out_name);
  ASSERT_TRUE(WriteAnimationFolder(first.value().animation, out, format).ok());
  const auto second = ReadAnimationFolder(out);
  ASSERT_TRUE(second.ok()) << second.status().ToString();
  std::string why;
  EXPECT_TRUE(mesh::test::SameAnimation(first.value().animation, second.value().animation, &why))
      << MeshFormatName(format) << ": " << why;
  ExpectSameAttributes(first.value().animation.attributes, second.value().animation.attributes);
}

// ExpectFolderRoundTrip through each PLY encoding; returns the headers written (frame 0's).
std::vector<std::string> PlyRoundTripHeaders(const TempDir& temp, const std::string& dir) {
  std::vector<std::string> headers;
  for (MeshFormat format : {MeshFormat::kPlyAscii, MeshFormat::kPlyBinaryLittleEndian,
                            MeshFormat::kPlyBinaryBigEndian}) {
    const std::string name = MeshFormatName(format);
    ExpectFolderRoundTrip(temp, dir, format, name);
    const std::string bytes = ReadBytes(temp.Sub(name + "/0.ply"));
    headers.push_back(bytes.substr(0, bytes.find("end_header")));
  }
  return headers;
}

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

TEST(AttributeIoTest, ObjFolderKeepsPolygonsTexturesGroupsAndMaterials) {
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

  ASSERT_TRUE(WriteAnimationFolder(a, temp.Sub("out"), MeshFormat::kObj).ok());
  const std::string text = ReadBytes(temp.Sub("out/0.obj"));
  for (const char* line : {"mtllib scene.mtl\n", "vt 0.75 0.75\n", "g left\nusemtl red\n",
                           "f 1/1 2/2 3/3 4/4\ng right\nf 2/5 5/2 6/3 3/6\nusemtl blue\n",
                           "f 4/4 3/6 6/3 7/7 8/8\n"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << " not in\n" << text;
  }
  ExpectFolderRoundTrip(temp, temp.Sub("in"), MeshFormat::kObj, "obj");
  // A folder the writer made reads and writes back the same.
  ExpectFolderRoundTrip(temp, temp.Sub("out"), MeshFormat::kObj, "obj-again");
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

TEST(AttributeIoTest, PlyVertexTexturesAndColoursInEveryEncoding) {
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
  const std::vector<std::string> headers = PlyRoundTripHeaders(temp, temp.Sub("in"));
  ASSERT_EQ(headers.size(), 3u);
  for (const std::string& header : headers) {
    EXPECT_NE(header.find("property float u\nproperty float v\nproperty uchar red\n"
                          "property uchar green\nproperty uchar blue\nproperty uchar alpha\n"),
              std::string::npos)
        << header;
    EXPECT_EQ(header.find("texcoord"), std::string::npos) << header;
  }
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

TEST(AttributeIoTest, PlyFaceTexcoordsAndFloatColoursInEveryEncoding) {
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
  const std::vector<std::string> headers = PlyRoundTripHeaders(temp, temp.Sub("in"));
  ASSERT_EQ(headers.size(), 3u);
  for (const std::string& header : headers) {
    EXPECT_NE(header.find("property float red\n"), std::string::npos) << header;
    EXPECT_NE(header.find("property list uchar float texcoord\n"), std::string::npos) << header;
    EXPECT_EQ(header.find("property float u\n"), std::string::npos) << header;
  }
  // OBJ keeps the per-corner map and the polygons; it carries no colours.
  ASSERT_TRUE(WriteAnimationFolder(read.value().animation, temp.Sub("obj"), MeshFormat::kObj).ok());
  const auto obj = ReadAnimationFolder(temp.Sub("obj"));
  ASSERT_TRUE(obj.ok()) << obj.status().ToString();
  MeshAttributes without_colours = at;
  without_colours.colors.clear();
  without_colours.color_channels = 0;
  ExpectSameAttributes(without_colours, obj.value().animation.attributes);
}

TEST(AttributeIoTest, OffPolygonsRoundTrip) {
  TempDir temp;
  WriteFile(temp.Sub("in/0.off"),
            "OFF\n6 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n2 1 0\n4 0 1 2 3\n3 1 4 2\n"
            "5 0 1 4 5 2\n");
  const auto read = ReadAnimationFolder(temp.Sub("in"));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read.value().animation.attributes.polygon_sizes, (std::vector<uint32_t>{4, 3, 5}));
  ExpectFolderRoundTrip(temp, temp.Sub("in"), MeshFormat::kOff, "off");
  EXPECT_NE(ReadBytes(temp.Sub("off/0.off")).find("\n4 0 1 2 3\n3 1 4 2\n5 0 1 4 5 2\n"),
            std::string::npos);
  // Without polygons the writer keeps writing triangles.
  WriteFile(temp.Sub("tri/0.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const auto triangle = ReadAnimationFolder(temp.Sub("tri"));
  ASSERT_TRUE(triangle.ok()) << triangle.status().ToString();
  EXPECT_TRUE(triangle.value().animation.attributes.empty());
}

// A polygon whose triangles disagree on a label is written as its triangles.
TEST(AttributeIoTest, PolygonWithMixedLabelsIsWrittenAsTriangles) {
  AnimatedMesh a;
  a.num_vertices = 4;
  a.num_frames = 1;
  a.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  a.triangles = {0, 1, 2, 0, 2, 3};
  a.attributes.polygon_sizes = {4};
  a.attributes.face_groups = {0, 1};
  a.attributes.group_names = {"a", "b"};
  ASSERT_TRUE(ValidateAnimation(a).ok());
  TempDir temp;
  ASSERT_TRUE(WriteMeshFile(a, 0, temp.Sub("m.obj"), MeshFormat::kObj).ok());
  EXPECT_EQ(ReadBytes(temp.Sub("m.obj")),
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\ng a\nf 1 2 3\ng b\nf 1 3 4\n");
  const auto read = ReadMeshFile(temp.Sub("m.obj"));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_TRUE(read.value().animation.attributes.polygon_sizes.empty());
  EXPECT_EQ(read.value().animation.attributes.face_groups, a.attributes.face_groups);
  // PLY writes no labels: the quad stays a quad there.
  ASSERT_TRUE(WriteMeshFile(a, 0, temp.Sub("m.ply"), MeshFormat::kPlyAscii).ok());
  const auto ply = ReadMeshFile(temp.Sub("m.ply"));
  ASSERT_TRUE(ply.ok()) << ply.status().ToString();
  EXPECT_EQ(ply.value().animation.attributes.polygon_sizes, (std::vector<uint32_t>{4}));
}

// A face of more than 255 corners needs uint list counts in PLY.
TEST(AttributeIoTest, PlyWritesWideCountsForLargePolygons) {
  constexpr uint32_t kCorners = 300;
  AnimatedMesh a;
  a.num_vertices = kCorners;
  a.num_frames = 1;
  for (uint32_t v = 0; v < kCorners; ++v) {
    a.positions.insert(a.positions.end(), {static_cast<float>(v % 17), static_cast<float>(v), 0});
    a.attributes.texcoords.insert(a.attributes.texcoords.end(), {0.5f, static_cast<float>(v)});
  }
  for (uint32_t k = 1; k + 1 < kCorners; ++k) a.triangles.insert(a.triangles.end(), {0, k, k + 1});
  a.triangles.insert(a.triangles.end(), {0, 2, 1});  // a second face at vertex 0, other texture
  a.attributes.polygon_sizes = {kCorners, 3};
  a.attributes.texcoord_indices = a.triangles;
  a.attributes.texcoord_indices.back() = 5;
  ASSERT_TRUE(ValidateAnimation(a).ok());
  TempDir temp;
  for (MeshFormat format : {MeshFormat::kPlyAscii, MeshFormat::kPlyBinaryBigEndian}) {
    ASSERT_TRUE(WriteMeshFile(a, 0, temp.Sub("big.ply"), format, /*overwrite=*/true).ok());
    const std::string bytes = ReadBytes(temp.Sub("big.ply"));
    EXPECT_NE(bytes.find("property list uint int vertex_indices\n"
                         "property list uint float texcoord\n"),
              std::string::npos);
    const auto read = ReadMeshFile(temp.Sub("big.ply"));
    ASSERT_TRUE(read.ok()) << read.status().ToString();
    EXPECT_EQ(read.value().animation.triangles, a.triangles);
    EXPECT_EQ(read.value().animation.attributes.polygon_sizes, a.attributes.polygon_sizes);
    // Per corner now: the same (u, v) at every corner, from a table of one pair per corner.
    const MeshAttributes& back = read.value().animation.attributes;
    ASSERT_EQ(back.texcoord_indices.size(), a.attributes.texcoord_indices.size());
    for (size_t c = 0; c < back.texcoord_indices.size(); ++c) {
      for (int k = 0; k < 2; ++k) {
        ASSERT_EQ(back.texcoords[2 * back.texcoord_indices[c] + k],
                  a.attributes.texcoords[2 * a.attributes.texcoord_indices[c] + k])
            << "corner " << c;
      }
    }
  }
}

TEST(AttributeIoTest, FrameProducerWriterTakesAndChecksAttributes) {
  TempDir temp;
  WriteFile(temp.Sub("in/0.obj"), ObjFrame(0));
  const auto read = ReadAnimationFolder(temp.Sub("in"));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const AnimatedMesh& a = read.value().animation;
  const FrameProducer produce = [&a](uint32_t f, float* positions) {
    std::copy_n(a.frame(f), size_t{a.num_vertices} * 3, positions);
    return OkStatus();
  };
  ASSERT_TRUE(WriteAnimationFolder(a.num_vertices, a.num_frames, a.triangles, a.frame_names,
                                   a.attributes, produce, temp.Sub("out"), MeshFormat::kObj)
                  .ok());
  const auto again = ReadAnimationFolder(temp.Sub("out"));
  ASSERT_TRUE(again.ok()) << again.status().ToString();
  ExpectSameAttributes(a.attributes, again.value().animation.attributes);
  MeshAttributes bad = a.attributes;
  bad.face_groups.pop_back();
  const Status refused =
      WriteAnimationFolder(a.num_vertices, a.num_frames, a.triangles, a.frame_names, bad, produce,
                           temp.Sub("bad"), MeshFormat::kObj);
  EXPECT_EQ(refused.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(refused.message().find("group labels"), std::string::npos) << refused.message();
  EXPECT_FALSE(Exists(temp.Sub("bad")));
}

TEST(AttributeIoTest, PointCacheBaseMeshKeepsItsAttributes) {
  TempDir temp;
  WriteFile(temp.Sub("in/0.obj"), ObjFrame(0));
  WriteFile(temp.Sub("in/1.obj"), ObjFrame(1));
  const auto read = ReadAnimationFolder(temp.Sub("in"));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const AnimatedMesh& a = read.value().animation;
  ASSERT_TRUE(WritePointCache(a, temp.Sub("a.pc2"), PointCacheFormat::kPc2).ok());
  ASSERT_TRUE(WriteMeshFile(a, 0, temp.Sub("base.obj"), MeshFormat::kObj).ok());
  const auto cached = ReadPointCache(temp.Sub("a.pc2"), temp.Sub("base.obj"));
  ASSERT_TRUE(cached.ok()) << cached.status().ToString();
  EXPECT_EQ(cached.value().animation.positions, a.positions);
  ExpectSameAttributes(a.attributes, cached.value().animation.attributes);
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

TEST(AttributeIoTest, FacesWithoutTextureCoordinatesBesideOnesWithThemShareAZeroCoordinate) {
  TempDir temp;
  const std::string path = temp.path() + "/some.obj";
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5 0.25\nf 1/1 2/1 3/1\nf 1 3 2\n";
  const Result<AnimationReadResult> read = ReadMeshFile(path);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const MeshAttributes& a = read.value().animation.attributes;
  EXPECT_EQ(a.texcoords, (std::vector<float>{0.5f, 0.25f, 0.0f, 0.0f}));
  EXPECT_EQ(a.texcoord_indices, (std::vector<uint32_t>{0, 0, 0, 1, 1, 1}));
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
