// SPDX-License-Identifier: Apache-2.0
// Quantization and entropy coding of the PCA mean trajectory and basis (encoder side).
// Quantization, prediction and contexts: pca/basis_shared.h; bytes: docs/FORMAT.md,
// "PCA basis and mean". The decoder is pca/basis_decoder.h.
//
// Typical use (C against the *dequantized* basis, so encoder and decoder agree on what C means):
//   DDC_ASSIGN_OR_RETURN(PcaResult pca, ComputePca(T, options));
//   DDC_ASSIGN_OR_RETURN(QuantizedBasis q,
//                        QuantizeBasis(pca.mean, pca.basis, /*basis_bits=*/16, DefaultMeanStep(T,
//                        F)));
//   DDC_ASSIGN_OR_RETURN(BasisCodingStats stats, EncodeBasis(q, {}, &writer));
//   DDC_ASSIGN_OR_RETURN(Eigen::MatrixXd C, ProjectOnBasis(T, DequantizeMean(q),
//   DequantizeBasis(q)));
#ifndef DDC_PCA_BASIS_ENCODER_H_
#define DDC_PCA_BASIS_ENCODER_H_

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bitstream/byte_io.h"
#include "ddcodec/status.h"
#include "pca/basis_shared.h"
#include "pca/trajectory_rows.h"

namespace ddc::pca {

// Quantizes a mean trajectory (3F, animation units) and a basis (3F × r, entries in [−1, 1] as
// for orthonormal columns) as specified in pca/basis_shared.h.
// Errors: kInvalidArgument when mean.size() is not a positive multiple of 3, basis.rows() differs
// from it, a value is not finite, a basis entry has |b| > 1 + 1e-9, basis_bits is outside
// [kMinBasisBits, kMaxBasisBits], mean_step is not finite and > 0, a third's centroid lies more
// than kMaxMeanOrigin steps from 0, or a value more than kMaxMeanMagnitude steps from its third's
// centroid (step too small for the motion: see MeanStepForMotion). Thread-safe.
Result<QuantizedBasis> QuantizeBasis(const Eigen::VectorXd& mean, const Eigen::MatrixXd& basis,
                                     int basis_bits, double mean_step);

// A mean step that keeps the mean's quantization error negligible next to any sensible δ step:
// the first frame's bounding-box diagonal × 2^-16 (≈ 1.5e-5 of the model's size; the error per
// coordinate is at most half of it). trajectories: V × 3F (pca/trajectory_layout.h). Returns
// 2^-16 for a degenerate first frame (all vertices at one point).
double DefaultMeanStep(const Eigen::MatrixXd& trajectories, uint32_t num_frames);
double DefaultMeanStep(const TrajectoryRows& trajectories);
// The same rule for a diagonal the caller measured (e.g. over the vertices faces reference).
double MeanStepOfDiagonal(double diagonal);

// `step`, or the finest coarser step at which every value of the mean (3F) lies within
// kMaxMeanMagnitude steps of its third's rounded centroid (QuantizeBasis's range): an animation
// that travels more than 2^28 steps (4096 first-frame diagonals at the default step) gets a
// coarser mean rather than an error.
double MeanStepForMotion(const Eigen::VectorXd& mean, double step);

// How the temporal prediction order of each vector is chosen.
enum class PredictionChoice {
  kBest = 0,  // per vector: the order whose trial coding (same contexts) is shortest
  kNone = 1,  // force one order for every vector (e.g. to measure what prediction saves)
  kFirstOrder = 2,
  kSecondOrder = 3,
};

struct BasisEncoderOptions {
  PredictionChoice prediction = PredictionChoice::kBest;
};

// Sizes of what EncodeBasis wrote, per part (exact: the two parts are separate range-coded
// streams).
struct BasisCodingStats {
  size_t mean_bytes = 0;   // the mean trajectory's stream
  size_t basis_bytes = 0;  // the basis's stream, order symbols included
  double order_bits = 0;   // of basis_bytes: the r order symbols (their ideal code length)
  TemporalPrediction mean_order = TemporalPrediction::kNone;
  std::vector<TemporalPrediction> orders;                   // per basis vector
  std::array<int, kNumTemporalPredictions> order_counts{};  // basis vectors per order

  size_t total_bytes() const { return mean_bytes + basis_bytes; }
  // basis_bytes · 8 / (r · 3F); 0 for r = 0.
  double BitsPerBasisValue(const BasisLayout& layout) const;
};

// Appends the mean stream, then the basis stream, to *out (docs/FORMAT.md). The layout
// (F, r, basis_bits, mean_step) is not written: the caller's header carries it and gives it to
// DecodeBasis. Byte-deterministic for a given input and options.
// Errors: kInvalidArgument when the layout is invalid (ValidateBasisLayout), the vectors' sizes
// disagree with it, or a value is outside its documented range. Not thread-safe on *out.
Result<BasisCodingStats> EncodeBasis(const QuantizedBasis& quantized,
                                     const BasisEncoderOptions& options,
                                     bitstream::ByteWriter* out);

}  // namespace ddc::pca

#endif  // DDC_PCA_BASIS_ENCODER_H_
