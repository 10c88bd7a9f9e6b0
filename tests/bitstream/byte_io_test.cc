// SPDX-License-Identifier: Apache-2.0
#include "bitstream/byte_io.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace ddc::bitstream {
namespace {

TEST(ByteIoTest, FixedWidthFieldsAreLittleEndian) {
  ByteWriter w;
  w.WriteU8(0x01);
  w.WriteU16(0x0302);
  w.WriteU32(0x07060504u);
  w.WriteU64(0x0F0E0D0C0B0A0908ull);
  ASSERT_EQ(w.size(), 15u);
  for (size_t i = 0; i < w.size(); ++i) EXPECT_EQ(w.data()[i], i + 1) << i;

  ByteReader r(w.data(), w.size());
  EXPECT_EQ(r.ReadU8().value(), 0x01);
  EXPECT_EQ(r.ReadU16().value(), 0x0302);
  EXPECT_EQ(r.ReadU32().value(), 0x07060504u);
  EXPECT_EQ(r.ReadU64().value(), 0x0F0E0D0C0B0A0908ull);
  EXPECT_TRUE(r.AtEnd());
  EXPECT_EQ(r.position(), 15u);
}

TEST(ByteIoTest, VarintsRoundTripExtremesAndRandomValues) {
  std::vector<uint64_t> values = {0,          1,
                                  127,        128,
                                  255,        16383,
                                  16384,      (1ull << 32) - 1,
                                  1ull << 63, std::numeric_limits<uint64_t>::max()};
  std::vector<int64_t> signed_values = {
      0, -1, 1, -64, 64, std::numeric_limits<int64_t>::min(), std::numeric_limits<int64_t>::max()};
  std::mt19937_64 rng(42);
  for (int i = 0; i < 1000; ++i) {
    values.push_back(rng() >> (rng() % 64));
    signed_values.push_back(static_cast<int64_t>(rng()) >> (rng() % 64));
  }
  ByteWriter w;
  for (uint64_t v : values) w.WriteVarint(v);
  for (int64_t v : signed_values) w.WriteSignedVarint(v);
  ByteReader r(w.data(), w.size());
  for (uint64_t v : values) ASSERT_EQ(r.ReadVarint().value(), v);
  for (int64_t v : signed_values) ASSERT_EQ(r.ReadSignedVarint().value(), v);
  EXPECT_TRUE(r.AtEnd());
}

TEST(ByteIoTest, VarintLengthsAreMinimal) {
  ByteWriter w;
  w.WriteVarint(127);
  EXPECT_EQ(w.size(), 1u);
  w.WriteVarint(128);
  EXPECT_EQ(w.size(), 3u);
  w.WriteVarint(std::numeric_limits<uint64_t>::max());
  EXPECT_EQ(w.size(), 13u);
  EXPECT_EQ(ZigzagEncode(-1), 1u);
  EXPECT_EQ(ZigzagEncode(1), 2u);
  EXPECT_EQ(ZigzagEncode(std::numeric_limits<int64_t>::min()),
            std::numeric_limits<uint64_t>::max());
}

TEST(ByteIoTest, ReadsPastTheEndAreTruncatedAndDoNotAdvance) {
  const std::vector<uint8_t> bytes = {1, 2, 3};
  ByteReader r(bytes.data(), bytes.size());
  EXPECT_EQ(r.ReadU32().status().code(), StatusCode::kTruncated);
  EXPECT_EQ(r.ReadU64().status().code(), StatusCode::kTruncated);
  EXPECT_EQ(r.ReadBytes(4).status().code(), StatusCode::kTruncated);
  EXPECT_EQ(r.Skip(4).code(), StatusCode::kTruncated);
  EXPECT_EQ(r.position(), 0u);
  EXPECT_EQ(r.ReadU16().value(), 0x0201);
  EXPECT_EQ(r.ReadU16().status().code(), StatusCode::kTruncated);
  EXPECT_EQ(r.ReadU8().value(), 3);
  EXPECT_EQ(r.ReadU8().status().code(), StatusCode::kTruncated);
  EXPECT_TRUE(r.AtEnd());

  ByteReader empty(nullptr, 0);
  EXPECT_EQ(empty.ReadU8().status().code(), StatusCode::kTruncated);
  EXPECT_EQ(empty.ReadVarint().status().code(), StatusCode::kTruncated);
  EXPECT_TRUE(empty.ReadBytes(0).ok());
}

TEST(ByteIoTest, EveryPrefixOfAVarintIsTruncated) {
  ByteWriter w;
  w.WriteVarint(std::numeric_limits<uint64_t>::max());
  for (size_t n = 0; n < w.size(); ++n) {
    std::vector<uint8_t> prefix(w.data(), w.data() + n);  // fresh buffer: ASan sees overreads
    ByteReader r(prefix.data(), prefix.size());
    EXPECT_EQ(r.ReadVarint().status().code(), StatusCode::kTruncated) << n;
    EXPECT_EQ(r.position(), 0u);
  }
}

TEST(ByteIoTest, MalformedVarintsAreCorrupt) {
  // 11 continuation bytes: longer than any uint64_t.
  std::vector<uint8_t> too_long(11, 0x80);
  too_long.push_back(0);
  EXPECT_EQ(ByteReader(too_long.data(), too_long.size()).ReadVarint().status().code(),
            StatusCode::kCorruptData);
  // Tenth byte carries more than the 64th bit.
  std::vector<uint8_t> overflow(9, 0xFF);
  overflow.push_back(0x02);
  EXPECT_EQ(ByteReader(overflow.data(), overflow.size()).ReadVarint().status().code(),
            StatusCode::kCorruptData);
  // Non-minimal encodings of 0 and 1.
  const std::vector<uint8_t> zero_padded = {0x80, 0x00};
  EXPECT_EQ(ByteReader(zero_padded.data(), zero_padded.size()).ReadVarint().status().code(),
            StatusCode::kCorruptData);
  const std::vector<uint8_t> one_padded = {0x81, 0x80, 0x00};
  EXPECT_EQ(ByteReader(one_padded.data(), one_padded.size()).ReadVarint().status().code(),
            StatusCode::kCorruptData);
}

TEST(ByteIoTest, BlobsRoundTripAndHugeLengthsAreRejectedBeforeUse) {
  ByteWriter w;
  const std::vector<uint8_t> payload = {9, 8, 7};
  w.WriteBlob(payload);
  w.WriteBlob(nullptr, 0);
  ByteReader r(w.data(), w.size());
  const ByteSpan a = r.ReadBlob().value();
  ASSERT_EQ(a.size, 3u);
  EXPECT_EQ(std::vector<uint8_t>(a.data, a.data + a.size), payload);
  EXPECT_EQ(r.ReadBlob().value().size, 0u);
  EXPECT_TRUE(r.AtEnd());

  ByteWriter huge;
  huge.WriteVarint(std::numeric_limits<uint64_t>::max());
  huge.WriteU8(0);
  ByteReader hr(huge.data(), huge.size());
  EXPECT_EQ(hr.ReadBlob().status().code(), StatusCode::kTruncated);
  EXPECT_EQ(hr.position(), 0u);
}

TEST(ByteIoTest, TakeEmptiesTheWriter) {
  ByteWriter w;
  w.WriteU32(5);
  const std::vector<uint8_t> taken = w.Take();
  EXPECT_EQ(taken.size(), 4u);
  EXPECT_EQ(w.size(), 0u);
  w.WriteU8(1);
  EXPECT_EQ(w.size(), 1u);
}

}  // namespace
}  // namespace ddc::bitstream
