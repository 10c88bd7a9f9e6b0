// SPDX-License-Identifier: Apache-2.0
// Hostile input for the whole decoder (meshoptimizer's decodeVertexMemorySafe, zstd's
// RejectExtraBytes): every truncation, trailing bytes and flipped bits fail cleanly.
#include <gtest/gtest.h>

#include <random>

#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "ddcodec/procedural.h"

namespace ddc {
namespace {

std::vector<uint8_t> EncodeOrDie(ProceduralKind kind, LaplacianKind laplacian) {
  ProceduralOptions p;
  p.frames = 6;
  p.resolution = 4;
  Result<AnimatedMesh> animation = MakeProceduralAnimation(kind, p);
  EXPECT_TRUE(animation.ok());
  EncoderOptions options;
  options.laplacian = laplacian;
  options.basis_size = 4;
  Result<EncodedStream> stream = Encode(animation.value(), options);
  EXPECT_TRUE(stream.ok()) << stream.status().ToString();
  return std::move(stream).value().bytes;
}

TEST(DecodeRobustnessTest, EveryTruncationAndTrailingByteIsRejected) {
  for (LaplacianKind kind : {LaplacianKind::kDd, LaplacianKind::kMeanValueAverage}) {
    const std::vector<uint8_t> stream = EncodeOrDie(ProceduralKind::kTube, kind);
    for (size_t n = 0; n < stream.size(); ++n) {
      std::vector<uint8_t> prefix(stream.begin(),
                                  stream.begin() + n);  // fresh: ASan sees overreads
      ASSERT_FALSE(Decode(prefix.data(), prefix.size()).ok()) << n << "-byte prefix decoded";
    }
    std::vector<uint8_t> padded = stream;
    padded.push_back(0);
    EXPECT_EQ(Decode(padded.data(), padded.size()).status().code(), StatusCode::kCorruptData);
  }
}

TEST(DecodeRobustnessTest, FlippedBitsAreRejectedWithoutCrashing) {
  const std::vector<uint8_t> stream =
      EncodeOrDie(ProceduralKind::kTwoComponent, LaplacianKind::kDd);
  std::mt19937 rng(99);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> damaged = stream;
    const size_t bit = rng() % (damaged.size() * 8);
    damaged[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    EXPECT_FALSE(Decode(damaged.data(), damaged.size()).ok()) << "bit " << bit;
  }
}

TEST(DecodeRobustnessTest, RandomBytesAreRejected) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<uint8_t> junk(rng() % 512);
    for (uint8_t& b : junk) b = static_cast<uint8_t>(rng());
    EXPECT_FALSE(Decode(junk.data(), junk.size()).ok());
  }
  EXPECT_FALSE(Decode(nullptr, 0).ok());
}

}  // namespace
}  // namespace ddc
