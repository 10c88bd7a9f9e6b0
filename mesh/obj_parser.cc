// SPDX-License-Identifier: Apache-2.0
// Wavefront OBJ, the subset that carries a mesh: "v x y z [w | r g b ...]" and
// "f i[/t[/n]] j... " (1-based, or negative = relative to the vertices read so far). Every
// other statement (vt, vn, vp, g, o, s, usemtl, mtllib, l, p, ...) and comments are skipped.
// One pass over the buffer, hand-written line scanning, std::from_chars for the floats.
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh_parsers.h"
#include "mesh/text_scan.h"

namespace ddc::mesh {
Status ParseObj(const char* data, size_t size, const std::string& name,
                std::vector<float>* positions, FaceSink* faces, ParsedFileInfo* info) {
  info->format = MeshFormat::kObj;
  positions->clear();
  const char* p = data;
  const char* const end = data + size;
  uint32_t line = 1;
  std::vector<uint32_t> polygon;
  polygon.reserve(16);

  while (p < end) {
    p = SkipBlanks(p, end);
    if (p >= end) break;
    const char c = *p;
    if (c == 'v' && p + 1 < end && IsBlank(p[1])) {
      p += 2;
      float xyz[3];
      for (float& coordinate : xyz) {
        p = SkipBlanks(p, end);
        const char* token = p;
        if (AtLineEnd(p, end)) {
          return LineError(name, line, "vertex needs 3 coordinates, found end of line");
        }
        const NumberError error = ParseFloat(p, end, &coordinate);
        if (error != NumberError::kOk) {
          return LineError(
              name, line,
              std::string(NumberErrorText(error)) + ", found " + TokenForMessage(token, end));
        }
      }
      positions->insert(positions->end(), xyz, xyz + 3);
      // Anything after x y z (w, vertex colors, a comment) is ignored.
      p = SkipBlanks(p, end);
      if (p < end && *p == '\n') {
        ++p;
      } else {
        p = SkipLine(p, end);
      }
      ++line;
      continue;
    }
    if (c == 'f' && p + 1 < end && IsBlank(p[1])) {
      p += 2;
      polygon.clear();
      const int64_t num_vertices = static_cast<int64_t>(positions->size() / 3);
      for (;;) {
        p = SkipBlanks(p, end);
        if (AtLineEnd(p, end)) break;
        const char* token = p;
        int64_t index = 0;
        if (!ParseInteger(p, end, &index)) {
          return LineError(name, line,
                           "expected a vertex index, found " + TokenForMessage(token, end));
        }
        // "i/t", "i/t/n", "i//n": skip the texture and normal references.
        if (p < end && *p == '/') {
          while (p < end && (IsDigit(*p) || *p == '/' || *p == '-')) ++p;
        }
        if (p < end && !EndsToken(*p)) {
          return LineError(name, line, "malformed face corner " + TokenForMessage(token, end));
        }
        int64_t resolved;
        if (index > 0) {
          resolved = index - 1;
        } else if (index < 0) {
          resolved = num_vertices + index;
          if (resolved < 0) {
            return LineError(name, line,
                             "relative vertex index " + std::to_string(index) + " refers before " +
                                 "the first vertex (" + std::to_string(num_vertices) +
                                 " vertices so far)");
          }
        } else {
          return LineError(name, line, "vertex index 0 (OBJ indices start at 1)");
        }
        if (resolved > UINT32_MAX - 1) {
          return LineError(name, line, "vertex index " + std::to_string(index) + " out of range");
        }
        polygon.push_back(static_cast<uint32_t>(resolved));
      }
      if (polygon.size() < 3) {
        return LineError(
            name, line,
            "face has " + std::to_string(polygon.size()) + " vertices, at least 3 are needed");
      }
      if (!faces->Add(polygon.data(), static_cast<uint32_t>(polygon.size()), line)) {
        return LineError(name, line, faces->Mismatch());
      }
      p = SkipLine(p, end);
      ++line;
      continue;
    }
    // Empty line, comment or a statement we do not need.
    p = SkipLine(p, end);
    ++line;
  }
  return OkStatus();
}

}  // namespace ddc::mesh
