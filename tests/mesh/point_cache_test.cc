// SPDX-License-Identifier: Apache-2.0
// PC2 and MDD point caches: round trips, files built byte by byte, malformed files, and the
// vertex count checked against the base mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "tests/mesh/mesh_test_util.h"

namespace ddc::mesh {
namespace {

// 32-bit words written explicitly in a chosen byte order (not by the library's writer).
std::string Word(uint32_t value, bool big_endian) {
  std::string out(4, '\0');
  for (int i = 0; i < 4; ++i) {
    const int shift = big_endian ? 24 - 8 * i : 8 * i;
    out[i] = static_cast<char>((value >> shift) & 0xffu);
  }
  return out;
}

// IEEE 754 single-precision bit patterns used by the hand-built files.
constexpr uint32_t kOne = 0x3f800000u;        // 1.0
constexpr uint32_t kTwo = 0x40000000u;        // 2.0
constexpr uint32_t kMinusHalf = 0xbf000000u;  // -0.5
constexpr uint32_t kQuarter = 0x3e800000u;    // 0.25
constexpr uint32_t kThree = 0x40400000u;      // 3.0
constexpr uint32_t kZero = 0x00000000u;
constexpr uint32_t kNaN = 0x7fc00000u;
constexpr uint32_t kInf = 0x7f800000u;

// Frame 0: (1, 2, -0.5), (0.25, 3, 0); frame 1: (0, 0, 1), (2, 2, 2).
const std::vector<uint32_t> kPositionBits = {kOne,  kTwo,  kMinusHalf, kQuarter, kThree, kZero,
                                             kZero, kZero, kOne,       kTwo,     kTwo,   kTwo};
const std::vector<float> kPositions = {1, 2, -0.5f, 0.25f, 3, 0, 0, 0, 1, 2, 2, 2};

std::string Pc2Bytes(int32_t version, int32_t points, uint32_t start, uint32_t rate,
                     int32_t samples, const std::vector<uint32_t>& positions) {
  std::string out("POINTCACHE2", 11);
  out.push_back('\0');
  out += Word(uint32_t(version), false) + Word(uint32_t(points), false) + Word(start, false) +
         Word(rate, false) + Word(uint32_t(samples), false);
  for (uint32_t bits : positions) out += Word(bits, false);
  return out;
}

std::string MddBytes(int32_t frames, int32_t points, const std::vector<uint32_t>& times,
                     const std::vector<uint32_t>& positions) {
  std::string out = Word(uint32_t(frames), true) + Word(uint32_t(points), true);
  for (uint32_t bits : times) out += Word(bits, true);
  for (uint32_t bits : positions) out += Word(bits, true);
  return out;
}

// Two vertices and one (degenerate) triangle: a base mesh for the two-point caches.
constexpr char kTwoPointObj[] = "v 0 0 0\nv 1 0 0\nf 1 2 2\n";

class PointCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    mesh_path_ = dir_.Sub("base.obj");
    test::WriteFile(mesh_path_, kTwoPointObj);
  }
  // Writes bytes to NAME and reads it against the two-point mesh.
  Result<AnimationReadResult> ReadBytes(const std::string& name, const std::string& bytes) {
    const std::string path = dir_.Sub(name);
    test::WriteFile(path, bytes);
    return ReadPointCache(path, mesh_path_);
  }
  // The read fails with kInvalidArgument, naming the file and holding `what`.
  void ExpectRefused(const std::string& name, const std::string& bytes, const std::string& what) {
    const auto read = ReadBytes(name, bytes);
    ASSERT_FALSE(read.ok()) << name;
    EXPECT_EQ(read.status().code(), StatusCode::kInvalidArgument) << read.status().ToString();
    EXPECT_NE(read.status().message().find(dir_.Sub(name)), std::string::npos)
        << read.status().ToString();
    EXPECT_NE(read.status().message().find(what), std::string::npos) << read.status().ToString();
  }

  test::TempDir dir_;
  std::string mesh_path_;
};

TEST_F(PointCacheTest, HandBuiltPc2ReadsToTheExpectedFloats) {
  const auto read = ReadBytes("hand.pc2", Pc2Bytes(1, 2, kOne, kOne, 2, kPositionBits));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  const AnimatedMesh& a = read.value().animation;
  EXPECT_EQ(a.num_vertices, 2u);
  EXPECT_EQ(a.num_frames, 2u);
  EXPECT_EQ(a.positions, kPositions);
  EXPECT_EQ(a.triangles, (std::vector<uint32_t>{0, 1, 1}));
  EXPECT_TRUE(a.frame_names.empty());
  EXPECT_EQ(read.value().report.num_frames, 2u);
}

TEST_F(PointCacheTest, HandBuiltMddReadsToTheExpectedFloats) {
  const auto read = ReadBytes("hand.mdd", MddBytes(2, 2, {kZero, kQuarter}, kPositionBits));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read.value().animation.num_frames, 2u);
  EXPECT_EQ(read.value().animation.positions, kPositions);
  EXPECT_EQ(read.value().animation.frame_times, (std::vector<double>{0.0, 0.25}));
}

TEST_F(PointCacheTest, BlendersMddRestFrameIsSkipped) {
  // export_mdd.py: header, times, a rest frame, then the header's frames.
  std::vector<uint32_t> with_rest(6, kOne);
  with_rest.insert(with_rest.end(), kPositionBits.begin(), kPositionBits.end());
  const auto read = ReadBytes("blender.mdd", MddBytes(2, 2, {kZero, kQuarter}, with_rest));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read.value().animation.num_frames, 2u);
  EXPECT_EQ(read.value().animation.positions, kPositions);
  // Two frames more is no known layout.
  with_rest.insert(with_rest.begin(), 6, kOne);
  ExpectRefused("two-more.mdd", MddBytes(2, 2, {kZero, kQuarter}, with_rest), "longer");
}

TEST_F(PointCacheTest, MddTimesThatDoNotIncreaseAreNotFrameTimes) {
  // Exporters that write zeros: the positions are read, the times are unknown.
  const auto read = ReadBytes("zeros.mdd", MddBytes(2, 2, {kZero, kZero}, kPositionBits));
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_TRUE(read.value().animation.frame_times.empty());
  const auto pc2 = ReadBytes("rate.pc2", Pc2Bytes(1, 2, kZero, kOne, 2, kPositionBits));
  ASSERT_TRUE(pc2.ok()) << pc2.status().ToString();
  EXPECT_TRUE(pc2.value().animation.frame_times.empty());
}

TEST_F(PointCacheTest, MddStoresTheFrameTimes) {
  AnimatedMesh animation = test::TwoTriangleAnimation();
  animation.frame_times = {0.5, 0.75};
  const std::string mesh = dir_.Sub("square.obj");
  ASSERT_TRUE(WriteMeshFile(animation, 0, mesh, MeshFormat::kObj).ok());
  const std::string path = dir_.Sub("timed.mdd");
  ASSERT_TRUE(WritePointCache(animation, path, PointCacheFormat::kMdd).ok());
  const auto read = ReadPointCache(path, mesh);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read.value().animation.frame_times, animation.frame_times);
  // The producer overload takes them as an argument, and refuses times that do not increase.
  const FrameProducer copy = [&](uint32_t f, float* out) {
    std::copy_n(animation.frame(f), animation.num_vertices * 3, out);
    return OkStatus();
  };
  const std::string produced = dir_.Sub("produced.mdd");
  ASSERT_TRUE(WritePointCache(animation.num_vertices, 2, copy, produced, PointCacheFormat::kMdd,
                              false, {2.0, 4.0})
                  .ok());
  EXPECT_EQ(ReadPointCache(produced, mesh).value().animation.frame_times,
            (std::vector<double>{2.0, 4.0}));
  const Status refused = WritePointCache(animation.num_vertices, 2, copy, dir_.Sub("bad.mdd"),
                                         PointCacheFormat::kMdd, false, {4.0, 2.0});
  EXPECT_EQ(refused.code(), StatusCode::kInvalidArgument) << refused.message();
  EXPECT_FALSE(std::filesystem::exists(dir_.Sub("bad.mdd")));
}

TEST_F(PointCacheTest, ExtensionIsCaseInsensitive) {
  EXPECT_TRUE(ReadBytes("upper.PC2", Pc2Bytes(1, 2, kZero, kOne, 2, kPositionBits)).ok());
  EXPECT_TRUE(ReadBytes("upper.Mdd", MddBytes(2, 2, {kZero, kOne}, kPositionBits)).ok());
  const auto other = ReadPointCache(dir_.Sub("x.bin"), mesh_path_);
  ASSERT_FALSE(other.ok());
  EXPECT_EQ(other.status().code(), StatusCode::kInvalidArgument);
}

TEST_F(PointCacheTest, RoundTripsBitExactInBothFormats) {
  AnimatedMesh animation = test::TwoTriangleAnimation();
  // Values whose bits a sloppy conversion would change: -0, a denormal, the largest float.
  animation.positions[0] = -0.0f;
  animation.positions[1] = std::numeric_limits<float>::denorm_min();
  animation.positions[2] = std::numeric_limits<float>::max();
  animation.positions[4] = 0.1f;
  animation.frame_names.clear();
  const std::string mesh = dir_.Sub("square.obj");
  ASSERT_TRUE(WriteMeshFile(animation, 0, mesh, MeshFormat::kObj).ok());
  for (PointCacheFormat format : {PointCacheFormat::kPc2, PointCacheFormat::kMdd}) {
    const std::string path = dir_.Sub(std::string("round.") + PointCacheFormatName(format));
    ASSERT_TRUE(WritePointCache(animation, path, format).ok());
    const auto read = ReadPointCache(path, mesh);
    ASSERT_TRUE(read.ok()) << read.status().ToString();
    std::string why;
    EXPECT_TRUE(test::SameAnimation(read.value().animation, animation, &why))
        << PointCacheFormatName(format) << ": " << why;
  }
}

TEST_F(PointCacheTest, WritesTheDocumentedHeaders) {
  AnimatedMesh animation = test::TwoTriangleAnimation();
  const std::string pc2 = dir_.Sub("h.pc2"), mdd = dir_.Sub("h.mdd");
  ASSERT_TRUE(WritePointCache(animation, pc2, PointCacheFormat::kPc2).ok());
  ASSERT_TRUE(WritePointCache(animation, mdd, PointCacheFormat::kMdd).ok());
  std::string expected_pc2 = Pc2Bytes(1, 4, kZero, kOne, 2, {});
  std::string expected_mdd = MddBytes(2, 4, {kZero, 0x3d088889u /* 1/30 */}, {});
  const auto head = [](const std::string& path, size_t n) {
    std::string bytes;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    bytes.resize(n);
    const size_t got = f ? std::fread(bytes.data(), 1, n, f) : 0;
    if (f) std::fclose(f);
    bytes.resize(got);
    return bytes;
  };
  EXPECT_EQ(head(pc2, expected_pc2.size()), expected_pc2);
  EXPECT_EQ(head(mdd, expected_mdd.size()), expected_mdd);
}

TEST_F(PointCacheTest, MalformedPc2IsRefusedNamingTheFile) {
  ExpectRefused("short-header.pc2", std::string("POINTCACHE2\0\1\0", 14), "header");
  ExpectRefused("signature.pc2",
                "POINTCACHE3" + Pc2Bytes(1, 2, kZero, kOne, 2, kPositionBits).substr(11),
                "signature");
  ExpectRefused("version.pc2", Pc2Bytes(2, 2, kZero, kOne, 2, kPositionBits), "version 2");
  ExpectRefused("zero.pc2", Pc2Bytes(1, 0, kZero, kOne, 2, {}), "positive");
  ExpectRefused("negative.pc2", Pc2Bytes(1, 2, kZero, kOne, -1, {}), "positive");
  ExpectRefused("overflow.pc2", Pc2Bytes(1, 0x7fffffff, kZero, kOne, 0x7fffffff, {}), "overflow");
  // Counts that fit but describe far more than the file holds: refused before allocating.
  ExpectRefused("huge.pc2", Pc2Bytes(1, 1000000, kZero, kOne, 1000000, {}), "shorter");
  std::vector<uint32_t> shorter(kPositionBits.begin(), kPositionBits.end() - 1);
  ExpectRefused("short.pc2", Pc2Bytes(1, 2, kZero, kOne, 2, shorter), "shorter");
  std::vector<uint32_t> longer = kPositionBits;
  longer.push_back(kOne);
  ExpectRefused("long.pc2", Pc2Bytes(1, 2, kZero, kOne, 2, longer), "longer");
  std::vector<uint32_t> nan = kPositionBits;
  nan[7] = kNaN;
  ExpectRefused("nan.pc2", Pc2Bytes(1, 2, kZero, kOne, 2, nan), "frame 1, point 0");
  std::vector<uint32_t> inf = kPositionBits;
  inf[3] = kInf;
  ExpectRefused("inf.pc2", Pc2Bytes(1, 2, kZero, kOne, 2, inf), "frame 0, point 1");
  ExpectRefused("inf-start.pc2", Pc2Bytes(1, 2, kInf, kOne, 2, kPositionBits), "start frame");
  ExpectRefused("nan-rate.pc2", Pc2Bytes(1, 2, kZero, kNaN, 2, kPositionBits), "sample rate");
}

TEST_F(PointCacheTest, MalformedMddIsRefusedNamingTheFile) {
  ExpectRefused("short-header.mdd", std::string("\0\0\0\2", 4), "header");
  ExpectRefused("zero.mdd", MddBytes(0, 2, {}, {}), "positive");
  ExpectRefused("negative.mdd", MddBytes(2, -5, {kZero, kOne}, {}), "positive");
  ExpectRefused("overflow.mdd", MddBytes(0x7fffffff, 0x7fffffff, {}, {}), "overflow");
  std::vector<uint32_t> shorter(kPositionBits.begin(), kPositionBits.end() - 1);
  ExpectRefused("short.mdd", MddBytes(2, 2, {kZero, kOne}, shorter), "shorter");
  std::vector<uint32_t> longer = kPositionBits;
  longer.push_back(kOne);
  ExpectRefused("long.mdd", MddBytes(2, 2, {kZero, kOne}, longer), "longer");
  ExpectRefused("nan-time.mdd", MddBytes(2, 2, {kZero, kNaN}, kPositionBits), "time of frame 1");
  std::vector<uint32_t> nan = kPositionBits;
  nan[11] = kNaN;
  ExpectRefused("nan.mdd", MddBytes(2, 2, {kZero, kOne}, nan), "frame 1, point 1");
}

TEST_F(PointCacheTest, PointCountMustMatchTheBaseMesh) {
  AnimatedMesh square = test::TwoTriangleAnimation();  // 4 vertices
  const std::string mesh = dir_.Sub("square.obj");
  ASSERT_TRUE(WriteMeshFile(square, 0, mesh, MeshFormat::kObj).ok());
  const std::string cache = dir_.Sub("two.pc2");
  test::WriteFile(cache, Pc2Bytes(1, 2, kZero, kOne, 2, kPositionBits));
  const auto read = ReadPointCache(cache, mesh);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.status().code(), StatusCode::kInvalidArgument);
  const std::string& message = read.status().message();
  EXPECT_NE(message.find(cache + " has 2 points"), std::string::npos) << message;
  EXPECT_NE(message.find(mesh + " has 4 vertices"), std::string::npos) << message;
}

TEST_F(PointCacheTest, MissingFilesAreIoErrors) {
  EXPECT_EQ(ReadPointCache(dir_.Sub("none.pc2"), mesh_path_).status().code(), StatusCode::kIoError);
  const std::string cache = dir_.Sub("ok.mdd");
  test::WriteFile(cache, MddBytes(2, 2, {kZero, kOne}, kPositionBits));
  EXPECT_EQ(ReadPointCache(cache, dir_.Sub("none.obj")).status().code(), StatusCode::kIoError);
}

TEST_F(PointCacheTest, WriterLeavesNothingBehindOnErrorAndRefusesExistingFiles) {
  const std::string sub = dir_.Sub("out");
  test::WriteFile(sub + "/keep.txt", "x");
  const std::string path = sub + "/c.pc2";
  int calls = 0;
  const FrameProducer failing = [&calls](uint32_t f, float* positions) {
    ++calls;
    for (int i = 0; i < 6; ++i) positions[i] = 1.0f;
    return f == 1 ? Status(StatusCode::kCorruptData, "frame 1 broke") : OkStatus();
  };
  const Status failed = WritePointCache(2, 3, failing, path, PointCacheFormat::kPc2);
  EXPECT_EQ(failed.code(), StatusCode::kCorruptData);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(test::ListDir(sub), std::vector<std::string>{"keep.txt"});

  const FrameProducer nan = [](uint32_t, float* positions) {
    for (int i = 0; i < 6; ++i) positions[i] = std::nanf("");
    return OkStatus();
  };
  EXPECT_EQ(WritePointCache(2, 3, nan, path, PointCacheFormat::kMdd).code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(test::ListDir(sub), std::vector<std::string>{"keep.txt"});

  const AnimatedMesh animation = test::TwoTriangleAnimation();
  ASSERT_TRUE(WritePointCache(animation, path, PointCacheFormat::kPc2).ok());
  EXPECT_EQ(WritePointCache(animation, path, PointCacheFormat::kPc2).code(), StatusCode::kIoError);
  EXPECT_TRUE(WritePointCache(animation, path, PointCacheFormat::kMdd, true).ok());
  EXPECT_EQ(test::ListDir(sub), (std::vector<std::string>{"c.pc2", "keep.txt"}));
  EXPECT_EQ(WritePointCache(animation, sub, PointCacheFormat::kPc2, true).code(),
            StatusCode::kIoError);
}

TEST(PointCacheFormatTest, NamesParseBack) {
  for (PointCacheFormat format : {PointCacheFormat::kPc2, PointCacheFormat::kMdd}) {
    const auto parsed = ParsePointCacheFormat(PointCacheFormatName(format));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(parsed.value(), format);
  }
  EXPECT_FALSE(ParsePointCacheFormat("obj").ok());
  EXPECT_EQ(PointCacheFormatForPath("a/b.c/x.MDD").value(), PointCacheFormat::kMdd);
  EXPECT_FALSE(PointCacheFormatForPath("a/b.pc2/x").ok());
}

}  // namespace
}  // namespace ddc::mesh
