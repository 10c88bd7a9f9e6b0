// SPDX-License-Identifier: Apache-2.0
#include "codec/reference_extent_encoder.h"

#include <vector>

#include "base/bounding_box.h"

namespace ddc::codec {

ReferenceExtent FirstFrameReferenceExtent(const AnimatedMesh& animation) {
  const uint32_t V = animation.num_vertices;
  std::vector<uint8_t> referenced(V, animation.triangles.empty() ? 1 : 0);
  for (const uint32_t v : animation.triangles) {
    if (v < V) referenced[v] = 1;
  }
  ReferenceExtent extent;
  for (const uint8_t r : referenced) extent.unreferenced_vertices += r ? 0 : 1;
  extent.diagonal = BoundingBoxDiagonal(animation.frame(0), V, referenced.data());
  return extent;
}

}  // namespace ddc::codec
