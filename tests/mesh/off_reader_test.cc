// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "tests/mesh/mesh_test_util.h"

namespace ddc {
namespace {

using mesh::test::TempDir;
using mesh::test::WriteFile;

TEST(OffReaderTest, ReadsCommentsBlankLinesAndPolygons) {
  TempDir dir;
  WriteFile(dir.Sub("m.off"),
            "OFF\n"
            "# a comment\n"
            "\n"
            "5 2 0\n"
            "0 0 0\n"
            "1 0 0 # comment\n"
            "1 1 0\n"
            "0 1 0\n"
            "   0.5 0.5 1\n"
            "4 0 1 2 3\n"
            "3 0 1 4 255 0 0\n");  // a per-face color
  const auto read = ReadMeshFile(dir.Sub("m.off"));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read.value().report.format, MeshFormat::kOff);
  EXPECT_EQ(read.value().animation.num_vertices, 5u);
  EXPECT_EQ(read.value().animation.triangles, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 1, 4}));
  EXPECT_EQ(read.value().animation.frame(0)[14], 1.0f);
}

TEST(OffReaderTest, AcceptsColorHeaderAndCountsOnTheHeaderLine) {
  TempDir dir;
  WriteFile(dir.Sub("c.off"),
            "COFF 3 1 3\n"
            "0 0 0 255 0 0 255\n"
            "1 0 0 0 255 0 255\n"
            "0 1 0 0 0 255 255\n"
            "3 0 1 2\n");
  const auto read = ReadMeshFile(dir.Sub("c.off"));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read.value().animation.positions, (std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
}

TEST(OffReaderTest, RefusesOtherDimensionsAndBinary) {
  TempDir dir;
  WriteFile(dir.Sub("four.off"), "4OFF\n1 0 0\n0 0 0 0\n");
  const auto four = ReadMeshFile(dir.Sub("four.off"));
  ASSERT_FALSE(four.ok());
  EXPECT_NE(four.status().message().find("four.off:1:"), std::string::npos)
      << four.status().message();
  WriteFile(dir.Sub("bin.off"), "OFF BINARY\n");
  const auto binary = ReadMeshFile(dir.Sub("bin.off"));
  ASSERT_FALSE(binary.ok());
  EXPECT_NE(binary.status().message().find("binary OFF"), std::string::npos);
}

// A UTF-8 byte-order mark before "OFF" or before the counts (Windows exporters) is skipped.
TEST(OffReaderTest, SkipsAUtf8ByteOrderMark) {
  TempDir dir;
  const std::string body = "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  WriteFile(dir.Sub("h.off"), "\xEF\xBB\xBFOFF\n" + body);
  WriteFile(dir.Sub("n.off"), "\xEF\xBB\xBF" + body);
  for (const char* name : {"h.off", "n.off"}) {
    const auto read = ReadMeshFile(dir.Sub(name));
    ASSERT_TRUE(read.ok()) << name << ": " << read.status().ToString();
    EXPECT_EQ(read.value().animation.positions, (std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
    EXPECT_EQ(read.value().animation.triangles, (std::vector<uint32_t>{0, 1, 2}));
  }
}

}  // namespace
}  // namespace ddc
