// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "bitstream/byte_io.h"
#include "bitstream/container_reader.h"
#include "bitstream/container_shared.h"
#include "bitstream/container_writer.h"
#include "bitstream/metadata_decoder.h"
#include "bitstream/metadata_encoder.h"

namespace ddc::bitstream {
namespace {

constexpr uint32_t kGeometryId = 1;
constexpr uint32_t kMetadataId = 2;
constexpr uint32_t kOptionalId = 0x7000;  // unknown to the reader in these tests

ContainerHeader TestHeader() {
  ContainerHeader h;
  h.flags = 0xA5;
  h.num_vertices = 3030;
  h.num_triangles = 5888;
  h.num_frames = 400;
  h.basis_size = 55;
  return h;
}

std::vector<uint8_t> Payload(size_t n, uint8_t seed) {
  std::vector<uint8_t> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = static_cast<uint8_t>(seed + 7 * i + (i >> 3));
  return p;
}

std::vector<uint8_t> TestStream() {
  ContainerWriter w(TestHeader());
  EXPECT_TRUE(w.AddChunk(kGeometryId, kChunkRequired, Payload(40, 1)).ok());
  EXPECT_TRUE(w.AddChunk(kOptionalId, 0, Payload(9, 2)).ok());
  EXPECT_TRUE(w.AddChunk(kMetadataId, 0, EncodeMetadata({{"units", "m"}})).ok());
  EXPECT_TRUE(w.AddChunk(kGeometryId, kChunkRequired, nullptr, 0).ok());
  return w.Finish();
}

const std::vector<uint32_t> kKnown = {kGeometryId, kMetadataId};

Status Read(const std::vector<uint8_t>& s, const ContainerLimits& limits = {}) {
  return ReadContainer(s.data(), s.size(), limits, kKnown).status();
}

TEST(ContainerTest, RoundTripsHeaderAndChunksAsViewsIntoTheBuffer) {
  const std::vector<uint8_t> stream = TestStream();
  const Result<ContainerView> view = ReadContainer(stream.data(), stream.size(), {}, kKnown);
  ASSERT_TRUE(view.ok()) << view.status().ToString();
  EXPECT_EQ(view.value().header, TestHeader());
  EXPECT_EQ(view.value().header.format_version, kContainerFormatVersion);
  const std::vector<ChunkView>& chunks = view.value().chunks;
  ASSERT_EQ(chunks.size(), 3u);
  EXPECT_EQ(chunks[0].id, kGeometryId);
  EXPECT_TRUE(chunks[0].required());
  EXPECT_EQ(std::vector<uint8_t>(chunks[0].data, chunks[0].data + chunks[0].size), Payload(40, 1));
  EXPECT_GE(chunks[0].data, stream.data());
  EXPECT_LT(chunks[0].data, stream.data() + stream.size());
  EXPECT_EQ(chunks[0].offset, kContainerHeaderBytes);
  EXPECT_EQ(chunks[1].id, kMetadataId);
  EXPECT_EQ(chunks[1].index, 2u);
  EXPECT_EQ(chunks[2].size, 0u);
  EXPECT_EQ(view.value().skipped_chunk_ids, std::vector<uint32_t>{kOptionalId});
  EXPECT_EQ(view.value().Find(kMetadataId), &chunks[1]);
  EXPECT_EQ(view.value().Find(99), nullptr);
  const Metadata md =
      DecodeMetadata(view.value().Find(kMetadataId)->data, view.value().Find(kMetadataId)->size)
          .value();
  EXPECT_EQ(md, (Metadata{{"units", "m"}}));

  const Result<ContainerHeader> header = ReadContainerHeader(stream.data(), stream.size());
  ASSERT_TRUE(header.ok());
  EXPECT_EQ(header.value(), TestHeader());
}

TEST(ContainerTest, EmptyContainerIsHeaderPlusEndChunk) {
  const std::vector<uint8_t> stream = ContainerWriter(ContainerHeader{}).Finish();
  EXPECT_EQ(stream.size(), kContainerHeaderBytes + kChunkOverheadBytes + kEndChunkPayloadBytes);
  const Result<ContainerView> view = ReadContainer(stream.data(), stream.size(), {}, {});
  ASSERT_TRUE(view.ok()) << view.status().ToString();
  EXPECT_TRUE(view.value().chunks.empty());
}

TEST(ContainerTest, EveryStrictPrefixIsRejected) {
  const std::vector<uint8_t> stream = TestStream();
  for (size_t n = 0; n < stream.size(); ++n) {
    std::vector<uint8_t> prefix(stream.begin(), stream.begin() + n);  // ASan sees overreads
    const Status s = Read(prefix);
    EXPECT_EQ(s.code(), StatusCode::kTruncated) << n << "-byte prefix: " << s.ToString();
  }
}

TEST(ContainerTest, TrailingBytesAreCorrupt) {
  std::vector<uint8_t> stream = TestStream();
  stream.push_back(0);
  EXPECT_EQ(Read(stream).code(), StatusCode::kCorruptData);
  stream.back() = 0x89;
  EXPECT_EQ(Read(stream).code(), StatusCode::kCorruptData);
}

TEST(ContainerTest, EveryFlippedBitIsRejectedAndNamesItsChunk) {
  const std::vector<uint8_t> stream = TestStream();
  // Chunk boundaries, from the valid parse: [offset, end) per chunk index.
  std::vector<std::pair<size_t, size_t>> chunk_ranges;
  size_t at = kContainerHeaderBytes;
  while (at < stream.size()) {
    const size_t len = stream[at + 8] | (stream[at + 9] << 8);
    chunk_ranges.push_back({at, at + kChunkOverheadBytes + len});
    at += kChunkOverheadBytes + len;
  }
  ASSERT_EQ(at, stream.size());
  ASSERT_EQ(chunk_ranges.size(), 5u);
  for (size_t byte = 0; byte < stream.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<uint8_t> bad = stream;
      bad[byte] ^= static_cast<uint8_t>(1u << bit);
      const Status s = Read(bad);
      ASSERT_FALSE(s.ok()) << "flip at byte " << byte << " bit " << bit;
      if (byte < kContainerHeaderBytes) continue;  // magic / version / header checksum errors
      size_t index = 0;
      while (byte >= chunk_ranges[index].second) ++index;
      const std::string name = "chunk #" + std::to_string(index);
      EXPECT_EQ(s.code(), StatusCode::kCorruptData) << s.ToString();
      EXPECT_NE(s.message().find(name), std::string::npos) << byte << ": " << s.ToString();
      EXPECT_NE(s.message().find("checksum mismatch"), std::string::npos) << s.ToString();
      if (byte >= chunk_ranges[index].first + kChunkHeaderBytes) {  // framing intact: id named
        const uint32_t id = index == 4 ? kEndChunkId : LoadLe32(&stream[chunk_ranges[index].first]);
        EXPECT_NE(s.message().find("(id " + std::to_string(id) + ")"), std::string::npos)
            << s.ToString();
      }
    }
  }
}

TEST(ContainerTest, HeaderErrorsHaveTheirCodes) {
  std::vector<uint8_t> stream = TestStream();
  std::vector<uint8_t> bad_magic = stream;
  bad_magic[1] = 'X';
  EXPECT_EQ(Read(bad_magic).code(), StatusCode::kCorruptData);
  std::vector<uint8_t> newer = stream;
  newer[4] = static_cast<uint8_t>(kContainerFormatVersion + 1);
  EXPECT_EQ(Read(newer).code(), StatusCode::kUnsupportedVersion);
  std::vector<uint8_t> zero_version = stream;
  zero_version[4] = 0;
  EXPECT_EQ(Read(zero_version).code(), StatusCode::kCorruptData);
  std::vector<uint8_t> bad_count = stream;
  bad_count[10] ^= 1;
  EXPECT_EQ(Read(bad_count).code(), StatusCode::kCorruptData);
  EXPECT_NE(Read(bad_count).message().find("header checksum"), std::string::npos);
  const std::vector<uint8_t> text = {'h', 'e', 'l', 'l', 'o'};
  EXPECT_EQ(Read(text).code(), StatusCode::kCorruptData);
}

TEST(ContainerTest, LimitsAreCheckedAgainstTheHeader) {
  const std::vector<uint8_t> stream = TestStream();
  const ContainerHeader h = TestHeader();
  ContainerLimits limits;
  limits.max_vertices = h.num_vertices;
  limits.max_triangles = h.num_triangles;
  limits.max_frames = h.num_frames;
  limits.max_basis_size = h.basis_size;
  limits.max_total_bytes = stream.size();
  limits.max_chunks = 4;
  EXPECT_TRUE(Read(stream, limits).ok());
  for (int which = 0; which < 6; ++which) {
    ContainerLimits tight = limits;
    switch (which) {
      case 0:
        --tight.max_vertices;
        break;
      case 1:
        --tight.max_triangles;
        break;
      case 2:
        --tight.max_frames;
        break;
      case 3:
        --tight.max_basis_size;
        break;
      case 4:
        --tight.max_total_bytes;
        break;
      default:
        --tight.max_chunks;
    }
    EXPECT_EQ(Read(stream, tight).code(), StatusCode::kLimitExceeded) << which;
  }
}

TEST(ContainerTest, UnknownRequiredChunkIsUnsupportedAndUnknownOptionalIsSkipped) {
  ContainerWriter w(TestHeader());
  ASSERT_TRUE(w.AddChunk(kOptionalId, 0, Payload(3, 0)).ok());
  ASSERT_TRUE(w.AddChunk(kOptionalId + 1, kChunkRequired | 0x80000000u, Payload(3, 0)).ok());
  const std::vector<uint8_t> stream = w.Finish();
  const Status s = Read(stream);
  EXPECT_EQ(s.code(), StatusCode::kUnsupportedVersion);
  EXPECT_NE(s.message().find("id " + std::to_string(kOptionalId + 1)), std::string::npos);
  const Result<ContainerView> ok =
      ReadContainer(stream.data(), stream.size(), {}, {kOptionalId + 1});
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok.value().chunks.size(), 1u);
  EXPECT_EQ(ok.value().chunks[0].flags, kChunkRequired | 0x80000000u);  // reserved bits kept
  EXPECT_EQ(ok.value().skipped_chunk_ids, std::vector<uint32_t>{kOptionalId});
}

TEST(ContainerTest, DroppedOrReorderedChunksAreCorrupt) {
  const std::vector<uint8_t> a = Payload(10, 1), b = Payload(12, 2);
  ContainerWriter w(TestHeader());
  ASSERT_TRUE(w.AddChunk(kGeometryId, kChunkRequired, a).ok());
  ASSERT_TRUE(w.AddChunk(kMetadataId, 0, b).ok());
  const std::vector<uint8_t> s = w.Finish();
  ASSERT_TRUE(Read(s).ok());
  const size_t c0 = kContainerHeaderBytes, c1 = c0 + kChunkOverheadBytes + a.size(),
               c2 = c1 + kChunkOverheadBytes + b.size();
  // Concatenates byte ranges [from, to) of s.
  auto splice = [&s](std::initializer_list<std::pair<size_t, size_t>> ranges) {
    std::vector<uint8_t> out;
    for (const auto& [from, to] : ranges) {
      for (size_t i = from; i < to; ++i) out.push_back(s[i]);
    }
    return out;
  };
  const Status swapped = Read(splice({{0, c0}, {c1, c2}, {c0, c1}, {c2, s.size()}}));
  EXPECT_EQ(swapped.code(), StatusCode::kCorruptData);
  EXPECT_NE(swapped.message().find("stream checksum"), std::string::npos) << swapped.ToString();
  const Status dropped = Read(splice({{0, c0}, {c1, c2}, {c2, s.size()}}));
  EXPECT_EQ(dropped.code(), StatusCode::kCorruptData);
  EXPECT_NE(dropped.message().find("end chunk counts"), std::string::npos) << dropped.ToString();
}

TEST(ContainerTest, WriterRejectsTheReservedIdAndUseAfterFinish) {
  ContainerWriter w(TestHeader());
  EXPECT_EQ(w.AddChunk(kEndChunkId, 0, nullptr, 0).code(), StatusCode::kInvalidArgument);
  const std::vector<uint8_t> s = w.Finish();
  EXPECT_EQ(w.AddChunk(kGeometryId, 0, nullptr, 0).code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(ReadContainer(s.data(), s.size(), {}, {}).ok());
}

TEST(ContainerTest, WriterIsDeterministic) { EXPECT_EQ(TestStream(), TestStream()); }

TEST(MetadataTest, RoundTripsPairsIncludingEmptyAndBinaryStrings) {
  const Metadata pairs = {{"encoder", "ddcodec 0.1.0"},
                          {"frame.0", "walk_000"},
                          {"", ""},
                          {std::string("a\0b", 3), std::string(5000, 'x')},
                          {"units", "m"},
                          {"units", "duplicate kept"}};
  const std::vector<uint8_t> payload = EncodeMetadata(pairs);
  EXPECT_LT(payload.size(), 200u);  // 5000 'x' compress
  EXPECT_EQ(DecodeMetadata(payload.data(), payload.size()).value(), pairs);
  const std::vector<uint8_t> empty = EncodeMetadata({});
  EXPECT_TRUE(DecodeMetadata(empty.data(), empty.size()).value().empty());
  EXPECT_EQ(EncodeMetadata(pairs), payload);
}

TEST(MetadataTest, RejectsOversizedTruncatedTrailingAndGarbage) {
  const Metadata pairs = {{"k", std::string(1000, 'v')}};
  const std::vector<uint8_t> payload = EncodeMetadata(pairs);
  EXPECT_EQ(DecodeMetadata(payload.data(), payload.size(), 1000).status().code(),
            StatusCode::kLimitExceeded);
  EXPECT_TRUE(DecodeMetadata(payload.data(), payload.size(), 1005).ok());
  for (size_t n = 0; n < payload.size(); ++n) {
    std::vector<uint8_t> prefix(payload.begin(), payload.begin() + n);
    EXPECT_FALSE(DecodeMetadata(prefix.data(), prefix.size()).ok()) << n;
  }
  std::vector<uint8_t> trailing = payload;
  trailing.push_back(0);
  EXPECT_EQ(DecodeMetadata(trailing.data(), trailing.size()).status().code(),
            StatusCode::kCorruptData);
  const std::vector<uint8_t> garbage = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(DecodeMetadata(garbage.data(), garbage.size()).status().code(),
            StatusCode::kCorruptData);
}

}  // namespace
}  // namespace ddc::bitstream
