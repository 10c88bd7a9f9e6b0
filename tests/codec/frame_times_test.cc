// SPDX-License-Identifier: Apache-2.0
// Frame times through the stream (format version 5): uniform times are stored as a start and
// a step, others as a list; Decode, FrameDecoder and ReadStreamFrameTimes return them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "ddcodec/procedural.h"

namespace ddc {
namespace {

AnimatedMesh Tube(uint32_t frames) {
  ProceduralOptions options;
  options.frames = frames;
  options.resolution = 4;
  return MakeProceduralAnimation(ProceduralKind::kTube, options).value();
}

EncoderOptions Small(uint32_t frames = 2) {
  EncoderOptions options;
  options.basis_size = std::min(4u, 3 * frames);
  options.threads = 1;
  return options;
}

struct Encoded {
  std::vector<uint8_t> bytes;
  std::vector<double> times;  // as decoded
};

Encoded EncodeAndDecode(const AnimatedMesh& animation) {
  const Result<EncodedStream> stream = Encode(animation, Small(animation.num_frames));
  EXPECT_TRUE(stream.ok()) << stream.status().ToString();
  if (!stream.ok()) return {};
  const std::vector<uint8_t>& bytes = stream.value().bytes;
  const Result<AnimatedMesh> decoded = Decode(bytes.data(), bytes.size());
  EXPECT_TRUE(decoded.ok()) << decoded.status().ToString();
  const Result<std::vector<double>> read = ReadStreamFrameTimes(bytes.data(), bytes.size());
  EXPECT_TRUE(read.ok()) << read.status().ToString();
  if (decoded.ok() && read.ok()) EXPECT_EQ(read.value(), decoded.value().frame_times);
  return {bytes, decoded.ok() ? decoded.value().frame_times : std::vector<double>{}};
}

void ExpectNear(const std::vector<double>& got, const std::vector<double>& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t f = 0; f < want.size(); ++f) EXPECT_NEAR(got[f], want[f], tol) << "frame " << f;
}

TEST(FrameTimesTest, NoTimesInNoTimesOut) {
  const Encoded e = EncodeAndDecode(Tube(6));
  EXPECT_TRUE(e.times.empty());
}

TEST(FrameTimesTest, UniformTimesAreStoredAsStartAndStep) {
  AnimatedMesh timed = Tube(60);
  for (uint32_t f = 0; f < 60; ++f) timed.frame_times.push_back(2.0 + f / 30.0);
  const Encoded e = EncodeAndDecode(timed);
  ExpectNear(e.times, timed.frame_times, 1e-12);
  // Start and step cost the same for any F: far less than a list of 60 doubles.
  const Encoded plain = EncodeAndDecode(Tube(60));
  EXPECT_LT(e.bytes.size(), plain.bytes.size() + 48);
}

TEST(FrameTimesTest, Float32TimesStayWithinFloat32Rounding) {
  // MDD stores float32 times: uniform only up to float32 rounding, which the uniform form
  // reproduces to within that rounding.
  AnimatedMesh timed = Tube(40);
  for (uint32_t f = 0; f < 40; ++f) timed.frame_times.push_back(static_cast<float>(100 + f / 24.0));
  const Encoded e = EncodeAndDecode(timed);
  ASSERT_EQ(e.times.size(), 40u);
  for (uint32_t f = 0; f < 40; ++f) {
    EXPECT_LE(std::abs(e.times[f] - timed.frame_times[f]), 0x1p-23 * timed.frame_times[f]) << f;
  }
}

TEST(FrameTimesTest, IrregularTimesAreStoredExactly) {
  AnimatedMesh timed = Tube(9);
  for (uint32_t f = 0; f < 9; ++f) timed.frame_times.push_back(-0.5 + 0.01 * f * f + 1e-7 * f);
  EXPECT_EQ(EncodeAndDecode(timed).times, timed.frame_times);
  AnimatedMesh single = Tube(1);
  single.frame_times = {3.25};
  EXPECT_EQ(EncodeAndDecode(single).times, single.frame_times);
}

TEST(FrameTimesTest, FrameDecoderAndRangesGiveTheirTimes) {
  AnimatedMesh timed = Tube(8);
  for (uint32_t f = 0; f < 8; ++f) timed.frame_times.push_back(f * f * 0.125);
  const Encoded e = EncodeAndDecode(timed);
  const Result<FrameDecoder> decoder = FrameDecoder::Open(e.bytes.data(), e.bytes.size());
  ASSERT_TRUE(decoder.ok()) << decoder.status().ToString();
  EXPECT_EQ(decoder.value().frame_times(), timed.frame_times);
  const Result<AnimatedMesh> range = decoder.value().Frames(3, 2);
  ASSERT_TRUE(range.ok());
  EXPECT_EQ(range.value().frame_times, (std::vector<double>{9 * 0.125, 16 * 0.125}));
  const Result<AnimatedMesh> decoded = DecodeFrames(e.bytes.data(), e.bytes.size(), 7, 1);
  ASSERT_TRUE(decoded.ok());
  EXPECT_EQ(decoded.value().frame_times, (std::vector<double>{49 * 0.125}));
  // The times are not options: ReadStreamMetadata leaves them out.
  const auto metadata = ReadStreamMetadata(e.bytes.data(), e.bytes.size());
  ASSERT_TRUE(metadata.ok());
  for (const auto& [key, value] : metadata.value()) EXPECT_NE(key, "frame_times");
}

TEST(FrameTimesTest, TheEncoderRefusesTimesTheDecoderWould) {
  AnimatedMesh timed = Tube(3);
  for (const std::vector<double>& times : std::vector<std::vector<double>>{
           {0, 1}, {0, 1, 1}, {0, 2, 1}, {0, NAN, 2}, {0, 1, INFINITY}}) {
    timed.frame_times = times;
    const Status refused = Encode(timed, Small()).status();
    EXPECT_EQ(refused.code(), StatusCode::kInvalidArgument) << refused.ToString();
  }
}

}  // namespace
}  // namespace ddc
