// SPDX-License-Identifier: Apache-2.0
// The part the scene readers (glTF, Assimp) share once they have read a scene: evaluate it at
// every sample time, weld the vertices by trajectory, and hand over an AnimationReadResult.
// Free of any importer's headers.
#ifndef DDC_MESH_SAMPLED_SCENE_H_
#define DDC_MESH_SAMPLED_SCENE_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "ddcodec/status.h"

namespace ddc::mesh {

// The drawn geometry over the input vertices (every drawn primitive's vertices, concatenated
// in drawing order).
struct SceneGeometry {
  std::vector<uint32_t> triangles;   // 3 per triangle, into the input vertices
  std::vector<uint32_t> face_group;  // per triangle: the primitive it came from
  uint64_t num_input = 0;
};

// evaluate(t, out) writes the num_input x 3 positions at time t (seconds).
using SceneEvaluator = std::function<Status(double, float*)>;

// Evaluates the scene at each of `times`, welds vertices whose trajectories are bit-identical
// (WeldByTrajectory), maps the triangles to the welded vertices, and fills frame_times,
// face_group, welded_vertex_of_input and the report (bytes_read: the size of `path`).
// Errors (kInvalidArgument, prefixed "PATH: "): too many vertices or frames; an evaluation's
// failure, as "PATH: LABEL frame F: MESSAGE"; an invalid sampled animation.
Result<AnimationReadResult> SampleScene(const std::string& path, const std::string& label,
                                        SceneGeometry geometry, std::vector<double> times,
                                        const SceneEvaluator& evaluate);

}  // namespace ddc::mesh

#endif  // DDC_MESH_SAMPLED_SCENE_H_
