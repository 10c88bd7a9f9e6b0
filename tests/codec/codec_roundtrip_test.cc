// SPDX-License-Identifier: Apache-2.0
// Encode -> decode on procedural animations, for every Laplacian kind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "codec/anchored_solver_shared.h"
#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "ddcodec/metrics.h"
#include "ddcodec/procedural.h"

namespace ddc {
namespace {

constexpr LaplacianKind kAllKinds[] = {
    LaplacianKind::kDd,           LaplacianKind::kDdAsymmetric, LaplacianKind::kMeanValueAverage,
    LaplacianKind::kCotanAverage, LaplacianKind::kTutte,        LaplacianKind::kKirchhoff};

AnimatedMesh Procedural(ProceduralKind kind, uint32_t frames, uint32_t resolution = 0) {
  ProceduralOptions options;
  options.frames = frames;
  options.resolution = resolution;
  options.seed = 7;
  Result<AnimatedMesh> animation = MakeProceduralAnimation(kind, options);
  EXPECT_TRUE(animation.ok()) << animation.status().ToString();
  return std::move(animation).value();
}

double KgOf(const AnimatedMesh& original, const AnimatedMesh& decoded) {
  const Result<QualityReport> report = CompareAnimations(original, decoded);
  EXPECT_TRUE(report.ok()) << report.status().ToString();
  return report.ok() ? report.value().kg : 1e9;
}

class CodecRoundTripTest : public ::testing::TestWithParam<LaplacianKind> {};

// In every order mode: kAll gives the input's triangle list back, kVertices the same oriented
// triangles in the coder's order, and both the input's vertices (compared by index); kNone the
// coder's numbering, whose error only the encoder can tell.
TEST_P(CodecRoundTripTest, FullRankAndFineStepsReconstructAlmostExactly) {
  const AnimatedMesh animation = Procedural(ProceduralKind::kTwoComponent, 12);
  for (const OrderMode mode : {OrderMode::kAll, OrderMode::kVertices, OrderMode::kNone}) {
    SCOPED_TRACE(OrderModeName(mode));
    EncoderOptions options;
    options.laplacian = GetParam();
    options.basis_size = 3 * animation.num_frames;  // full rank
    options.basis_bits = 24;
    options.delta_bits = 24;
    options.weight_bits = 16;
    options.average_frame_bits = 20;
    options.keep_order = mode;
    const Result<EncodedStream> stream = Encode(animation, options);
    ASSERT_TRUE(stream.ok()) << stream.status().ToString();
    const Result<AnimatedMesh> decoded =
        Decode(stream.value().bytes.data(), stream.value().bytes.size());
    ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
    const AnimatedMesh& out = decoded.value();
    EXPECT_EQ(out.frame_names, animation.frame_names);
    ASSERT_EQ(out.num_vertices, animation.num_vertices);
    ASSERT_EQ(out.triangles.size(), animation.triangles.size());
    EXPECT_LT(stream.value().stats.kg, 0.01);
    if (mode == OrderMode::kNone) continue;
    if (mode == OrderMode::kAll) {
      EXPECT_EQ(out.triangles, animation.triangles);
    } else {
      EXPECT_NE(out.triangles, animation.triangles);
    }
    EXPECT_FALSE(FindUnmatchedTriangle(out.triangles.data(), out.num_triangles(),
                                       animation.triangles.data(), animation.num_triangles())
                     .found);
    EXPECT_LT(KgOf(animation, out), 0.01) << LaplacianKindName(GetParam());
    float max_error = 0;
    for (size_t i = 0; i < animation.positions.size(); ++i) {
      max_error = std::max(max_error, std::abs(out.positions[i] - animation.positions[i]));
    }
    EXPECT_LT(max_error, 1e-3f) << "vertex positions compared by index";
  }
}

TEST_P(CodecRoundTripTest, DefaultOptionsGiveSmallErrorAndCompactStream) {
  const AnimatedMesh animation = Procedural(ProceduralKind::kTube, 40);
  EncoderOptions options;
  options.laplacian = GetParam();
  const Result<EncodedStream> stream = Encode(animation, options);
  ASSERT_TRUE(stream.ok()) << stream.status().ToString();
  const EncodeStats& stats = stream.value().stats;
  EXPECT_EQ(stats.total_bytes, stream.value().bytes.size());
  // Far below float32 positions (96 bits per vertex and frame).
  EXPECT_LT(stats.total_bpfv, 12.0);
  const Result<AnimatedMesh> decoded =
      Decode(stream.value().bytes.data(), stream.value().bytes.size());
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  const double measured = KgOf(animation, decoded.value());
  EXPECT_LT(measured, 2.0) << LaplacianKindName(GetParam());
  // The encoder's own KG comes from its coefficients and the decoder's (no second look at the
  // input): it must be the KG of what the decoder outputs, up to the float32 output rounding.
  EXPECT_NEAR(stats.kg, measured, 1e-4 * measured) << LaplacianKindName(GetParam());
}

TEST_P(CodecRoundTripTest, ConsumingEncodeWritesTheSameBytesAndEmptiesTheAnimation) {
  const AnimatedMesh animation = Procedural(ProceduralKind::kTube, 24);
  EncoderOptions options;
  options.laplacian = GetParam();
  const Result<EncodedStream> kept = Encode(animation, options);
  AnimatedMesh handed_over = animation;
  const Result<EncodedStream> consumed = Encode(std::move(handed_over), options);
  ASSERT_TRUE(kept.ok() && consumed.ok());
  EXPECT_EQ(kept.value().bytes, consumed.value().bytes);
  EXPECT_EQ(kept.value().stats.kg, consumed.value().stats.kg);
  EXPECT_TRUE(handed_over.positions.empty());
  EXPECT_EQ(handed_over.num_frames, 0u);
  // A rejected animation is still consumed, and the error is the same.
  AnimatedMesh broken = animation;
  broken.positions[5] = std::nanf("");
  AnimatedMesh broken_copy = broken;
  EXPECT_EQ(Encode(std::move(broken), options).status().code(),
            Encode(broken_copy, options).status().code());
}

INSTANTIATE_TEST_SUITE_P(AllKinds, CodecRoundTripTest, ::testing::ValuesIn(kAllKinds),
                         [](const auto& param_info) {
                           std::string name = LaplacianKindName(param_info.param);
                           for (char& c : name) c = (c == '-') ? '_' : c;
                           return name;
                         });

TEST(CodecTest, EncodingIsByteDeterministicAcrossThreadCounts) {
  const AnimatedMesh animation = Procedural(ProceduralKind::kCloth, 20);
  EncoderOptions options;
  options.basis_size = 24;  // three blocks of columns for the self-check's solve
  options.threads = 1;
  const Result<EncodedStream> one = Encode(animation, options);
  options.threads = 2;
  const Result<EncodedStream> two = Encode(animation, options);
  const Result<EncodedStream> again = Encode(animation, options);
  ASSERT_TRUE(one.ok() && two.ok() && again.ok());
  EXPECT_EQ(one.value().bytes, two.value().bytes);
  EXPECT_EQ(two.value().bytes, again.value().bytes);
  // The self-check solves its blocks of columns on the threads too: the same KG, bit for bit.
  EXPECT_GT(one.value().stats.basis_size, 2 * codec::AnchoredSolver::kColumnsPerSolve);
  EXPECT_EQ(one.value().stats.kg, two.value().stats.kg);
}

TEST(CodecTest, FrameRangeDecodeMatchesFullDecode) {
  const AnimatedMesh animation = Procedural(ProceduralKind::kSphere, 16);
  const Result<EncodedStream> stream = Encode(animation, EncoderOptions());
  ASSERT_TRUE(stream.ok()) << stream.status().ToString();
  const auto& bytes = stream.value().bytes;
  const Result<AnimatedMesh> all = Decode(bytes.data(), bytes.size());
  const Result<AnimatedMesh> part = DecodeFrames(bytes.data(), bytes.size(), 5, 4);
  ASSERT_TRUE(all.ok() && part.ok());
  ASSERT_EQ(part.value().num_frames, 4u);
  for (uint32_t f = 0; f < 4; ++f) {
    for (size_t i = 0; i < size_t{animation.num_vertices} * 3; ++i) {
      ASSERT_EQ(part.value().frame(f)[i], all.value().frame(f + 5)[i]) << "frame " << f + 5;
    }
  }
  EXPECT_EQ(DecodeFrames(bytes.data(), bytes.size(), 14, 3).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(CodecTest, PeekStreamInfoReportsHeader) {
  const AnimatedMesh animation = Procedural(ProceduralKind::kTube, 10);
  EncoderOptions options;
  options.laplacian = LaplacianKind::kMeanValueAverage;
  options.basis_size = 5;
  const Result<EncodedStream> stream = Encode(animation, options);
  ASSERT_TRUE(stream.ok());
  const Result<StreamInfo> info =
      PeekStreamInfo(stream.value().bytes.data(), stream.value().bytes.size());
  ASSERT_TRUE(info.ok()) << info.status().ToString();
  EXPECT_EQ(info.value().num_vertices, animation.num_vertices);
  EXPECT_EQ(info.value().num_frames, 10u);
  EXPECT_EQ(info.value().basis_size, 5u);
  EXPECT_EQ(info.value().laplacian, LaplacianKind::kMeanValueAverage);
  EXPECT_EQ(info.value().order, OrderMode::kVertices);  // the default
  EXPECT_TRUE(info.value().vertex_order_kept);
  for (const OrderMode mode : {OrderMode::kAll, OrderMode::kNone}) {
    options.keep_order = mode;
    const Result<EncodedStream> other = Encode(animation, options);
    ASSERT_TRUE(other.ok());
    const Result<StreamInfo> other_info =
        PeekStreamInfo(other.value().bytes.data(), other.value().bytes.size());
    ASSERT_TRUE(other_info.ok());
    EXPECT_EQ(other_info.value().order, mode);
    EXPECT_EQ(other_info.value().vertex_order_kept, mode == OrderMode::kAll);
  }
}

TEST(CodecTest, RejectsInvalidAnimationAndOptions) {
  AnimatedMesh animation = Procedural(ProceduralKind::kTube, 4);
  EncoderOptions options;
  options.basis_bits = 40;
  EXPECT_EQ(Encode(animation, options).status().code(), StatusCode::kInvalidArgument);
  for (LaplacianKind kind : kAllLaplacianKinds) {
    if (IsStreamLaplacian(kind)) continue;
    EncoderOptions processing_kind;
    processing_kind.laplacian = kind;  // a processing operator no stream can carry
    const Status refused = Encode(animation, processing_kind).status();
    EXPECT_EQ(refused.code(), StatusCode::kInvalidArgument) << LaplacianKindName(kind);
    EXPECT_NE(refused.message().find(LaplacianKindNames(IsStreamLaplacian)), std::string::npos)
        << refused.message();
  }
  animation.positions[5] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(Encode(animation, EncoderOptions()).status().code(), StatusCode::kInvalidArgument);
}

TEST(CodecTest, MotionlessAnimationsEncodeOrFailCleanly) {
  // Every frame identical: the trajectories have no variance. Every vertex at the origin:
  // PCA rank 0 too, and no extent. roundtrip_fuzzer found that rank 0 offset a null pointer
  // in the PCA (UB, reported by the sanitizer build of this test).
  AnimatedMesh still = Procedural(ProceduralKind::kTube, 4);
  const size_t frame_floats = size_t{still.num_vertices} * 3;
  for (uint32_t f = 1; f < still.num_frames; ++f) {
    std::copy(still.frame(0), still.frame(0) + frame_floats, still.frame(f));
  }
  const Result<EncodedStream> encoded = Encode(still, EncoderOptions());
  if (encoded.ok()) {
    const Result<AnimatedMesh> decoded =
        Decode(encoded.value().bytes.data(), encoded.value().bytes.size());
    ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
    EXPECT_EQ(decoded.value().num_frames, still.num_frames);
  } else {
    EXPECT_EQ(encoded.status().code(), StatusCode::kInvalidArgument) << encoded.status().ToString();
  }
  AnimatedMesh collapsed = still;
  std::fill(collapsed.positions.begin(), collapsed.positions.end(), 0.0f);
  EXPECT_EQ(Encode(collapsed, EncoderOptions()).status().code(), StatusCode::kInvalidArgument);
}

TEST(CodecTest, DecoderLimitsAreCheckedBeforeDecoding) {
  const AnimatedMesh animation = Procedural(ProceduralKind::kTube, 6);
  const Result<EncodedStream> stream = Encode(animation, EncoderOptions());
  ASSERT_TRUE(stream.ok());
  DecoderLimits limits;
  limits.max_vertices = animation.num_vertices - 1;
  EXPECT_EQ(
      Decode(stream.value().bytes.data(), stream.value().bytes.size(), limits).status().code(),
      StatusCode::kLimitExceeded);
  limits = DecoderLimits();
  limits.max_output_bytes = 100;
  EXPECT_EQ(
      Decode(stream.value().bytes.data(), stream.value().bytes.size(), limits).status().code(),
      StatusCode::kLimitExceeded);
}

// Automatic weight bits: kAutoWeightBits where that decodes, kFallbackWeightBits where the
// coarse operator is singular. The smallest two-component mesh (two anchors) is such a case
// at 8 bits (the first assertion pins that, so that the test keeps testing the fallback).
TEST(CodecTest, AutomaticWeightBitsFallBackWhenTheCoarseOperatorIsSingular) {
  ProceduralOptions p;
  p.frames = 6;
  p.resolution = 4;
  const AnimatedMesh tiny = MakeProceduralAnimation(ProceduralKind::kTwoComponent, p).value();
  EncoderOptions options;
  options.basis_size = 4;
  options.weight_bits = kAutoWeightBits;
  ASSERT_EQ(Encode(tiny, options).status().code(), StatusCode::kNumericalFailure);
  options.weight_bits = 0;
  const Result<EncodedStream> stream = Encode(tiny, options);
  ASSERT_TRUE(stream.ok()) << stream.status().ToString();
  EXPECT_EQ(stream.value().stats.weight_bits, kFallbackWeightBits);
  EXPECT_TRUE(Decode(stream.value().bytes.data(), stream.value().bytes.size()).ok());
  options.weight_bits = kFallbackWeightBits;  // what the stats say reproduces the bytes
  EXPECT_EQ(Encode(tiny, options).value().bytes, stream.value().bytes);
}

TEST(CodecTest, AutomaticWeightBitsAreTheEconomicalOnesOnOrdinaryMeshes) {
  const AnimatedMesh animation = Procedural(ProceduralKind::kCloth, 12);
  EncoderOptions options;
  const Result<EncodedStream> automatic = Encode(animation, options);
  ASSERT_TRUE(automatic.ok()) << automatic.status().ToString();
  EXPECT_EQ(automatic.value().stats.weight_bits, kAutoWeightBits);
  options.weight_bits = kAutoWeightBits;
  EXPECT_EQ(Encode(animation, options).value().bytes, automatic.value().bytes);
  options.laplacian = LaplacianKind::kTutte;  // no weights: nothing to choose
  EXPECT_EQ(Encode(animation, options).value().stats.weight_bits, 0u);
  options.weight_bits = 3;
  options.laplacian = LaplacianKind::kDd;
  EXPECT_EQ(Encode(animation, options).status().code(), StatusCode::kInvalidArgument);
}

// Two frames of a regular n-gon fan-triangulated around corner 0, rippling in z.
AnimatedMesh FannedPolygon(uint32_t corners) {
  AnimatedMesh a;
  a.num_vertices = corners;
  a.num_frames = 2;
  a.frame_names = {"a", "b"};
  for (uint32_t f = 0; f < 2; ++f) {
    for (uint32_t i = 0; i < corners; ++i) {
      const double t = 2 * 3.141592653589793 * i / corners;
      a.positions.insert(a.positions.end(),
                         {static_cast<float>(std::cos(t)), static_cast<float>(std::sin(t)),
                          static_cast<float>(0.1 * f * std::cos(3 * t))});
    }
  }
  for (uint32_t i = 1; i + 1 < corners; ++i) a.triangles.insert(a.triangles.end(), {0, i, i + 1});
  return a;
}

// The decoder's normal equations hold a dense k x k block for a vertex with k neighbours
// (O(k^3) time): a polygon of 10^4 corners took 6 minutes, 10^6 never ended. Refused at once.
TEST(CodecTest, RefusesAVertexWithMoreNeighboursThanTheSolveTakes) {
  const Result<EncodedStream> refused = Encode(FannedPolygon(5000), EncoderOptions());
  ASSERT_EQ(refused.status().code(), StatusCode::kInvalidArgument) << refused.status().ToString();
  const std::string& message = refused.status().message();
  EXPECT_NE(message.find("vertex 0 (0-based) has 4999 neighbours, more than the 4096"),
            std::string::npos)
      << message;
  EXPECT_TRUE(Encode(FannedPolygon(500), EncoderOptions()).ok());  // a busy vertex, well below
}

// Many copies of one face (and no other) are no neighbours: 10^5 copies encode and decode
// exactly (they took minutes through Draco's corner table before the connectivity coder
// split busy vertices and sent excess copies as side faces).
TEST(CodecTest, EncodesManyCopiesOfOneTriangleExactly) {
  AnimatedMesh a = FannedPolygon(3);
  for (int i = 0; i < 100000; ++i) a.triangles.insert(a.triangles.end(), {0, 1, 2});
  const Result<EncodedStream> stream = Encode(a, EncoderOptions());
  ASSERT_TRUE(stream.ok()) << stream.status().ToString();
  const std::vector<uint8_t>& bytes = stream.value().bytes;
  const Result<AnimatedMesh> decoded = Decode(bytes.data(), bytes.size());
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_TRUE(decoded.value().triangles == a.triangles);
}

}  // namespace
}  // namespace ddc
