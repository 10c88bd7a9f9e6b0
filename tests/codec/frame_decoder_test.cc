// SPDX-License-Identifier: Apache-2.0
// FrameDecoder: one solve, frames on demand, identical to Decode, safe to share across threads.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "ddcodec/procedural.h"

namespace ddc {
namespace {

std::vector<uint8_t> EncodedCloth() {
  ProceduralOptions procedural;
  procedural.frames = 21;
  procedural.seed = 11;
  const AnimatedMesh animation =
      MakeProceduralAnimation(ProceduralKind::kCloth, procedural).value();
  EncoderOptions options;
  options.basis_size = 8;
  const Result<EncodedStream> stream = Encode(animation, options);
  EXPECT_TRUE(stream.ok()) << stream.status().ToString();
  return stream.ok() ? stream.value().bytes : std::vector<uint8_t>();
}

TEST(FrameDecoderTest, FramesEqualTheWholeDecodeFrameByFrame) {
  const std::vector<uint8_t> bytes = EncodedCloth();
  const Result<AnimatedMesh> whole = Decode(bytes.data(), bytes.size());
  ASSERT_TRUE(whole.ok()) << whole.status().ToString();
  const Result<FrameDecoder> decoder = FrameDecoder::Open(bytes.data(), bytes.size());
  ASSERT_TRUE(decoder.ok()) << decoder.status().ToString();
  const FrameDecoder& d = decoder.value();
  EXPECT_EQ(d.num_vertices(), whole.value().num_vertices);
  EXPECT_EQ(d.num_frames(), whole.value().num_frames);
  EXPECT_EQ(d.triangles(), whole.value().triangles);
  EXPECT_EQ(d.frame_names(), whole.value().frame_names);
  const size_t per_frame = size_t{d.num_vertices()} * 3;
  std::vector<float> frame(per_frame);
  for (uint32_t f = 0; f < d.num_frames(); f += 5) {
    ASSERT_TRUE(d.DecodeFrames(f, 1, frame.data()).ok());
    EXPECT_TRUE(std::equal(frame.begin(), frame.end(), whole.value().frame(f))) << "frame " << f;
  }
  const Result<AnimatedMesh> middle = d.Frames(3, 17);
  ASSERT_TRUE(middle.ok());
  EXPECT_EQ(middle.value().num_frames, 17u);
  EXPECT_TRUE(std::equal(middle.value().positions.begin(), middle.value().positions.end(),
                         whole.value().frame(3)));
}

TEST(FrameDecoderTest, RejectsRangesOutsideTheStreamAndNullOutput) {
  const std::vector<uint8_t> bytes = EncodedCloth();
  const FrameDecoder d = FrameDecoder::Open(bytes.data(), bytes.size()).value();
  std::vector<float> frame(size_t{d.num_vertices()} * 3);
  EXPECT_EQ(d.DecodeFrames(d.num_frames(), 1, frame.data()).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(d.DecodeFrames(0, 0, frame.data()).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(d.DecodeFrames(1, d.num_frames(), frame.data()).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(d.DecodeFrames(0, 1, nullptr).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(d.Frames(2, 0xFFFFFFFFu).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(DecodeFrames(bytes.data(), bytes.size(), d.num_frames(), 1).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(FrameDecoderTest, OpenFailsLikeDecodeOnDamagedStreams) {
  std::vector<uint8_t> bytes = EncodedCloth();
  bytes[bytes.size() / 2] ^= 0x20;
  const Result<AnimatedMesh> decoded = Decode(bytes.data(), bytes.size());
  const Result<FrameDecoder> opened = FrameDecoder::Open(bytes.data(), bytes.size());
  ASSERT_FALSE(decoded.ok());
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.status().code(), decoded.status().code());
  EXPECT_EQ(FrameDecoder::Open(bytes.data(), 10).status().code(), StatusCode::kTruncated);
}

TEST(FrameDecoderTest, ConcurrentCallsOnSharedCopiesAgree) {
  const std::vector<uint8_t> bytes = EncodedCloth();
  const FrameDecoder d = FrameDecoder::Open(bytes.data(), bytes.size()).value();
  const FrameDecoder copy = d;  // shares the model
  const size_t per_frame = size_t{d.num_vertices()} * 3;
  std::vector<float> a(per_frame * d.num_frames()), b(per_frame * d.num_frames());
  std::thread worker([&] {
    for (uint32_t f = 0; f < copy.num_frames(); ++f)
      ASSERT_TRUE(copy.DecodeFrames(f, 1, b.data() + f * per_frame).ok());
  });
  for (uint32_t f = 0; f < d.num_frames(); ++f)
    ASSERT_TRUE(d.DecodeFrames(f, 1, a.data() + f * per_frame).ok());
  worker.join();
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace ddc
