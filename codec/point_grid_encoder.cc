// SPDX-License-Identifier: Apache-2.0
#include "codec/point_grid_encoder.h"

#include <algorithm>
#include <cmath>

namespace ddc::codec {
namespace {

// Cells of side `size` over a box of these extents, as a double (it may not fit an integer).
double CellCount(const Eigen::Vector3d& extent, double size) {
  double count = 1.0;
  for (int k = 0; k < 3; ++k) count *= std::max(1.0, std::ceil(extent[k] / size));
  return count;
}

}  // namespace

PointGrid::PointGrid(const Eigen::MatrixXd& positions) {
  const auto num_points = static_cast<uint32_t>(positions.rows());
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();
  if (num_points > 0) {
    origin_ = positions.colwise().minCoeff().transpose();
    extent = positions.colwise().maxCoeff().transpose() - origin_;
    scale_ = positions.cwiseAbs().maxCoeff();
  }
  // The smallest cell (bisection on a log scale) that gives at most one cell per point: the
  // cloth of a flat sheet gets one layer of cells, a curve one row.
  const double largest = extent.maxCoeff();
  if (largest > 0) {
    const double target = std::max(1.0, static_cast<double>(num_points));
    double fine = largest / std::max(2.0, target);  // too many cells (or exactly one per point)
    double coarse = largest;                        // one cell along the largest axis
    for (int i = 0; i < 60 && CellCount(extent, fine) > target; ++i) {
      const double middle = std::sqrt(fine * coarse);
      (CellCount(extent, middle) > target ? fine : coarse) = middle;
    }
    cell_size_ = CellCount(extent, fine) > target ? coarse : fine;
    for (int k = 0; k < 3; ++k) {
      cells_[k] = static_cast<int64_t>(std::max(1.0, std::ceil(extent[k] / cell_size_)));
    }
  }
  const auto num_cells = static_cast<size_t>(cells_[0] * cells_[1] * cells_[2]);
  std::vector<size_t> cell_of_point(num_points);
  cell_start_.assign(num_cells + 1, 0);
  for (uint32_t v = 0; v < num_points; ++v) {
    const int64_t x = CellCoordinate(0, positions(v, 0));
    const int64_t y = CellCoordinate(1, positions(v, 1));
    const int64_t z = CellCoordinate(2, positions(v, 2));
    cell_of_point[v] = static_cast<size_t>((z * cells_[1] + y) * cells_[0] + x);
    ++cell_start_[cell_of_point[v] + 1];
  }
  for (size_t c = 0; c < num_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  points_.resize(num_points);
  std::vector<uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (uint32_t v = 0; v < num_points; ++v) points_[fill[cell_of_point[v]]++] = v;
}

int64_t PointGrid::CellCoordinate(int axis, double x) const {
  const double cell = std::floor((x - origin_[axis]) / cell_size_);
  if (!(cell > 0)) return 0;
  const auto last = static_cast<double>(cells_[axis] - 1);
  return cell >= last ? cells_[axis] - 1 : static_cast<int64_t>(cell);
}

}  // namespace ddc::codec
