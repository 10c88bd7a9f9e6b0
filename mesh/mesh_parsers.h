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

// What a parser reports besides positions and faces.
struct ParsedFileInfo {
  MeshFormat format = MeshFormat::kObj;  // for PLY, the encoding found in the header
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

// The parse error every text format reports: "<file>:<line>: <what>", kInvalidArgument.
inline Status LineError(const std::string& name, uint32_t line, const std::string& what) {
  return Status(StatusCode::kInvalidArgument, name + ":" + std::to_string(line) + ": " + what);
}

}  // namespace ddc::mesh

#endif  // DDC_MESH_MESH_PARSERS_H_
