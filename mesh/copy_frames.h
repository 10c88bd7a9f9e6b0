// SPDX-License-Identifier: Apache-2.0
// The FrameProducer of an animation already in memory, for the writers' AnimatedMesh overloads.
#ifndef DDC_MESH_COPY_FRAMES_H_
#define DDC_MESH_COPY_FRAMES_H_

#include <algorithm>
#include <cstddef>

#include "ddcodec/animation.h"
#include "ddcodec/animation_io.h"

namespace ddc::mesh {

// Copies frame f of `animation` (which must outlive the producer and be valid). Thread-safe.
inline FrameProducer CopyFramesOf(const AnimatedMesh& animation) {
  const size_t floats_per_frame = size_t{animation.num_vertices} * 3;
  return [&animation, floats_per_frame](uint32_t f, float* positions) {
    std::copy_n(animation.frame(f), floats_per_frame, positions);
    return OkStatus();
  };
}

}  // namespace ddc::mesh

#endif  // DDC_MESH_COPY_FRAMES_H_
