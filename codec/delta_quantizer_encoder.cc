// SPDX-License-Identifier: Apache-2.0
#include "codec/delta_quantizer_encoder.h"

#include <cmath>

#include "base/status_macros.h"
#include "codec/integer_columns_shared.h"

namespace ddc::codec {
namespace {

Result<Eigen::MatrixXi> RoundToSteps(const Eigen::MatrixXd& values, double step, const char* what) {
  Eigen::MatrixXi q(values.rows(), values.cols());
  for (Eigen::Index c = 0; c < values.cols(); ++c) {
    for (Eigen::Index r = 0; r < values.rows(); ++r) {
      const double v = std::round(values(r, c) / step);
      DDC_FAIL_IF(
          !(std::abs(v) <= kMaxQuantizedMagnitude), kInvalidArgument,
          std::string(what) + " do not fit the integer range at this step: use a larger step");
      q(r, c) = static_cast<int32_t>(v);
    }
  }
  return q;
}

}  // namespace

Result<QuantizedDeltas> UniformDeltaQuantizer::Quantize(const DeltaQuantizationInput& input) const {
  QuantizedDeltas out;
  DDC_ASSIGN_OR_RETURN(out.deltas, RoundToSteps(input.deltas, input.step, "delta-trajectories"));
  DDC_ASSIGN_OR_RETURN(out.anchor_values,
                       RoundToSteps(input.anchor_values, input.step, "anchor coefficients"));
  return out;
}

}  // namespace ddc::codec
