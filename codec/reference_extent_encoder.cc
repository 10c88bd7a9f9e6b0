// SPDX-License-Identifier: Apache-2.0
#include "codec/reference_extent_encoder.h"

#include <vector>

#include "base/bounding_box.h"

namespace ddc::codec {

ReferenceExtent FirstFrameReferenceExtent(const AnimationView& animation) {
  const uint32_t V = animation.num_vertices;
  const size_t num_indices = animation.triangles ? animation.num_triangles * 3 : 0;
  std::vector<uint8_t> referenced(V, num_indices == 0 ? 1 : 0);
  for (size_t i = 0; i < num_indices; ++i) {
    const uint32_t v = animation.triangles[i];
    if (v < V) referenced[v] = 1;
  }
  ReferenceExtent extent;
  for (const uint8_t r : referenced) extent.unreferenced_vertices += r ? 0 : 1;
  extent.diagonal = BoundingBoxDiagonal(animation.frame(0), V, referenced.data());
  return extent;
}

}  // namespace ddc::codec
