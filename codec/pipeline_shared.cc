// SPDX-License-Identifier: Apache-2.0
#include "codec/pipeline_shared.h"

#include <algorithm>
#include <cmath>

#include "laplacian/operators.h"

namespace ddc::codec {

BusyVertex FindVertexWithTooManyNeighbours(uint32_t num_vertices,
                                           const std::vector<uint32_t>& triangles) {
  std::vector<uint32_t> corners(num_vertices, 0);
  for (const uint32_t v : triangles) ++corners[v];
  std::vector<uint64_t> pairs;  // (vertex, neighbour) of busy vertices
  for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = triangles[t + k];
      if (corners[v] <= kMaxVertexNeighbours / 2) continue;
      for (int j = 1; j < 3; ++j) {
        const uint32_t u = triangles[t + (k + j) % 3];
        if (u != v) pairs.push_back(uint64_t{v} << 32 | u);
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (size_t i = 0; i < pairs.size();) {
    const auto v = static_cast<uint32_t>(pairs[i] >> 32);
    size_t j = i;
    while (j < pairs.size() && static_cast<uint32_t>(pairs[j] >> 32) == v) ++j;
    if (j - i > kMaxVertexNeighbours) return {v, j - i};
    i = j;
  }
  return {};
}
namespace {

std::vector<double> ToWeights(const std::vector<int32_t>& q, int32_t weight_bits) {
  std::vector<double> w(q.size());
  const double scale = std::ldexp(1.0, -weight_bits);
  for (size_t i = 0; i < q.size(); ++i) w[i] = q[i] * scale;
  return w;
}

}  // namespace

IncidentEdges IncidentEdgesOf(const laplacian::MeshTopology& topology) {
  IncidentEdges graph;
  graph.num_vertices = topology.num_vertices();
  graph.edges.reserve(topology.num_edges());
  for (const auto& e : topology.edges()) graph.edges.emplace_back(e[0], e[1]);
  graph.offsets = topology.ring_offsets();
  graph.edge_ids = topology.ring_edges();
  return graph;
}

Result<Eigen::SparseMatrix<double>> SymmetricLaplacianFromWeights(
    const laplacian::MeshTopology& topology, const std::vector<int32_t>& weights,
    int32_t weight_bits) {
  return laplacian::AssembleSymmetric(topology, ToWeights(weights, weight_bits));
}

Result<Eigen::SparseMatrix<double>> AsymmetricLaplacianFromWeights(
    const laplacian::MeshTopology& topology, const std::vector<int32_t>& slot_weights,
    int32_t weight_bits) {
  return laplacian::AssembleAsymmetric(topology, ToWeights(slot_weights, weight_bits));
}

Result<Eigen::SparseMatrix<double>> GeometricLaplacian(LaplacianKind kind,
                                                       const laplacian::MeshTopology& topology,
                                                       const Eigen::MatrixXd& average_frame) {
  switch (kind) {
    case LaplacianKind::kTutte:
      return laplacian::BuildCombinatorialLaplacian(LaplacianKind::kTutte, topology);
    case LaplacianKind::kKirchhoff:
      return laplacian::BuildCombinatorialLaplacian(LaplacianKind::kKirchhoff, topology);
    case LaplacianKind::kMeanValueAverage:
      return laplacian::BuildLaplacian(LaplacianKind::kMeanValue, topology, average_frame);
    case LaplacianKind::kCotanAverage:
      return laplacian::BuildLaplacian(LaplacianKind::kCotan, topology, average_frame);
    case LaplacianKind::kDd:
    case LaplacianKind::kDdAsymmetric:
      return Status(StatusCode::kInternal, "GeometricLaplacian called for a fitted kind");
    case LaplacianKind::kCotan:
    case LaplacianKind::kCotanArea:
    case LaplacianKind::kSymCotan:
    case LaplacianKind::kMeanValue:
      break;
  }
  return Status(StatusCode::kInternal, "GeometricLaplacian called for a kind no stream has");
}

}  // namespace ddc::codec
