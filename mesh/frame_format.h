// SPDX-License-Identifier: Apache-2.0
// One frame's file as bytes (OBJ, PLY in its three encodings, OFF), for WriteAnimationFolder and
// WriteMeshFile. What every frame shares (the faces as written, the texture coordinate layout,
// the colour encoding) is planned once per write (FileLayout), then each frame is formatted.
#ifndef DDC_MESH_FRAME_FORMAT_H_
#define DDC_MESH_FRAME_FORMAT_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "ddcodec/mesh_attributes.h"

namespace ddc::mesh {

struct FileLayout {
  // The faces written: the input's polygons (attributes.polygon_sizes), else the triangles. A
  // polygon whose fan triangles disagree on something the format writes (texture coordinate
  // fan, group, material in OBJ) is written as its triangles, so nothing is lost.
  std::vector<uint32_t> corners;           // vertex indices of all faces, back to back
  std::vector<uint64_t> offsets{0};        // face i is corners[offsets[i] .. offsets[i + 1])
  std::vector<size_t> first_triangle;      // per face: its first triangle (for its labels)
  std::vector<uint32_t> texcoord_corners;  // per corner (OBJ; PLY when not per vertex), or empty
  uint32_t max_corners = 3;                // the largest face
  // PLY: one (u, v) per vertex when every corner at a vertex has the same (bit-identical)
  // texture coordinate; then texcoord_corners is empty.
  std::vector<float> vertex_texcoords;
  // PLY: colours as float when one is not exactly k / 255 (ColorFromByte, mesh_parsers.h),
  // else as uchar.
  bool float_colors = false;
};

// Plans the faces and attribute encoding of `format` for a valid mesh (ValidateAnimation).
void PlanFileLayout(uint32_t num_vertices, const std::vector<uint32_t>& triangles,
                    const MeshAttributes& attributes, MeshFormat format, FileLayout* layout);

// One frame: num_vertices x 3 positions and what goes with them.
struct FrameData {
  uint32_t num_vertices = 0;
  const float* positions = nullptr;
  const MeshAttributes* attributes = nullptr;
  // PLY only: null, or num_vertices values written as "property float <scalar_name>".
  const float* scalars = nullptr;
  std::string scalar_name;
};

// Replaces *out with the frame's file in `format`, faces and attributes as `layout` plans.
void FormatFrame(const FrameData& frame, const FileLayout& layout, MeshFormat format,
                 std::string* out);

}  // namespace ddc::mesh

#endif  // DDC_MESH_FRAME_FORMAT_H_
