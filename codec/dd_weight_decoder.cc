// SPDX-License-Identifier: Apache-2.0
#include "codec/dd_weight_decoder.h"

#include "base/status_macros.h"
#include "bitstream/adaptive_models.h"
#include "bitstream/range_decoder.h"
#include "codec/integer_columns_shared.h"

namespace ddc::codec {
namespace {

// Decodes one weight as prediction + residual, keeping it inside the representable range
// even for hostile data (the range coder's sticky error flags the damage).
int32_t DecodeWeight(bitstream::RangeDecoder& decoder, bitstream::AdaptiveIntegerModel& model,
                     int32_t prediction, bool* out_of_range) {
  const int64_t value = int64_t{prediction} + model.Decode(decoder);
  if (value > kMaxQuantizedMagnitude || value < -kMaxQuantizedMagnitude) {
    *out_of_range = true;
    return 0;
  }
  return static_cast<int32_t>(value);
}

}  // namespace

Result<std::vector<int32_t>> DecodeWeights(const IncidentEdges& graph, WeightLayout layout,
                                           int32_t weight_bits, bitstream::ByteReader* in) {
  bitstream::RangeDecoder decoder(in);
  DdWeightModels models;
  bool out_of_range = false;
  std::vector<int32_t> weights;
  TraverseWeights(layout, graph, weight_bits, &weights,
                  [&](uint32_t, int32_t prediction, uint32_t unknown_left) {
                    return DecodeWeight(decoder, models.For(unknown_left), prediction,
                                        &out_of_range);
                  });
  DDC_FAIL_IF(out_of_range, kCorruptData, "DD weight out of range");
  DDC_RETURN_IF_ERROR(decoder.Finish());
  return weights;
}

}  // namespace ddc::codec
