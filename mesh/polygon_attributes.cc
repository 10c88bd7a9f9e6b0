// SPDX-License-Identifier: Apache-2.0
// Frame 0's attributes as the parsers found them (per polygon, per polygon corner) turned into
// MeshAttributes (per triangle, per triangle corner) for the reader's fan triangulation.
#include <utility>

#include "mesh/mesh_parsers.h"

namespace ddc::mesh {

MeshAttributes TriangulateAttributes(const FaceList& faces, const std::vector<uint32_t>& triangles,
                                     ParsedAttributes&& parsed) {
  MeshAttributes out;
  const size_t num_polygons = faces.size();
  bool any_polygon = false;
  for (size_t p = 0; p < num_polygons && !any_polygon; ++p) {
    any_polygon = faces.offsets[p + 1] - faces.offsets[p] > 3;
  }
  if (any_polygon) {
    out.polygon_sizes.reserve(num_polygons);
    for (size_t p = 0; p < num_polygons; ++p) {
      out.polygon_sizes.push_back(static_cast<uint32_t>(faces.offsets[p + 1] - faces.offsets[p]));
    }
  }
  // Per corner: the fan (c0, ci, ci+1) of each polygon, as Triangulate builds the triangles.
  if (!parsed.corner_texcoords.empty()) {
    out.texcoord_indices.reserve(triangles.size());
    for (size_t p = 0; p < num_polygons; ++p) {
      const uint32_t* c = parsed.corner_texcoords.data() + faces.offsets[p];
      const size_t n = faces.offsets[p + 1] - faces.offsets[p];
      for (size_t i = 1; i + 1 < n; ++i) {
        out.texcoord_indices.insert(out.texcoord_indices.end(), {c[0], c[i], c[i + 1]});
      }
    }
    out.texcoords = std::move(parsed.texcoords);
  } else if (parsed.per_vertex_texcoords) {
    out.texcoord_indices = triangles;
    out.texcoords = std::move(parsed.texcoords);
  }
  out.color_channels = parsed.colors.empty() ? 0 : parsed.color_channels;
  out.colors = std::move(parsed.colors);
  // Per polygon labels: one per fan triangle.
  const auto expand = [&](const std::vector<uint32_t>& labels,
                          std::vector<uint32_t>* per_triangle) {
    if (labels.empty()) return;
    per_triangle->reserve(triangles.size() / 3);
    for (size_t p = 0; p < num_polygons; ++p) {
      per_triangle->insert(per_triangle->end(), faces.offsets[p + 1] - faces.offsets[p] - 2,
                           labels[p]);
    }
  };
  expand(parsed.polygon_groups, &out.face_groups);
  expand(parsed.polygon_materials, &out.face_materials);
  out.group_names = std::move(parsed.group_names);
  out.material_names = std::move(parsed.material_names);
  out.material_library = std::move(parsed.material_library);
  return out;
}

}  // namespace ddc::mesh
