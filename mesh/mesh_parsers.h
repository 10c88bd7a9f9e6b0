// SPDX-License-Identifier: Apache-2.0
// Parsers for one frame's file (OBJ, PLY, OFF) from a memory buffer. Faces go to a FaceSink
// that either stores them (frame 0, which defines the connectivity) or compares them with
// frame 0's as they are read (every other frame), so later frames never store faces.
#ifndef DDC_MESH_MESH_PARSERS_H_
#define DDC_MESH_MESH_PARSERS_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ddcodec/animation_io.h"
#include "ddcodec/mesh_attributes.h"
#include "ddcodec/status.h"

namespace ddc::mesh {

// Polygons exactly as read from one file, before triangulation.
struct FaceList {
  std::vector<uint32_t> corners;     // 0-based vertex indices of all polygons, back to back
  std::vector<uint64_t> offsets{0};  // polygon p is corners[offsets[p] .. offsets[p + 1])
  std::vector<uint32_t> lines;       // 1-based source line of each polygon; 0 in binary files

  size_t size() const { return offsets.size() - 1; }
  void Clear() {
    corners.clear();
    offsets.assign(1, 0);
    lines.clear();
  }
};

// Receives the polygons of one file in order.
class FaceSink {
 public:
  // Store mode: polygons are appended to *out (cleared first).
  static FaceSink Storing(FaceList* out);
  // Compare mode: polygon p must equal reference polygon p (same corners, same order).
  static FaceSink Comparing(const FaceList* reference);

  // Adds one polygon (n >= 3 corners, 0-based indices). Returns false on a mismatch with the
  // reference; Mismatch() then describes it ("face 8 has vertices [...], frame 0 has [...]").
  bool Add(const uint32_t* corners, uint32_t n, uint32_t line);
  const std::string& Mismatch() const { return mismatch_; }
  size_t count() const { return count_; }
  // After the last polygon, in compare mode: empty when the count matches the reference's,
  // else a description ("5663 faces, frame 0 has 5664").
  std::string CountMismatch() const;

 private:
  FaceSink(FaceList* store, const FaceList* reference) : store_(store), reference_(reference) {}

  FaceList* store_;
  const FaceList* reference_;
  size_t count_ = 0;
  std::string mismatch_;
};

// Frame 0's attributes as a parser finds them, polygon by polygon; the reader turns them into
// MeshAttributes (per triangle) once the polygons are triangulated. Every member may be empty.
struct ParsedAttributes {
  std::vector<float> texcoords;  // (u, v) pairs, in file order
  // Per polygon corner, back to back like FaceList::corners: an index into texcoords. Empty
  // when the file has no per-corner texture coordinates.
  std::vector<uint32_t> corner_texcoords;
  // PLY vertex "u v" (or "s t", "texture_u texture_v"): texcoords holds one pair per vertex
  // and a corner's texture coordinate is its vertex's; corner_texcoords stays empty.
  bool per_vertex_texcoords = false;
  uint32_t color_channels = 0;  // 0, 3 or 4
  std::vector<float> colors;    // per vertex, in [0, 1]
  // Per polygon: an index into the names (OBJ g or o, usemtl); empty when the file has none.
  std::vector<uint32_t> polygon_groups;
  std::vector<std::string> group_names;
  std::vector<uint32_t> polygon_materials;
  std::vector<std::string> material_names;
  std::string material_library;
};

// What a parser reports besides positions and faces.
struct ParsedFileInfo {
  MeshFormat format = MeshFormat::kObj;  // for PLY, the encoding found in the header
  // Set by the caller for frame 0: the parser then fills `attributes` (and checks them: texture
  // coordinate indices, colour ranges). Other frames leave it false and skip attributes.
  bool read_attributes = false;
  ParsedAttributes attributes;
};

// Each parser reads the whole buffer [data, data + size) (data[size] must be readable; the
// FileBuffer sentinel), clears and fills *positions with x, y, z float32 per vertex, and sends
// polygons to *faces with 0-based indices. Indices are NOT checked against the vertex count
// (faces may precede vertices in OBJ); the caller does that for the stored frame. Errors are
// kInvalidArgument with messages "<path>:<line>: <what>" (binary PLY: "<path>: <what> at byte
// N"). name is the file path used in messages.
Status ParseObj(const char* data, size_t size, const std::string& name,
                std::vector<float>* positions, FaceSink* faces, ParsedFileInfo* info);
Status ParsePly(const char* data, size_t size, const std::string& name,
                std::vector<float>* positions, FaceSink* faces, ParsedFileInfo* info);
Status ParseOff(const char* data, size_t size, const std::string& name,
                std::vector<float>* positions, FaceSink* faces, ParsedFileInfo* info);

// Frame 0's attributes per triangle (MeshAttributes) for `triangles`, the fan triangulation
// (c0 ci ci+1) of `faces` in polygon order; polygon_sizes is filled when a face has more than 3
// corners. `parsed` must be the attributes read with `faces` (indices already checked).
MeshAttributes TriangulateAttributes(const FaceList& faces, const std::vector<uint32_t>& triangles,
                                     ParsedAttributes&& parsed);

// The PLY colour encoding, shared by the reader and the writer so a uchar colour read and
// written back is the same byte: channel k of 0..255 is k / 255 in float32.
inline float ColorFromByte(uint32_t k) { return static_cast<float>(k) / 255.0f; }

// The parse error every text format reports: "<file>:<line>: <what>", kInvalidArgument.
inline Status LineError(const std::string& name, uint32_t line, const std::string& what) {
  return Status(StatusCode::kInvalidArgument, name + ":" + std::to_string(line) + ": " + what);
}

}  // namespace ddc::mesh

#endif  // DDC_MESH_MESH_PARSERS_H_
