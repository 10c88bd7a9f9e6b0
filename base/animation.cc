// SPDX-License-Identifier: Apache-2.0
#include "ddcodec/animation.h"

#include <cmath>
#include <string>

#include "base/status_builders.h"

namespace ddc {

Status ValidateAnimation(const AnimatedMesh& animation) {
  const size_t num_vertices = animation.num_vertices;
  if (num_vertices == 0) return InvalidArgument("animation has no vertices");
  if (animation.num_frames == 0) return InvalidArgument("animation has no frames");
  if (animation.triangles.empty()) return InvalidArgument("animation has no triangles");
  if (animation.triangles.size() % 3 != 0) {
    return InvalidArgument("triangle index count " + std::to_string(animation.triangles.size()) +
                           " is not a multiple of 3");
  }
  const size_t expected = size_t{animation.num_frames} * num_vertices * 3;
  if (animation.positions.size() != expected) {
    return InvalidArgument("positions hold " + std::to_string(animation.positions.size()) +
                           " floats, expected frames x vertices x 3 = " + std::to_string(expected));
  }
  if (!animation.frame_names.empty() && animation.frame_names.size() != animation.num_frames) {
    return InvalidArgument(std::to_string(animation.frame_names.size()) + " frame names for " +
                           std::to_string(animation.num_frames) + " frames");
  }
  for (size_t t = 0; t < animation.triangles.size(); ++t) {
    if (animation.triangles[t] >= num_vertices) {
      return InvalidArgument("triangle " + std::to_string(t / 3) + ": vertex index " +
                             std::to_string(animation.triangles[t]) + " out of range (" +
                             std::to_string(num_vertices) + " vertices)");
    }
  }
  for (size_t i = 0; i < animation.positions.size(); ++i) {
    if (!std::isfinite(animation.positions[i])) {
      const size_t f = i / (num_vertices * 3);
      const size_t v = (i / 3) % num_vertices;
      return InvalidArgument("frame " + std::to_string(f) + ", vertex " + std::to_string(v) +
                             ": coordinate is " +
                             (std::isnan(animation.positions[i]) ? "NaN" : "infinite"));
    }
  }
  return OkStatus();
}

}  // namespace ddc
