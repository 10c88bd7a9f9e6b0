// SPDX-License-Identifier: Apache-2.0
// PLY reading: ASCII, binary little endian and binary big endian files built byte by byte here
// (independently of our writer), with extra properties and elements that must be skipped.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "tests/mesh/mesh_test_util.h"

namespace ddc {
namespace {

using mesh::test::TempDir;
using mesh::test::WriteFile;

// Appends a value's bytes in the requested byte order, whatever the host's.
template <typename T>
void Put(std::string* out, T value, bool big_endian) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  const bool host_little = first == 1;
  if (host_little == big_endian) {
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  out->append(reinterpret_cast<const char*>(bytes), sizeof(T));
}

const float kPositions[] = {0.1f, -2.5f, 3e-7f, 1, 0, 0, 1, 1, 0.75f, -0.0f, 1, 1e20f};

// A square (4 vertices: float x, double y, float z, plus normals and a color), one quad and one
// triangle face with ushort indices and a per-face flag, an "edge" element in between.
std::string BinaryPly(bool big_endian) {
  std::string s = std::string("ply\nformat ") +
                  (big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\n"
                  "comment made by hand\n"
                  "obj_info test\n"
                  "element vertex 4\n"
                  "property float x\nproperty double y\nproperty float z\n"
                  "property float nx\nproperty uchar red\n"
                  "element edge 1\n"
                  "property int vertex1\nproperty int vertex2\n"
                  "element face 2\n"
                  "property list uchar ushort vertex_indices\n"
                  "property uchar flags\n"
                  "property list uchar float weights\n"
                  "end_header\n";
  for (int v = 0; v < 4; ++v) {
    Put(&s, kPositions[3 * v], big_endian);
    Put(&s, static_cast<double>(kPositions[3 * v + 1]), big_endian);
    Put(&s, kPositions[3 * v + 2], big_endian);
    Put(&s, 0.5f, big_endian);
    Put(&s, static_cast<uint8_t>(200), big_endian);
  }
  Put(&s, int32_t{0}, big_endian);
  Put(&s, int32_t{1}, big_endian);
  Put(&s, uint8_t{4}, big_endian);
  for (uint16_t i : {0, 1, 2, 3}) Put(&s, i, big_endian);
  Put(&s, uint8_t{7}, big_endian);
  Put(&s, uint8_t{2}, big_endian);
  Put(&s, 0.25f, big_endian);
  Put(&s, 0.5f, big_endian);
  Put(&s, uint8_t{3}, big_endian);
  for (uint16_t i : {3, 2, 1}) Put(&s, i, big_endian);
  Put(&s, uint8_t{0}, big_endian);
  Put(&s, uint8_t{0}, big_endian);
  return s;
}

void ExpectSquare(const Result<AnimationReadResult>& read, MeshFormat format) {
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const AnimatedMesh& a = read.value().animation;
  EXPECT_EQ(read.value().report.format, format);
  EXPECT_EQ(a.num_vertices, 4u);
  EXPECT_EQ(a.triangles, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 3, 2, 1}));
  ASSERT_EQ(a.positions.size(), 12u);
  EXPECT_EQ(std::memcmp(a.positions.data(), kPositions, sizeof(kPositions)), 0);
  EXPECT_EQ(read.value().report.num_input_faces, 2u);
}

TEST(PlyReaderTest, ReadsBinaryLittleEndian) {
  TempDir dir;
  WriteFile(dir.Sub("le.ply"), BinaryPly(false));
  ExpectSquare(ReadMeshFile(dir.Sub("le.ply")), MeshFormat::kPlyBinaryLittleEndian);
}

TEST(PlyReaderTest, ReadsBinaryBigEndian) {
  TempDir dir;
  WriteFile(dir.Sub("be.ply"), BinaryPly(true));
  ExpectSquare(ReadMeshFile(dir.Sub("be.ply")), MeshFormat::kPlyBinaryBigEndian);
}

// Frame 0's attributes from binary data built here: uchar colours, a face texcoord list.
std::string BinaryAttributePly(bool big_endian, float green_of_vertex_1) {
  std::string s = std::string("ply\nformat ") +
                  (big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 3\n"
                  "property float x\nproperty float y\nproperty float z\n"
                  "property uchar red\nproperty float green\nproperty uchar blue\n"
                  "element face 1\nproperty list uchar int vertex_indices\n"
                  "property list uchar float texcoord\nend_header\n";
  const uint8_t red[3] = {0, 51, 255};
  for (int v = 0; v < 3; ++v) {
    for (int k = 0; k < 3; ++k) Put(&s, kPositions[3 * v + k], big_endian);
    Put(&s, red[v], big_endian);
    Put(&s, v == 1 ? green_of_vertex_1 : 0.25f, big_endian);
    Put(&s, uint8_t{1}, big_endian);
  }
  Put(&s, uint8_t{3}, big_endian);
  for (int32_t i : {0, 1, 2}) Put(&s, i, big_endian);
  Put(&s, uint8_t{6}, big_endian);
  for (float t : {0.0f, 0.5f, 1.0f, 0.5f, 0.25f, 0.75f}) Put(&s, t, big_endian);
  return s;
}

TEST(PlyReaderTest, ReadsBinaryColoursAndFaceTexcoords) {
  TempDir dir;
  for (bool big_endian : {false, true}) {
    WriteFile(dir.Sub("c.ply"), BinaryAttributePly(big_endian, 0.5f));
    const auto read = ReadMeshFile(dir.Sub("c.ply"));
    ASSERT_TRUE(read.ok()) << read.status().ToString();
    const MeshAttributes& at = read.value().animation.attributes;
    EXPECT_EQ(at.color_channels, 3u);
    EXPECT_EQ(at.colors, (std::vector<float>{0, 0.25f, 1 / 255.0f, 51 / 255.0f, 0.5f, 1 / 255.0f, 1,
                                             0.25f, 1 / 255.0f}));
    EXPECT_EQ(at.texcoords, (std::vector<float>{0, 0.5f, 1, 0.5f, 0.25f, 0.75f}));
    EXPECT_EQ(at.texcoord_indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_TRUE(at.polygon_sizes.empty());
    // Vertex 1's green (a float) outside [0, 1]: the item's first byte is named.
    WriteFile(dir.Sub("bad.ply"), BinaryAttributePly(big_endian, 2.0f));
    const auto bad = ReadMeshFile(dir.Sub("bad.ply"));
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.status().code(), StatusCode::kInvalidArgument);
    const size_t header = BinaryAttributePly(big_endian, 0.5f).find("end_header\n") + 11;
    EXPECT_NE(bad.status().message().find("bad.ply: vertex 1: colour 'green' is outside [0, 1] at "
                                          "byte " +
                                          std::to_string(header + 18)),
              std::string::npos)
        << bad.status().message();
  }
}

TEST(PlyReaderTest, ReadsAscii) {
  TempDir dir;
  WriteFile(dir.Sub("a.ply"),
            "ply\r\n"
            "format ascii 1.0\r\n"
            "comment CRLF header\r\n"
            "element vertex 4\r\n"
            "property float x\r\nproperty double y\r\nproperty float z\r\nproperty uchar red\r\n"
            "element face 2\r\n"
            "property list uchar int vertex_index\r\n"
            "property int flags\r\n"
            "end_header\r\n"
            "0.1 -2.5 3e-7 255\r\n"
            "1 0 0 0\r\n"
            "1 1 0.75 1\r\n"
            "-0 1 1e20 2\r\n"
            "4 0 1 2 3 9\r\n"
            "3 3 2 1 9\r\n");
  ExpectSquare(ReadMeshFile(dir.Sub("a.ply")), MeshFormat::kPlyAscii);
}

// A UTF-8 byte-order mark before "ply" (Windows exporters) is skipped, in every encoding.
TEST(PlyReaderTest, SkipsAUtf8ByteOrderMark) {
  TempDir dir;
  WriteFile(dir.Sub("a.ply"),
            "\xEF\xBB\xBFply\nformat ascii 1.0\n"
            "element vertex 4\n"
            "property float x\nproperty double y\nproperty float z\nproperty uchar red\n"
            "element face 2\nproperty list uchar int vertex_index\nend_header\n"
            "0.1 -2.5 3e-7 255\n1 0 0 0\n1 1 0.75 1\n-0 1 1e20 2\n"
            "4 0 1 2 3\n3 3 2 1\n");
  ExpectSquare(ReadMeshFile(dir.Sub("a.ply")), MeshFormat::kPlyAscii);
  WriteFile(dir.Sub("le.ply"), "\xEF\xBB\xBF" + BinaryPly(false));
  ExpectSquare(ReadMeshFile(dir.Sub("le.ply")), MeshFormat::kPlyBinaryLittleEndian);
}

TEST(PlyReaderTest, FramesMayMixPlyEncodings) {
  TempDir dir;
  WriteFile(dir.Sub("f0.ply"), BinaryPly(false));
  WriteFile(dir.Sub("f1.ply"), BinaryPly(true));
  const auto read = ReadAnimationFolder(dir.path());
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read.value().animation.num_frames, 2u);
  EXPECT_EQ(std::memcmp(read.value().animation.frame(1), kPositions, sizeof(kPositions)), 0);
}

}  // namespace
}  // namespace ddc
