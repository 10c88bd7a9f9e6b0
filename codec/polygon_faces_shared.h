// SPDX-License-Identifier: Apache-2.0
// Polygons over a decoded triangle list (docs/FORMAT.md, "Attributes chunk", polygons): which
// triangle edges carry a diagonal flag, and how flagged triangles join into fan polygons. The
// decoder rebuilds the input's polygons this way; the encoder runs the same rebuild to check
// what it will send.
#ifndef DDC_CODEC_POLYGON_FACES_SHARED_H_
#define DDC_CODEC_POLYGON_FACES_SHARED_H_

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ddc::codec {

// An undirected edge {a, b} as one sortable key.
inline uint64_t EdgeKey(uint32_t a, uint32_t b) {
  return (uint64_t{a < b ? a : b} << 32) | (a < b ? b : a);
}

// Corner edge 3t + e runs from corner e of triangle t to corner (e + 1) mod 3.
inline uint32_t CornerEdgeFrom(const std::vector<uint32_t>& triangles, uint32_t corner_edge) {
  return triangles[corner_edge];
}
inline uint32_t CornerEdgeTo(const std::vector<uint32_t>& triangles, uint32_t corner_edge) {
  return triangles[corner_edge - corner_edge % 3 + (corner_edge % 3 + 1) % 3];
}

// The corner edges (t, e) of the triangles that are coded with one diagonal flag each: edge e
// of triangle t runs from corner e to corner (e + 1) mod 3. An undirected edge is coded when
// exactly two corner edges have it, in opposite directions (a manifold, consistently oriented
// interior edge), at the first of the two in (t, e) order; its flag applies to both.
// coded_edge_of[3t + e] is the index (into `first`) of the coded edge (t, e) belongs to, or
// kNotCoded; first[i] is 3t + e of coded edge i's first corner edge, in increasing order.
struct CodedEdges {
  static constexpr uint32_t kNotCoded = ~0u;
  std::vector<uint32_t> coded_edge_of;  // 3T
  std::vector<uint32_t> first;          // one per coded edge
  std::vector<uint32_t> second;         // 3t + e of its other corner edge
};
CodedEdges FindCodedEdges(const std::vector<uint32_t>& triangles);

// Faces rebuilt from triangles and the coded edges' diagonal flags.
struct PolygonFaces {
  // Faces in the order of their first triangle; face k has sizes[k] corners (3: a lone
  // triangle), its sizes[k] - 2 triangles following those of the faces before it.
  std::vector<uint32_t> sizes;
  // The output triangles, the fans of the faces in face order: out triangle j is input
  // triangle source[j] rotated left by rotation[j] (out corner c = input corner (c + r) mod 3).
  std::vector<uint32_t> triangles;
  std::vector<uint32_t> source;
  std::vector<uint8_t> rotation;
  // For each input triangle, the face it belongs to.
  std::vector<uint32_t> face_of_triangle;
  // Faces of more than 3 corners whose triangles do not form one fan polygon (a flagged group
  // that is not a fan around one apex with a simple boundary): their input triangles, face by
  // face. Empty on a valid stream; the encoder unflags them and retries.
  std::vector<std::vector<uint32_t>> invalid_groups;
  bool has_polygons = false;  // some face has more than 3 corners
};

// Joins triangles across flagged coded edges (flags[i] for coded edge i) into faces. A group
// of k >= 2 joined triangles is a polygon of k + 2 corners when all its triangles share one
// vertex (the apex: the first of the group's first triangle's corners, in corner order, that
// all share) and its unflagged corner edges form one cycle through k + 2 distinct vertices;
// its corners start at the apex and follow that cycle, and its triangles are the fan
// (apex c1 c2), (apex c2 c3), ... Otherwise the group is listed in invalid_groups and its
// triangles come out as lone triangles.
PolygonFaces BuildPolygonFaces(const std::vector<uint32_t>& triangles, const CodedEdges& edges,
                               const std::vector<uint8_t>& flags);

// The faces of a triangle list without polygons: each triangle on its own, in order.
PolygonFaces LoneTriangleFaces(const std::vector<uint32_t>& triangles);

}  // namespace ddc::codec

#endif  // DDC_CODEC_POLYGON_FACES_SHARED_H_
