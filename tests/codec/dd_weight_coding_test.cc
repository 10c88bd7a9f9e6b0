// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "bitstream/byte_io.h"
#include "codec/dd_weight_decoder.h"
#include "codec/dd_weight_encoder.h"
#include "codec/pipeline_shared.h"
#include "ddcodec/procedural.h"
#include "laplacian/mesh_topology.h"

namespace ddc::codec {
namespace {

constexpr uint32_t kHeadMagic = 0xDDC0FFEE;
constexpr uint32_t kTailMagic = 0x5EA1ED00;

laplacian::MeshTopology SphereTopology() {
  ProceduralOptions p;
  p.frames = 1;
  const AnimatedMesh mesh = MakeProceduralAnimation(ProceduralKind::kSphere, p).value();
  return laplacian::MeshTopology::Build(mesh.num_vertices, mesh.triangles).value();
}

// Weights near 1/deg with noise, like a fitted DD operator.
std::vector<int32_t> NoisyWeights(size_t count, int32_t bits, std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> w(count);
  for (double& x : w) x = 1.0 / 6.0 + noise(*rng);
  return QuantizeWeights(w, bits);
}

TEST(DdWeightCodingTest, SymmetricWeightsRoundTripBetweenSentinels) {
  const laplacian::MeshTopology topology = SphereTopology();
  const IncidentEdges graph = IncidentEdgesOf(topology);
  std::mt19937 rng(11);
  for (int32_t bits : {4, 10, 20}) {
    const std::vector<int32_t> weights = NoisyWeights(graph.edges.size(), bits, &rng);
    bitstream::ByteWriter out;
    out.WriteU32(kHeadMagic);
    ASSERT_TRUE(EncodeWeights(graph, WeightLayout::kSymmetricPerEdge, bits, weights, &out).ok());
    out.WriteU32(kTailMagic);
    bitstream::ByteReader in(out.data(), out.size());
    ASSERT_EQ(in.ReadU32().value(), kHeadMagic);
    const auto decoded = DecodeWeights(graph, WeightLayout::kSymmetricPerEdge, bits, &in);
    ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
    EXPECT_EQ(decoded.value(), weights) << bits << " bits";
    EXPECT_EQ(in.ReadU32().value(), kTailMagic);
  }
}

TEST(DdWeightCodingTest, AsymmetricWeightsRoundTrip) {
  const laplacian::MeshTopology topology = SphereTopology();
  const IncidentEdges graph = IncidentEdgesOf(topology);
  std::mt19937 rng(12);
  const std::vector<int32_t> weights = NoisyWeights(graph.edge_ids.size(), 12, &rng);
  bitstream::ByteWriter out;
  ASSERT_TRUE(EncodeWeights(graph, WeightLayout::kAsymmetricPerSlot, 12, weights, &out).ok());
  bitstream::ByteReader in(out.data(), out.size());
  const auto decoded = DecodeWeights(graph, WeightLayout::kAsymmetricPerSlot, 12, &in);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded.value(), weights);
  EXPECT_TRUE(in.AtEnd());
}

TEST(DdWeightCodingTest, UnitSumPredictionMakesRowConsistentWeightsCheap) {
  // Rows that sum exactly to 2^bits are what the prediction expects: the last unknown weight
  // of every vertex is then free, so they code smaller than the same values shuffled.
  const laplacian::MeshTopology topology = SphereTopology();
  const IncidentEdges graph = IncidentEdgesOf(topology);
  const int32_t bits = 12;
  std::vector<int32_t> exact(graph.edge_ids.size());
  for (uint32_t v = 0; v < graph.num_vertices; ++v) {
    const uint32_t degree = graph.offsets[v + 1] - graph.offsets[v];
    int32_t left = 1 << bits;
    for (uint32_t k = graph.offsets[v]; k < graph.offsets[v + 1]; ++k) {
      const int32_t w =
          (k + 1 == graph.offsets[v + 1])
              ? left
              : (1 << bits) / static_cast<int32_t>(degree) + static_cast<int32_t>(k % 7) - 3;
      exact[k] = w;
      left -= w;
    }
  }
  std::vector<int32_t> shuffled = exact;
  std::mt19937 rng(13);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  bitstream::ByteWriter consistent_out, shuffled_out;
  ASSERT_TRUE(
      EncodeWeights(graph, WeightLayout::kAsymmetricPerSlot, bits, exact, &consistent_out).ok());
  ASSERT_TRUE(
      EncodeWeights(graph, WeightLayout::kAsymmetricPerSlot, bits, shuffled, &shuffled_out).ok());
  EXPECT_LT(consistent_out.size() * 10, shuffled_out.size() * 9);
}

TEST(DdWeightCodingTest, TruncatedBlockIsAnError) {
  const laplacian::MeshTopology topology = SphereTopology();
  const IncidentEdges graph = IncidentEdgesOf(topology);
  std::mt19937 rng(14);
  const std::vector<int32_t> weights = NoisyWeights(graph.edges.size(), 10, &rng);
  bitstream::ByteWriter out;
  ASSERT_TRUE(EncodeWeights(graph, WeightLayout::kSymmetricPerEdge, 10, weights, &out).ok());
  for (size_t n = 0; n + 1 < out.size(); n += 7) {
    std::vector<uint8_t> prefix(out.data(), out.data() + n);
    bitstream::ByteReader in(prefix.data(), prefix.size());
    EXPECT_FALSE(DecodeWeights(graph, WeightLayout::kSymmetricPerEdge, 10, &in).ok()) << n;
  }
}

TEST(DdWeightCodingTest, WeightsWhoseResidualOverflowsAreRefusedNotMiscoded) {
  // Path 0 - 1 - 2, both weights at the clamp -(2^30 - 1): vertex 0 codes e0 against the unit
  // sum, then vertex 1 predicts e1 = 2^10 + 2^30 - 1, a residual of -2^31 - 1021. Found by
  // roundtrip_fuzzer (a signed overflow in the encoder, and a stream the decoder rejects).
  const IncidentEdges graph = BuildIncidentEdges(3, {{0, 1}, {1, 2}});
  const int32_t clamp = -((1 << 30) - 1);
  bitstream::ByteWriter out;
  const Status status =
      EncodeWeights(graph, WeightLayout::kSymmetricPerEdge, 10, {clamp, clamp}, &out);
  EXPECT_EQ(status.code(), StatusCode::kNumericalFailure) << status.ToString();
  EXPECT_EQ(out.size(), 0u);
  // Large weights whose residuals do fit still round-trip.
  ASSERT_TRUE(
      EncodeWeights(graph, WeightLayout::kSymmetricPerEdge, 10, {clamp, 1 << 29}, &out).ok());
  bitstream::ByteReader in(out.data(), out.size());
  const auto decoded = DecodeWeights(graph, WeightLayout::kSymmetricPerEdge, 10, &in);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded.value(), (std::vector<int32_t>{clamp, 1 << 29}));
}

}  // namespace
}  // namespace ddc::codec
