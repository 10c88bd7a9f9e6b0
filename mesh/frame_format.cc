// SPDX-License-Identifier: Apache-2.0
// Formatting one frame. Floats are written as the shortest decimal that reads back to the same
// float32 (std::to_chars without precision), binary PLY stores float32 as it is.
#include "mesh/frame_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <utility>

#include "base/mesh_attributes.h"
#include "mesh/mesh_parsers.h"

namespace ddc::mesh {
namespace {

constexpr bool kHostLittleEndian =
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    false;
#else
    true;
#endif

void AppendFloat(std::string* out, float value) {
  char buffer[32];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, r.ptr);
}

void AppendUint(std::string* out, uint64_t value) {
  char buffer[24];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, r.ptr);
}

template <typename T>
void AppendBinary(std::string* out, T value, bool little_endian) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (little_endian != kHostLittleEndian) {
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  out->append(reinterpret_cast<const char*>(bytes), sizeof(T));
}

bool IsPly(MeshFormat format) {
  return format == MeshFormat::kPlyAscii || format == MeshFormat::kPlyBinaryLittleEndian ||
         format == MeshFormat::kPlyBinaryBigEndian;
}

bool SameBits(float a, float b) { return std::memcmp(&a, &b, sizeof(float)) == 0; }

// True when the n - 2 fan triangles from `first` agree on everything written per face.
bool FanIsUniform(const MeshAttributes& a, bool texcoords, bool labels, size_t first, uint32_t n) {
  for (size_t t = first + 1; t < first + n - 2; ++t) {
    if (texcoords) {
      const uint32_t* previous = a.texcoord_indices.data() + 3 * (t - 1);
      if (previous[3] != previous[0] || previous[4] != previous[2]) return false;
    }
    if (labels && !a.face_groups.empty() && a.face_groups[t] != a.face_groups[first]) return false;
    if (labels && !a.face_materials.empty() && a.face_materials[t] != a.face_materials[first]) {
      return false;
    }
  }
  return true;
}

// One (u, v) per vertex if every corner at a vertex has the same one; else empty.
std::vector<float> VertexTexcoords(uint32_t num_vertices, const std::vector<uint32_t>& triangles,
                                   const MeshAttributes& a) {
  std::vector<float> uv(size_t{num_vertices} * 2, 0.0f);
  // Vertices no triangle uses keep the table's pair when the table has one per vertex (a map
  // read per vertex then comes back unchanged).
  if (a.texcoords.size() == uv.size()) uv = a.texcoords;
  std::vector<bool> seen(num_vertices, false);
  for (size_t c = 0; c < triangles.size(); ++c) {
    const uint32_t v = triangles[c];
    const float* pair = a.texcoords.data() + 2 * size_t{a.texcoord_indices[c]};
    if (seen[v]) {
      if (!SameBits(uv[2 * v], pair[0]) || !SameBits(uv[2 * v + 1], pair[1])) return {};
    } else {
      seen[v] = true;
      uv[2 * v] = pair[0];
      uv[2 * v + 1] = pair[1];
    }
  }
  return uv;
}

void AppendVertexLines(const float* xyz, uint32_t num_vertices, const char* prefix,
                       std::string* out) {
  for (uint32_t v = 0; v < num_vertices; ++v, xyz += 3) {
    out->append(prefix);
    AppendFloat(out, xyz[0]);
    out->push_back(' ');
    AppendFloat(out, xyz[1]);
    out->push_back(' ');
    AppendFloat(out, xyz[2]);
    out->push_back('\n');
  }
}

// "n i0 i1 ..." per face, 0-based (OFF, ASCII PLY faces without texture coordinates).
void AppendCountedFace(const FileLayout& layout, size_t i, std::string* out) {
  AppendUint(out, layout.offsets[i + 1] - layout.offsets[i]);
  for (uint64_t c = layout.offsets[i]; c < layout.offsets[i + 1]; ++c) {
    out->push_back(' ');
    AppendUint(out, layout.corners[c]);
  }
}

// "g" / "usemtl" line when face i's label differs from the face before it.
void AppendLabelChange(const char* keyword, const std::vector<uint32_t>& labels,
                       const std::vector<std::string>& names, const FileLayout& layout, size_t i,
                       std::string* out) {
  if (labels.empty()) return;
  const uint32_t label = labels[layout.first_triangle[i]];
  if (i > 0 && labels[layout.first_triangle[i - 1]] == label) return;
  out->append(keyword);
  if (!names[label].empty()) {
    out->push_back(' ');
    out->append(names[label]);
  }
  out->push_back('\n');
}

void FormatObj(const FrameData& frame, const FileLayout& layout, std::string* out) {
  const MeshAttributes& a = *frame.attributes;
  if (!a.material_library.empty()) out->append("mtllib " + a.material_library + "\n");
  AppendVertexLines(frame.positions, frame.num_vertices, "v ", out);
  if (!layout.texcoord_corners.empty()) {
    for (size_t i = 0; i < a.texcoords.size(); i += 2) {
      out->append("vt ");
      AppendFloat(out, a.texcoords[i]);
      out->push_back(' ');
      AppendFloat(out, a.texcoords[i + 1]);
      out->push_back('\n');
    }
  }
  for (size_t i = 0; i + 1 < layout.offsets.size(); ++i) {
    AppendLabelChange("g", a.face_groups, a.group_names, layout, i, out);
    AppendLabelChange("usemtl", a.face_materials, a.material_names, layout, i, out);
    out->push_back('f');
    for (uint64_t c = layout.offsets[i]; c < layout.offsets[i + 1]; ++c) {
      out->push_back(' ');
      AppendUint(out, uint64_t{layout.corners[c]} + 1);
      if (!layout.texcoord_corners.empty()) {
        out->push_back('/');
        AppendUint(out, uint64_t{layout.texcoord_corners[c]} + 1);
      }
    }
    out->push_back('\n');
  }
}

void FormatOff(const FrameData& frame, const FileLayout& layout, std::string* out) {
  out->append("OFF\n");
  AppendUint(out, frame.num_vertices);
  out->push_back(' ');
  AppendUint(out, layout.offsets.size() - 1);
  out->append(" 0\n");
  AppendVertexLines(frame.positions, frame.num_vertices, "", out);
  for (size_t i = 0; i + 1 < layout.offsets.size(); ++i) {
    AppendCountedFace(layout, i, out);
    out->push_back('\n');
  }
}

// The PLY header; the body follows the same property order:
// vertex: x y z [scalar] [u v] [red green blue [alpha]]; face: vertex_indices [texcoord].
void AppendPlyHeader(const FrameData& frame, const FileLayout& layout, MeshFormat format,
                     std::string* out) {
  const MeshAttributes& a = *frame.attributes;
  const bool ascii = format == MeshFormat::kPlyAscii;
  const bool little = format == MeshFormat::kPlyBinaryLittleEndian;
  out->append("ply\nformat ");
  out->append(ascii ? "ascii" : (little ? "binary_little_endian" : "binary_big_endian"));
  out->append(" 1.0\ncomment written by ddcodec\nelement vertex ");
  AppendUint(out, frame.num_vertices);
  out->append("\nproperty float x\nproperty float y\nproperty float z\n");
  if (frame.scalars != nullptr) out->append("property float " + frame.scalar_name + "\n");
  if (!layout.vertex_texcoords.empty()) out->append("property float u\nproperty float v\n");
  static constexpr const char* kChannels[4] = {"red", "green", "blue", "alpha"};
  for (uint32_t k = 0; k < a.color_channels; ++k) {
    out->append(layout.float_colors ? "property float " : "property uchar ");
    out->append(kChannels[k]);
    out->push_back('\n');
  }
  out->append("element face ");
  AppendUint(out, layout.offsets.size() - 1);
  // uchar counts unless a face has more than 255 corners (or 127 with texcoord pairs).
  const bool wide_count = layout.max_corners > 255;
  const bool wide_indices = frame.num_vertices > 0x7fffffffu;
  out->append(wide_count ? "\nproperty list uint " : "\nproperty list uchar ");
  out->append(wide_indices ? "uint vertex_indices\n" : "int vertex_indices\n");
  if (!layout.texcoord_corners.empty()) {
    out->append(2 * layout.max_corners > 255 ? "property list uint float texcoord\n"
                                             : "property list uchar float texcoord\n");
  }
  out->append("end_header\n");
}

void FormatPly(const FrameData& frame, const FileLayout& layout, MeshFormat format,
               std::string* out) {
  AppendPlyHeader(frame, layout, format, out);
  const MeshAttributes& a = *frame.attributes;
  const bool ascii = format == MeshFormat::kPlyAscii;
  const bool little = format == MeshFormat::kPlyBinaryLittleEndian;
  const bool uv = !layout.vertex_texcoords.empty();
  const uint32_t channels = a.color_channels;
  // One vertex's values after x y z, in header order, as floats (colours in [0, 1]).
  auto put_float = [&](float value) {
    if (ascii) {
      out->push_back(' ');
      AppendFloat(out, value);
    } else {
      AppendBinary(out, value, little);
    }
  };
  auto put_color = [&](float value) {
    if (layout.float_colors) return put_float(value);
    const auto byte = static_cast<uint8_t>(std::lround(value * 255.0f));
    if (ascii) {
      out->push_back(' ');
      AppendUint(out, byte);
    } else {
      out->push_back(static_cast<char>(byte));
    }
  };
  for (uint32_t v = 0; v < frame.num_vertices; ++v) {
    const float* xyz = frame.positions + size_t{v} * 3;
    if (ascii) {
      AppendFloat(out, xyz[0]);
      put_float(xyz[1]);
      put_float(xyz[2]);
    } else {
      for (int k = 0; k < 3; ++k) put_float(xyz[k]);
    }
    if (frame.scalars != nullptr) put_float(frame.scalars[v]);
    if (uv) {
      put_float(layout.vertex_texcoords[2 * size_t{v}]);
      put_float(layout.vertex_texcoords[2 * size_t{v} + 1]);
    }
    for (uint32_t k = 0; k < channels; ++k) put_color(a.colors[size_t{v} * channels + k]);
    if (ascii) out->push_back('\n');
  }
  const bool wide_count = layout.max_corners > 255;
  const bool wide_texcoord_count = 2 * layout.max_corners > 255;
  auto put_count = [&](uint64_t n, bool wide) {
    if (ascii) {
      AppendUint(out, n);
    } else if (wide) {
      AppendBinary(out, static_cast<uint32_t>(n), little);
    } else {
      out->push_back(static_cast<char>(n));
    }
  };
  for (size_t i = 0; i + 1 < layout.offsets.size(); ++i) {
    const uint64_t begin = layout.offsets[i];
    const uint64_t end = layout.offsets[i + 1];
    put_count(end - begin, wide_count);
    for (uint64_t c = begin; c < end; ++c) {
      if (ascii) {
        out->push_back(' ');
        AppendUint(out, layout.corners[c]);
      } else {
        AppendBinary(out, layout.corners[c], little);
      }
    }
    if (!layout.texcoord_corners.empty()) {
      if (ascii) out->push_back(' ');
      put_count(2 * (end - begin), wide_texcoord_count);
      for (uint64_t c = begin; c < end; ++c) {
        const float* pair = a.texcoords.data() + 2 * size_t{layout.texcoord_corners[c]};
        put_float(pair[0]);
        put_float(pair[1]);
      }
    }
    if (ascii) out->push_back('\n');
  }
}

}  // namespace

void PlanFileLayout(uint32_t num_vertices, const std::vector<uint32_t>& triangles,
                    const MeshAttributes& attributes, MeshFormat format, FileLayout* layout) {
  *layout = FileLayout();
  const MeshAttributes& a = attributes;
  const bool has_texcoords = !a.texcoord_indices.empty() && format != MeshFormat::kOff;
  if (has_texcoords && IsPly(format)) {
    layout->vertex_texcoords = VertexTexcoords(num_vertices, triangles, a);
  }
  const bool corner_texcoords = has_texcoords && layout->vertex_texcoords.empty();
  const bool labels = format == MeshFormat::kObj;
  const size_t num_triangles = triangles.size() / 3;
  std::vector<uint32_t> polygon;
  auto add_face = [&](size_t first, uint32_t n) {
    base::PolygonCorners(triangles.data(), first, n, &polygon);
    layout->corners.insert(layout->corners.end(), polygon.begin(), polygon.end());
    if (corner_texcoords) {
      base::PolygonCorners(a.texcoord_indices.data(), first, n, &polygon);
      layout->texcoord_corners.insert(layout->texcoord_corners.end(), polygon.begin(),
                                      polygon.end());
    }
    layout->offsets.push_back(layout->corners.size());
    layout->first_triangle.push_back(first);
    layout->max_corners = std::max(layout->max_corners, n);
  };
  if (a.polygon_sizes.empty()) {
    for (size_t t = 0; t < num_triangles; ++t) add_face(t, 3);
  } else {
    size_t first = 0;
    for (const uint32_t n : a.polygon_sizes) {
      if (FanIsUniform(a, corner_texcoords, labels, first, n)) {
        add_face(first, n);
      } else {
        for (size_t t = first; t < first + n - 2; ++t) add_face(t, 3);
      }
      first += n - 2;
    }
  }
  for (const float c : a.colors) {
    const long k = std::lround(c * 255.0f);
    if (!SameBits(ColorFromByte(static_cast<uint32_t>(k)), c)) layout->float_colors = true;
  }
}

void FormatFrame(const FrameData& frame, const FileLayout& layout, MeshFormat format,
                 std::string* out) {
  out->clear();
  switch (format) {
    case MeshFormat::kObj:
      FormatObj(frame, layout, out);
      break;
    case MeshFormat::kOff:
      FormatOff(frame, layout, out);
      break;
    case MeshFormat::kPlyAscii:
    case MeshFormat::kPlyBinaryLittleEndian:
    case MeshFormat::kPlyBinaryBigEndian:
      FormatPly(frame, layout, format, out);
      break;
  }
}

}  // namespace ddc::mesh
