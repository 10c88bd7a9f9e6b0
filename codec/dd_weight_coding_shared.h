// SPDX-License-Identifier: Apache-2.0
// The traversal and the unit-sum prediction shared by the DD weight encoder and decoder
// (thesis §5.4). Everything here is integer arithmetic: both sides must rebuild
// bit-identical weights.
#ifndef DDC_CODEC_DD_WEIGHT_CODING_SHARED_H_
#define DDC_CODEC_DD_WEIGHT_CODING_SHARED_H_

#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "bitstream/adaptive_models.h"
#include "codec/integer_math_shared.h"

namespace ddc::codec {

// Vertex -> incident undirected edges, CSR. edges[e] = {i, j}.
struct IncidentEdges {
  uint32_t num_vertices = 0;
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  std::vector<uint32_t> offsets;   // num_vertices + 1
  std::vector<uint32_t> edge_ids;  // incident edge ids of vertex v: [offsets[v], offsets[v+1])
};

// Builds the CSR from an edge list (edge ids are indices into `edges`).
IncidentEdges BuildIncidentEdges(uint32_t num_vertices,
                                 std::vector<std::pair<uint32_t, uint32_t>> edges);

// Symmetric weights with (approximately) unit row sums, quantized as integers q_e with
// weight = q_e / 2^weight_bits, are visited vertex by vertex: next is always the unvisited
// vertex with the most already-known incident weights (ties: lowest index). At a vertex,
// its unknown incident edges (in CSR order) are coded one by one, each predicted as
//   p = round((2^weight_bits - sum of the vertex's known weights) / (number still unknown)),
// so the last unknown weight of a vertex is predicted by the unit sum itself and costs
// almost nothing. `code(edge, prediction, unknown_left)` returns the edge's integer weight
// (the encoder codes q_e - p and returns q_e; the decoder decodes the residual and returns
// p + residual); unknown_left counts this edge. The visit order depends only on the
// connectivity, never on the values.
template <typename CodeEdge>
void TraverseSymmetricWeights(const IncidentEdges& graph, int32_t weight_bits,
                              std::vector<int32_t>* weights, CodeEdge&& code) {
  const uint32_t n = graph.num_vertices;
  std::vector<uint8_t> known(graph.edges.size(), 0);
  std::vector<uint32_t> known_count(n, 0);
  std::vector<uint8_t> visited(n, 0);
  weights->assign(graph.edges.size(), 0);
  // Ordered by (-known_count, vertex): begin() is the next vertex to visit.
  std::set<std::pair<int64_t, uint32_t>> queue;
  for (uint32_t v = 0; v < n; ++v) queue.emplace(0, v);
  const int64_t unit = int64_t{1} << weight_bits;
  while (!queue.empty()) {
    const uint32_t v = queue.begin()->second;
    queue.erase(queue.begin());
    visited[v] = 1;
    int64_t known_sum = 0;
    uint32_t unknown = 0;
    for (uint32_t k = graph.offsets[v]; k < graph.offsets[v + 1]; ++k) {
      const uint32_t e = graph.edge_ids[k];
      if (known[e]) {
        known_sum += (*weights)[e];
      } else {
        ++unknown;
      }
    }
    for (uint32_t k = graph.offsets[v]; k < graph.offsets[v + 1] && unknown > 0; ++k) {
      const uint32_t e = graph.edge_ids[k];
      if (known[e]) continue;
      const int64_t prediction = DivideRounded(unit - known_sum, unknown);
      const int32_t value = code(e, static_cast<int32_t>(prediction), unknown);
      (*weights)[e] = value;
      known[e] = 1;
      known_sum += value;
      --unknown;
      const uint32_t other =
          graph.edges[e].first == v ? graph.edges[e].second : graph.edges[e].first;
      if (!visited[other]) {
        queue.erase({-static_cast<int64_t>(known_count[other]), other});
        ++known_count[other];
        queue.emplace(-static_cast<int64_t>(known_count[other]), other);
      }
    }
  }
}

// The last unknown weight of a vertex is predicted by the unit sum alone and has a far
// narrower residual than the others: it gets a context set of its own.
struct DdWeightModels {
  bitstream::AdaptiveIntegerModel last;
  bitstream::AdaptiveIntegerModel other;
  bitstream::AdaptiveIntegerModel& For(uint32_t unknown_left) {
    return unknown_left == 1 ? last : other;
  }
};

// The asymmetric variant: every vertex has its own weights on its incident edges (CSR
// slots), each row summing to about 2^weight_bits; rows are independent, so vertices are
// visited in index order and each row is predicted from its own unit sum as above.
template <typename CodeSlot>
void TraverseAsymmetricWeights(const IncidentEdges& graph, int32_t weight_bits,
                               std::vector<int32_t>* slot_weights, CodeSlot&& code) {
  slot_weights->assign(graph.edge_ids.size(), 0);
  const int64_t unit = int64_t{1} << weight_bits;
  for (uint32_t v = 0; v < graph.num_vertices; ++v) {
    int64_t known_sum = 0;
    uint32_t unknown = graph.offsets[v + 1] - graph.offsets[v];
    for (uint32_t k = graph.offsets[v]; k < graph.offsets[v + 1]; ++k, --unknown) {
      const int64_t prediction = DivideRounded(unit - known_sum, unknown);
      const int32_t value = code(k, static_cast<int32_t>(prediction), unknown);
      (*slot_weights)[k] = value;
      known_sum += value;
    }
  }
}

// Which of the two traversals a weight block uses.
enum class WeightLayout {
  kSymmetricPerEdge,   // dd: one weight per undirected edge, TraverseSymmetricWeights
  kAsymmetricPerSlot,  // dd-asym: one weight per CSR slot, TraverseAsymmetricWeights
};

template <typename Code>
void TraverseWeights(WeightLayout layout, const IncidentEdges& graph, int32_t weight_bits,
                     std::vector<int32_t>* weights, Code&& code) {
  if (layout == WeightLayout::kSymmetricPerEdge) {
    TraverseSymmetricWeights(graph, weight_bits, weights, code);
  } else {
    TraverseAsymmetricWeights(graph, weight_bits, weights, code);
  }
}

}  // namespace ddc::codec

#endif  // DDC_CODEC_DD_WEIGHT_CODING_SHARED_H_
