// SPDX-License-Identifier: Apache-2.0
// InspectStream: the chunk table agrees with the encoder's section sizes and the stream's
// length; damaged or truncated streams fail as ReadStreamMetadata does. ReadStreamMetadata and
// ReadStreamFrameNames split the metadata chunk into the options and the frame names.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <string>

#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "ddcodec/inspect.h"
#include "ddcodec/procedural.h"

namespace ddc {
namespace {

EncodedStream EncodeOrDie(LaplacianKind laplacian, uint32_t frames = 6, uint32_t resolution = 4) {
  ProceduralOptions p;
  p.frames = frames;
  p.resolution = resolution;
  Result<AnimatedMesh> animation = MakeProceduralAnimation(ProceduralKind::kTube, p);
  EXPECT_TRUE(animation.ok());
  EncoderOptions options;
  options.laplacian = laplacian;
  options.basis_size = 4;
  Result<EncodedStream> stream = Encode(animation.value(), options);
  EXPECT_TRUE(stream.ok()) << stream.status().ToString();
  return std::move(stream).value();
}

std::map<std::string, uint64_t> SectionBytes(const EncodeStats& stats) {
  std::map<std::string, uint64_t> out;
  for (const SectionSize& s : stats.sections) out[StreamSectionName(s.id)] = s.bytes;
  return out;
}

TEST(StreamInspectTest, MetadataHoldsTheOptionsAndTheFrameNamesComeApart) {
  ProceduralOptions p;
  p.frames = 5;
  p.resolution = 4;
  Result<AnimatedMesh> animation = MakeProceduralAnimation(ProceduralKind::kTube, p);
  ASSERT_TRUE(animation.ok());
  AnimatedMesh mesh = std::move(animation).value();
  for (const bool named : {true, false}) {
    mesh.frame_names.clear();
    if (named) mesh.frame_names = {"walk_1", "walk_2", "walk_3", "walk_4", "walk_10"};
    EncoderOptions options;
    options.basis_size = 3;
    Result<EncodedStream> stream = Encode(mesh, options);
    ASSERT_TRUE(stream.ok()) << stream.status().ToString();
    const std::vector<uint8_t>& bytes = stream.value().bytes;

    const auto metadata = ReadStreamMetadata(bytes.data(), bytes.size());
    ASSERT_TRUE(metadata.ok()) << metadata.status().ToString();
    std::map<std::string, std::string> entries(metadata.value().begin(), metadata.value().end());
    EXPECT_EQ(entries.count("frame_names"), 0u);
    EXPECT_EQ(entries.count("option.laplacian"), 1u) << "the encoder's options are missing";
    const auto names = ReadStreamFrameNames(bytes.data(), bytes.size());
    ASSERT_TRUE(names.ok()) << names.status().ToString();
    EXPECT_EQ(names.value(), mesh.frame_names);
    const auto decoded = Decode(bytes.data(), bytes.size());
    ASSERT_TRUE(decoded.ok());
    EXPECT_EQ(decoded.value().frame_names, names.value());

    // A truncated stream fails both as it fails InspectStream.
    const size_t half = bytes.size() / 2;
    const StatusCode truncated = InspectStream(bytes.data(), half).status().code();
    EXPECT_EQ(ReadStreamMetadata(bytes.data(), half).status().code(), truncated);
    EXPECT_EQ(ReadStreamFrameNames(bytes.data(), half).status().code(), truncated);
  }
}

TEST(StreamInspectTest, ChunkSizesMatchTheEncoderSectionsAndAddUpToTheStream) {
  for (LaplacianKind kind :
       {LaplacianKind::kDd, LaplacianKind::kMeanValueAverage, LaplacianKind::kTutte}) {
    const EncodedStream stream = EncodeOrDie(kind, 12, 6);
    const Result<StreamLayout> layout = InspectStream(stream.bytes.data(), stream.bytes.size());
    ASSERT_TRUE(layout.ok()) << layout.status().ToString();
    const StreamLayout& l = layout.value();
    EXPECT_EQ(l.total_bytes, stream.bytes.size());
    EXPECT_EQ(l.header_bytes, 34u);
    EXPECT_EQ(l.unknown_chunk_bytes, 0u);
    EXPECT_TRUE(l.unknown_chunk_ids.empty());
    uint64_t sum = l.header_bytes + l.end_chunk_bytes;
    uint64_t expected_offset = l.header_bytes;
    std::map<std::string, uint64_t> payload;
    for (const StreamChunk& c : l.chunks) {
      EXPECT_EQ(c.offset, expected_offset) << c.name;  // chunks are contiguous, in order
      EXPECT_EQ(c.total_bytes, c.payload_bytes + 24) << c.name;
      expected_offset += c.total_bytes;
      sum += c.total_bytes;
      EXPECT_EQ(payload.count(c.name), 0u) << c.name << " listed twice";
      payload[c.name] = c.payload_bytes;
      EXPECT_EQ(c.required, c.name != "metadata") << c.name;
    }
    EXPECT_EQ(sum, stream.bytes.size());
    EXPECT_EQ(expected_offset + l.end_chunk_bytes, stream.bytes.size());

    const std::map<std::string, uint64_t> sections = SectionBytes(stream.stats);
    EXPECT_EQ(payload.at("connectivity"), sections.at("connectivity"));
    EXPECT_EQ(payload.at("basis"), sections.at("basis") + sections.at("mean"));
    EXPECT_EQ(payload.at("anchors"), sections.at("anchors"));
    EXPECT_EQ(payload.at("deltas"), sections.at("deltas"));
    EXPECT_EQ(payload.at("metadata"), sections.at("metadata"));
    EXPECT_EQ(payload.count("parameters"), 1u);
    if (kind == LaplacianKind::kDd) {
      EXPECT_EQ(payload.at("laplacian"), sections.at("weights"));
    } else if (kind == LaplacianKind::kMeanValueAverage) {
      EXPECT_EQ(payload.at("laplacian"), sections.at("average_frame"));
    } else {
      EXPECT_EQ(payload.count("laplacian"), 0u);  // Tutte sends no Laplacian data
    }

    const Result<StreamInfo> info = PeekStreamInfo(stream.bytes.data(), stream.bytes.size());
    ASSERT_TRUE(info.ok());
    EXPECT_EQ(l.info.num_vertices, info.value().num_vertices);
    EXPECT_EQ(l.info.num_frames, 12u);
    EXPECT_EQ(l.info.basis_size, 4u);
    EXPECT_EQ(l.info.laplacian, kind);
  }
}

TEST(StreamInspectTest, EveryTruncationAndTrailingByteIsRejected) {
  const EncodedStream stream = EncodeOrDie(LaplacianKind::kDd);
  for (size_t n = 0; n < stream.bytes.size(); ++n) {
    std::vector<uint8_t> prefix(stream.bytes.begin(), stream.bytes.begin() + n);
    const Result<StreamLayout> layout = InspectStream(prefix.data(), prefix.size());
    ASSERT_FALSE(layout.ok()) << n << "-byte prefix inspected";
    ASSERT_EQ(layout.status().code(), StatusCode::kTruncated)
        << n << ": " << layout.status().ToString();
  }
  std::vector<uint8_t> padded = stream.bytes;
  padded.push_back(0);
  EXPECT_EQ(InspectStream(padded.data(), padded.size()).status().code(), StatusCode::kCorruptData);
}

TEST(StreamInspectTest, FlippedBitsFailTheChecksums) {
  const EncodedStream stream = EncodeOrDie(LaplacianKind::kDd);
  std::mt19937 rng(17);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<uint8_t> damaged = stream.bytes;
    const size_t bit = rng() % (damaged.size() * 8);
    damaged[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    EXPECT_FALSE(InspectStream(damaged.data(), damaged.size()).ok()) << "bit " << bit;
  }
}

TEST(StreamInspectTest, RejectsNullDataAndHeadersOverTheLimits) {
  uint8_t byte = 0;
  EXPECT_EQ(InspectStream(nullptr, 5).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(InspectStream(&byte, 0).status().code(), StatusCode::kTruncated);
  const EncodedStream stream = EncodeOrDie(LaplacianKind::kDd);
  DecoderLimits limits;
  limits.max_vertices = 10;
  EXPECT_EQ(InspectStream(stream.bytes.data(), stream.bytes.size(), limits).status().code(),
            StatusCode::kLimitExceeded);
}

}  // namespace
}  // namespace ddc
