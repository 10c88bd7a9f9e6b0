// SPDX-License-Identifier: Apache-2.0
// The δ quantization stage, pluggable: the plain high-pass quantizer rounds every δ and
// anchor coefficient independently; error-feedback schemes, which look at what the decoder
// will reconstruct, implement the same interface.
#ifndef DDC_CODEC_DELTA_QUANTIZER_ENCODER_H_
#define DDC_CODEC_DELTA_QUANTIZER_ENCODER_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

#include "ddcodec/status.h"

namespace ddc::codec {

// What a quantizer may look at. All matrices are those the decoder will rebuild (L from the
// decoded weights or average frame).
struct DeltaQuantizationInput {
  const Eigen::SparseMatrix<double>& L;  // V x V
  const std::vector<uint32_t>& anchors;  // sorted, distinct
  double anchor_weight;                  // ω
  double step;                           // > 0, input units
  const Eigen::MatrixXd& deltas;         // D = L·C, V x r
  const Eigen::MatrixXd& anchor_values;  // C at the anchors, A x r
};

struct QuantizedDeltas {
  Eigen::MatrixXi deltas;         // V x r, |value| <= kMaxQuantizedMagnitude
  Eigen::MatrixXi anchor_values;  // A x r
};

class DeltaQuantizer {
 public:
  virtual ~DeltaQuantizer() = default;
  // Errors: kInvalidArgument when a value does not fit the integer range (the step is too
  // small for the data).
  virtual Result<QuantizedDeltas> Quantize(const DeltaQuantizationInput& input) const = 0;
};

// q = round(value / step) for every δ and anchor coefficient.
class UniformDeltaQuantizer : public DeltaQuantizer {
 public:
  Result<QuantizedDeltas> Quantize(const DeltaQuantizationInput& input) const override;
};

}  // namespace ddc::codec

#endif  // DDC_CODEC_DELTA_QUANTIZER_ENCODER_H_
