// SPDX-License-Identifier: Apache-2.0
// Golden streams of every format version that carries an animation (2 to 6): the decoder still
// reads them, to the same integers (symbol-layer hash) and within tolerance of the reference
// positions; the encoder writes the newest version's symbols again on this build's reference
// platform.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "codec/stream_decoder.h"
#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "tests/codec/golden_streams.h"
#include "tests/support/test_paths.h"

namespace ddc {
namespace {

std::vector<uint8_t> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The newest golden directory: what the encoder writes today.
constexpr const char* kCurrentGoldenVersion = "v6";

std::string GoldenDir(const std::string& version) {
  return ddc::testing::TestDataDir() + "/golden/" + version + "/";
}

nlohmann::json ReadExpected(const std::string& dir) {
  std::ifstream in(dir + "expected_codec.json");
  EXPECT_TRUE(in) << "missing " << dir << "expected_codec.json";
  return in ? nlohmann::json::parse(in) : nlohmann::json::object();
}

class CodecGoldenTest : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    dir_ = GoldenDir(GetParam());
    expected_ = ReadExpected(dir_);
    ASSERT_FALSE(expected_.empty());
  }
  std::string dir_;
  nlohmann::json expected_;
};

TEST_P(CodecGoldenTest, EveryGoldenStreamDecodesToItsSymbolsAndReference) {
  // Older directories hold the streams of their day (version 4 added tube_dd_vertex_order,
  // version 5 the two with frame times, version 6 the two with attributes).
  if (std::string(GetParam()) == kCurrentGoldenVersion) {
    ASSERT_EQ(expected_.size(), ddc::testing::CodecGoldenStreams().size());
  }
  for (const auto& [name, e] : expected_.items()) {
    SCOPED_TRACE(name);
    const std::vector<uint8_t> bytes = ReadBytes(dir_ + name + ".ddm");
    ASSERT_EQ(bytes.size(), e["size"].get<size_t>());
    const auto symbols = codec::DecodeSymbols(bytes.data(), bytes.size(), {});
    ASSERT_TRUE(symbols.ok()) << symbols.status().ToString();
    EXPECT_EQ(codec::SymbolLayerHash(symbols.value()),
              std::stoull(e["symbol_hash"].get<std::string>(), nullptr, 16));

    const auto decoded = Decode(bytes.data(), bytes.size());
    ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
    const std::vector<uint8_t> ref_bytes = ReadBytes(dir_ + name + ".ref.f32");
    ASSERT_EQ(ref_bytes.size(), decoded.value().positions.size() * sizeof(float));
    std::vector<float> ref(decoded.value().positions.size());
    std::memcpy(ref.data(), ref_bytes.data(), ref_bytes.size());
    double max_abs = 0, sum_sq = 0;
    for (size_t i = 0; i < ref.size(); ++i) {
      const double d = std::abs(double{decoded.value().positions[i]} - ref[i]);
      max_abs = std::max(max_abs, d);
      sum_sq += d * d;
    }
    EXPECT_LE(max_abs, e["max_abs_error"].get<double>());
    // Times are float64 on the wire and computed in one way: equal, not within a tolerance.
    const std::vector<double> times = e.contains("frame_times")
                                          ? e["frame_times"].get<std::vector<double>>()
                                          : std::vector<double>{};
    EXPECT_EQ(decoded.value().frame_times, times);
    const MeshAttributes& a = decoded.value().attributes;
    if (e.contains("attributes")) {
      const auto& want = e["attributes"];
      EXPECT_EQ(a.polygon_sizes.size(), want["polygons"].get<size_t>());
      EXPECT_EQ(a.texcoords.size() / 2, want["texcoords"].get<size_t>());
      EXPECT_EQ(a.color_channels, want["color_channels"].get<uint32_t>());
      EXPECT_EQ(a.group_names.size(), want["groups"].get<size_t>());
      EXPECT_EQ(a.material_names.size(), want["materials"].get<size_t>());
    } else {
      EXPECT_TRUE(a.empty());
    }
    EXPECT_LE(std::sqrt(sum_sq / static_cast<double>(ref.size())), e["rmse"].get<double>());
  }
}

TEST_P(CodecGoldenTest, EveryStrictPrefixAndFlippedByteOfAGoldenStreamIsRejected) {
  const std::vector<uint8_t> bytes = ReadBytes(dir_ + "tube_dd.ddm");
  ASSERT_FALSE(bytes.empty());
  for (size_t n = 0; n < bytes.size(); ++n) {
    std::vector<uint8_t> prefix(bytes.begin(), bytes.begin() + n);
    ASSERT_FALSE(Decode(prefix.data(), prefix.size()).ok()) << n << "-byte prefix";
  }
  for (size_t i = 0; i < bytes.size(); ++i) {
    std::vector<uint8_t> damaged = bytes;
    damaged[i] ^= 0x10;
    ASSERT_FALSE(Decode(damaged.data(), damaged.size()).ok()) << "byte " << i;
  }
}

TEST(CodecGoldenEncoderTest, SymbolLayerIsReproducedByTheEncoder) {
  // The entropy-coded integers depend on floating-point PCA and fits, so only a build that
  // computes them identically reproduces them; the symbols (not the metadata, which holds
  // the library version) must then match. Older versions' symbols are history.
  const nlohmann::json expected = ReadExpected(GoldenDir(kCurrentGoldenVersion));
  ASSERT_EQ(expected.size(), ddc::testing::CodecGoldenStreams().size());
  for (const auto& golden : ddc::testing::CodecGoldenStreams()) {
    SCOPED_TRACE(golden.name);
    const auto stream = Encode(golden.animation(), golden.options);
    ASSERT_TRUE(stream.ok()) << stream.status().ToString();
    const auto symbols =
        codec::DecodeSymbols(stream.value().bytes.data(), stream.value().bytes.size(), {});
    ASSERT_TRUE(symbols.ok());
    const auto& e = expected[golden.name];
    if (codec::SymbolLayerHash(symbols.value()) !=
        std::stoull(e["symbol_hash"].get<std::string>(), nullptr, 16)) {
      ADD_FAILURE() << "re-encoding gives other symbols: the encoder changed (or this platform's "
                       "floating point differs from the golden files' machine)";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(FormatVersions, CodecGoldenTest,
                         ::testing::Values("v2", "v3", "v4", "v5", "v6"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           return std::string(info.param);
                         });

}  // namespace
}  // namespace ddc
