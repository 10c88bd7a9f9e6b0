// SPDX-License-Identifier: Apache-2.0
#include "pca/basis_shared.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "base/status_builders.h"

namespace ddc::pca {
namespace {

// Prediction of s_f from the values before it in the same third.
inline int64_t Predict(const int32_t* third, uint32_t f, TemporalPrediction order) {
  switch (order) {
    case TemporalPrediction::kNone:
      return 0;
    case TemporalPrediction::kFirstOrder:
      return f >= 1 ? int64_t{third[f - 1]} : 0;
    case TemporalPrediction::kSecondOrder:
      if (f >= 2) return 2 * int64_t{third[f - 1]} - third[f - 2];
      return f == 1 ? int64_t{third[0]} : 0;
  }
  return 0;
}

}  // namespace

Status ValidateBasisLayout(const BasisLayout& layout) {
  if (layout.num_frames == 0) return InvalidArgument("basis layout: no frames");
  if (layout.basis_bits < kMinBasisBits || layout.basis_bits > kMaxBasisBits) {
    return InvalidArgument("basis layout: basis_bits " + std::to_string(layout.basis_bits) +
                           " outside [" + std::to_string(kMinBasisBits) + ", " +
                           std::to_string(kMaxBasisBits) + "]");
  }
  if (!(layout.mean_step > 0.0) || !std::isfinite(layout.mean_step)) {
    return InvalidArgument("basis layout: mean step must be finite and > 0");
  }
  for (int k = 0; k < 3; ++k) {
    if (layout.mean_origin[k] < -kMaxMeanOrigin || layout.mean_origin[k] > kMaxMeanOrigin) {
      return InvalidArgument("basis layout: mean origin " + std::to_string(layout.mean_origin[k]) +
                             " of axis " + std::to_string(k) + " beyond 2^52 steps");
    }
  }
  const uint64_t width = 3 * uint64_t{layout.num_frames};
  if (layout.rank > width) {
    return InvalidArgument("basis layout: rank " + std::to_string(layout.rank) +
                           " exceeds 3F = " + std::to_string(width));
  }
  if (width * (uint64_t{layout.rank} + 1) > (uint64_t{1} << 31)) {
    return InvalidArgument("basis layout: 3F x (r + 1) values exceed 2^31");
  }
  return OkStatus();
}

void PredictResiduals(const int32_t* values, uint32_t num_frames, TemporalPrediction order,
                      int32_t* residuals) {
  for (int k = 0; k < 3; ++k) {
    const int32_t* third = values + size_t(k) * num_frames;
    int32_t* out = residuals + size_t(k) * num_frames;
    for (uint32_t f = 0; f < num_frames; ++f) {
      out[f] = static_cast<int32_t>(third[f] - Predict(third, f, order));
    }
  }
}

Status UndoPrediction(const int32_t* residuals, uint32_t num_frames, TemporalPrediction order,
                      int32_t max_magnitude, int32_t* values) {
  for (int k = 0; k < 3; ++k) {
    const int32_t* in = residuals + size_t(k) * num_frames;
    int32_t* third = values + size_t(k) * num_frames;
    for (uint32_t f = 0; f < num_frames; ++f) {
      const int64_t value = in[f] + Predict(third, f, order);
      if (value < -int64_t{max_magnitude} || value > max_magnitude) {
        return Status(StatusCode::kCorruptData, "basis value " + std::to_string(value) +
                                                    " outside [-" + std::to_string(max_magnitude) +
                                                    ", " + std::to_string(max_magnitude) + "]");
      }
      third[f] = static_cast<int32_t>(value);
    }
  }
  return OkStatus();
}

Eigen::VectorXd DequantizeMean(const QuantizedBasis& quantized) {
  const BasisLayout& layout = quantized.layout;
  Eigen::VectorXd mean(static_cast<Eigen::Index>(quantized.mean.size()));
  for (size_t i = 0; i < quantized.mean.size(); ++i) {
    const size_t axis = std::min<size_t>(i / layout.num_frames, 2);
    // o_k + q is an integer below 2^52: exact in a double, so one rounding, the product's.
    const auto steps = static_cast<double>(layout.mean_origin[axis] + quantized.mean[i]);
    mean[static_cast<Eigen::Index>(i)] = steps * layout.mean_step;
  }
  return mean;
}

Eigen::MatrixXd DequantizeBasis(const QuantizedBasis& quantized) {
  const Eigen::Index width = 3 * static_cast<Eigen::Index>(quantized.layout.num_frames);
  const Eigen::Index rank = quantized.layout.rank;
  const double scale = BasisScale(quantized.layout.basis_bits);
  Eigen::MatrixXd basis(width, rank);
  for (Eigen::Index j = 0; j < rank; ++j) {
    const int32_t* v = quantized.vector(static_cast<uint32_t>(j));
    for (Eigen::Index i = 0; i < width; ++i) basis(i, j) = v[i] / scale;
  }
  return basis;
}

}  // namespace ddc::pca
