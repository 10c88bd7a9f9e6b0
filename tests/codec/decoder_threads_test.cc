// SPDX-License-Identifier: Apache-2.0
// DecoderOptions::threads: the decoded frames are bit-identical for one and two threads, on
// every procedural kind and on the shared sequences (skipped visibly when absent). The meshes
// and bases are big enough for the decoder to use its threads, and span several of the
// solve's column blocks and of the synthesis's vertex tiles.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "ddcodec/procedural.h"
#include "tests/support/test_paths.h"

namespace ddc {
namespace {

std::vector<uint8_t> EncodeWithBasis(const AnimatedMesh& animation, uint32_t basis_size) {
  EncoderOptions options;
  options.basis_size = basis_size;
  const Result<EncodedStream> stream = Encode(animation, options);
  EXPECT_TRUE(stream.ok()) << stream.status().ToString();
  return stream.ok() ? stream.value().bytes : std::vector<uint8_t>();
}

void ExpectSameFramesForOneAndTwoThreads(const std::vector<uint8_t>& bytes) {
  const Result<AnimatedMesh> one = Decode(bytes.data(), bytes.size(), {}, DecoderOptions{1});
  const Result<AnimatedMesh> two = Decode(bytes.data(), bytes.size(), {}, DecoderOptions{2});
  ASSERT_TRUE(one.ok()) << one.status().ToString();
  ASSERT_TRUE(two.ok()) << two.status().ToString();
  EXPECT_EQ(one.value().positions, two.value().positions);
  // Frame by frame (dddec's path) agrees with the whole decode too.
  const FrameDecoder decoder =
      FrameDecoder::Open(bytes.data(), bytes.size(), {}, DecoderOptions{2}).value();
  const size_t per_frame = size_t{decoder.num_vertices()} * 3;
  std::vector<float> frame(per_frame);
  for (uint32_t f = 0; f < decoder.num_frames(); f += 7) {
    ASSERT_TRUE(decoder.DecodeFrames(f, 1, frame.data()).ok());
    EXPECT_TRUE(std::equal(frame.begin(), frame.end(), one.value().frame(f))) << "frame " << f;
  }
}

TEST(DecoderThreadsTest, ProceduralKindsDecodeBitIdenticallyWithOneAndTwoThreads) {
  for (ProceduralKind kind : {ProceduralKind::kTube, ProceduralKind::kCloth,
                              ProceduralKind::kTwoComponent, ProceduralKind::kSphere}) {
    SCOPED_TRACE(static_cast<int>(kind));
    ProceduralOptions procedural;
    procedural.frames = 24;
    procedural.resolution = kind == ProceduralKind::kSphere ? 26 : 80;
    const AnimatedMesh animation = MakeProceduralAnimation(kind, procedural).value();
    // Enough work for the decoder to use its threads (codec/decoder.cc), and several tiles.
    ASSERT_GT(animation.num_vertices, 6000u);
    ExpectSameFramesForOneAndTwoThreads(EncodeWithBasis(animation, 19));  // 3 column blocks
  }
}

TEST(DecoderThreadsTest, SharedSequencesDecodeBitIdenticallyWithOneAndTwoThreads) {
  for (const char* name : {"chickenCrossing", "samba"}) {
    SCOPED_TRACE(name);
    const auto dir = ddc::testing::UnpackedSequenceDir(name);
    if (!dir) GTEST_SKIP() << ddc::testing::MissingSequenceMessage(name);
    const auto read = ReadAnimationFolder(*dir);
    ASSERT_TRUE(read.ok()) << read.status().ToString();
    AnimatedMesh animation = read.value().animation;
    animation.num_frames = std::min<uint32_t>(animation.num_frames, 40);
    animation.positions.resize(size_t{animation.num_frames} * animation.num_vertices * 3);
    if (!animation.frame_names.empty()) animation.frame_names.resize(animation.num_frames);
    ExpectSameFramesForOneAndTwoThreads(EncodeWithBasis(animation, 30));
  }
}

}  // namespace
}  // namespace ddc
