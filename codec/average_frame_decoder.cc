// SPDX-License-Identifier: Apache-2.0
#include "codec/average_frame_decoder.h"

#include <cmath>

#include "base/status_macros.h"
#include "bitstream/adaptive_models.h"
#include "bitstream/range_decoder.h"
#include "codec/integer_math_shared.h"

namespace ddc::codec {
Result<AverageFrameGridded> DecodeAverageFrame(const laplacian::MeshTopology& topology,
                                               bitstream::ByteReader* in) {
  AverageFrameGrid spec;
  DDC_ASSIGN_OR_RETURN(const uint8_t bits, in->ReadU8());
  DDC_FAIL_IF(bits < 4 || bits > 24, kCorruptData, "average frame: grid bits out of range");
  spec.bits = bits;
  for (int k = 0; k < 3; ++k) {
    DDC_ASSIGN_OR_RETURN(const uint64_t raw, in->ReadU64());
    spec.origin[k] = BitsToDouble(raw);
    DDC_FAIL_IF(!std::isfinite(spec.origin[k]), kCorruptData, "average frame: origin not finite");
  }
  DDC_ASSIGN_OR_RETURN(const uint64_t raw_cell, in->ReadU64());
  spec.cell = BitsToDouble(raw_cell);
  DDC_FAIL_IF(!std::isfinite(spec.cell) || !(spec.cell > 0), kCorruptData,
              "average frame: cell size not positive");

  const uint32_t n = topology.num_vertices();
  const int64_t max_q = (int64_t{1} << bits) - 1;
  std::vector<std::array<int32_t, 3>> grid(n);
  std::vector<uint8_t> known(n, 0);
  bitstream::RangeDecoder decoder(in);
  std::array<bitstream::AdaptiveIntegerModel, 3> models;
  std::array<int64_t, 3> previous = {0, 0, 0};
  bool out_of_range = false;
  for (uint32_t v : AverageFrameVisitOrder(topology)) {
    const auto prediction = PredictGridPosition(topology, v, grid, known, previous);
    for (int k = 0; k < 3; ++k) {
      const int64_t q = prediction[k] + models[k].Decode(decoder);
      if (q < 0 || q > max_q) out_of_range = true;
      grid[v][k] = static_cast<int32_t>(q < 0 ? 0 : (q > max_q ? max_q : q));
      previous[k] = grid[v][k];
    }
    known[v] = 1;
  }
  DDC_FAIL_IF(out_of_range, kCorruptData, "average frame: grid coordinate out of range");
  DDC_RETURN_IF_ERROR(decoder.Finish());
  return AverageFrameGridded{spec, std::move(grid)};
}

}  // namespace ddc::codec
