// SPDX-License-Identifier: Apache-2.0
// How WriteGltfAnimation lays MeshAttributes out in glTF, which is per vertex and draws one
// material per primitive: a glTF vertex per distinct (vertex, texture coordinate) pair the
// corners use (texture seams split), and a primitive per (group, material) pair.
#ifndef DDC_MESH_GLB_SPLIT_H_
#define DDC_MESH_GLB_SPLIT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "ddcodec/mesh_attributes.h"

namespace ddc::mesh {

// The primitive extras member holding its group's name (ReadGltfAnimation reads it back).
inline constexpr const char* kGltfGroupExtra = "ddcodec_group";

struct GlbPrimitive {
  uint32_t group = 0;             // into group_names (0 without group labels)
  uint32_t material = 0;          // into material_names (0 without material labels)
  std::vector<uint32_t> indices;  // 3 per triangle, into the glTF vertices
};

struct GlbSplit {
  static constexpr uint32_t kNoTexcoord = UINT32_MAX;
  // Per glTF vertex: the animation's vertex it shows, and its texcoords entry (kNoTexcoord
  // without texture coordinates, or for a vertex no corner uses). glTF vertices are in
  // vertex order, a vertex's copies in order of first use by a corner, so the first copies
  // keep the animation's vertex order (ReadGltfAnimation's welding gives it back).
  std::vector<uint32_t> source;
  std::vector<uint32_t> texcoord;
  // In order of first appearance over the triangles; a primitive's triangles in their order.
  std::vector<GlbPrimitive> primitives;
};

// Preconditions: triangles' indices < num_vertices; attributes valid for them
// (base::CheckMeshAttributes); 3 * triangles + num_vertices < 2^32.
GlbSplit SplitForGltf(uint32_t num_vertices, const std::vector<uint32_t>& triangles,
                      const MeshAttributes& attributes);

// `text` as a JSON string literal, quotes included. Bytes that are not UTF-8 are read as
// Latin-1 (JSON text must be UTF-8; OBJ names may be in a legacy encoding).
std::string JsonString(const std::string& text);

}  // namespace ddc::mesh

#endif  // DDC_MESH_GLB_SPLIT_H_
