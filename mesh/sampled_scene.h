// SPDX-License-Identifier: Apache-2.0
// The part the scene readers (glTF, Assimp) share once they have read a scene: gather the drawn
// parts' triangles and attributes, evaluate the scene at every sample time, weld the vertices
// by trajectory, and hand over an AnimationReadResult. Free of any importer's headers.
#ifndef DDC_MESH_SAMPLED_SCENE_H_
#define DDC_MESH_SAMPLED_SCENE_H_

#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include "ddcodec/animation_io.h"
#include "ddcodec/status.h"

namespace ddc::mesh {

// One drawn part (a glTF primitive, an Assimp mesh as a node draws it) as SceneGeometry::Add
// takes it. The pointers are read during Add only.
struct ScenePart {
  const std::vector<uint32_t>* triangles = nullptr;  // 3 per triangle, into the part's vertices
  uint32_t num_vertices = 0;
  // >= 0: the part adds no vertices (num_vertices 0) and its triangles index the input
  // vertices from this one on (a glTF primitive drawing an earlier one's vertices).
  int64_t vertices_from = -1;
  const float* texcoords = nullptr;  // num_vertices x (u, v), origin bottom left as OBJ; or null
  const float* colors = nullptr;     // num_vertices x color_channels, or null
  uint32_t color_channels = 0;       // 3 or 4 when colors is set
  std::string group;                 // the group's name: parts of one name are one group
  const std::string* material = nullptr;  // the material's name; null: no material
};

// The drawn geometry over the input vertices (every drawn part's vertices, concatenated in
// drawing order), with what the parts carry per input vertex and per triangle.
class SceneGeometry {
 public:
  void Add(const ScenePart& part);

  std::vector<uint32_t> triangles;  // 3 per triangle, into the input vertices
  uint64_t num_input = 0;
  // Per input vertex; empty when no part had any. Parts without get (0, 0) and white; colours
  // are clamped into [0, 1] (NaN read as 0).
  std::vector<float> texcoords;  // num_input x 2
  std::vector<float> colors;     // num_input x 4 (RGBA; alpha 1 for RGB parts)
  uint32_t color_channels = 0;   // 4 when a part had RGBA, else 3 (0: no colours)
  // Per triangle: face_groups into group_names; material_of_face into material_names, or
  // kNoMaterial.
  std::vector<uint32_t> face_groups;
  std::vector<std::string> group_names;
  static constexpr uint32_t kNoMaterial = UINT32_MAX;
  std::vector<uint32_t> material_of_face;
  std::vector<std::string> material_names;
  bool any_material = false;

 private:
  std::unordered_map<std::string, uint32_t> group_of_name_, material_of_name_;
};

// evaluate(t, out) writes the num_input x 3 positions at time t (seconds).
using SceneEvaluator = std::function<Status(double, float*)>;

// Evaluates the scene at each of `times`, welds vertices whose trajectories are bit-identical
// (WeldByTrajectory), maps the triangles to the welded vertices, and fills frame_times,
// welded_vertex_of_input, the attributes and the report (bytes_read: the size of `path`).
// Attributes (documented for users in ddcodec/animation_io.h, ReadGltfAnimation):
//   texcoords: one table entry per distinct (u, v) bit pattern, in order of first use by a
//     corner; a corner gets its input vertex's entry, so welded seams keep their UVs apart.
//   colors: a welded vertex takes the colour of the first input vertex welded into it.
//   face_groups, group_names: as gathered. face_materials: the gathered materials, with the
//     name "" added for the faces of parts without one; empty when no part had a material.
// Errors (kInvalidArgument, prefixed "PATH: "): too many vertices or frames; an evaluation's
// failure, as "PATH: LABEL frame F: MESSAGE"; an invalid sampled animation.
Result<AnimationReadResult> SampleScene(const std::string& path, const std::string& label,
                                        SceneGeometry geometry, std::vector<double> times,
                                        const SceneEvaluator& evaluate);

}  // namespace ddc::mesh

#endif  // DDC_MESH_SAMPLED_SCENE_H_
