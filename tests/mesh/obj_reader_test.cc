// SPDX-License-Identifier: Apache-2.0
// OBJ reading through the public API: the statements we take, the ones we skip, fan
// triangulation, index forms.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "tests/mesh/mesh_test_util.h"

namespace ddc {
namespace {

using mesh::test::TempDir;
using mesh::test::WriteFile;

Result<AnimationReadResult> ReadText(const TempDir& dir, const std::string& name,
                                     const std::string& text) {
  WriteFile(dir.Sub(name), text);
  return ReadMeshFile(dir.Sub(name));
}

TEST(ObjReaderTest, ReadsVerticesAndTriangles) {
  TempDir dir;
  const auto read = ReadText(dir, "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const AnimatedMesh& a = read.value().animation;
  EXPECT_EQ(a.num_vertices, 3u);
  EXPECT_EQ(a.num_frames, 1u);
  EXPECT_EQ(a.triangles, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(a.positions, (std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(a.frame_names, std::vector<std::string>{"tri"});
  EXPECT_EQ(read.value().report.format, MeshFormat::kObj);
}

TEST(ObjReaderTest, FanTriangulatesPolygonsFromTheFirstCorner) {
  TempDir dir;
  const auto read = ReadText(dir, "poly.obj",
                             "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nv 5 5 5\n"
                             "f 1 2 3 4 5\n"
                             "f 6 1 2 3\n");
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read.value().animation.triangles,
            (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4, 5, 0, 1, 5, 1, 2}));
  EXPECT_EQ(read.value().report.num_input_faces, 2u);
  EXPECT_EQ(read.value().report.num_polygons_split, 2u);
  EXPECT_EQ(read.value().report.num_triangles, 5u);
}

TEST(ObjReaderTest, TriangulatesEveryFrameTheSameWay) {
  TempDir dir;
  for (int f = 0; f < 3; ++f) {
    const std::string z = std::to_string(f);
    WriteFile(dir.Sub("q" + z + ".obj"),
              "v 0 0 " + z + "\nv 1 0 " + z + "\nv 1 1 " + z + "\nv 0 1 " + z + "\nf 1 2 3 4\n");
  }
  const auto read = ReadAnimationFolder(dir.path());
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read.value().animation.num_frames, 3u);
  EXPECT_EQ(read.value().animation.triangles, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(read.value().animation.frame(2)[2], 2.0f);
}

TEST(ObjReaderTest, SkipsNormalsSmoothingLinesPointsAndComments) {
  TempDir dir;
  const auto read = ReadText(dir, "full.obj",
                             "# a comment\n"
                             "mtllib scene.mtl\n"
                             "o thing\n"
                             "g group1 group2\n"
                             "usemtl red\n"
                             "s 1\n"
                             "v 0 0 0 1.0\n"          // w component
                             "v 1 0 0 0.5 0.5 0.5\n"  // vertex color
                             "v 0 1 0 # trailing comment\n"
                             "vt 0 0\nvt 1 0\nvt 0 1\n"
                             "vn 0 0 1\n"
                             "vp 0.5\n"
                             "l 1 2\n"
                             "p 3\n"
                             "\n"
                             "   \t\n"
                             "f 1/1/1 2/2/1 3/3/1\n"
                             "f 1/1/1 3/3/1 2/2/1\n"
                             "f 3/3 2/2 1/1 # comment after a face\n");
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const AnimatedMesh& a = read.value().animation;
  EXPECT_EQ(a.num_vertices, 3u);
  EXPECT_EQ(a.triangles, (std::vector<uint32_t>{0, 1, 2, 0, 2, 1, 2, 1, 0}));
  EXPECT_EQ(a.positions, (std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
  // "g group1 group2" names one group; "o" is not used when the file has a "g".
  EXPECT_EQ(a.attributes.group_names, (std::vector<std::string>{"group1 group2"}));
  EXPECT_EQ(a.attributes.face_groups, (std::vector<uint32_t>{0, 0, 0}));
  EXPECT_EQ(a.attributes.material_names, (std::vector<std::string>{"red"}));
  EXPECT_EQ(a.attributes.material_library, "scene.mtl");
  EXPECT_EQ(a.attributes.texcoord_indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 1, 2, 1, 0}));
  EXPECT_TRUE(a.attributes.polygon_sizes.empty());
  EXPECT_TRUE(a.attributes.colors.empty());  // OBJ "v x y z r g b" colours are not read
}

TEST(ObjReaderTest, NormalOnlyCornersCarryNoTextureCoordinates) {
  TempDir dir;
  const auto read = ReadText(dir, "normals.obj",
                             "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1//1 2//1 3//1\n");
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_TRUE(read.value().animation.attributes.empty());  // the vt no face uses is dropped
}

TEST(ObjReaderTest, ResolvesNegativeIndicesAndFacesBeforeVertices) {
  TempDir dir;
  const auto relative = ReadText(dir, "rel.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
  ASSERT_TRUE(relative.ok()) << relative.status().ToString();
  EXPECT_EQ(relative.value().animation.triangles, (std::vector<uint32_t>{0, 1, 2}));
  const auto early = ReadText(dir, "early.obj", "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
  ASSERT_TRUE(early.ok()) << early.status().ToString();
  EXPECT_EQ(early.value().animation.triangles, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(ObjReaderTest, AcceptsCrLfTabsAndNumberForms) {
  TempDir dir;
  const auto read = ReadText(dir, "crlf.obj",
                             "v\t+1.5e0  -2.25E+1\t0.\r\n"
                             "v .5 1e-3 -0\r\n"
                             "v 3 4 5\r\n"
                             "f 1 2 3\r\n");
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const std::vector<float>& p = read.value().animation.positions;
  ASSERT_EQ(p.size(), 9u);
  EXPECT_EQ(p[0], 1.5f);
  EXPECT_EQ(p[1], -22.5f);
  EXPECT_EQ(p[2], 0.0f);
  EXPECT_EQ(p[3], 0.5f);
  EXPECT_EQ(p[4], 1e-3f);
  EXPECT_TRUE(std::signbit(p[5]));
}

TEST(ObjReaderTest, CountsLinesWithOldMacLineEnds) {
  TempDir dir;
  const auto good = ReadText(dir, "cr.obj", "v 0 0 0\rv 1 0 0\r\rv 0 1 0\rf 1 2 3\r");
  ASSERT_TRUE(good.ok()) << good.status().ToString();
  EXPECT_EQ(good.value().animation.num_vertices, 3u);
  const auto bad = ReadText(dir, "crbad.obj", "v 0 0 0\rv 1 0 0\r\rv 0 1 q\rf 1 2 3\r");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("crbad.obj:4:"), std::string::npos)
      << bad.status().message();
}

TEST(ObjReaderTest, RoundsSeventeenDigitDecimalsDirectlyToFloat) {
  // 17 significant digits, as in the shared datasets: must give the correctly rounded float,
  // the same value a compiler gives the literal.
  TempDir dir;
  const auto read = ReadText(dir, "digits.obj",
                             "v 25.308636374799999 0.72366507479999997 8.7920114377999994\n"
                             "v 1.0000000596046448 1e-40 -3.4028234663852886e38\n"
                             "v 0 0 1\nf 1 2 3\n");
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const std::vector<float>& p = read.value().animation.positions;
  EXPECT_EQ(p[0], 25.308636374799999f);
  EXPECT_EQ(p[1], 0.72366507479999997f);
  EXPECT_EQ(p[2], 8.7920114377999994f);
  EXPECT_EQ(p[3], 1.0000000596046448f);  // a halfway case between two floats
  EXPECT_EQ(p[4], 1e-40f);               // subnormal
  EXPECT_EQ(p[5], -3.4028234663852886e38f);
}

TEST(ObjReaderTest, ReportsDegenerateAndUnreferencedVertices) {
  TempDir dir;
  const auto read = ReadText(dir, "deg.obj",
                             "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 9 9 9\n"
                             "f 1 2 4\n"
                             "f 1 2 3\n"    // collinear: zero area
                             "f 1 1 4\n");  // repeated index
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const MeshReport& r = read.value().report;
  EXPECT_EQ(r.num_degenerate_triangles, 2u);
  EXPECT_EQ(r.num_unreferenced_vertices, 1u);
  EXPECT_EQ(r.num_components, 1u);
}

// Windows exporters start files with a UTF-8 byte-order mark. Before the fix the mark glued
// onto the first "v" made the line an unknown statement: one vertex silently fewer, every
// face shifted (or an index out of range).
TEST(ObjReaderTest, SkipsAUtf8ByteOrderMark) {
  TempDir dir;
  const auto read = ReadText(dir, "bom.obj",
                             "\xEF\xBB\xBFv 7 8 9\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 2 3 4\n");
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const AnimatedMesh& a = read.value().animation;
  EXPECT_EQ(a.num_vertices, 4u);
  EXPECT_EQ(a.triangles, (std::vector<uint32_t>{0, 1, 2, 1, 2, 3}));
  ASSERT_EQ(a.positions.size(), 12u);
  EXPECT_EQ(a.positions[0], 7.0f);
  // A face on the first line names its line correctly: line 1 is the mark's line.
  const auto bad = ReadText(dir, "bombad.obj",
                            "\xEF\xBB\xBF"
                            "f 1 2\nv 0 0 0\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("bombad.obj:1: face has 2 vertices"), std::string::npos)
      << bad.status().message();
}

TEST(ObjReaderTest, SkipsAByteOrderMarkInAnyFrame) {
  TempDir dir;
  const std::string body = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  WriteFile(dir.Sub("f0.obj"), body);
  WriteFile(dir.Sub("f1.obj"), "\xEF\xBB\xBF" + body);
  WriteFile(dir.Sub("f2.obj"), "\xEF\xBB\xBF# exported\n" + body);
  const auto read = ReadAnimationFolder(dir.path());
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read.value().animation.num_frames, 3u);
  EXPECT_EQ(read.value().animation.num_vertices, 3u);
}

// Only a mark at the very start is one: elsewhere the bytes are text like any other.
TEST(ObjReaderTest, RefusesAByteOrderMarkInsideTheFile) {
  TempDir dir;
  const auto read = ReadText(dir, "mid.obj",
                             "v 0 0 0\nv 1 0 0\nv 0 1 \xEF\xBB\xBF"
                             "0\nf 1 2 3\n");
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find("mid.obj:3:"), std::string::npos)
      << read.status().message();
}

}  // namespace
}  // namespace ddc
