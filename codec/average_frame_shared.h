// SPDX-License-Identifier: Apache-2.0
// The per-vertex temporal average frame that the *-average Laplacians are built on
// (Váša et al. 2014). It is quantized on a uniform grid and predicted along a traversal of
// the connectivity; both sides build the operator from the dequantized frame, so they agree.
#ifndef DDC_CODEC_AVERAGE_FRAME_SHARED_H_
#define DDC_CODEC_AVERAGE_FRAME_SHARED_H_

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "laplacian/mesh_topology.h"

namespace ddc::codec {

// Uniform grid: coordinate k of a vertex is origin[k] + q * cell, q in [0, 2^bits - 1].
struct AverageFrameGrid {
  std::array<double, 3> origin = {0, 0, 0};
  double cell = 1.0;  // > 0 and finite
  int32_t bits = 14;  // 4..24
};

// A decoded average frame: the grid and its integer coordinates, one per vertex.
struct AverageFrameGridded {
  AverageFrameGrid spec;
  std::vector<std::array<int32_t, 3>> coordinates;
};

// Every vertex once: breadth-first from the lowest unvisited index, neighbours in ring
// order. Depends only on the connectivity.
std::vector<uint32_t> AverageFrameVisitOrder(const laplacian::MeshTopology& topology);

// Integer prediction of vertex v's grid coordinates from those already known
// (known[u] != 0): the mean of every parallelogram a + b - c over triangles (v, a, b) whose
// neighbour (a, b, c) across edge ab is known; else the mean of the known ring neighbours;
// else `fallback`. Rounded with DivideRounded; exact on both sides.
std::array<int64_t, 3> PredictGridPosition(const laplacian::MeshTopology& topology, uint32_t v,
                                           const std::vector<std::array<int32_t, 3>>& grid,
                                           const std::vector<uint8_t>& known,
                                           const std::array<int64_t, 3>& fallback);

// Positions (V x 3) of the grid coordinates.
Eigen::MatrixXd DequantizeAverageFrame(const AverageFrameGrid& grid_spec,
                                       const std::vector<std::array<int32_t, 3>>& grid);

}  // namespace ddc::codec

#endif  // DDC_CODEC_AVERAGE_FRAME_SHARED_H_
