// SPDX-License-Identifier: Apache-2.0
#include "pca/streaming_pca.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <new>
#include <string>
#include <vector>

#include "base/parallel.h"
#include "base/status_builders.h"
#include "base/status_macros.h"
#include "pca/pca_internal.h"

namespace ddc::pca {

Status AnimatedMeshFrameSource::ReadFrame(uint32_t f, float* out) {
  if (f >= animation_.num_frames ||
      animation_.positions.size() != size_t{animation_.num_frames} * animation_.num_vertices * 3) {
    return Status(StatusCode::kInvalidArgument, "frame " + std::to_string(f) + " not available");
  }
  std::memcpy(out, animation_.frame(f), size_t{animation_.num_vertices} * 3 * sizeof(float));
  return OkStatus();
}

namespace {

// SplitMix64 (Steele, Lea & Flood 2014): an integer generator, identical on every platform.
uint64_t SplitMix64(uint64_t* state) {
  uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Rademacher test matrix (entries ±1), which works as well as a Gaussian one for range finding
// (HMT §4.6, §11) and needs no floating-point transcendental functions.
Eigen::MatrixXd RademacherMatrix(Eigen::Index rows, Eigen::Index cols, uint64_t seed) {
  Eigen::MatrixXd m(rows, cols);
  uint64_t state = seed;
  uint64_t bits = 0;
  int left = 0;
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) {
      if (left == 0) {
        bits = SplitMix64(&state);
        left = 64;
      }
      m(i, j) = (bits & 1u) ? 1.0 : -1.0;
      bits >>= 1;
      --left;
    }
  }
  return m;
}

// Reads the source in blocks of frames, centres each frame and hands the block to a visitor as
// a V × 3n matrix whose column k·n + j is trajectory column k·F + (first + j).
class BlockPass {
 public:
  using Visitor = std::function<void(uint32_t first, uint32_t n, const Eigen::MatrixXd& block)>;

  BlockPass(FrameSource& source, uint32_t frames_per_block)
      : source_(source),
        num_vertices_(source.num_vertices()),
        num_frames_(source.num_frames()),
        frames_per_block_(frames_per_block),
        frame_(size_t{num_vertices_} * 3),
        block_(num_vertices_, 3 * static_cast<Eigen::Index>(frames_per_block)) {}

  // Pass 1 computes the mean (per-frame centroids) and the total energy; later passes use it.
  Status Run(bool first_pass, Eigen::VectorXd* mean, double* total_energy, const Visitor& visit) {
    const Eigen::Index width = 3 * static_cast<Eigen::Index>(num_frames_);
    if (first_pass) {
      mean->setZero(width);
      *total_energy = 0.0;
    }
    for (uint32_t first = 0; first < num_frames_; first += frames_per_block_) {
      const uint32_t n = std::min(frames_per_block_, num_frames_ - first);
      for (uint32_t j = 0; j < n; ++j) {
        const uint32_t f = first + j;
        DDC_RETURN_IF_ERROR(source_.ReadFrame(f, frame_.data()));
        for (int k = 0; k < 3; ++k) {
          double* column = block_.col(static_cast<Eigen::Index>(k) * n + j).data();
          double sum = 0.0;
          for (uint32_t v = 0; v < num_vertices_; ++v) {
            const float value = frame_[size_t{v} * 3 + k];
            if (!std::isfinite(value)) {
              return InvalidArgument("frame " + std::to_string(f) + ", vertex " +
                                     std::to_string(v) + ": coordinate is not finite");
            }
            column[v] = value;
            sum += value;
          }
          const Eigen::Index c = TrajectoryColumn(num_frames_, k, f);
          if (first_pass) (*mean)[c] = sum / num_vertices_;
          const double centroid = (*mean)[c];
          double energy = 0.0;
          for (uint32_t v = 0; v < num_vertices_; ++v) {
            column[v] -= centroid;
            energy += column[v] * column[v];
          }
          if (first_pass) *total_energy += energy;
        }
      }
      if (n == frames_per_block_) {
        visit(first, n, block_);
      } else {
        const Eigen::MatrixXd tail = block_.leftCols(3 * static_cast<Eigen::Index>(n));
        visit(first, n, tail);
      }
    }
    return OkStatus();
  }

  // Rows of a 3F × c matrix for a block (k-major, matching the block's columns).
  Eigen::MatrixXd GatherRows(const Eigen::MatrixXd& m, uint32_t first, uint32_t n) const {
    Eigen::MatrixXd rows(3 * static_cast<Eigen::Index>(n), m.cols());
    for (int k = 0; k < 3; ++k) {
      rows.middleRows(static_cast<Eigen::Index>(k) * n, n) =
          m.middleRows(TrajectoryColumn(num_frames_, k, first), n);
    }
    return rows;
  }
  void ScatterRows(const Eigen::MatrixXd& rows, uint32_t first, uint32_t n,
                   Eigen::MatrixXd* m) const {
    for (int k = 0; k < 3; ++k) {
      m->middleRows(TrajectoryColumn(num_frames_, k, first), n) =
          rows.middleRows(static_cast<Eigen::Index>(k) * n, n);
    }
  }

 private:
  FrameSource& source_;
  const uint32_t num_vertices_;
  const uint32_t num_frames_;
  const uint32_t frames_per_block_;
  std::vector<float> frame_;
  Eigen::MatrixXd block_;
};

// Y = X·W (V × c) for W (3F × c), one pass.
Status MultiplyRight(BlockPass& pass, bool first_pass, const Eigen::MatrixXd& w, unsigned threads,
                     Eigen::VectorXd* mean, double* total_energy, Eigen::MatrixXd* y) {
  y->setZero();
  const Eigen::Index half = y->rows() / 2;
  const Eigen::Index rest = y->rows() - half;
  return pass.Run(first_pass, mean, total_energy,
                  [&](uint32_t first, uint32_t n, const Eigen::MatrixXd& block) {
                    const Eigen::MatrixXd wb = pass.GatherRows(w, first, n);
                    RunTwo(
                        threads, [&] { y->topRows(half).noalias() += block.topRows(half) * wb; },
                        [&] { y->bottomRows(rest).noalias() += block.bottomRows(rest) * wb; });
                  });
}

// Z = Xᵀ·Q (3F × c) for Q (V × c), one pass. The two row halves' partial products are summed in
// a fixed order.
Status MultiplyLeft(BlockPass& pass, const Eigen::MatrixXd& q, unsigned threads,
                    Eigen::VectorXd* mean, double* total_energy, Eigen::MatrixXd* z) {
  const Eigen::Index half = q.rows() / 2;
  const Eigen::Index rest = q.rows() - half;
  return pass.Run(
      false, mean, total_energy, [&](uint32_t first, uint32_t n, const Eigen::MatrixXd& block) {
        Eigen::MatrixXd top(block.cols(), q.cols());
        Eigen::MatrixXd bottom(block.cols(), q.cols());
        RunTwo(
            threads, [&] { top.noalias() = block.topRows(half).transpose() * q.topRows(half); },
            [&] { bottom.noalias() = block.bottomRows(rest).transpose() * q.bottomRows(rest); });
        top += bottom;
        pass.ScatterRows(top, first, n, z);
      });
}

Result<PcaResult> StreamingPcaImpl(FrameSource& source, const StreamingPcaOptions& options,
                                   StreamingPcaStats* stats) {
  const uint32_t num_vertices = source.num_vertices();
  const uint32_t num_frames = source.num_frames();
  if (num_vertices == 0 || num_frames == 0)
    return InvalidArgument("frame source has no vertices or frames");
  const Eigen::Index width = 3 * static_cast<Eigen::Index>(num_frames);
  const Eigen::Index max_rank = std::min<Eigen::Index>(num_vertices, width);
  if (options.oversampling < 0 || options.power_iterations < 0) {
    return InvalidArgument("oversampling and power iterations must be >= 0");
  }
  int sketch_rank = 0;  // the r the sketch is built for
  const RankChoice& choice = options.rank;
  switch (choice.rule) {
    case RankChoice::Rule::kExplicit:
      sketch_rank = choice.rank;
      break;
    case RankChoice::Rule::kEnergyFraction:
      if (!(choice.energy_fraction >= 0.0 && choice.energy_fraction <= 1.0)) {
        return InvalidArgument("energy fraction outside [0, 1]");
      }
      sketch_rank = choice.max_rank;
      break;
    case RankChoice::Rule::kTargetKg:
      if (!(choice.target_kg >= 0.0) || !std::isfinite(choice.target_kg)) {
        return InvalidArgument("target KG is not >= 0");
      }
      sketch_rank = choice.max_rank;
      break;
  }
  if (choice.rule != RankChoice::Rule::kExplicit && sketch_rank <= 0) {
    return InvalidArgument("the streaming path needs rank.max_rank > 0 for a searched rank");
  }
  if (sketch_rank < 0 || sketch_rank > max_rank) {
    return InvalidArgument("rank " + std::to_string(sketch_rank) + " outside [0, " +
                           std::to_string(max_rank) + "]");
  }
  const Eigen::Index sketch = std::min<Eigen::Index>(
      static_cast<Eigen::Index>(sketch_rank) + options.oversampling, max_rank);
  uint32_t frames_per_block =
      options.frames_per_block > 0
          ? static_cast<uint32_t>(options.frames_per_block)
          : static_cast<uint32_t>(std::max<Eigen::Index>(1, (sketch + 2) / 3));
  frames_per_block = std::min(frames_per_block, num_frames);

  PcaResult result;
  result.route = PcaRoute::kAuto;
  BlockPass pass(source, frames_per_block);
  int passes = 0;
  const unsigned threads = options.threads;

  Eigen::MatrixXd y(num_vertices, sketch);  // V × ℓ
  Eigen::MatrixXd z(width, sketch);         // 3F × ℓ
  {
    const Eigen::MatrixXd omega = RademacherMatrix(width, sketch, options.seed);
    DDC_RETURN_IF_ERROR(
        MultiplyRight(pass, true, omega, threads, &result.mean, &result.total_energy, &y));
    ++passes;
  }
  if (sketch > 0) {
    y = internal::OrthonormalColumns(y);
    for (int i = 0; i < options.power_iterations; ++i) {
      DDC_RETURN_IF_ERROR(MultiplyLeft(pass, y, threads, &result.mean, &result.total_energy, &z));
      z = internal::OrthonormalColumns(z);
      DDC_RETURN_IF_ERROR(
          MultiplyRight(pass, false, z, threads, &result.mean, &result.total_energy, &y));
      y = internal::OrthonormalColumns(y);
      passes += 2;
    }
    DDC_RETURN_IF_ERROR(MultiplyLeft(pass, y, threads, &result.mean, &result.total_energy, &z));
    ++passes;
    y.resize(0, 0);
    // Z = Xᵀ·Q = (Qᵀ·X)ᵀ: its left singular vectors are the right singular vectors of Qᵀ·X.
    Eigen::BDCSVD<Eigen::MatrixXd> svd(z, Eigen::ComputeThinU);
    if (svd.info() != Eigen::Success) {
      return Status(StatusCode::kNumericalFailure, "SVD of the sketch did not converge");
    }
    result.spectrum = svd.singularValues().cwiseAbs2();
    int r = ChooseRank(choice, result.spectrum, result.total_energy);
    if (choice.rule != RankChoice::Rule::kExplicit) r = std::min(r, sketch_rank);
    result.basis = svd.matrixU().leftCols(r);
    internal::NormalizeSigns(&result.basis);
  } else {
    result.basis.resize(width, 0);
  }
  if (options.compute_coefficients) {
    Eigen::MatrixXd c(num_vertices, result.basis.cols());
    DDC_RETURN_IF_ERROR(
        MultiplyRight(pass, false, result.basis, threads, &result.mean, &result.total_energy, &c));
    ++passes;
    result.coefficients = std::move(c);
  }
  if (stats != nullptr) {
    stats->passes = passes;
    stats->sketch_size = static_cast<int>(sketch);
    stats->frames_per_block = static_cast<int>(frames_per_block);
  }
  return result;
}

}  // namespace

Result<PcaResult> ComputeStreamingPca(FrameSource& source, const StreamingPcaOptions& options,
                                      StreamingPcaStats* stats) {
  try {
    return StreamingPcaImpl(source, options, stats);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory in streaming PCA");
  }
}

Result<Eigen::MatrixXd> ProjectOnBasis(FrameSource& source, const Eigen::VectorXd& mean,
                                       const Eigen::MatrixXd& basis) {
  const uint32_t num_vertices = source.num_vertices();
  const uint32_t num_frames = source.num_frames();
  const Eigen::Index width = 3 * static_cast<Eigen::Index>(num_frames);
  if (num_vertices == 0 || num_frames == 0 || mean.size() != width || basis.rows() != width) {
    return InvalidArgument("ProjectOnBasis: source of " + std::to_string(num_frames) +
                           " frames, mean of " + std::to_string(mean.size()) +
                           " entries, basis of " + std::to_string(basis.rows()) + " rows");
  }
  try {
    const uint32_t frames_per_block = std::min<uint32_t>(
        num_frames, static_cast<uint32_t>(std::max<Eigen::Index>(1, (basis.cols() + 2) / 3)));
    BlockPass pass(source, frames_per_block);
    Eigen::VectorXd given_mean = mean;  // the pass centres with the caller's mean
    double unused_energy = 0.0;
    Eigen::MatrixXd product(num_vertices, basis.cols());
    DDC_RETURN_IF_ERROR(
        MultiplyRight(pass, false, basis, 0, &given_mean, &unused_energy, &product));
    return internal::SolveAgainstGram(basis, std::move(product));
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory in ProjectOnBasis");
  }
}

}  // namespace ddc::pca
