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
