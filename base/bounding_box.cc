// SPDX-License-Identifier: Apache-2.0
#include "base/bounding_box.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ddc {

double BoundingBoxDiagonal(const float* xyz, size_t num_points, const uint8_t* include) {
  double lo[3], hi[3];
  std::fill(lo, lo + 3, std::numeric_limits<double>::infinity());
  std::fill(hi, hi + 3, -std::numeric_limits<double>::infinity());
  bool any = false;
  for (size_t i = 0; i < num_points; ++i) {
    if (include != nullptr && !include[i]) continue;
    any = true;
    for (int k = 0; k < 3; ++k) {
      const double x = xyz[3 * i + k];
      lo[k] = std::min(lo[k], x);
      hi[k] = std::max(hi[k], x);
    }
  }
  if (!any) return 0.0;
  // The summation order is part of the stream format: the encoder's steps derive from it.
  const double dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace ddc
