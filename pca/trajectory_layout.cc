// SPDX-License-Identifier: Apache-2.0
#include "pca/trajectory_layout.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <new>
#include <string>

#include "base/status_builders.h"
#include "pca/trajectory_rows.h"

namespace ddc::pca {

Result<Eigen::MatrixXd> BuildTrajectoryMatrix(const AnimatedMesh& animation) {
  Result<TrajectoryRows> rows = TrajectoryRows::OfAnimation(animation);
  if (!rows.ok()) return rows.status();
  return rows.value().Materialize();
}

Result<std::vector<float>> TrajectoriesToPositions(const Eigen::MatrixXd& trajectories,
                                                   uint32_t num_frames) {
  if (num_frames == 0 || trajectories.cols() != 3 * static_cast<Eigen::Index>(num_frames)) {
    return Status(StatusCode::kInvalidArgument,
                  "trajectory matrix has " + std::to_string(trajectories.cols()) +
                      " columns, expected 3 x " + std::to_string(num_frames));
  }
  const size_t num_vertices = static_cast<size_t>(trajectories.rows());
  try {
    std::vector<float> positions(size_t{num_frames} * num_vertices * 3);
    for (uint32_t f = 0; f < num_frames; ++f) {
      float* frame = positions.data() + size_t{f} * num_vertices * 3;
      for (int k = 0; k < 3; ++k) {
        const double* column = trajectories.col(TrajectoryColumn(num_frames, k, f)).data();
        for (size_t v = 0; v < num_vertices; ++v) frame[v * 3 + k] = static_cast<float>(column[v]);
      }
    }
    return positions;
  } catch (const std::bad_alloc&) {
    return OutOfMemory("cannot allocate the frame positions");
  }
}

Eigen::MatrixXd ReconstructTrajectories(const Eigen::VectorXd& mean, const Eigen::MatrixXd& basis,
                                        const Eigen::MatrixXd& coefficients) {
  assert(basis.rows() == mean.size() && coefficients.cols() == basis.cols());
  Eigen::MatrixXd reconstructed(coefficients.rows(), mean.size());
  reconstructed.noalias() = coefficients * basis.transpose();
  reconstructed.rowwise() += mean.transpose();
  return reconstructed;
}

double KgError(const Eigen::MatrixXd& original, const Eigen::MatrixXd& reconstructed) {
  assert(original.rows() == reconstructed.rows() && original.cols() == reconstructed.cols());
  const Eigen::RowVectorXd centroid = original.colwise().mean();
  const double spread = (original.rowwise() - centroid).squaredNorm();
  const double error = (original - reconstructed).squaredNorm();
  if (error == 0.0) return 0.0;
  if (spread == 0.0) return std::numeric_limits<double>::infinity();
  return 100.0 * std::sqrt(error / spread);
}

double KgErrorOfModel(const Eigen::MatrixXd& original, const Eigen::VectorXd& mean,
                      const Eigen::MatrixXd& basis, const Eigen::MatrixXd& coefficients) {
  return KgErrorOfModel(TrajectoryRows::OfMatrix(original), mean, basis, coefficients);
}

}  // namespace ddc::pca
