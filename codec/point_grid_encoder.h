// SPDX-License-Identifier: Apache-2.0
// A uniform grid of cubic cells over a point set, for the neighbourhood queries of anchor
// selection (encoder only).
#ifndef DDC_CODEC_POINT_GRID_ENCODER_H_
#define DDC_CODEC_POINT_GRID_ENCODER_H_

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace ddc::codec {

class PointGrid {
 public:
  // Bins the rows of `positions` (V x 3, finite), about one point per cell when they fill
  // their bounding box. `positions` is not kept.
  explicit PointGrid(const Eigen::MatrixXd& positions);

  // Calls visit(v) once for every point v whose Euclidean distance to `center` may be at most
  // `radius` (rounding included), and possibly for some farther ones; in no particular
  // order. An infinite radius visits every point.
  template <typename Visit>
  void ForEachPointNear(const Eigen::Vector3d& center, double radius, Visit&& visit) const {
    const double reach = radius * (1.0 + kRelativeMargin) + kRelativeMargin * scale_;
    std::array<int64_t, 3> low{};
    std::array<int64_t, 3> high{};
    for (int k = 0; k < 3; ++k) {
      low[k] = CellCoordinate(k, center[k] - reach);
      high[k] = CellCoordinate(k, center[k] + reach);
    }
    for (int64_t z = low[2]; z <= high[2]; ++z) {
      for (int64_t y = low[1]; y <= high[1]; ++y) {
        const int64_t row = (z * cells_[1] + y) * cells_[0];
        const uint32_t first = cell_start_[static_cast<size_t>(row + low[0])];
        const uint32_t last = cell_start_[static_cast<size_t>(row + high[0] + 1)];
        for (uint32_t i = first; i < last; ++i) visit(points_[i]);
      }
    }
  }

 private:
  // Far above the rounding of a squared distance and its square root (about 1e-16 relative),
  // so that no point the caller could find within `radius` is left out.
  static constexpr double kRelativeMargin = 1e-9;

  // The cell index along `axis` of coordinate x, clamped to the grid: non-decreasing in x, so
  // a point whose coordinate lies in [a, b] has its index in [CellCoordinate(a),
  // CellCoordinate(b)].
  int64_t CellCoordinate(int axis, double x) const;

  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_size_ = 1.0;
  double scale_ = 0.0;  // the largest coordinate magnitude: the absolute part of the margin
  std::array<int64_t, 3> cells_{1, 1, 1};
  std::vector<uint32_t> cell_start_;  // cells + 1 offsets into points_ (x fastest, then y, z)
  std::vector<uint32_t> points_;      // point indices grouped by cell
};

}  // namespace ddc::codec

#endif  // DDC_CODEC_POINT_GRID_ENCODER_H_
