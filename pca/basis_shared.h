// SPDX-License-Identifier: Apache-2.0
// The quantized PCA basis and mean trajectory, shared by the basis encoder and decoder:
// quantization scales, the integer temporal prediction, the entropy-coding contexts and the
// dequantization. Wire format: docs/FORMAT.md, "PCA basis and mean".
//
// Quantization (all vectors in the trajectory layout of pca/trajectory_layout.h, index k·F + f):
//   basis  B (3F × r), orthonormal, so every entry lies in [−1, 1]:
//            q = round(b · S),  S = 2^(basis_bits − 1) − 1,  q in [−S, S];  b̂ = q / S
//   mean   μ (3F), in the animation's units, with a step h > 0 chosen by the encoder and an
//          origin o_k per axis (integer, in steps: the rounded centroid of the axis's third):
//            q = round(μ / h) − o_k,  |q| <= kMaxMeanMagnitude;          μ̂ = (o_k + q) · h
// round() is to nearest, halves away from zero. b̂ and μ̂ are single IEEE-754 double operations
// on both sides (one division, one multiplication of an exact integer), hence bit-identical
// everywhere. The origin makes the mean's range relative to the motion, not to the position:
// an animation 10 km from the origin quantizes as finely as one at it.
//
// Temporal prediction, in integers, inside each 3F-vector and separately in each of its x, y, z
// thirds s_0 .. s_{F−1} (the thirds never predict from each other):
//   kNone          e_f = s_f
//   kFirstOrder    e_f = s_f − s_{f−1}                      (s_{−1} = 0)
//   kSecondOrder   e_f = s_f − (2·s_{f−1} − s_{f−2})  for f >= 2;  e_1 = s_1 − s_0;  e_0 = s_0
// The order is chosen per vector by the encoder and signalled.
#ifndef DDC_PCA_BASIS_SHARED_H_
#define DDC_PCA_BASIS_SHARED_H_

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "bitstream/adaptive_models.h"
#include "ddcodec/status.h"

namespace ddc::pca {

inline constexpr int kMinBasisBits = 2;
inline constexpr int kMaxBasisBits = 24;
// Largest |q| of a quantized mean entry (so second-order residuals fit in int32 comfortably).
inline constexpr int32_t kMaxMeanMagnitude = (1 << 28) - 1;
// Largest |o_k| of a mean origin: o_k + q stays below 2^52, so it is exact in a double.
inline constexpr int64_t kMaxMeanOrigin = (int64_t{1} << 52) - (int64_t{1} << 28);

// S = 2^(bits − 1) − 1 for bits in [kMinBasisBits, kMaxBasisBits].
inline int32_t BasisScale(int basis_bits) { return (int32_t{1} << (basis_bits - 1)) - 1; }

// Wire values (2 bits' worth, coded with an adaptive 3-symbol model): append-only.
enum class TemporalPrediction : uint8_t {
  kNone = 0,
  kFirstOrder = 1,
  kSecondOrder = 2,
};
inline constexpr int kNumTemporalPredictions = 3;

// The sizes and parameters a decoder must know before reading the payload; the codec carries
// them in its own header.
struct BasisLayout {
  uint32_t num_frames = 0;               // F >= 1: every vector has 3F entries
  uint32_t rank = 0;                     // r >= 0 basis vectors
  int basis_bits = 0;                    // in [kMinBasisBits, kMaxBasisBits]
  double mean_step = 0.0;                // h: finite, > 0
  std::array<int64_t, 3> mean_origin{};  // o_k, in steps of h: |o_k| <= kMaxMeanOrigin
};

// Checks a layout: kInvalidArgument naming the bad field (F = 0, bits out of range, step not
// finite or <= 0, an origin beyond kMaxMeanOrigin, r > 3F, or 3F·(r + 1) values exceeding 2^31).
Status ValidateBasisLayout(const BasisLayout& layout);

// The quantized mean and basis: every integer that is entropy-coded.
struct QuantizedBasis {
  BasisLayout layout;
  std::vector<int32_t> mean;   // 3F values, trajectory layout
  std::vector<int32_t> basis;  // r × 3F values: vector j at [j·3F, (j + 1)·3F), trajectory layout

  // Vector j's 3F values (j < layout.rank).
  const int32_t* vector(uint32_t j) const {
    return basis.data() + size_t{j} * 3 * layout.num_frames;
  }
};

// Residuals of one 3F-vector (see the header comment). values and residuals hold 3F entries.
// Preconditions (met by quantized vectors): |values| <= 2^28, so every residual fits in int32.
void PredictResiduals(const int32_t* values, uint32_t num_frames, TemporalPrediction order,
                      int32_t* residuals);

// Inverse of PredictResiduals. Computed in 64 bits; returns kCorruptData when a value leaves
// [−max_magnitude, max_magnitude] (which no valid stream produces), leaving values partly
// written. Safe on untrusted residuals.
Status UndoPrediction(const int32_t* residuals, uint32_t num_frames, TemporalPrediction order,
                      int32_t max_magnitude, int32_t* values);

// μ̂ (3F) and B̂ (3F × r) from the integers.
Eigen::VectorXd DequantizeMean(const QuantizedBasis& quantized);
Eigen::MatrixXd DequantizeBasis(const QuantizedBasis& quantized);

namespace internal {

// The adaptive contexts of one basis payload, created identically by encoder and decoder.
// Residuals are coded with one of kNumMagnitudeContexts integer models, selected by the
// magnitude of the two previous residuals of the payload (m = (|e'| + |e''| + 1) >> 1, context
// = min(bit length of m, kNumMagnitudeContexts − 1)), so a model sees residuals of a similar
// scale, whichever vector, third or order they come from. The order symbols have their own model.
class BasisContexts {
 public:
  static constexpr int kNumMagnitudeContexts = 20;

  BasisContexts() : orders_(kNumTemporalPredictions) {}

  bitstream::AdaptiveFrequencyModel& orders() { return orders_; }
  bitstream::AdaptiveIntegerModel& ResidualModel() { return residuals_[Context()]; }
  // Records a coded residual (updates the context of the next one).
  void Push(int32_t residual) {
    previous2_ = previous1_;
    previous1_ =
        residual < 0 ? 0u - static_cast<uint32_t>(residual) : static_cast<uint32_t>(residual);
  }

 private:
  int Context() const {
    const uint64_t m = (uint64_t{previous1_} + previous2_ + 1) >> 1;
    int bits = 0;
    for (uint64_t x = m; x != 0; x >>= 1) ++bits;
    return bits < kNumMagnitudeContexts ? bits : kNumMagnitudeContexts - 1;
  }

  bitstream::AdaptiveFrequencyModel orders_;
  std::array<bitstream::AdaptiveIntegerModel, kNumMagnitudeContexts> residuals_;
  uint32_t previous1_ = 0;
  uint32_t previous2_ = 0;
};

}  // namespace internal
}  // namespace ddc::pca

#endif  // DDC_PCA_BASIS_SHARED_H_
