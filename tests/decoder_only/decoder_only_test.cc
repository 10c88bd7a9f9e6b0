// SPDX-License-Identifier: Apache-2.0
// Decodes every golden stream through the decoder-only library: the same positions as the
// full library's golden test accepts, from a program that links nothing of the encoder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ddcodec/decoder.h"

namespace {

std::vector<uint8_t> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

nlohmann::json Expected() {
  std::ifstream in(std::string(DDC_GOLDEN_DIR) + "expected_codec.json");
  return nlohmann::json::parse(in);
}

TEST(DecoderOnlyLibraryTest, DecodesEveryGoldenStreamToItsReference) {
  const nlohmann::json expected = Expected();
  ASSERT_FALSE(expected.empty());
  for (const auto& [name, e] : expected.items()) {
    SCOPED_TRACE(name);
    const std::vector<uint8_t> bytes = ReadBytes(DDC_GOLDEN_DIR + name + ".ddm");
    ASSERT_EQ(bytes.size(), e["size"].get<size_t>());
    const ddc::Result<ddc::AnimatedMesh> decoded = ddc::Decode(bytes.data(), bytes.size());
    ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
    const std::vector<uint8_t> ref_bytes = ReadBytes(DDC_GOLDEN_DIR + name + ".ref.f32");
    ASSERT_EQ(ref_bytes.size(), decoded.value().positions.size() * sizeof(float));
    std::vector<float> ref(decoded.value().positions.size());
    std::memcpy(ref.data(), ref_bytes.data(), ref_bytes.size());
    double max_abs = 0;
    for (size_t i = 0; i < ref.size(); ++i) {
      max_abs = std::max(max_abs, std::abs(double{decoded.value().positions[i]} - ref[i]));
    }
    EXPECT_LE(max_abs, e["max_abs_error"].get<double>());
  }
}

TEST(DecoderOnlyLibraryTest, FrameDecoderAndStreamInfoWork) {
  const std::vector<uint8_t> bytes = ReadBytes(std::string(DDC_GOLDEN_DIR) + "tube_dd.ddm");
  const ddc::Result<ddc::StreamInfo> info = ddc::PeekStreamInfo(bytes.data(), bytes.size());
  ASSERT_TRUE(info.ok()) << info.status().ToString();
  EXPECT_EQ(info.value().laplacian, ddc::LaplacianKind::kDd);
  ddc::Result<ddc::FrameDecoder> frames = ddc::FrameDecoder::Open(bytes.data(), bytes.size());
  ASSERT_TRUE(frames.ok()) << frames.status().ToString();
  EXPECT_EQ(frames.value().num_frames(), info.value().num_frames);
  const ddc::Result<ddc::AnimatedMesh> whole = ddc::Decode(bytes.data(), bytes.size());
  ASSERT_TRUE(whole.ok());
  const ddc::Result<ddc::AnimatedMesh> last = frames.value().Frames(info.value().num_frames - 1, 1);
  ASSERT_TRUE(last.ok()) << last.status().ToString();
  const size_t frame_floats = size_t{3} * info.value().num_vertices;
  EXPECT_TRUE(std::equal(last.value().positions.begin(), last.value().positions.end(),
                         whole.value().positions.end() - frame_floats));
}

TEST(DecoderOnlyLibraryTest, RejectsGarbageWithAStatus) {
  const std::vector<uint8_t> garbage(64, 0xAB);
  const ddc::Result<ddc::AnimatedMesh> decoded = ddc::Decode(garbage.data(), garbage.size());
  ASSERT_FALSE(decoded.ok());
  EXPECT_EQ(decoded.status().code(), ddc::StatusCode::kCorruptData);
}

}  // namespace
