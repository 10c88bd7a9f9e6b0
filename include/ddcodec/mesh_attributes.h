// SPDX-License-Identifier: Apache-2.0
// What a mesh carries besides positions and triangles, the same in every frame: the input's
// polygons, texture coordinates, vertex colours, and per-face group and material labels.
#ifndef DDCODEC_MESH_ATTRIBUTES_H_
#define DDCODEC_MESH_ATTRIBUTES_H_

#include <cstdint>
#include <string>
#include <vector>

namespace ddc {

// Every member may be empty (the input had no such attribute). Sizes refer to the animation
// holding the attributes: V vertices, T triangles.
struct MeshAttributes {
  // The input's faces when some had more than 3 corners; empty when every face is a triangle.
  // polygon_sizes[p] >= 3 is polygon p's corner count, the polygons' fans are the triangles in
  // order: polygon p with corners c0 ... c(n-1) is the n - 2 consecutive triangles
  // (c0 c1 c2), (c0 c2 c3), ..., (c0 c(n-2) c(n-1)), so the sizes' (n - 2) sum to T.
  std::vector<uint32_t> polygon_sizes;

  // Texture coordinates (u, v) per triangle corner, as OBJ stores them: texcoords holds
  // num_texcoords x 2 floats, texcoord_indices 3 indices per triangle (in the triangles' corner
  // order) into it. A per-vertex map (PLY, glTF) is the case where every corner of vertex v
  // has the same index. Both empty, or texcoord_indices of size 3T and texcoords non-empty.
  std::vector<float> texcoords;
  std::vector<uint32_t> texcoord_indices;

  // Vertex colours, linear [0, 1] per channel: V x color_channels floats, color_channels 3
  // (RGB) or 4 (RGBA); color_channels is 0 when colors is empty.
  uint32_t color_channels = 0;
  std::vector<float> colors;

  // Per-face labels: face_groups[t] indexes group_names (OBJ "g", a glTF primitive, an Assimp
  // mesh), face_materials[t] indexes material_names (OBJ "usemtl", a glTF or Assimp material).
  // Each label list is empty or of size T, every index < its names' size; names may be empty
  // strings (an unnamed group) but hold no control bytes (0x00-0x1F, 0x7F).
  std::vector<uint32_t> face_groups;
  std::vector<std::string> group_names;
  std::vector<uint32_t> face_materials;
  std::vector<std::string> material_names;
  // The material library the materials come from (OBJ "mtllib" file name); empty if none.
  std::string material_library;

  bool empty() const {
    return polygon_sizes.empty() && texcoord_indices.empty() && colors.empty() &&
           face_groups.empty() && face_materials.empty() && material_library.empty();
  }
};

}  // namespace ddc

#endif  // DDCODEC_MESH_ATTRIBUTES_H_
