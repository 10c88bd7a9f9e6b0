// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>
#include <xxhash.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "bitstream/adaptive_models.h"
#include "bitstream/byte_io.h"
#include "bitstream/range_decoder.h"
#include "bitstream/range_encoder.h"

namespace ddc::bitstream {
namespace {

constexpr uint32_t kHeadMagic = 0xDDC0FFEE;  // sentinels prove the decoder consumed
constexpr uint32_t kTailMagic = 0x5EA1ED00;  // exactly what was written (libjxl ans_test)

// Discretized Laplacian: round(b * (E1 - E2)) with E1, E2 ~ Exp(1).
std::vector<int32_t> LaplacianSamples(double scale, size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::exponential_distribution<double> e(1.0);
  std::vector<int32_t> out(n);
  for (int32_t& v : out) v = static_cast<int32_t>(std::lround(scale * (e(rng) - e(rng))));
  return out;
}

// Heavy-tailed values from integer operations only (std:: distributions are not portable across
// standard libraries; std::mt19937 is): for pinned hashes.
std::vector<int32_t> LaplacianSamplesPinned() {
  std::mt19937 rng(2024);
  std::vector<int32_t> out(5000);
  for (int32_t& v : out) {
    const uint32_t r = rng();
    v = static_cast<int32_t>(rng()) >> (20 + r % 12);
  }
  return out;
}

std::vector<int32_t> ExtremeIntegers() {
  std::vector<int32_t> v = {0,
                            1,
                            -1,
                            2,
                            -2,
                            3,
                            -3,
                            std::numeric_limits<int32_t>::max(),
                            std::numeric_limits<int32_t>::min(),
                            std::numeric_limits<int32_t>::min() + 1,
                            std::numeric_limits<int32_t>::max() - 1};
  for (int k = 0; k < 31; ++k) {
    const int32_t p = static_cast<int32_t>(1u << k);
    for (int32_t x : {p, p - 1, p + 1}) {
      v.push_back(x);
      v.push_back(-x);
    }
  }
  return v;
}

TEST(RangeCoderTest, RoundTripsAdaptiveBitsBetweenSentinels) {
  std::mt19937 rng(1234);  // fixed seed: every failure reproduces
  std::bernoulli_distribution skewed(0.03);
  std::vector<uint32_t> bits(200000);
  for (size_t i = 0; i < bits.size(); ++i) bits[i] = i < 100000 ? skewed(rng) : (rng() & 1);

  ByteWriter out;
  out.WriteU32(kHeadMagic);
  RangeEncoder enc(&out);
  AdaptiveBitModel model;
  for (uint32_t b : bits) model.Encode(enc, b);
  enc.Finish();
  out.WriteU32(kTailMagic);

  ByteReader in(out.data(), out.size());
  ASSERT_EQ(in.ReadU32().value(), kHeadMagic);
  RangeDecoder dec(&in);
  AdaptiveBitModel decoder_model;
  for (size_t i = 0; i < bits.size(); ++i) {
    ASSERT_EQ(decoder_model.Decode(dec), bits[i]) << "at bit " << i;
  }
  ASSERT_TRUE(dec.Finish().ok());
  EXPECT_EQ(in.ReadU32().value(), kTailMagic);
  EXPECT_TRUE(in.AtEnd());
}

TEST(RangeCoderTest, RoundTripsSkewedAlphabetExactly) {
  std::mt19937 rng(1234);
  const std::vector<uint32_t> counts = {9000, 900, 90, 9, 1};
  std::discrete_distribution<uint32_t> dist(counts.begin(), counts.end());
  std::vector<uint32_t> symbols(50000);
  for (uint32_t& s : symbols) s = dist(rng);

  ByteWriter out;
  out.WriteU32(kHeadMagic);
  RangeEncoder enc(&out);
  AdaptiveFrequencyModel model(5);
  for (uint32_t s : symbols) model.Encode(enc, s);
  enc.Finish();
  out.WriteU32(kTailMagic);

  ByteReader in(out.data(), out.size());
  ASSERT_EQ(in.ReadU32().value(), kHeadMagic);
  RangeDecoder dec(&in);
  AdaptiveFrequencyModel decoder_model(5);
  for (size_t i = 0; i < symbols.size(); ++i) {
    ASSERT_EQ(decoder_model.Decode(dec), symbols[i]) << "at symbol " << i;
  }
  ASSERT_TRUE(dec.Finish().ok());
  EXPECT_EQ(in.ReadU32().value(), kTailMagic);
}

TEST(RangeCoderTest, FrequencyModelHandlesOneSymbolAndTheLargestAlphabet) {
  std::mt19937 rng(7);
  for (uint32_t n : {1u, 2u, 255u, AdaptiveFrequencyModel::kMaxSymbols}) {
    std::vector<uint32_t> symbols(30000);
    for (uint32_t& s : symbols) s = (rng() % 3 == 0) ? n - 1 : rng() % n;
    ByteWriter out;
    RangeEncoder enc(&out);
    AdaptiveFrequencyModel model(n);
    ASSERT_EQ(model.num_symbols(), n);
    for (uint32_t s : symbols) model.Encode(enc, s);
    enc.Finish();
    RangeDecoder dec(out.data(), out.size());
    AdaptiveFrequencyModel decoder_model(n);
    for (size_t i = 0; i < symbols.size(); ++i) {
      ASSERT_EQ(decoder_model.Decode(dec), symbols[i]) << "n=" << n << " at " << i;
    }
    EXPECT_TRUE(dec.Finish().ok()) << n;
  }
  EXPECT_EQ(AdaptiveFrequencyModel(0).num_symbols(), 1u);
  EXPECT_EQ(AdaptiveFrequencyModel(1u << 20).num_symbols(), AdaptiveFrequencyModel::kMaxSymbols);
}

TEST(RangeCoderTest, RoundTripsLaplacianIntegersAtEveryScaleAsBlobs) {
  const std::vector<double> scales = {0.0, 0.3, 3, 30, 1000, 1e6, 1e9};
  ByteWriter out;
  out.WriteU32(kHeadMagic);
  std::vector<std::vector<int32_t>> columns;
  for (size_t c = 0; c < scales.size(); ++c) {
    columns.push_back(LaplacianSamples(scales[c], 20000, 100 + static_cast<uint32_t>(c)));
    ByteWriter coded;
    RangeEncoder enc(&coded);
    AdaptiveIntegerModel model;  // one context set per column
    for (int32_t v : columns.back()) model.Encode(enc, v);
    enc.Finish();
    out.WriteBlob(coded.bytes());
  }
  out.WriteU32(kTailMagic);

  ByteReader in(out.data(), out.size());
  ASSERT_EQ(in.ReadU32().value(), kHeadMagic);
  for (size_t c = 0; c < scales.size(); ++c) {
    const ByteSpan coded = in.ReadBlob().value();
    RangeDecoder dec(coded.data, coded.size);
    AdaptiveIntegerModel model;
    for (size_t i = 0; i < columns[c].size(); ++i) {
      ASSERT_EQ(model.Decode(dec), columns[c][i]) << "scale " << scales[c] << " at " << i;
    }
    EXPECT_TRUE(dec.Finish().ok()) << dec.status().ToString();
  }
  EXPECT_EQ(in.ReadU32().value(), kTailMagic);
  EXPECT_TRUE(in.AtEnd());
}

TEST(RangeCoderTest, RoundTripsExtremeIntegers) {
  const std::vector<int32_t> values = ExtremeIntegers();
  ByteWriter out;
  RangeEncoder enc(&out);
  AdaptiveIntegerModel model(4);  // a fast-adapting model too
  for (int rep = 0; rep < 3; ++rep) {
    for (int32_t v : values) model.Encode(enc, v);
  }
  enc.Finish();
  RangeDecoder dec(out.data(), out.size());
  AdaptiveIntegerModel decoder_model(4);
  for (int rep = 0; rep < 3; ++rep) {
    for (int32_t v : values) ASSERT_EQ(decoder_model.Decode(dec), v);
  }
  EXPECT_TRUE(dec.Finish().ok());
}

TEST(RangeCoderTest, RoundTripsRawBitsOfEveryWidth) {
  std::mt19937 rng(99);
  std::vector<std::pair<uint32_t, int>> fields;
  for (int i = 0; i < 5000; ++i) {
    const int n = static_cast<int>(rng() % 33);
    const uint32_t v = n == 32 ? rng() : (rng() & ((1u << n) - 1));
    fields.push_back({v, n});
  }
  fields.push_back({0xFFFFFFFFu, 32});
  fields.push_back({0, 32});
  ByteWriter out;
  out.WriteU32(kHeadMagic);
  RangeEncoder enc(&out);
  for (const auto& [v, n] : fields) enc.EncodeBits(v, n);
  enc.Finish();
  out.WriteU32(kTailMagic);
  ByteReader in(out.data(), out.size());
  ASSERT_EQ(in.ReadU32().value(), kHeadMagic);
  RangeDecoder dec(&in);
  for (size_t i = 0; i < fields.size(); ++i) {
    ASSERT_EQ(dec.DecodeBits(fields[i].second), fields[i].first) << i;
  }
  ASSERT_TRUE(dec.Finish().ok());
  EXPECT_EQ(in.ReadU32().value(), kTailMagic);
}

TEST(RangeCoderTest, RoundTripsInterleavedModelsWithExtremeProbabilities) {
  // Probabilities at both ends of the range force long carry chains (runs of 0xFF bytes).
  std::mt19937 rng(5);
  struct Op {
    int kind;
    uint32_t p0;
    uint32_t value;
  };
  std::vector<Op> ops(100000);
  for (Op& op : ops) {
    op.kind = static_cast<int>(rng() % 4);
    const uint32_t r = rng() % 4;
    op.p0 = r == 0 ? 1 : r == 1 ? kProbOne - 1 : 1 + rng() % (kProbOne - 1);
    op.value = rng();
  }
  auto value_for = [](const Op& op) -> uint32_t {
    switch (op.kind) {
      case 0:
        return op.value & 1;
      case 1:
        return op.value % 7;
      case 2:
        return op.value;
      default:
        return (op.value >> 5) & 0x7FF;  // 11 raw bits
    }
  };
  ByteWriter out;
  out.WriteU32(kHeadMagic);
  RangeEncoder enc(&out);
  AdaptiveFrequencyModel freq(7);
  AdaptiveIntegerModel ints;
  for (const Op& op : ops) {
    const uint32_t v = value_for(op);
    switch (op.kind) {
      case 0:
        enc.EncodeBit(op.p0, v);
        break;
      case 1:
        freq.Encode(enc, v);
        break;
      case 2:
        ints.Encode(enc, static_cast<int32_t>(v) >> (v & 31));
        break;
      default:
        enc.EncodeBits(v, 11);
    }
  }
  enc.Finish();
  out.WriteU32(kTailMagic);
  ByteReader in(out.data(), out.size());
  ASSERT_EQ(in.ReadU32().value(), kHeadMagic);
  RangeDecoder dec(&in);
  AdaptiveFrequencyModel dfreq(7);
  AdaptiveIntegerModel dints;
  for (size_t i = 0; i < ops.size(); ++i) {
    const Op& op = ops[i];
    const uint32_t v = value_for(op);
    switch (op.kind) {
      case 0:
        ASSERT_EQ(dec.DecodeBit(op.p0), v) << i;
        break;
      case 1:
        ASSERT_EQ(dfreq.Decode(dec), v) << i;
        break;
      case 2:
        ASSERT_EQ(dints.Decode(dec), static_cast<int32_t>(v) >> (v & 31)) << i;
        break;
      default:
        ASSERT_EQ(dec.DecodeBits(11), v) << i;
    }
  }
  ASSERT_TRUE(dec.Finish().ok());
  EXPECT_EQ(in.ReadU32().value(), kTailMagic);
}

TEST(RangeCoderTest, EmptyStreamIsFourBytesAndDecodesCleanly) {
  ByteWriter out;
  out.WriteU32(kHeadMagic);
  RangeEncoder enc(&out);
  enc.Finish();
  EXPECT_EQ(enc.bytes_written(), kRangeCoderMinBytes);
  out.WriteU32(kTailMagic);
  ByteReader in(out.data(), out.size());
  ASSERT_EQ(in.ReadU32().value(), kHeadMagic);
  RangeDecoder dec(&in);
  EXPECT_TRUE(dec.Finish().ok());
  EXPECT_EQ(in.ReadU32().value(), kTailMagic);

  RangeDecoder nothing(nullptr, 0);  // not even the 4 initial bytes
  EXPECT_EQ(nothing.Finish().code(), StatusCode::kCorruptData);
}

// Codes a mixed stream of every model type and returns the bytes.
std::vector<uint8_t> EncodeMixed(const std::vector<int32_t>& values) {
  ByteWriter out;
  RangeEncoder enc(&out);
  AdaptiveBitModel bit;
  AdaptiveFrequencyModel freq(6);
  AdaptiveIntegerModel ints;
  for (int32_t v : values) {
    bit.Encode(enc, v > 0);
    freq.Encode(enc, static_cast<uint32_t>(v & 0xFFFF) % 6);
    ints.Encode(enc, v);
    enc.EncodeBits(static_cast<uint32_t>(v) & 0x1F, 5);
  }
  enc.Finish();
  return out.Take();
}

// Decodes what EncodeMixed wrote; returns false at the first mismatch.
bool DecodeMixed(RangeDecoder& dec, const std::vector<int32_t>& values) {
  AdaptiveBitModel bit;
  AdaptiveFrequencyModel freq(6);
  AdaptiveIntegerModel ints;
  bool same = true;
  for (int32_t v : values) {
    same &= bit.Decode(dec) == static_cast<uint32_t>(v > 0);
    same &= freq.Decode(dec) == static_cast<uint32_t>(v & 0xFFFF) % 6;
    same &= ints.Decode(dec) == v;
    same &= dec.DecodeBits(5) == (static_cast<uint32_t>(v) & 0x1F);
  }
  return same;
}

TEST(RangeCoderTest, EveryTruncationIsAnErrorWithoutOverreading) {
  const std::vector<int32_t> values = LaplacianSamples(20.0, 300, 11);
  const std::vector<uint8_t> coded = EncodeMixed(values);
  {
    RangeDecoder dec(coded.data(), coded.size());
    ASSERT_TRUE(DecodeMixed(dec, values));
    ASSERT_TRUE(dec.Finish().ok());
  }
  for (size_t n = 0; n < coded.size(); ++n) {
    std::vector<uint8_t> prefix(coded.begin(), coded.begin() + n);  // ASan sees overreads
    RangeDecoder dec(prefix.data(), prefix.size());
    DecodeMixed(dec, values);
    EXPECT_EQ(dec.Finish().code(), StatusCode::kCorruptData) << n << "-byte prefix";

    ByteReader reader(prefix.data(), prefix.size());
    RangeDecoder rdec(&reader);
    DecodeMixed(rdec, values);
    EXPECT_EQ(rdec.Finish().code(), StatusCode::kTruncated) << n << "-byte prefix";
    EXPECT_TRUE(reader.AtEnd());
  }
}

TEST(RangeCoderTest, TrailingBytesInASpanAreCorrupt) {
  const std::vector<int32_t> values = LaplacianSamples(5.0, 200, 12);
  std::vector<uint8_t> coded = EncodeMixed(values);
  coded.push_back(0);
  RangeDecoder dec(coded.data(), coded.size());
  EXPECT_TRUE(DecodeMixed(dec, values));
  EXPECT_TRUE(dec.ok());
  EXPECT_EQ(dec.Finish().code(), StatusCode::kCorruptData);
}

TEST(RangeCoderTest, GarbageInputNeverCrashesAndIsUsuallyRejected) {
  std::mt19937 rng(77);
  const std::vector<int32_t> values = LaplacianSamples(50.0, 100, 13);
  int rejected = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<uint8_t> garbage(4 + rng() % 200);
    for (uint8_t& b : garbage) b = static_cast<uint8_t>(rng());
    RangeDecoder dec(garbage.data(), garbage.size());
    DecodeMixed(dec, values);
    rejected += !dec.Finish().ok();
  }
  EXPECT_GE(rejected, 190);  // a random stream ends with code == 0 and no overread rarely
}

TEST(RangeCoderTest, CodedSizeOfSkewedBitsIsNearTheEntropy) {
  std::mt19937 rng(3);
  const double p = 0.05;
  std::bernoulli_distribution source(p);
  const size_t n = 200000;
  ByteWriter out;
  RangeEncoder enc(&out);
  AdaptiveBitModel model;
  for (size_t i = 0; i < n; ++i) model.Encode(enc, source(rng));
  enc.Finish();
  const double entropy_bytes = n * -(p * std::log2(p) + (1 - p) * std::log2(1 - p)) / 8;
  EXPECT_LT(out.size(), entropy_bytes * 1.02);
  EXPECT_GT(out.size(), entropy_bytes * 0.97);
}

TEST(RangeCoderTest, CodedBytesArePinned) {
  // Bit-exactness across platforms and versions: any change of the arithmetic, the models or
  // the binarization changes this hash and must come with a format version bump.
  const std::vector<uint8_t> coded = EncodeMixed(LaplacianSamplesPinned());
  EXPECT_EQ(XXH64(coded.data(), coded.size(), 0), 0xad58cd5b1ca2b6e6ull)
      << std::hex << XXH64(coded.data(), coded.size(), 0);
}

}  // namespace
}  // namespace ddc::bitstream
