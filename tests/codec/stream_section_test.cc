// SPDX-License-Identifier: Apache-2.0
// EncodeStats sections: every kind lists its sections once each, in the order of the
// StreamSection values, and the names ddenc prints (text and JSON) stay as they are.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ddcodec/encoder.h"
#include "ddcodec/options.h"
#include "ddcodec/procedural.h"

namespace ddc {
namespace {

TEST(StreamSectionTest, NamesArePinned) {
  EXPECT_STREQ(StreamSectionName(StreamSection::kConnectivity), "connectivity");
  EXPECT_STREQ(StreamSectionName(StreamSection::kMean), "mean");
  EXPECT_STREQ(StreamSectionName(StreamSection::kBasis), "basis");
  EXPECT_STREQ(StreamSectionName(StreamSection::kWeights), "weights");
  EXPECT_STREQ(StreamSectionName(StreamSection::kAverageFrame), "average_frame");
  EXPECT_STREQ(StreamSectionName(StreamSection::kAnchors), "anchors");
  EXPECT_STREQ(StreamSectionName(StreamSection::kDeltas), "deltas");
  EXPECT_STREQ(StreamSectionName(StreamSection::kMetadata), "metadata");
  EXPECT_STREQ(StreamSectionName(StreamSection::kContainer), "container");
  EXPECT_STREQ(StreamSectionName(static_cast<StreamSection>(99)), "unknown");
}

std::vector<StreamSection> SectionsOf(LaplacianKind laplacian) {
  ProceduralOptions p;
  p.frames = 6;
  p.resolution = 4;
  Result<AnimatedMesh> animation = MakeProceduralAnimation(ProceduralKind::kTube, p);
  EXPECT_TRUE(animation.ok());
  EncoderOptions options;
  options.laplacian = laplacian;
  options.basis_size = 3;
  const Result<EncodedStream> stream = Encode(animation.value(), options);
  EXPECT_TRUE(stream.ok()) << stream.status().ToString();
  std::vector<StreamSection> ids;
  uint64_t bytes = 0;
  for (const SectionSize& s : stream.value().stats.sections) {
    ids.push_back(s.id);
    bytes += s.bytes;
  }
  EXPECT_EQ(bytes, stream.value().stats.total_bytes);
  return ids;
}

TEST(StreamSectionTest, EachKindListsItsSectionsInOrder) {
  using S = StreamSection;
  EXPECT_EQ(SectionsOf(LaplacianKind::kDd),
            (std::vector<S>{S::kConnectivity, S::kMean, S::kBasis, S::kWeights, S::kAnchors,
                            S::kDeltas, S::kMetadata, S::kContainer}));
  EXPECT_EQ(SectionsOf(LaplacianKind::kCotanAverage),
            (std::vector<S>{S::kConnectivity, S::kMean, S::kBasis, S::kAverageFrame, S::kAnchors,
                            S::kDeltas, S::kMetadata, S::kContainer}));
  EXPECT_EQ(SectionsOf(LaplacianKind::kTutte),
            (std::vector<S>{S::kConnectivity, S::kMean, S::kBasis, S::kAnchors, S::kDeltas,
                            S::kMetadata, S::kContainer}));
}

}  // namespace
}  // namespace ddc
