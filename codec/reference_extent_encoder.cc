// SPDX-License-Identifier: Apache-2.0
#include "codec/reference_extent_encoder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace ddc::codec {

ReferenceExtent FirstFrameReferenceExtent(const AnimatedMesh& animation) {
  const uint32_t V = animation.num_vertices;
  std::vector<uint8_t> referenced(V, animation.triangles.empty() ? 1 : 0);
  for (const uint32_t v : animation.triangles) {
    if (v < V) referenced[v] = 1;
  }
  double lo[3], hi[3];
  std::fill(lo, lo + 3, std::numeric_limits<double>::infinity());
  std::fill(hi, hi + 3, -std::numeric_limits<double>::infinity());
  ReferenceExtent extent;
  const float* frame = animation.frame(0);
  for (uint32_t v = 0; v < V; ++v) {
    if (!referenced[v]) {
      ++extent.unreferenced_vertices;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const double x = frame[size_t{v} * 3 + k];
      lo[k] = std::min(lo[k], x);
      hi[k] = std::max(hi[k], x);
    }
  }
  if (extent.unreferenced_vertices == V) return extent;  // no vertex: no extent
  extent.diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                              (hi[2] - lo[2]) * (hi[2] - lo[2]));
  return extent;
}

}  // namespace ddc::codec
