// SPDX-License-Identifier: Apache-2.0
#include "codec/average_frame_shared.h"

#include <queue>

#include "codec/integer_math_shared.h"

namespace ddc::codec {

std::vector<uint32_t> AverageFrameVisitOrder(const laplacian::MeshTopology& topology) {
  const uint32_t n = topology.num_vertices();
  std::vector<uint32_t> order;
  order.reserve(n);
  std::vector<uint8_t> seen(n, 0);
  const auto& offsets = topology.ring_offsets();
  const auto& neighbors = topology.ring_neighbors();
  for (uint32_t start = 0; start < n; ++start) {
    if (seen[start]) continue;
    std::queue<uint32_t> queue;
    queue.push(start);
    seen[start] = 1;
    while (!queue.empty()) {
      const uint32_t v = queue.front();
      queue.pop();
      order.push_back(v);
      for (uint32_t k = offsets[v]; k < offsets[v + 1]; ++k) {
        const uint32_t u = neighbors[k];
        if (!seen[u]) {
          seen[u] = 1;
          queue.push(u);
        }
      }
    }
  }
  return order;
}

std::array<int64_t, 3> PredictGridPosition(const laplacian::MeshTopology& topology, uint32_t v,
                                           const std::vector<std::array<int32_t, 3>>& grid,
                                           const std::vector<uint8_t>& known,
                                           const std::array<int64_t, 3>& fallback) {
  const auto& offsets = topology.ring_offsets();
  const auto& neighbors = topology.ring_neighbors();
  const auto& ring_edges = topology.ring_edges();
  const auto& opposite_offsets = topology.opposite_offsets();
  const auto& opposites = topology.opposite_vertices();

  std::array<int64_t, 3> parallelogram_sum = {0, 0, 0};
  int64_t parallelograms = 0;
  std::array<int64_t, 3> neighbor_sum = {0, 0, 0};
  int64_t known_neighbors = 0;
  for (uint32_t k = offsets[v]; k < offsets[v + 1]; ++k) {
    const uint32_t a = neighbors[k];
    if (!known[a]) continue;
    for (int c = 0; c < 3; ++c) neighbor_sum[c] += grid[a][c];
    ++known_neighbors;
    // Triangles (v, a, b): the opposite vertices of edge va.
    const uint32_t va = ring_edges[k];
    for (uint32_t o = opposite_offsets[va]; o < opposite_offsets[va + 1]; ++o) {
      const uint32_t b = opposites[o];
      if (!known[b]) continue;
      const uint32_t ab = topology.FindEdge(a, b);
      if (ab == laplacian::MeshTopology::kNone) continue;
      for (uint32_t p = opposite_offsets[ab]; p < opposite_offsets[ab + 1]; ++p) {
        const uint32_t c = opposites[p];
        if (c == v || !known[c]) continue;
        for (int i = 0; i < 3; ++i) {
          parallelogram_sum[i] += int64_t{grid[a][i]} + grid[b][i] - grid[c][i];
        }
        ++parallelograms;
      }
    }
  }
  std::array<int64_t, 3> prediction = fallback;
  if (parallelograms > 0) {
    for (int i = 0; i < 3; ++i) prediction[i] = DivideRounded(parallelogram_sum[i], parallelograms);
  } else if (known_neighbors > 0) {
    for (int i = 0; i < 3; ++i) prediction[i] = DivideRounded(neighbor_sum[i], known_neighbors);
  }
  return prediction;
}

Eigen::MatrixXd DequantizeAverageFrame(const AverageFrameGrid& grid_spec,
                                       const std::vector<std::array<int32_t, 3>>& grid) {
  Eigen::MatrixXd positions(static_cast<Eigen::Index>(grid.size()), 3);
  for (size_t v = 0; v < grid.size(); ++v) {
    for (int k = 0; k < 3; ++k) {
      positions(static_cast<Eigen::Index>(v), k) =
          grid_spec.origin[k] + grid[v][k] * grid_spec.cell;
    }
  }
  return positions;
}

}  // namespace ddc::codec
