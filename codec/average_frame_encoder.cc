// SPDX-License-Identifier: Apache-2.0
#include "codec/average_frame_encoder.h"

#include <algorithm>
#include <cmath>

#include "bitstream/adaptive_models.h"
#include "bitstream/range_encoder.h"
#include "codec/integer_math_shared.h"

namespace ddc::codec {
Eigen::MatrixXd EncodeAverageFrame(const laplacian::MeshTopology& topology,
                                   const Eigen::MatrixXd& positions, int32_t bits,
                                   bitstream::ByteWriter* out) {
  AverageFrameGrid spec;
  spec.bits = bits;
  const Eigen::RowVector3d low = positions.colwise().minCoeff();
  const Eigen::RowVector3d high = positions.colwise().maxCoeff();
  const double extent = (high - low).maxCoeff();
  const double max_q = std::ldexp(1.0, bits) - 1.0;
  spec.cell = extent > 0 ? extent / max_q : 1.0;
  for (int k = 0; k < 3; ++k) spec.origin[k] = low[k];

  const auto n = static_cast<size_t>(positions.rows());
  std::vector<std::array<int32_t, 3>> grid(n);
  for (size_t v = 0; v < n; ++v) {
    for (int k = 0; k < 3; ++k) {
      const double q =
          std::round((positions(static_cast<Eigen::Index>(v), k) - spec.origin[k]) / spec.cell);
      grid[v][k] = static_cast<int32_t>(std::clamp(q, 0.0, max_q));
    }
  }

  out->WriteU8(static_cast<uint8_t>(bits));
  for (int k = 0; k < 3; ++k) out->WriteU64(DoubleToBits(spec.origin[k]));
  out->WriteU64(DoubleToBits(spec.cell));

  bitstream::RangeEncoder encoder(out);
  std::array<bitstream::AdaptiveIntegerModel, 3> models;
  std::vector<uint8_t> known(n, 0);
  std::array<int64_t, 3> previous = {0, 0, 0};
  for (uint32_t v : AverageFrameVisitOrder(topology)) {
    const auto prediction = PredictGridPosition(topology, v, grid, known, previous);
    for (int k = 0; k < 3; ++k) {
      models[k].Encode(encoder, static_cast<int32_t>(grid[v][k] - prediction[k]));
      previous[k] = grid[v][k];
    }
    known[v] = 1;
  }
  encoder.Finish();
  return DequantizeAverageFrame(spec, grid);
}

}  // namespace ddc::codec
