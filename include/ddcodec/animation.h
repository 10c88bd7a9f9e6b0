// SPDX-License-Identifier: Apache-2.0
// The data model shared by the whole library: an animated triangle mesh with one
// connectivity and F frames of vertex positions.
#ifndef DDCODEC_ANIMATION_H_
#define DDCODEC_ANIMATION_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ddcodec/export.h"
#include "ddcodec/mesh_attributes.h"
#include "ddcodec/status.h"

namespace ddc {

// One connectivity, many frames.
//   triangles: 3 vertex indices per face, 0-based, in [0, num_vertices); counter-clockwise
//              order as read (orientation is preserved, never changed).
//   positions: frame-major, num_frames x num_vertices x 3 floats (x, y, z), in the units of
//              the input files: positions[(f * num_vertices + v) * 3 + k].
//   frame_names: empty, or one name per frame (e.g. the input file name without folder).
//   frame_times: empty (no timing known), or one time per frame in seconds, finite and
//                strictly increasing: when frame f is shown (e.g. a glTF sample time, an MDD
//                frame time, or f / fps).
//   attributes: polygons, texture coordinates, colours and face labels, the same in every frame
//               (ddcodec/mesh_attributes.h); empty when the input had none.
struct AnimatedMesh {
  uint32_t num_vertices = 0;
  uint32_t num_frames = 0;
  std::vector<uint32_t> triangles;
  std::vector<float> positions;
  std::vector<std::string> frame_names;
  std::vector<double> frame_times;
  MeshAttributes attributes;

  size_t num_triangles() const { return triangles.size() / 3; }
  // Pointer to frame f's num_vertices x 3 positions. Precondition: f < num_frames.
  const float* frame(uint32_t f) const { return positions.data() + size_t{f} * num_vertices * 3; }
  float* frame(uint32_t f) { return positions.data() + size_t{f} * num_vertices * 3; }
};

// A read-only view of an animation whose arrays live elsewhere (a caller's buffers, e.g. a
// numpy array): the layout of AnimatedMesh, without ownership. The viewed memory must stay
// valid and unchanged during every call given the view; no function keeps the view (or a
// pointer into it) after it returns. Every function taking an AnimatedMesh for reading has an
// overload taking a view, with the same contract.
struct AnimationView {
  uint32_t num_vertices = 0;
  uint32_t num_frames = 0;
  const uint32_t* triangles = nullptr;  // num_triangles * 3 indices
  size_t num_triangles = 0;
  const float* positions = nullptr;  // num_frames * num_vertices * 3 floats, frame-major
  const std::vector<std::string>* frame_names = nullptr;  // null: no names
  const std::vector<double>* frame_times = nullptr;       // null: no times
  const MeshAttributes* attributes = nullptr;             // null: no attributes

  // Pointer to frame f's num_vertices x 3 positions. Precondition: f < num_frames.
  const float* frame(uint32_t f) const { return positions + size_t{f} * num_vertices * 3; }
};

// A view of `animation` (valid while it lives and is not modified). Explicit on purpose: no
// AnimatedMesh converts to a view implicitly, so a call with an AnimatedMesh (or a braced one
// with its vectors) always picks the AnimatedMesh overload; a bare `{}` matches both.
inline AnimationView ViewOf(const AnimatedMesh& animation) {
  AnimationView view;
  view.num_vertices = animation.num_vertices;
  view.num_frames = animation.num_frames;
  view.triangles = animation.triangles.data();
  view.num_triangles = animation.num_triangles();
  view.positions = animation.positions.data();
  view.frame_names = &animation.frame_names;
  view.frame_times = &animation.frame_times;
  view.attributes = &animation.attributes;
  return view;
}

// Checks the invariants above: array sizes agree with the counts, at least one vertex,
// frame and triangle, every index in range, every coordinate finite, frame_names empty or
// of size num_frames, frame_times empty or of size num_frames, finite and strictly increasing,
// and the attributes' rules (ddcodec/mesh_attributes.h: sizes, indices in range, polygons that
// are the triangles' fans, colours and texture coordinates finite, colours in [0, 1]).
// Returns kInvalidArgument naming the first violation (e.g. "frame 3, vertex 17: coordinate is
// NaN"). Thread-safe; reads only its argument.
DDC_EXPORT Status ValidateAnimation(const AnimatedMesh& animation);
// The same rules and messages for a view, whose array sizes are the counts themselves: a null
// triangles or positions pointer (with the nonzero counts a valid animation has) is
// kInvalidArgument naming the pointer; frame_names (frame_times, attributes) null or empty means
// no names (no times, no attributes).
DDC_EXPORT Status ValidateAnimation(const AnimationView& animation);

}  // namespace ddc

#endif  // DDCODEC_ANIMATION_H_
