// SPDX-License-Identifier: Apache-2.0
#include "pca/basis_encoder.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "base/status_builders.h"
#include "base/status_macros.h"
#include "bitstream/range_encoder.h"
#include "pca/trajectory_layout.h"

namespace ddc::pca {
namespace {

constexpr double kRelativeMeanStep = 1.0 / 65536.0;

Status CheckQuantized(const QuantizedBasis& q) {
  DDC_RETURN_IF_ERROR(ValidateBasisLayout(q.layout));
  const size_t width = 3 * size_t{q.layout.num_frames};
  if (q.mean.size() != width || q.basis.size() != width * q.layout.rank) {
    return InvalidArgument("quantized basis: " + std::to_string(q.mean.size()) + " mean and " +
                           std::to_string(q.basis.size()) + " basis values for 3F = " +
                           std::to_string(width) + ", r = " + std::to_string(q.layout.rank));
  }
  for (int32_t v : q.mean) {
    if (v < -kMaxMeanMagnitude || v > kMaxMeanMagnitude)
      return InvalidArgument("mean value out of range");
  }
  const int32_t scale = BasisScale(q.layout.basis_bits);
  for (int32_t v : q.basis) {
    if (v < -scale || v > scale) return InvalidArgument("basis value out of range");
  }
  return OkStatus();
}

// Codes one vector: its order symbol, then its 3F residuals.
void EncodeVector(const int32_t* values, uint32_t num_frames, TemporalPrediction order,
                  internal::BasisContexts* contexts, bitstream::RangeEncoder* enc,
                  std::vector<int32_t>* residuals) {
  contexts->orders().Encode(*enc, static_cast<uint32_t>(order));
  PredictResiduals(values, num_frames, order, residuals->data());
  for (int32_t e : *residuals) {
    contexts->ResidualModel().Encode(*enc, e);
    contexts->Push(e);
  }
}

TemporalPrediction ChooseOrder(const int32_t* values, uint32_t num_frames,
                               const internal::BasisContexts& contexts, PredictionChoice choice,
                               std::vector<int32_t>* residuals) {
  switch (choice) {
    case PredictionChoice::kNone:
      return TemporalPrediction::kNone;
    case PredictionChoice::kFirstOrder:
      return TemporalPrediction::kFirstOrder;
    case PredictionChoice::kSecondOrder:
      return TemporalPrediction::kSecondOrder;
    case PredictionChoice::kBest:
      break;
  }
  TemporalPrediction best = TemporalPrediction::kNone;
  size_t best_size = 0;
  for (int o = 0; o < kNumTemporalPredictions; ++o) {
    const TemporalPrediction order = static_cast<TemporalPrediction>(o);
    internal::BasisContexts trial = contexts;
    bitstream::ByteWriter scratch;
    bitstream::RangeEncoder enc(&scratch);
    EncodeVector(values, num_frames, order, &trial, &enc, residuals);
    enc.Finish();
    if (o == 0 || scratch.size() < best_size) {  // ties keep the lower order
      best = order;
      best_size = scratch.size();
    }
  }
  return best;
}

double SymbolBits(const bitstream::AdaptiveFrequencyModel& model, uint32_t symbol) {
  return -std::log2(static_cast<double>(model.frequency(symbol)) / model.total());
}

}  // namespace

Result<QuantizedBasis> QuantizeBasis(const Eigen::VectorXd& mean, const Eigen::MatrixXd& basis,
                                     int basis_bits, double mean_step) {
  if (mean.size() == 0 || mean.size() % 3 != 0) {
    return InvalidArgument("mean trajectory has " + std::to_string(mean.size()) +
                           " entries, not a positive multiple of 3");
  }
  if (basis.rows() != mean.size()) {
    return InvalidArgument("basis has " + std::to_string(basis.rows()) + " rows, mean " +
                           std::to_string(mean.size()));
  }
  QuantizedBasis q;
  q.layout.num_frames = static_cast<uint32_t>(mean.size() / 3);
  q.layout.rank = static_cast<uint32_t>(basis.cols());
  q.layout.basis_bits = basis_bits;
  q.layout.mean_step = mean_step;
  DDC_RETURN_IF_ERROR(ValidateBasisLayout(q.layout));
  if (!mean.allFinite() || !basis.allFinite())
    return InvalidArgument("mean or basis is not finite");

  const Eigen::Index third = mean.size() / 3;
  q.mean.resize(static_cast<size_t>(mean.size()));
  for (int k = 0; k < 3; ++k) {
    const auto values = mean.segment(k * third, third);
    const double origin = std::round(values.mean() / mean_step);
    if (!(std::abs(origin) <= double(kMaxMeanOrigin))) {
      return InvalidArgument("mean step " + std::to_string(mean_step) +
                             " too small for a mean centred at " + std::to_string(values.mean()) +
                             " (more than 2^52 steps from the origin)");
    }
    q.layout.mean_origin[k] = static_cast<int64_t>(origin);
    for (Eigen::Index f = 0; f < third; ++f) {
      // Both terms are integers below 2^53: the difference is exact.
      const double scaled = std::round(values[f] / mean_step) - origin;
      if (std::abs(scaled) > kMaxMeanMagnitude) {
        return InvalidArgument("mean step " + std::to_string(mean_step) +
                               " too small for the mean's motion: " + std::to_string(values[f]) +
                               " lies more than 2^28 steps from its centre " +
                               std::to_string(values.mean()) + " (use MeanStepForMotion)");
      }
      q.mean[static_cast<size_t>(k * third + f)] = static_cast<int32_t>(scaled);
    }
  }
  const int32_t scale = BasisScale(basis_bits);
  q.basis.resize(static_cast<size_t>(basis.size()));
  for (Eigen::Index j = 0; j < basis.cols(); ++j) {
    for (Eigen::Index i = 0; i < basis.rows(); ++i) {
      const double b = basis(i, j);
      if (std::abs(b) > 1.0 + 1e-9) {
        return InvalidArgument("basis entry " + std::to_string(b) +
                               " outside [-1, 1]: not orthonormal");
      }
      const double scaled = std::clamp(std::round(b * scale), -double(scale), double(scale));
      q.basis[static_cast<size_t>(j * basis.rows() + i)] = static_cast<int32_t>(scaled);
    }
  }
  return q;
}

double MeanStepForMotion(const Eigen::VectorXd& mean, double step) {
  const Eigen::Index third = mean.size() / 3;
  double spread = 0;
  for (int k = 0; k < 3 && third > 0; ++k) {
    const auto values = mean.segment(k * third, third);
    spread = std::max(spread, (values.array() - values.mean()).abs().maxCoeff());
  }
  // Rounding the origin and each value adds at most one step to |q|.
  return std::max(step, spread / double(kMaxMeanMagnitude - 2));
}

double DefaultMeanStep(const Eigen::MatrixXd& trajectories, uint32_t num_frames) {
  if (num_frames == 0 || trajectories.rows() == 0 ||
      trajectories.cols() != 3 * static_cast<Eigen::Index>(num_frames)) {
    return kRelativeMeanStep;
  }
  return DefaultMeanStep(TrajectoryRows::OfMatrix(trajectories));
}

double DefaultMeanStep(const TrajectoryRows& trajectories) {
  const uint32_t num_frames = trajectories.num_frames();
  if (num_frames == 0 || trajectories.rows() == 0) return kRelativeMeanStep;
  double diagonal2 = 0.0;
  Eigen::VectorXd column;
  for (int k = 0; k < 3; ++k) {
    trajectories.GatherColumn(TrajectoryColumn(num_frames, k, 0), &column);
    const double extent = column.maxCoeff() - column.minCoeff();
    diagonal2 += extent * extent;
  }
  return MeanStepOfDiagonal(std::sqrt(diagonal2));
}

double MeanStepOfDiagonal(double diagonal) {
  return (diagonal > 0.0 && std::isfinite(diagonal)) ? diagonal * kRelativeMeanStep
                                                     : kRelativeMeanStep;
}

double BasisCodingStats::BitsPerBasisValue(const BasisLayout& layout) const {
  const double values = 3.0 * layout.num_frames * layout.rank;
  return values > 0 ? 8.0 * basis_bytes / values : 0.0;
}

Result<BasisCodingStats> EncodeBasis(const QuantizedBasis& quantized,
                                     const BasisEncoderOptions& options,
                                     bitstream::ByteWriter* out) {
  DDC_RETURN_IF_ERROR(CheckQuantized(quantized));
  const uint32_t num_frames = quantized.layout.num_frames;
  std::vector<int32_t> residuals(3 * size_t{num_frames});
  BasisCodingStats stats;
  {
    internal::BasisContexts contexts;
    bitstream::RangeEncoder enc(out);
    stats.mean_order =
        ChooseOrder(quantized.mean.data(), num_frames, contexts, options.prediction, &residuals);
    EncodeVector(quantized.mean.data(), num_frames, stats.mean_order, &contexts, &enc, &residuals);
    enc.Finish();
    stats.mean_bytes = enc.bytes_written();
  }
  {
    internal::BasisContexts contexts;
    bitstream::RangeEncoder enc(out);
    for (uint32_t j = 0; j < quantized.layout.rank; ++j) {
      const int32_t* values = quantized.vector(j);
      const TemporalPrediction order =
          ChooseOrder(values, num_frames, contexts, options.prediction, &residuals);
      stats.order_bits += SymbolBits(contexts.orders(), static_cast<uint32_t>(order));
      EncodeVector(values, num_frames, order, &contexts, &enc, &residuals);
      stats.orders.push_back(order);
      ++stats.order_counts[static_cast<size_t>(order)];
    }
    enc.Finish();
    stats.basis_bytes = enc.bytes_written();
  }
  return stats;
}

}  // namespace ddc::pca
