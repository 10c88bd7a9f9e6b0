// SPDX-License-Identifier: Apache-2.0
// Write -> read is the identity (bit-exact float32) for every format on procedural data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "ddcodec/procedural.h"
#include "tests/mesh/mesh_test_util.h"

namespace ddc {
namespace {

using mesh::test::ListDir;
using mesh::test::SameAnimation;
using mesh::test::TempDir;

constexpr MeshFormat kFormats[] = {MeshFormat::kObj, MeshFormat::kPlyBinaryLittleEndian,
                                   MeshFormat::kPlyAscii, MeshFormat::kPlyBinaryBigEndian,
                                   MeshFormat::kOff};
constexpr ProceduralKind kKinds[] = {ProceduralKind::kTube, ProceduralKind::kCloth,
                                     ProceduralKind::kTwoComponent, ProceduralKind::kSphere};

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RoundTripTest, EveryFormatReadsBackBitExactOnProceduralData) {
  TempDir dir;
  for (ProceduralKind kind : kKinds) {
    ProceduralOptions options;
    options.frames = 4;
    options.seed = 7;
    const Result<AnimatedMesh> made = MakeProceduralAnimation(kind, options);
    ASSERT_TRUE(made.ok()) << made.status().ToString();
    for (MeshFormat format : kFormats) {
      SCOPED_TRACE(std::string(ProceduralKindName(kind)) + " as " + MeshFormatName(format));
      const std::string out =
          dir.Sub(std::string(ProceduralKindName(kind)) + "-" + MeshFormatName(format));
      ASSERT_TRUE(WriteAnimationFolder(made.value(), out, format).ok());
      ReadOptions read_options;
      read_options.threads = 2;
      const Result<AnimationReadResult> read = ReadAnimationFolder(out, read_options);
      ASSERT_TRUE(read.ok()) << read.status().ToString();
      EXPECT_EQ(read.value().report.format, format);
      // No names given: the writer numbers the frames, and those come back as names.
      AnimatedMesh expected = made.value();
      expected.frame_names = {"0000", "0001", "0002", "0003"};
      std::string why;
      EXPECT_TRUE(SameAnimation(expected, read.value().animation, &why)) << why;
    }
  }
}

TEST(RoundTripTest, RestoresFrameNamesAcrossFormats) {
  TempDir dir;
  AnimatedMesh a = mesh::test::TwoTriangleAnimation();
  a.frame_names = {"walk_2", "walk_10"};
  for (MeshFormat format : kFormats) {
    const std::string out = dir.Sub(MeshFormatName(format));
    ASSERT_TRUE(WriteAnimationFolder(a, out, format).ok());
    const std::string ext = MeshFormatExtension(format);
    EXPECT_EQ(ListDir(out), (std::vector<std::string>{"walk_10." + ext, "walk_2." + ext}));
    const auto read = ReadAnimationFolder(out);
    ASSERT_TRUE(read.ok()) << read.status().ToString();
    std::string why;
    EXPECT_TRUE(SameAnimation(a, read.value().animation, &why))
        << MeshFormatName(format) << ": " << why;
  }
}

TEST(RoundTripTest, ExtremeFloatsSurviveTextFormats) {
  // Subnormals, signed zero, the largest float, values needing 9 significant digits.
  AnimatedMesh a;
  a.num_vertices = 4;
  a.num_frames = 1;
  a.triangles = {0, 1, 2, 1, 3, 2};
  a.positions = {std::numeric_limits<float>::denorm_min(),
                 -0.0f,
                 std::numeric_limits<float>::max(),
                 -std::numeric_limits<float>::max(),
                 std::numeric_limits<float>::min(),
                 1.0f / 3.0f,
                 16777217.0f,
                 0.1f,
                 -1.17549421e-38f,
                 10.0001545f,
                 123456.789f,
                 -9.99999944e-11f};  // 10.0001545: needs 9 digits
  TempDir dir;
  for (MeshFormat format : kFormats) {
    const std::string out = dir.Sub(MeshFormatName(format));
    ASSERT_TRUE(WriteAnimationFolder(a, out, format).ok());
    const auto read = ReadAnimationFolder(out);
    ASSERT_TRUE(read.ok()) << read.status().ToString();
    const std::vector<float>& p = read.value().animation.positions;
    ASSERT_EQ(p.size(), a.positions.size());
    for (size_t i = 0; i < p.size(); ++i) {
      EXPECT_EQ(std::memcmp(&p[i], &a.positions[i], sizeof(float)), 0)
          << MeshFormatName(format) << " coordinate " << i << ": " << a.positions[i] << " -> "
          << p[i];
    }
  }
}

TEST(RoundTripTest, WritesPlainShortestText) {
  TempDir dir;
  const AnimatedMesh a = mesh::test::TwoTriangleAnimation();
  ASSERT_TRUE(WriteAnimationFolder(a, dir.Sub("obj"), MeshFormat::kObj).ok());
  EXPECT_EQ(ReadAll(dir.Sub("obj/0001.obj")),
            "v 0 0 0.5\nv 1 0 0.5\nv 1 1 0.25\nv 0 1 0.125\nf 1 2 3\nf 1 3 4\n");
  ASSERT_TRUE(WriteAnimationFolder(a, dir.Sub("off"), MeshFormat::kOff).ok());
  EXPECT_EQ(ReadAll(dir.Sub("off/0000.off")),
            "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  ASSERT_TRUE(WriteAnimationFolder(a, dir.Sub("ply"), MeshFormat::kPlyBinaryLittleEndian).ok());
  const std::string ply = ReadAll(dir.Sub("ply/0000.ply"));
  const std::string header_end = "end_header\n";
  const size_t body = ply.find(header_end) + header_end.size();
  EXPECT_EQ(ply.size() - body, 4u * 12u + 2u * 13u);  // float xyz; uchar count + 3 int32
}

TEST(RoundTripTest, NumbersFramesWithPaddingThatSortsNaturally) {
  ProceduralOptions options;
  options.frames = 12;
  options.resolution = 3;
  const auto made = MakeProceduralAnimation(ProceduralKind::kSphere, options);
  ASSERT_TRUE(made.ok());
  TempDir dir;
  ASSERT_TRUE(WriteAnimationFolder(made.value(), dir.Sub("out"), MeshFormat::kOff).ok());
  const std::vector<std::string> names = ListDir(dir.Sub("out"));
  ASSERT_EQ(names.size(), 12u);
  EXPECT_EQ(names.front(), "0000.off");
  EXPECT_EQ(names.back(), "0011.off");
}

TEST(RoundTripTest, ReplacesEmptyFolderAndOverwritesOnlyWhenAsked) {
  TempDir dir;
  const AnimatedMesh a = mesh::test::TwoTriangleAnimation();
  const std::string out = dir.Sub("out");
  mesh::test::WriteFile(out + "/old.txt", "keep me");
  const Status refused = WriteAnimationFolder(a, out, MeshFormat::kObj);
  EXPECT_EQ(refused.code(), StatusCode::kIoError);
  EXPECT_NE(refused.message().find("not empty"), std::string::npos) << refused.message();
  EXPECT_EQ(ListDir(out), std::vector<std::string>{"old.txt"});
  EXPECT_EQ(ListDir(dir.path()), std::vector<std::string>{"out"});

  WriteOptions overwrite;
  overwrite.overwrite = true;
  ASSERT_TRUE(WriteAnimationFolder(a, out, MeshFormat::kObj, overwrite).ok());
  EXPECT_EQ(ListDir(out), (std::vector<std::string>{"0000.obj", "0001.obj"}));
  EXPECT_EQ(ListDir(dir.path()), std::vector<std::string>{"out"});  // no temporary left

  const std::string empty = dir.Sub("empty");
  std::filesystem::create_directory(empty);
  ASSERT_TRUE(WriteAnimationFolder(a, empty + "/", MeshFormat::kOff).ok());
  EXPECT_EQ(ListDir(empty), (std::vector<std::string>{"0000.off", "0001.off"}));

  ASSERT_TRUE(WriteAnimationFolder(a, dir.Sub("new/parents/out"), MeshFormat::kOff).ok());
  EXPECT_EQ(ListDir(dir.Sub("new/parents/out")).size(), 2u);
}

TEST(RoundTripTest, ResultDoesNotDependOnThreadCount) {
  ProceduralOptions options;
  options.frames = 9;
  const auto made = MakeProceduralAnimation(ProceduralKind::kCloth, options);
  ASSERT_TRUE(made.ok());
  TempDir dir;
  WriteOptions write_options;
  write_options.threads = 3;
  ASSERT_TRUE(
      WriteAnimationFolder(made.value(), dir.Sub("c"), MeshFormat::kObj, write_options).ok());
  ReadOptions one;
  one.threads = 1;
  ReadOptions many;
  many.threads = 4;
  const auto a = ReadAnimationFolder(dir.Sub("c"), one);
  const auto b = ReadAnimationFolder(dir.Sub("c"), many);
  ASSERT_TRUE(a.ok() && b.ok());
  std::string why;
  EXPECT_TRUE(SameAnimation(a.value().animation, b.value().animation, &why)) << why;
}

}  // namespace
}  // namespace ddc
