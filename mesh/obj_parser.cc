// SPDX-License-Identifier: Apache-2.0
// Wavefront OBJ, the subset that carries a mesh: "v x y z [w | r g b ...]" and
// "f i[/t[/n]] j... " (1-based, or negative = relative to the vertices read so far). For frame 0
// (info->read_attributes) also "vt u [v ...]", the faces' texture references, "g", "o",
// "usemtl" and "mtllib" (rules in ddcodec/animation_io.h, ReadAnimationFolder). Every other
// statement (vn, vp, s, l, p, ...) and comments are skipped.
// One pass over the buffer, hand-written line scanning, std::from_chars for the floats.
#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "base/mesh_attributes.h"
#include "mesh/mesh_parsers.h"
#include "mesh/text_scan.h"

namespace ddc::mesh {
namespace {

constexpr uint32_t kNoLabel = UINT32_MAX;

// Names in order of first appearance, each once; polygons hold their index.
class LabelTable {
 public:
  uint32_t Intern(const std::string& name) {
    const auto [it, inserted] = index_.emplace(name, static_cast<uint32_t>(names_.size()));
    if (inserted) names_.push_back(name);
    return it->second;
  }
  std::vector<std::string>& names() { return names_; }

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, uint32_t> index_;
};

// One label kind (g, o or usemtl): the current label and one per polygon.
struct LabelTrack {
  LabelTable table;
  std::vector<uint32_t> per_polygon;
  uint32_t current = kNoLabel;
  bool seen = false;  // a statement of this kind occurred

  // The polygon just read gets the current label, `before_any` before the first statement.
  void Label(const char* before_any) {
    if (current == kNoLabel) current = table.Intern(before_any);
    per_polygon.push_back(current);
  }
};

// p just past a keyword: true if the keyword stands alone (a blank, the line's end or the
// file's end follows), i.e. "g" but not "gx".
bool KeywordEnds(const char* p, const char* end) {
  return p >= end || IsBlank(*p) || IsLineEnd(*p);
}

// The rest of the line up to a comment as a name: its words joined by one space. Moves p to
// the line's end or comment. False on a control byte.
bool ReadName(const char*& p, const char* end, std::string* name) {
  name->clear();
  for (;;) {
    p = SkipBlanks(p, end);
    if (AtLineEnd(p, end)) return true;
    if (!name->empty()) name->push_back(' ');
    while (p < end && !IsBlank(*p) && !IsLineEnd(*p) && *p != '#') name->push_back(*p++);
    if (!base::IsValidLabelName(*name)) return false;
  }
}

// A corner of a face without texture coordinates, until the end of the file says what it gets.
constexpr uint32_t kNoTexcoord = UINT32_MAX;

// A texture coordinate reference of a face corner, resolved against the count read so far.
// Forward references (a vt further down) are checked once the file is read.
struct PendingTexcoord {
  uint32_t index;
  uint32_t line;
};

}  // namespace

Status ParseObj(const char* data, size_t size, const std::string& name,
                std::vector<float>* positions, FaceSink* faces, ParsedFileInfo* info) {
  info->format = MeshFormat::kObj;
  positions->clear();
  const bool attributes = info->read_attributes;
  ParsedAttributes& out = info->attributes;
  out = ParsedAttributes();
  LabelTrack groups, objects, materials;
  std::vector<PendingTexcoord> forward_texcoords;
  uint32_t first_line_with_texcoords = 0;
  uint32_t first_line_without_texcoords = 0;
  std::string label;

  const char* p = data;
  const char* const end = data + size;
  uint32_t line = 1;
  std::vector<uint32_t> polygon;
  std::vector<uint32_t> polygon_texcoords;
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
      polygon_texcoords.clear();
      const int64_t num_vertices = static_cast<int64_t>(positions->size() / 3);
      const int64_t num_texcoords = static_cast<int64_t>(out.texcoords.size() / 2);
      for (;;) {
        p = SkipBlanks(p, end);
        if (AtLineEnd(p, end)) break;
        const char* token = p;
        int64_t index = 0;
        if (!ParseInteger(p, end, &index)) {
          return LineError(name, line,
                           "expected a vertex index, found " + TokenForMessage(token, end));
        }
        if (attributes && p + 1 < end && *p == '/' &&
            (IsDigit(p[1]) || p[1] == '-' || p[1] == '+')) {
          // "i/t" or "i/t/n": the texture reference, then skip the normal's.
          ++p;
          int64_t texcoord = 0;
          if (!ParseInteger(p, end, &texcoord)) {
            return LineError(name, line, "malformed face corner " + TokenForMessage(token, end));
          }
          int64_t resolved = texcoord > 0 ? texcoord - 1 : num_texcoords + texcoord;
          if (texcoord == 0 || resolved < 0 || resolved > UINT32_MAX - 1) {
            return LineError(name, line,
                             "texture coordinate index " + std::to_string(texcoord) +
                                 " out of range (" + std::to_string(num_texcoords) +
                                 " texture coordinates so far, indices 1-based)");
          }
          if (resolved >= num_texcoords) {
            forward_texcoords.push_back({static_cast<uint32_t>(resolved), line});
          }
          polygon_texcoords.push_back(static_cast<uint32_t>(resolved));
        }
        // "i//n", the normal reference, or (other frames) the whole "/t/n": skipped.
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
        if (!polygon_texcoords.empty() && polygon_texcoords.size() != polygon.size()) {
          return LineError(name, line, "face mixes corners with and without a texture coordinate");
        }
      }
      if (polygon.size() < 3) {
        return LineError(
            name, line,
            "face has " + std::to_string(polygon.size()) + " vertices, at least 3 are needed");
      }
      if (!faces->Add(polygon.data(), static_cast<uint32_t>(polygon.size()), line)) {
        return LineError(name, line, faces->Mismatch());
      }
      if (attributes) {
        uint32_t& first =
            polygon_texcoords.empty() ? first_line_without_texcoords : first_line_with_texcoords;
        if (first == 0) first = line;
        if (polygon_texcoords.empty()) {
          // Resolved at the end: a shared (0, 0) if other faces have texture coordinates.
          out.corner_texcoords.insert(out.corner_texcoords.end(), polygon.size(), kNoTexcoord);
        } else {
          out.corner_texcoords.insert(out.corner_texcoords.end(), polygon_texcoords.begin(),
                                      polygon_texcoords.end());
        }
        groups.Label("default");
        objects.Label("default");
        materials.Label("");
      }
      p = SkipLine(p, end);
      ++line;
      continue;
    }
    if (attributes) {
      const char* q = p + 1;
      LabelTrack* track = nullptr;
      if (c == 'v' && q < end && *q == 't' && KeywordEnds(q + 1, end)) {
        // "vt u [v [w]]": v is 0 when missing (the specification's default), w is ignored.
        p = q + 1;
        float uv[2] = {0.0f, 0.0f};
        for (int k = 0; k < 2; ++k) {
          p = SkipBlanks(p, end);
          if (k == 1 && AtLineEnd(p, end)) break;
          const char* token = p;
          const NumberError error =
              AtLineEnd(p, end) ? NumberError::kNotANumber : ParseFloat(p, end, &uv[k]);
          if (error != NumberError::kOk) {
            return LineError(name, line,
                             std::string("texture ") + NumberErrorText(error) + ", found " +
                                 TokenForMessage(token, end));
          }
        }
        out.texcoords.insert(out.texcoords.end(), uv, uv + 2);
      } else if (c == 'g' && KeywordEnds(q, end)) {
        track = &groups;
        p = q;
      } else if (c == 'o' && KeywordEnds(q, end)) {
        track = &objects;
        p = q;
      } else if (end - p >= 6 && std::memcmp(p, "usemtl", 6) == 0 && KeywordEnds(p + 6, end)) {
        track = &materials;
        p += 6;
      } else if (end - p >= 6 && std::memcmp(p, "mtllib", 6) == 0 && KeywordEnds(p + 6, end)) {
        p += 6;
        if (!ReadName(p, end, &label)) {
          return LineError(name, line, "material library name holds a control byte");
        }
        if (out.material_library.empty()) out.material_library = label;
      }
      if (track != nullptr) {
        if (!ReadName(p, end, &label)) return LineError(name, line, "name holds a control byte");
        // "g" alone is the default group (the specification's name for it).
        if (label.empty() && track != &materials) label = "default";
        track->current = track->table.Intern(label);
        track->seen = true;
      }
    }
    // Empty line, comment, the rest of a statement read above, or one we do not need.
    p = SkipLine(p, end);
    ++line;
  }
  if (!attributes) return OkStatus();

  const size_t num_texcoords = out.texcoords.size() / 2;
  for (const PendingTexcoord& pending : forward_texcoords) {
    if (pending.index >= num_texcoords) {
      return LineError(name, pending.line,
                       "texture coordinate index " + std::to_string(uint64_t{pending.index} + 1) +
                           " out of range (" + std::to_string(num_texcoords) +
                           " texture coordinates, indices 1-based)");
    }
  }
  if (first_line_with_texcoords == 0) {
    // No face uses the vt lines.
    out.corner_texcoords.clear();
    out.texcoords.clear();
  } else if (first_line_without_texcoords != 0) {
    // Some faces have texture coordinates and others none (e.g. an exporter's object without
    // a UV map, "f 1//1"): those get one shared (0, 0), as importers commonly assign.
    const auto shared = static_cast<uint32_t>(out.texcoords.size() / 2);
    out.texcoords.insert(out.texcoords.end(), {0.0f, 0.0f});
    for (uint32_t& t : out.corner_texcoords) {
      if (t == kNoTexcoord) t = shared;
    }
  }
  // Groups from "g"; from "o" when the file has no "g".
  LabelTrack& chosen = groups.seen ? groups : objects;
  if (chosen.seen) {
    out.polygon_groups = std::move(chosen.per_polygon);
    out.group_names = std::move(chosen.table.names());
  }
  if (materials.seen) {
    out.polygon_materials = std::move(materials.per_polygon);
    out.material_names = std::move(materials.table.names());
  }
  return OkStatus();
}

}  // namespace ddc::mesh
