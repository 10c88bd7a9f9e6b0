// SPDX-License-Identifier: Apache-2.0
// Steps both sides of the codec take identically: the Laplacian built from decoded data,
// the δ quantization step, the frames rebuilt from coefficients.
#ifndef DDC_CODEC_PIPELINE_SHARED_H_
#define DDC_CODEC_PIPELINE_SHARED_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

#include "codec/dd_weight_coding_shared.h"
#include "ddcodec/options.h"
#include "ddcodec/status.h"
#include "laplacian/mesh_topology.h"

namespace ddc::codec {

// Anchor rows weigh as much as a Laplacian row: every supported operator has rows of unit
// scale (unit sums, or degree-sized for Kirchhoff, where the anchors are relatively weaker).
inline constexpr double kAnchorWeight = 1.0;

// Most distinct neighbours a vertex may have. The decoder factors normal equations (LᵀL plus
// the anchors) whose pattern holds a dense k × k block for a vertex with k neighbours, so its
// time grows with k³ and its memory with k²: a fan-triangulated polygon of 3000 corners took
// 12 s, one of 10^4 corners 6 min and 3 GB. The encoder refuses such meshes before any work;
// the decoder refuses such streams before building anything (docs/FORMAT.md, "Connectivity").
inline constexpr uint32_t kMaxVertexNeighbours = 4096;

// The first vertex (lowest index) with more than kMaxVertexNeighbours distinct neighbours in
// `triangles` (indices < num_vertices), and that count; {kNone, 0} when there is none.
// O(T) plus O(P log P) for the P corners of vertices in more than kMaxVertexNeighbours / 2
// triangles (only those can have that many neighbours).
struct BusyVertex {
  uint32_t vertex = laplacian::MeshTopology::kNone;
  size_t neighbours = 0;
};
BusyVertex FindVertexWithTooManyNeighbours(uint32_t num_vertices,
                                           const std::vector<uint32_t>& triangles);

// The incident-edge graph of the weight coder, with edge ids and CSR slots exactly those of
// `topology` (so slot weights line up with laplacian::AssembleAsymmetric).
IncidentEdges IncidentEdgesOf(const laplacian::MeshTopology& topology);

// L from integer weights: weight = q / 2^weight_bits; diagonal = -Σ of the row's weights.
Result<Eigen::SparseMatrix<double>> SymmetricLaplacianFromWeights(
    const laplacian::MeshTopology& topology, const std::vector<int32_t>& weights,
    int32_t weight_bits);
Result<Eigen::SparseMatrix<double>> AsymmetricLaplacianFromWeights(
    const laplacian::MeshTopology& topology, const std::vector<int32_t>& slot_weights,
    int32_t weight_bits);

// The operators that need no transmitted data (tutte, kirchhoff) or only the average
// frame (mv-average, cotan-average; positions V x 3).
Result<Eigen::SparseMatrix<double>> GeometricLaplacian(LaplacianKind kind,
                                                       const laplacian::MeshTopology& topology,
                                                       const Eigen::MatrixXd& average_frame);

}  // namespace ddc::codec

#endif  // DDC_CODEC_PIPELINE_SHARED_H_
