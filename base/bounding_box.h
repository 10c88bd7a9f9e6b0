// SPDX-License-Identifier: Apache-2.0
// The size of a frame: the diagonal of its axis-aligned bounding box. The encoder measures
// its relative steps against it (so stream bytes depend on every bit of it) and the metrics
// normalize KG and RMSE by it; one definition keeps the two the same number. Not installed.
#ifndef DDC_BASE_BOUNDING_BOX_H_
#define DDC_BASE_BOUNDING_BOX_H_

#include <cstddef>
#include <cstdint>

namespace ddc {

// Diagonal of the bounding box of the points xyz[3 i .. 3 i + 2], i < num_points, counting
// only the points with include[i] != 0 when include is not null. Coordinates are widened
// to double; the result is sqrt((dx² + dy²) + dz²), in that order. 0 when no point counts.
// Precondition: the counted coordinates are finite.
double BoundingBoxDiagonal(const float* xyz, size_t num_points, const uint8_t* include = nullptr);

}  // namespace ddc

#endif  // DDC_BASE_BOUNDING_BOX_H_
