// SPDX-License-Identifier: Apache-2.0
#include "ddcodec/animation.h"

#include <cmath>
#include <string>

#include "base/animation_storage.h"
#include "base/frame_times.h"
#include "base/mesh_attributes.h"
#include "base/status_builders.h"
#include "base/status_macros.h"

namespace ddc {
namespace {

// The first rules of either overload, in the order both report them.
Status CheckCounts(uint32_t num_vertices, uint32_t num_frames, bool has_triangles) {
  if (num_vertices == 0) return InvalidArgument("animation has no vertices");
  if (num_frames == 0) return InvalidArgument("animation has no frames");
  if (!has_triangles) return InvalidArgument("animation has no triangles");
  return OkStatus();
}

}  // namespace

namespace base {

Status CheckAnimationStorage(const AnimatedMesh& animation) {
  DDC_RETURN_IF_ERROR(
      CheckCounts(animation.num_vertices, animation.num_frames, !animation.triangles.empty()));
  if (animation.triangles.size() % 3 != 0) {
    return InvalidArgument("triangle index count " + std::to_string(animation.triangles.size()) +
                           " is not a multiple of 3");
  }
  const size_t expected = size_t{animation.num_frames} * animation.num_vertices * 3;
  if (animation.positions.size() != expected) {
    return InvalidArgument("positions hold " + std::to_string(animation.positions.size()) +
                           " floats, expected frames x vertices x 3 = " + std::to_string(expected));
  }
  return OkStatus();
}

}  // namespace base

Status ValidateAnimation(const AnimatedMesh& animation) {
  DDC_RETURN_IF_ERROR(base::CheckAnimationStorage(animation));
  return ValidateAnimation(ViewOf(animation));
}

Status ValidateAnimation(const AnimationView& animation) {
  const size_t num_vertices = animation.num_vertices;
  DDC_RETURN_IF_ERROR(
      CheckCounts(animation.num_vertices, animation.num_frames, animation.num_triangles > 0));
  if (animation.triangles == nullptr) {
    return InvalidArgument("triangles is null for " + std::to_string(animation.num_triangles) +
                           " triangles");
  }
  if (animation.positions == nullptr) {
    return InvalidArgument("positions is null for " + std::to_string(animation.num_frames) +
                           " frames x " + std::to_string(num_vertices) + " vertices");
  }
  const size_t num_names = animation.frame_names ? animation.frame_names->size() : 0;
  if (num_names != 0 && num_names != animation.num_frames) {
    return InvalidArgument(std::to_string(num_names) + " frame names for " +
                           std::to_string(animation.num_frames) + " frames");
  }
  if (animation.frame_times != nullptr && !animation.frame_times->empty()) {
    DDC_RETURN_IF_ERROR(base::CheckFrameTimes(*animation.frame_times, animation.num_frames));
  }
  const size_t num_indices = animation.num_triangles * 3;
  for (size_t t = 0; t < num_indices; ++t) {
    if (animation.triangles[t] >= num_vertices) {
      return InvalidArgument("triangle " + std::to_string(t / 3) + ": vertex index " +
                             std::to_string(animation.triangles[t]) + " out of range (" +
                             std::to_string(num_vertices) + " vertices)");
    }
  }
  if (animation.attributes != nullptr) {
    DDC_RETURN_IF_ERROR(base::CheckMeshAttributes(*animation.attributes, animation.num_vertices,
                                                  animation.triangles, animation.num_triangles));
  }
  const size_t num_floats = size_t{animation.num_frames} * num_vertices * 3;
  for (size_t i = 0; i < num_floats; ++i) {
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
