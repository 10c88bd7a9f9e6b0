// SPDX-License-Identifier: Apache-2.0
// The codec's own coding blocks, each round-tripped on its own.
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "bitstream/byte_io.h"
#include "bitstream/container_shared.h"
#include "codec/anchors_decoder.h"
#include "codec/anchors_encoder.h"
#include "codec/integer_columns_decoder.h"
#include "codec/integer_columns_encoder.h"
#include "codec/integer_math_shared.h"
#include "codec/stream_parameters_shared.h"

namespace ddc::codec {
namespace {

constexpr uint32_t kHeadMagic = 0xDDC0FFEE;
constexpr uint32_t kTailMagic = 0x5EA1ED00;

TEST(DivideRoundedTest, RoundsHalfAwayFromZeroForBothSigns) {
  EXPECT_EQ(DivideRounded(7, 2), 4);
  EXPECT_EQ(DivideRounded(-7, 2), -4);
  EXPECT_EQ(DivideRounded(5, 3), 2);
  EXPECT_EQ(DivideRounded(-5, 3), -2);
  EXPECT_EQ(DivideRounded(4, 3), 1);
  EXPECT_EQ(DivideRounded(-4, 3), -1);
  EXPECT_EQ(DivideRounded(0, 5), 0);
}

TEST(IntegerColumnsTest, RoundTripsBetweenSentinels) {
  for (ColumnContexts contexts : {ColumnContexts::kNone, ColumnContexts::kPreviousColumn}) {
    std::mt19937 rng(42);
    Eigen::MatrixXi values(500, 7);
    for (Eigen::Index c = 0; c < values.cols(); ++c) {
      // Columns of very different scales, as PCA coefficient columns are.
      std::geometric_distribution<int> magnitude(1.0 / (1 + 40 * c * c));
      for (Eigen::Index r = 0; r < values.rows(); ++r) {
        values(r, c) = magnitude(rng) * ((rng() & 1) ? 1 : -1);
      }
    }
    values(3, 2) = kMaxQuantizedMagnitude;
    values(4, 2) = -kMaxQuantizedMagnitude;
    bitstream::ByteWriter out;
    out.WriteU32(kHeadMagic);
    EncodeIntegerColumns(values, contexts, &out);
    out.WriteU32(kTailMagic);

    bitstream::ByteReader in(out.data(), out.size());
    ASSERT_EQ(in.ReadU32().value(), kHeadMagic);
    const Result<Eigen::MatrixXi> decoded =
        DecodeIntegerColumns(&in, values.rows(), values.cols(), contexts);
    ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
    EXPECT_EQ(decoded.value(), values);
    EXPECT_EQ(in.ReadU32().value(), kTailMagic);
  }
}

TEST(IntegerColumnsTest, TruncatedBlockIsAnError) {
  const ColumnContexts contexts = ColumnContexts::kPreviousColumn;
  Eigen::MatrixXi values = Eigen::MatrixXi::Constant(200, 3, 1234);
  bitstream::ByteWriter out;
  EncodeIntegerColumns(values, contexts, &out);
  for (size_t n = 0; n + 1 < out.size(); ++n) {
    std::vector<uint8_t> prefix(out.data(), out.data() + n);
    bitstream::ByteReader in(prefix.data(), prefix.size());
    const auto decoded = DecodeIntegerColumns(&in, values.rows(), values.cols(), contexts);
    EXPECT_FALSE(decoded.ok()) << n << "-byte prefix decoded";
  }
}

TEST(AnchorsTest, RoundTripsIndicesAndCoefficients) {
  const std::vector<uint32_t> indices = {0, 1, 17, 400, 999};
  Eigen::MatrixXi q(5, 3);
  q << 1, -2, 3, 40, 0, -6, 7, 8, 9, -100, 0, 1, 5, 5, 5;
  const std::vector<uint8_t> payload = EncodeAnchors(indices, q);
  const auto decoded = DecodeAnchors(payload.data(), payload.size(), 5, 1000, 3);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded.value().indices, indices);
  EXPECT_EQ(decoded.value().quantized_coefficients, q);
  // The last index is out of range for 999 vertices.
  EXPECT_EQ(DecodeAnchors(payload.data(), payload.size(), 5, 999, 3).status().code(),
            StatusCode::kCorruptData);
}

TEST(StreamParametersTest, RoundTripsAndRejectsBadFields) {
  constexpr uint16_t kVersion = bitstream::kContainerFormatVersion;
  StreamParameters p;
  p.laplacian = LaplacianKind::kDd;
  p.weight_bits = 10;
  p.delta_step = 0.125;
  p.mean_step = 1.0 / 4096;
  p.anchor_weight = 1.0;
  p.num_anchors = 7;
  p.mean_origin = {-5, 0, int64_t{1} << 40};
  std::vector<uint8_t> bytes = SerializeStreamParameters(p);
  const auto parsed =
      ParseStreamParameters(bytes.data(), bytes.size(), LaplacianKind::kDd, 100, kVersion);
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  EXPECT_EQ(parsed.value().weight_bits, 10);
  EXPECT_EQ(parsed.value().delta_step, 0.125);
  EXPECT_EQ(parsed.value().num_anchors, 7u);
  EXPECT_EQ(parsed.value().mean_origin, p.mean_origin);
  // Weight bits are meaningless for Tutte.
  EXPECT_EQ(ParseStreamParameters(bytes.data(), bytes.size(), LaplacianKind::kTutte, 100, kVersion)
                .status()
                .code(),
            StatusCode::kCorruptData);
  // More anchors than vertices.
  EXPECT_EQ(ParseStreamParameters(bytes.data(), bytes.size(), LaplacianKind::kDd, 5, kVersion)
                .status()
                .code(),
            StatusCode::kCorruptData);
  bytes.push_back(0);
  EXPECT_EQ(ParseStreamParameters(bytes.data(), bytes.size(), LaplacianKind::kDd, 100, kVersion)
                .status()
                .code(),
            StatusCode::kCorruptData);
  EXPECT_EQ(LaplacianKindFromHeaderFlags(HeaderFlags(LaplacianKind::kCotanAverage, OrderMode::kAll))
                .value(),
            LaplacianKind::kCotanAverage);
  for (const OrderMode mode : {OrderMode::kAll, OrderMode::kVertices, OrderMode::kNone}) {
    const uint32_t flags = HeaderFlags(LaplacianKind::kDd, mode);
    EXPECT_EQ(OrderModeFromHeaderFlags(flags).value(), mode);
    EXPECT_TRUE(LaplacianKindFromHeaderFlags(flags).ok());
  }
  // Faces in the coder's order without the vertex order: no encoder writes it.
  EXPECT_EQ(OrderModeFromHeaderFlags(kHeaderFlagCoderFaceOrder).status().code(),
            StatusCode::kCorruptData);
  EXPECT_FALSE(LaplacianKindFromHeaderFlags(1u << 20).ok());
  EXPECT_FALSE(LaplacianKindFromHeaderFlags(200u << kHeaderLaplacianShift).ok());
  // The first value after the stream kinds belongs to a processing operator, not to a stream.
  EXPECT_EQ(LaplacianKindFromHeaderFlags(uint32_t{static_cast<uint8_t>(LaplacianKind::kCotan)}
                                         << kHeaderLaplacianShift)
                .status()
                .code(),
            StatusCode::kCorruptData);
}

TEST(StreamParametersTest, MeanOriginIsReadFromVersion3AndAbsentBefore) {
  StreamParameters p;
  p.laplacian = LaplacianKind::kTutte;
  p.weight_bits = 0;
  p.delta_step = 0.5;
  p.mean_step = 0.25;
  p.num_anchors = 1;
  p.mean_origin = {7, -8, 9};
  const std::vector<uint8_t> v3 = SerializeStreamParameters(p);
  const auto parsed = ParseStreamParameters(v3.data(), v3.size(), LaplacianKind::kTutte, 4, 3);
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  EXPECT_EQ(parsed.value().mean_origin, p.mean_origin);
  // Version 2 has no origin: the same fields without the 24 origin bytes, origin 0.
  std::vector<uint8_t> v2 = v3;
  v2.erase(v2.begin() + 9, v2.begin() + 33);  // after u8 basis_bits, f64 mean_step
  const auto old = ParseStreamParameters(v2.data(), v2.size(), LaplacianKind::kTutte, 4, 2);
  ASSERT_TRUE(old.ok()) << old.status().ToString();
  EXPECT_EQ(old.value().mean_origin, (std::array<int64_t, 3>{0, 0, 0}));
  EXPECT_EQ(old.value().delta_step, 0.5);
  // A version-3 reader sees the short chunk as truncated; an origin beyond 2^52 is corrupt.
  EXPECT_FALSE(ParseStreamParameters(v2.data(), v2.size(), LaplacianKind::kTutte, 4, 3).ok());
  p.mean_origin[1] = int64_t{1} << 53;
  const std::vector<uint8_t> far = SerializeStreamParameters(p);
  EXPECT_EQ(
      ParseStreamParameters(far.data(), far.size(), LaplacianKind::kTutte, 4, 3).status().code(),
      StatusCode::kCorruptData);
}

}  // namespace
}  // namespace ddc::codec
