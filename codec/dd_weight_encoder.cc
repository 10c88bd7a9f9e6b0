// SPDX-License-Identifier: Apache-2.0
#include "codec/dd_weight_encoder.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "bitstream/adaptive_models.h"
#include "bitstream/range_encoder.h"
#include "codec/integer_columns_shared.h"

namespace ddc::codec {

std::vector<int32_t> QuantizeWeights(const std::vector<double>& weights, int32_t weight_bits) {
  std::vector<int32_t> q(weights.size());
  const double scale = std::ldexp(1.0, weight_bits);
  for (size_t e = 0; e < weights.size(); ++e) {
    const double v = std::clamp(std::round(weights[e] * scale), -double{kMaxQuantizedMagnitude},
                                double{kMaxQuantizedMagnitude});
    q[e] = static_cast<int32_t>(v);
  }
  return q;
}

Status EncodeWeights(const IncidentEdges& graph, WeightLayout layout, int32_t weight_bits,
                     const std::vector<int32_t>& weights, bitstream::ByteWriter* out) {
  // Residuals first, in 64 bits: a prediction from weights near ±kMaxQuantizedMagnitude can
  // be ~2^31 away from the weight (the fuzzer's roundtrip target found one).
  std::vector<int32_t> residuals;
  std::vector<uint32_t> unknown_lefts;  // the model context of each residual
  bool representable = true;
  std::vector<int32_t> rebuilt;
  TraverseWeights(layout, graph, weight_bits, &rebuilt,
                  [&](uint32_t index, int32_t prediction, uint32_t unknown_left) {
                    const int64_t residual = int64_t{weights[index]} - prediction;
                    if (residual < std::numeric_limits<int32_t>::min() ||
                        residual > std::numeric_limits<int32_t>::max()) {
                      representable = false;
                    }
                    residuals.push_back(static_cast<int32_t>(residual));
                    unknown_lefts.push_back(unknown_left);
                    return weights[index];
                  });
  if (!representable) {
    return Status(StatusCode::kNumericalFailure,
                  "DD weights too large to code (ill-conditioned fit); try a larger dd_ridge");
  }
  bitstream::RangeEncoder encoder(out);
  DdWeightModels models;
  for (size_t i = 0; i < residuals.size(); ++i) {
    models.For(unknown_lefts[i]).Encode(encoder, residuals[i]);
  }
  encoder.Finish();
  return OkStatus();
}

}  // namespace ddc::codec
