// SPDX-License-Identifier: Apache-2.0
// Golden .ddm files of format version 1: the committed bytes still parse to the recorded fields,
// the same content still encodes to the same bytes, and every corruption of them is caught.
#include <gtest/gtest.h>
#include <xxhash.h>
#include <zstd.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bitstream/byte_io.h"
#include "bitstream/container_reader.h"
#include "bitstream/metadata_decoder.h"
#include "tests/bitstream/golden_content.h"
#include "tests/support/test_paths.h"

namespace ddc::bitstream {
namespace {

using Json = nlohmann::json;

// Hex strings in expected.json keep 64-bit hashes exact and readable.
uint64_t Hex(const Json& j) { return std::stoull(j.get<std::string>(), nullptr, 16); }

std::string GoldenDir() { return ddc::testing::TestDataDir() + "/golden/v1"; }

std::vector<uint8_t> ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

const std::vector<uint32_t> kKnown = {golden::kCodedChunkId, golden::kMetadataChunkId,
                                      golden::kVarintChunkId};

class GoldenContainerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    stream_ = ReadFileBytes(GoldenDir() + "/container_basic.ddm");
    const std::vector<uint8_t> json = ReadFileBytes(GoldenDir() + "/expected.json");
    ASSERT_FALSE(stream_.empty()) << "missing " << GoldenDir() << "/container_basic.ddm";
    ASSERT_FALSE(json.empty()) << "missing " << GoldenDir() << "/expected.json";
    expected_ = Json::parse(json.begin(), json.end());
  }
  Status Read(const std::vector<uint8_t>& s) const {
    return ReadContainer(s.data(), s.size(), {}, kKnown).status();
  }

  std::vector<uint8_t> stream_;
  Json expected_;
};

TEST_F(GoldenContainerTest, FileMatchesItsRecordedHashAndFields) {
  EXPECT_EQ(stream_.size(), expected_["size"].get<uint64_t>());
  EXPECT_EQ(XXH64(stream_.data(), stream_.size(), 0), Hex(expected_["xxh64"]));
  const Result<ContainerView> view = ReadContainer(stream_.data(), stream_.size(), {}, kKnown);
  ASSERT_TRUE(view.ok()) << view.status().ToString();
  const ContainerHeader& h = view.value().header;
  EXPECT_EQ(h.format_version, expected_["format_version"].get<uint64_t>());
  EXPECT_EQ(h.flags, expected_["header"]["flags"].get<uint64_t>());
  EXPECT_EQ(h.num_vertices, expected_["header"]["num_vertices"].get<uint64_t>());
  EXPECT_EQ(h.num_triangles, expected_["header"]["num_triangles"].get<uint64_t>());
  EXPECT_EQ(h.num_frames, expected_["header"]["num_frames"].get<uint64_t>());
  EXPECT_EQ(h.basis_size, expected_["header"]["basis_size"].get<uint64_t>());

  // Known chunks in order, matching the recorded list minus skipped and end chunks.
  const Json& chunks = expected_["chunks"];
  size_t known = 0;
  for (size_t i = 0; i < chunks.size(); ++i) {
    const uint32_t id = static_cast<uint32_t>(chunks[i]["id"].get<uint64_t>());
    if (id == kEndChunkId || id == golden::kUnknownChunkId) continue;
    ASSERT_LT(known, view.value().chunks.size());
    const ChunkView& c = view.value().chunks[known++];
    EXPECT_EQ(c.id, id);
    EXPECT_EQ(c.index, i);
    EXPECT_EQ(c.offset, chunks[i]["offset"].get<uint64_t>());
    EXPECT_EQ(c.flags, chunks[i]["flags"].get<uint64_t>());
    EXPECT_EQ(c.size, chunks[i]["size"].get<uint64_t>());
    EXPECT_EQ(XXH64(c.data, c.size, 0), Hex(chunks[i]["xxh64"]));
  }
  EXPECT_EQ(known, view.value().chunks.size());
  ASSERT_EQ(view.value().skipped_chunk_ids.size(), expected_["skipped_chunk_ids"].size());
  EXPECT_EQ(view.value().skipped_chunk_ids[0], expected_["skipped_chunk_ids"][0].get<uint64_t>());

  const ChunkView* md = view.value().Find(golden::kMetadataChunkId);
  ASSERT_NE(md, nullptr);
  const Result<Metadata> pairs = DecodeMetadata(md->data, md->size);
  ASSERT_TRUE(pairs.ok()) << pairs.status().ToString();
  ASSERT_EQ(pairs.value().size(), expected_["metadata"].size());
  for (size_t i = 0; i < pairs.value().size(); ++i) {
    EXPECT_EQ(pairs.value()[i].first, expected_["metadata"][i][0].get<std::string>());
    EXPECT_EQ(pairs.value()[i].second, expected_["metadata"][i][1].get<std::string>());
  }

  const ChunkView* coded = view.value().Find(golden::kCodedChunkId);
  ASSERT_NE(coded, nullptr);
  std::vector<int32_t> values;
  EXPECT_TRUE(golden::DecodeCodedPayload(coded->data, coded->size, &values));
  ASSERT_EQ(values.size(), expected_["coded_integers"]["count"].get<uint64_t>());
  ByteWriter le;
  for (int32_t v : values) le.WriteU32(static_cast<uint32_t>(v));
  EXPECT_EQ(XXH64(le.data(), le.size(), 0), Hex(expected_["coded_integers"]["xxh64_of_u32le"]));

  const ChunkView* varints = view.value().Find(golden::kVarintChunkId);
  ASSERT_NE(varints, nullptr);
  EXPECT_EQ(std::vector<uint8_t>(varints->data, varints->data + varints->size),
            golden::VarintPayload());
}

TEST_F(GoldenContainerTest, ReencodingReproducesTheGoldenBytes) {
  // The range-coded and framing bytes are ours and must never change within a format version.
  // The metadata payload is zstd's output, stable only within one zstd version.
  if (ZSTD_versionNumber() != expected_["zstd_version"].get<uint64_t>()) {
    GTEST_SKIP() << "golden file made with zstd " << expected_["zstd_version"].get<uint64_t>()
                 << ", this is " << ZSTD_versionNumber();
  }
  const std::vector<uint8_t> again = golden::Stream();
  ASSERT_EQ(again.size(), stream_.size());
  for (size_t i = 0; i < again.size(); ++i) ASSERT_EQ(again[i], stream_[i]) << "byte " << i;
}

TEST_F(GoldenContainerTest, CodedPayloadReencodesIdenticallyWhateverTheZstdVersion) {
  const Result<ContainerView> view = ReadContainer(stream_.data(), stream_.size(), {}, kKnown);
  ASSERT_TRUE(view.ok());
  const ChunkView* coded = view.value().Find(golden::kCodedChunkId);
  ASSERT_NE(coded, nullptr);
  EXPECT_EQ(std::vector<uint8_t>(coded->data, coded->data + coded->size), golden::CodedPayload());
}

TEST_F(GoldenContainerTest, EveryStrictPrefixIsRejected) {
  for (size_t n = 0; n < stream_.size(); ++n) {
    std::vector<uint8_t> prefix(stream_.begin(), stream_.begin() + n);  // ASan sees overreads
    EXPECT_EQ(Read(prefix).code(), StatusCode::kTruncated) << n << "-byte prefix";
  }
}

TEST_F(GoldenContainerTest, TrailingBytesAreRejected) {
  for (uint8_t extra : {0x00, 0xFF}) {
    std::vector<uint8_t> padded = stream_;
    padded.push_back(extra);
    EXPECT_EQ(Read(padded).code(), StatusCode::kCorruptData);
  }
}

TEST_F(GoldenContainerTest, EveryBitFlipIsRejectedAndChunkFlipsNameTheChunk) {
  const Json& chunks = expected_["chunks"];
  for (size_t byte = 0; byte < stream_.size(); ++byte) {
    size_t index = chunks.size();
    for (size_t i = 0; i < chunks.size(); ++i) {
      const uint64_t off = chunks[i]["offset"].get<uint64_t>();
      if (byte >= off && byte < off + kChunkOverheadBytes + chunks[i]["size"].get<uint64_t>())
        index = i;
    }
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<uint8_t> bad = stream_;
      bad[byte] ^= static_cast<uint8_t>(1u << bit);
      const Status s = Read(bad);
      ASSERT_FALSE(s.ok()) << "flip of byte " << byte << " bit " << bit << " went unnoticed";
      if (index == chunks.size()) continue;  // in the header
      EXPECT_EQ(s.code(), StatusCode::kCorruptData) << s.ToString();
      EXPECT_NE(s.message().find("checksum mismatch"), std::string::npos) << s.ToString();
      EXPECT_NE(s.message().find("chunk #" + std::to_string(index)), std::string::npos)
          << byte << ": " << s.ToString();
      if (byte >= chunks[index]["offset"].get<uint64_t>() + kChunkHeaderBytes) {
        EXPECT_NE(
            s.message().find("(id " + std::to_string(chunks[index]["id"].get<uint64_t>()) + ")"),
            std::string::npos)
            << s.ToString();
      }
    }
  }
}

}  // namespace
}  // namespace ddc::bitstream
