// SPDX-License-Identifier: Apache-2.0
#include "pca/trajectory_rows.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <new>
#include <string>
#include <utility>

#include "base/status_builders.h"
#include "pca/trajectory_layout.h"

namespace ddc::pca {

TrajectoryRows TrajectoryRows::OfMatrix(const Eigen::MatrixXd& trajectories) {
  TrajectoryRows rows;
  rows.matrix_ = &trajectories;
  rows.rows_ = trajectories.rows();
  rows.cols_ = trajectories.cols();
  return rows;
}

Result<TrajectoryRows> TrajectoryRows::OfAnimation(const AnimatedMesh& animation,
                                                   std::vector<uint32_t> order) {
  const size_t expected = size_t{animation.num_frames} * animation.num_vertices * 3;
  if (expected != 0 && animation.positions.size() != expected) {
    return Status(StatusCode::kInvalidArgument,
                  "positions hold " + std::to_string(animation.positions.size()) +
                      " floats, expected frames x vertices x 3 = " + std::to_string(expected));
  }
  return OfAnimation(ViewOf(animation), std::move(order));
}

Result<TrajectoryRows> TrajectoryRows::OfAnimation(const AnimationView& animation,
                                                   std::vector<uint32_t> order) {
  const uint32_t num_vertices = animation.num_vertices;
  const uint32_t num_frames = animation.num_frames;
  if (num_vertices == 0 || num_frames == 0) {
    return Status(StatusCode::kInvalidArgument, "animation has no vertices or no frames");
  }
  if (animation.positions == nullptr) {
    return Status(StatusCode::kInvalidArgument, "animation positions are null");
  }
  if (!order.empty()) {
    if (order.size() != num_vertices) {
      return Status(StatusCode::kInvalidArgument,
                    "vertex order has " + std::to_string(order.size()) + " entries for " +
                        std::to_string(num_vertices) + " vertices");
    }
    std::vector<uint8_t> seen(num_vertices, 0);
    for (uint32_t v : order) {
      if (v >= num_vertices || seen[v]) {
        return Status(StatusCode::kInvalidArgument, "vertex order is not a permutation");
      }
      seen[v] = 1;
    }
  }
  TrajectoryRows rows;
  rows.positions_ = animation.positions;
  rows.order_ = std::move(order);
  rows.rows_ = num_vertices;
  rows.cols_ = 3 * static_cast<Eigen::Index>(num_frames);
  return rows;
}

void TrajectoryRows::Gather(Eigen::Index first_row, Eigen::Index count,
                            Eigen::MatrixXd* block) const {
  assert(first_row >= 0 && count >= 0 && first_row + count <= rows_);
  if (matrix_ != nullptr) {
    *block = matrix_->middleRows(first_row, count);
    return;
  }
  block->resize(count, cols_);
  const uint32_t num_frames = this->num_frames();
  const size_t num_vertices = static_cast<size_t>(rows_);
  // Frame by frame: each frame's rows are (nearly, with an order) contiguous in the input.
  for (uint32_t f = 0; f < num_frames; ++f) {
    const float* frame = positions_ + size_t{f} * num_vertices * 3;
    double* x = block->col(TrajectoryColumn(num_frames, 0, f)).data();
    double* y = block->col(TrajectoryColumn(num_frames, 1, f)).data();
    double* z = block->col(TrajectoryColumn(num_frames, 2, f)).data();
    for (Eigen::Index i = 0; i < count; ++i) {
      const size_t row = static_cast<size_t>(first_row + i);
      const float* p = frame + 3 * (order_.empty() ? row : size_t{order_[row]});
      x[i] = p[0];
      y[i] = p[1];
      z[i] = p[2];
    }
  }
}

void TrajectoryRows::GatherColumn(Eigen::Index column, Eigen::VectorXd* out) const {
  assert(column >= 0 && column < cols_);
  if (matrix_ != nullptr) {
    *out = matrix_->col(column);
    return;
  }
  const uint32_t num_frames = this->num_frames();
  const size_t f = static_cast<size_t>(column % num_frames);
  const size_t k = static_cast<size_t>(column / num_frames);
  const float* frame = positions_ + f * static_cast<size_t>(rows_) * 3;
  out->resize(rows_);
  for (Eigen::Index i = 0; i < rows_; ++i) {
    const size_t v =
        order_.empty() ? static_cast<size_t>(i) : size_t{order_[static_cast<size_t>(i)]};
    (*out)[i] = frame[3 * v + k];
  }
}

Result<Eigen::MatrixXd> TrajectoryRows::Materialize() const {
  try {
    Eigen::MatrixXd whole;
    Gather(0, rows_, &whole);
    return whole;
  } catch (const std::bad_alloc&) {
    return OutOfMemory("cannot allocate the " + std::to_string(rows_) + " x " +
                       std::to_string(cols_) + " trajectory matrix");
  }
}

Eigen::VectorXd MeanTrajectory(const TrajectoryRows& trajectories, bool* all_finite) {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(trajectories.cols());
  bool finite = true;
  ForEachRowBlock(trajectories, 0, trajectories.rows(),
                  [&](Eigen::Index, const Eigen::MatrixXd& block) {
                    if (!block.allFinite()) finite = false;
                    sum += block.colwise().sum().transpose();
                  });
  if (all_finite != nullptr) *all_finite = finite;
  return sum / static_cast<double>(std::max<Eigen::Index>(1, trajectories.rows()));
}

KgSums KgSumsOfModel(const TrajectoryRows& original, const Eigen::VectorXd& centroid,
                     const Eigen::VectorXd& mean, const Eigen::MatrixXd& basis,
                     const Eigen::MatrixXd& coefficients) {
  assert(centroid.size() == original.cols() && mean.size() == original.cols() &&
         basis.rows() == original.cols() && coefficients.rows() == original.rows() &&
         coefficients.cols() == basis.cols());
  KgSums sums;
  Eigen::MatrixXd model;
  ForEachRowBlock(original, 0, original.rows(), [&](Eigen::Index b, const Eigen::MatrixXd& block) {
    sums.spread += (block.rowwise() - centroid.transpose()).squaredNorm();
    model.noalias() = coefficients.middleRows(b, block.rows()) * basis.transpose();
    model.rowwise() += mean.transpose();
    sums.error += (block - model).squaredNorm();
  });
  return sums;
}

double KgFromSums(const KgSums& sums) {
  if (sums.error == 0.0) return 0.0;
  if (sums.spread == 0.0) return std::numeric_limits<double>::infinity();
  return 100.0 * std::sqrt(sums.error / sums.spread);
}

double KgErrorOfModel(const TrajectoryRows& original, const Eigen::VectorXd& mean,
                      const Eigen::MatrixXd& basis, const Eigen::MatrixXd& coefficients) {
  return KgFromSums(
      KgSumsOfModel(original, MeanTrajectory(original, nullptr), mean, basis, coefficients));
}

}  // namespace ddc::pca
