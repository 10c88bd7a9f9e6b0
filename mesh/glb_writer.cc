// SPDX-License-Identifier: Apache-2.0
// WriteGltfAnimation: a binary glTF 2.0 file whose morph targets, one per frame after the
// first, are played by a one-hot LINEAR weights animation; the attributes as glb_split.h lays
// them out (split vertices, one primitive per group and material, all sharing the vertex
// accessors).
//
// GLB puts the JSON chunk before the binary one, but the POSITION min/max the spec requires
// for every target are only known once all frames are seen. Every such bound is therefore
// printed with a fixed width: the JSON is written first with zeros, the frames are streamed
// into the BIN chunk, and the JSON is rewritten in place with the real bounds (same length).
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include "base/frame_times.h"
#include "base/mesh_attributes.h"
#include "base/status_builders.h"
#include "ddcodec/animation_io.h"
#include "mesh/copy_frames.h"
#include "mesh/glb_split.h"
#include "mesh/temporary_file.h"

namespace ddc::mesh {
namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A;
constexpr uint32_t kBinChunk = 0x004E4942;
constexpr int kUnsignedShort = 5123, kUnsignedInt = 5125, kFloat = 5126;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
// Frames without times (and without an fps) play at this rate (documented in animation_io.h).
constexpr double kDefaultFramesPerSecond = 30.0;

uint64_t PadTo4(uint64_t n) { return (n + 3) & ~uint64_t{3}; }

// Byte offsets of everything in the BIN chunk, known before any frame is produced.
struct GlbLayout {
  uint32_t num_vertices = 0, num_frames = 0;  // glTF vertices (after the split)
  bool short_indices = false;
  std::vector<uint64_t> index_offsets;  // per primitive
  uint64_t index_bytes = 0;             // unpadded
  uint64_t texcoords_offset = 0, colors_offset = 0, times_offset = 0, weights_offset = 0;
  uint64_t positions_offset = 0, frame_bytes = 0, bin_bytes = 0;
};

// What the file shows: the split vertices and primitives, and the attributes they carry.
struct GlbContent {
  GlbSplit split;
  const MeshAttributes* attributes = nullptr;
  bool textured() const { return !attributes->texcoord_indices.empty(); }
  uint32_t color_channels() const { return attributes->color_channels; }
};

GlbLayout LayOut(const GlbContent& content, uint32_t num_frames) {
  GlbLayout l;
  l.num_vertices = static_cast<uint32_t>(content.split.source.size());
  l.num_frames = num_frames;
  l.short_indices = l.num_vertices < 65536;  // 65535 is primitive restart, never an index here
  const uint64_t index_size = l.short_indices ? 2 : 4;
  for (const GlbPrimitive& primitive : content.split.primitives) {
    l.index_offsets.push_back(l.index_bytes);
    l.index_bytes += primitive.indices.size() * index_size;
  }
  l.texcoords_offset = PadTo4(l.index_bytes);
  l.colors_offset = l.texcoords_offset + (content.textured() ? uint64_t{l.num_vertices} * 8 : 0);
  l.times_offset = l.colors_offset + uint64_t{l.num_vertices} * 4 * content.color_channels();
  const uint64_t keys = num_frames > 1 ? num_frames : 0;
  l.weights_offset = l.times_offset + keys * 4;
  l.positions_offset = l.weights_offset + keys * (num_frames - 1) * 4;
  l.frame_bytes = uint64_t{l.num_vertices} * 12;
  l.bin_bytes = l.positions_offset + uint64_t{num_frames} * l.frame_bytes;
  return l;
}

// A float32 as JSON in exactly 23 characters (17 significant digits: the exact value reads
// back), so that the JSON's length does not depend on the bounds.
std::string FixedWidthNumber(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.16e", static_cast<double>(value));
  if (text[0] == '+') text[0] = ' ';  // JSON has no leading '+'
  return text;
}

using Bounds = std::vector<float>;  // per POSITION accessor: min x y z, max x y z

std::string Vec3(const float* v) {
  return "[" + FixedWidthNumber(v[0]) + "," + FixedWidthNumber(v[1]) + "," +
         FixedWidthNumber(v[2]) + "]";
}

std::string BufferView(uint64_t offset, uint64_t length, int target) {
  std::string s = "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
                  ",\"byteLength\":" + std::to_string(length);
  if (target != 0) s += ",\"target\":" + std::to_string(target);
  return s + "}";
}

std::string Accessor(int view, int component, uint64_t count, const char* type) {
  return "{\"bufferView\":" + std::to_string(view) +
         ",\"componentType\":" + std::to_string(component) + ",\"count\":" + std::to_string(count) +
         ",\"type\":\"" + type + "\"";
}

// Materials: one per non-empty material name, in the names' order (the name "" is "no
// material": its primitives have none). Returns the glTF index per name, -1 for "".
std::vector<int> GltfMaterials(const MeshAttributes& attributes, std::string* json) {
  std::vector<int> index;
  if (attributes.face_materials.empty()) return index;
  int next = 0;
  for (const std::string& name : attributes.material_names) {
    if (name.empty()) {
      index.push_back(-1);
      continue;
    }
    *json += std::string(next ? "," : "") + "{\"name\":" + JsonString(name) +
             ",\"pbrMetallicRoughness\":{}}";
    index.push_back(next++);
  }
  return index;
}

// The JSON chunk. Buffer views: 0 the indices, 1..F the frames (frame 0's positions, then the
// morph targets), then the texture coordinates, colours, key times and weights that exist.
// Accessors: the primitives' indices, the F frames, then the same order. bounds: 6 floats per
// POSITION accessor.
std::string GltfJson(const GlbLayout& l, const GlbContent& content, const Bounds& bounds,
                     float first_time, float last_time) {
  const uint32_t targets = l.num_frames - 1;
  const MeshAttributes& attributes = *content.attributes;
  const int num_primitives = static_cast<int>(content.split.primitives.size());
  const int first_frame_accessor = num_primitives;
  int next_view = static_cast<int>(l.num_frames) + 1;
  int next_accessor = first_frame_accessor + static_cast<int>(l.num_frames);
  std::string views, accessors;
  views += BufferView(0, l.index_bytes, kElementArrayBuffer);
  for (int p = 0; p < num_primitives; ++p) {
    accessors += std::string(p ? "," : "") +
                 Accessor(0, l.short_indices ? kUnsignedShort : kUnsignedInt,
                          content.split.primitives[p].indices.size(), "SCALAR") +
                 ",\"byteOffset\":" + std::to_string(l.index_offsets[p]) + "}";
  }
  for (uint32_t f = 0; f < l.num_frames; ++f) {
    views += "," + BufferView(l.positions_offset + f * l.frame_bytes, l.frame_bytes, kArrayBuffer);
    accessors += "," + Accessor(static_cast<int>(f + 1), kFloat, l.num_vertices, "VEC3") +
                 ",\"min\":" + Vec3(&bounds[6 * f]) + ",\"max\":" + Vec3(&bounds[6 * f + 3]) + "}";
  }
  std::string vertex_attributes = "\"POSITION\":" + std::to_string(first_frame_accessor);
  if (content.textured()) {
    views += "," + BufferView(l.texcoords_offset, uint64_t{l.num_vertices} * 8, kArrayBuffer);
    accessors += "," + Accessor(next_view++, kFloat, l.num_vertices, "VEC2") + "}";
    vertex_attributes += ",\"TEXCOORD_0\":" + std::to_string(next_accessor++);
  }
  if (content.color_channels() != 0) {
    views +=
        "," + BufferView(l.colors_offset, uint64_t{l.num_vertices} * 4 * content.color_channels(),
                         kArrayBuffer);
    accessors += "," +
                 Accessor(next_view++, kFloat, l.num_vertices,
                          content.color_channels() == 4 ? "VEC4" : "VEC3") +
                 "}";
    vertex_attributes += ",\"COLOR_0\":" + std::to_string(next_accessor++);
  }
  std::string shared = "{\"attributes\":{" + vertex_attributes + "},";
  std::string morph, mesh;
  if (targets > 0) {
    morph = ",\"targets\":[";
    std::string weights;
    for (uint32_t t = 0; t < targets; ++t) {
      morph += std::string(t ? "," : "") +
               "{\"POSITION\":" + std::to_string(first_frame_accessor + 1 + static_cast<int>(t)) +
               "}";
      weights += t ? ",0" : "0";
    }
    morph += "]";
    mesh = ",\"weights\":[" + weights + "]";
  }
  std::string materials;
  const std::vector<int> material_index = GltfMaterials(attributes, &materials);
  std::string primitives;
  for (int p = 0; p < num_primitives; ++p) {
    const GlbPrimitive& primitive = content.split.primitives[p];
    primitives += std::string(p ? "," : "") + shared + "\"indices\":" + std::to_string(p) +
                  ",\"mode\":4" + morph;
    if (!material_index.empty() && material_index[primitive.material] >= 0) {
      primitives += ",\"material\":" + std::to_string(material_index[primitive.material]);
    }
    if (!attributes.face_groups.empty()) {
      primitives += ",\"extras\":{\"" + std::string(kGltfGroupExtra) +
                    "\":" + JsonString(attributes.group_names[primitive.group]) + "}";
    }
    primitives += "}";
  }
  std::string json =
      "{\"asset\":{\"version\":\"2.0\",\"generator\":\"ddcodec\"},\"scene\":0,"
      "\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],"
      "\"meshes\":[{\"primitives\":[" +
      primitives + "]" + mesh + "}]";
  if (!materials.empty()) json += ",\"materials\":[" + materials + "]";
  if (targets > 0) {
    const int times_view = next_view;
    views += "," + BufferView(l.times_offset, uint64_t{l.num_frames} * 4, 0);
    views += "," + BufferView(l.weights_offset, uint64_t{l.num_frames} * targets * 4, 0);
    accessors += "," + Accessor(times_view, kFloat, l.num_frames, "SCALAR") + ",\"min\":[" +
                 FixedWidthNumber(first_time) + "],\"max\":[" + FixedWidthNumber(last_time) + "]}";
    accessors +=
        "," + Accessor(times_view + 1, kFloat, uint64_t{l.num_frames} * targets, "SCALAR") + "}";
    json +=
        ",\"animations\":[{\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":"
        "\"weights\"}}],\"samplers\":[{\"input\":" +
        std::to_string(next_accessor) +
        ",\"interpolation\":\"LINEAR\",\"output\":" + std::to_string(next_accessor + 1) + "}]}]";
  }
  json += ",\"buffers\":[{\"byteLength\":" + std::to_string(l.bin_bytes) + "}],\"bufferViews\":[" +
          views + "],\"accessors\":[" + accessors + "]}";
  json.resize(PadTo4(json.size()), ' ');
  return json;
}

void AppendUint32(std::string* out, uint32_t value) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((value >> (8 * i)) & 0xffu));
}

void AppendFloat(std::string* out, float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  AppendUint32(out, bits);
}

// The indices, texture coordinates, colours, key times and weights that precede the frames in
// the BIN chunk.
std::string StaticBinData(const GlbLayout& l, const GlbContent& content,
                          const std::vector<float>& times) {
  std::string bin;
  bin.reserve(l.positions_offset);
  for (const GlbPrimitive& primitive : content.split.primitives) {
    for (const uint32_t index : primitive.indices) {
      bin.push_back(static_cast<char>(index & 0xffu));
      bin.push_back(static_cast<char>((index >> 8) & 0xffu));
      if (!l.short_indices) {
        bin.push_back(static_cast<char>((index >> 16) & 0xffu));
        bin.push_back(static_cast<char>(index >> 24));
      }
    }
  }
  bin.resize(l.texcoords_offset, '\0');
  const MeshAttributes& attributes = *content.attributes;
  if (content.textured()) {
    for (const uint32_t entry : content.split.texcoord) {
      if (entry == GlbSplit::kNoTexcoord) {
        AppendFloat(&bin, 0.0f);
        AppendFloat(&bin, 1.0f);  // (0, 0) with OBJ's origin
        continue;
      }
      AppendFloat(&bin, attributes.texcoords[2 * size_t{entry}]);
      // glTF's texture origin is the top left, OBJ's (the attributes') the bottom left.
      AppendFloat(&bin, static_cast<float>(1.0 - static_cast<double>(
                                                     attributes.texcoords[2 * size_t{entry} + 1])));
    }
  }
  const uint32_t channels = content.color_channels();
  for (const uint32_t vertex : content.split.source) {
    for (uint32_t c = 0; c < channels; ++c) {
      AppendFloat(&bin, attributes.colors[size_t{vertex} * channels + c]);
    }
  }
  if (l.num_frames < 2) return bin;
  for (const float t : times) AppendFloat(&bin, t);
  const uint32_t targets = l.num_frames - 1;
  for (uint32_t key = 0; key < l.num_frames; ++key) {
    for (uint32_t t = 0; t < targets; ++t) AppendFloat(&bin, key == t + 1 ? 1.0f : 0.0f);
  }
  return bin;
}

// The key times as glTF stores them: float32 seconds, the first >= 0, strictly increasing.
Status KeyTimes(uint32_t num_frames, const GltfWriteOptions& options, std::vector<float>* times) {
  const double fps = options.fps;
  if (!std::isfinite(fps) || fps < 0) {
    return InvalidArgument("fps " + std::to_string(fps) + " is not finite and >= 0");
  }
  const bool timed = fps == 0 && !options.frame_times.empty();
  if (timed) {
    if (Status s = base::CheckFrameTimes(options.frame_times, num_frames); !s.ok()) return s;
  }
  const double rate = fps > 0 ? fps : kDefaultFramesPerSecond;
  const double shift = timed ? std::min(options.frame_times.front(), 0.0) : 0.0;
  for (uint32_t f = 0; f < num_frames; ++f) {
    times->push_back(static_cast<float>(timed ? options.frame_times[f] - shift : f / rate));
    if (f > 0 && !((*times)[f] > (*times)[f - 1])) {
      return InvalidArgument(
          timed ? "frame times " + std::to_string(options.frame_times[f - 1]) + " and " +
                      std::to_string(options.frame_times[f]) + " s are equal in float32"
                : "fps " + std::to_string(fps) + " is too large: frame times repeat in float32");
    }
  }
  return OkStatus();
}

Status CheckRequest(uint32_t num_vertices, uint32_t num_frames,
                    const std::vector<uint32_t>& triangles, const MeshAttributes& attributes,
                    const GltfWriteOptions& options, std::vector<float>* times) {
  if (num_vertices == 0 || num_frames == 0 || triangles.empty() || triangles.size() % 3 != 0) {
    return InvalidArgument("a glTF animation needs at least one vertex, frame and triangle");
  }
  if (num_frames > kMaxGltfFrames) {
    return InvalidArgument(std::to_string(num_frames) +
                           " frames exceed the glTF writer's limit of " +
                           std::to_string(kMaxGltfFrames) +
                           " (its weights grow as frames squared): write a point cache (.pc2) or "
                           "a frame range");
  }
  for (size_t i = 0; i < triangles.size(); ++i) {
    if (triangles[i] >= num_vertices) {
      return InvalidArgument("triangle " + std::to_string(i / 3) + " has vertex index " +
                             std::to_string(triangles[i]) + " >= " + std::to_string(num_vertices));
    }
  }
  if (Status s = base::CheckMeshAttributes(attributes, num_vertices, triangles.data(),
                                           triangles.size() / 3);
      !s.ok()) {
    return InvalidArgument("attributes: " + s.message());
  }
  // The split makes at most one glTF vertex per corner plus one per vertex; far below 2^32
  // whenever the file fits 4 GiB (checked once the split is known).
  if (uint64_t{num_vertices} + triangles.size() >= std::numeric_limits<uint32_t>::max()) {
    return InvalidArgument(std::to_string(triangles.size() / 3) +
                           " triangles are too many for a .glb file");
  }
  return KeyTimes(num_frames, options, times);
}

// The whole file below the GLB format's 4 GiB (its lengths are uint32).
Status CheckSize(const GlbLayout& l, size_t json_bytes) {
  if (l.bin_bytes + json_bytes + 28 > std::numeric_limits<uint32_t>::max()) {
    return InvalidArgument(std::to_string(l.num_frames) + " frames of " +
                           std::to_string(l.num_vertices) +
                           " glTF vertices do not fit a .glb file (4 GiB): write a point cache "
                           "(.pc2)");
  }
  return OkStatus();
}

// json: GltfJson with zero bounds, rewritten with the real ones at the end (same length).
Status WriteGlb(int fd, const GlbLayout& l, const GlbContent& content, const std::string& json,
                const std::vector<float>& times, const FrameProducer& produce,
                uint32_t num_source_vertices, const std::string& path) {
  const auto write_error = [&path] {
    return IoError("cannot write " + path + ": " + ErrnoText(errno));
  };
  Bounds bounds(6 * size_t{l.num_frames}, 0.0f);
  std::string head;
  AppendUint32(&head, kGlbMagic);
  AppendUint32(&head, 2);
  AppendUint32(&head, static_cast<uint32_t>(12 + 8 + json.size() + 8 + l.bin_bytes));
  AppendUint32(&head, static_cast<uint32_t>(json.size()));
  AppendUint32(&head, kJsonChunk);
  const size_t json_offset = head.size();
  head += json;
  AppendUint32(&head, static_cast<uint32_t>(l.bin_bytes));
  AppendUint32(&head, kBinChunk);
  head += StaticBinData(l, content, times);
  if (!WriteAll(fd, head.data(), head.size())) return write_error();

  const size_t floats = size_t{num_source_vertices} * 3;
  std::vector<float> frame0(floats), frame(floats);
  std::vector<float> values(floats);  // a frame's POSITION (frame 0) or displacements
  std::string bytes;
  bytes.reserve(size_t{l.num_vertices} * 12);
  for (uint32_t f = 0; f < l.num_frames; ++f) {
    float* positions = f == 0 ? frame0.data() : frame.data();
    if (Status s = produce(f, positions); !s.ok()) return s;
    float* lo = &bounds[6 * f];
    float* hi = lo + 3;
    std::fill_n(lo, 3, std::numeric_limits<float>::infinity());
    std::fill_n(hi, 3, -std::numeric_limits<float>::infinity());
    for (size_t i = 0; i < floats; ++i) {
      if (!std::isfinite(positions[i])) {
        return InvalidArgument("frame " + std::to_string(f) + ", vertex " + std::to_string(i / 3) +
                               ": coordinate is NaN or infinite");
      }
      // Rounded once; a viewer's frame0 + 1 * value rounds again (bounds in the header).
      values[i] = f == 0 ? positions[i] : positions[i] - frame0[i];
      if (!std::isfinite(values[i])) {
        return InvalidArgument("frame " + std::to_string(f) + ", vertex " + std::to_string(i / 3) +
                               ": displacement from frame 0 overflows float32");
      }
      lo[i % 3] = std::min(lo[i % 3], values[i]);
      hi[i % 3] = std::max(hi[i % 3], values[i]);
    }
    // Every vertex has at least one glTF copy, so the bounds are the copies' bounds too.
    bytes.clear();
    for (const uint32_t vertex : content.split.source) {
      for (int c = 0; c < 3; ++c) AppendFloat(&bytes, values[size_t{vertex} * 3 + c]);
    }
    if (!WriteAll(fd, bytes.data(), bytes.size())) return write_error();
  }
  const std::string final_json = GltfJson(l, content, bounds, times.front(), times.back());
  if (final_json.size() != json.size())
    return Status(StatusCode::kInternal, "glTF JSON changed length");

  if (::pwrite(fd, final_json.data(), final_json.size(), static_cast<off_t>(json_offset)) !=
      static_cast<ssize_t>(final_json.size())) {
    return write_error();
  }
  return OkStatus();
}

}  // namespace
}  // namespace ddc::mesh

namespace ddc {

Status WriteGltfAnimation(const AnimatedMesh& animation, const std::string& path,
                          const GltfWriteOptions& options) {
  if (Status valid = ValidateAnimation(animation); !valid.ok()) return valid;
  if (options.frame_times.empty() && !animation.frame_times.empty()) {
    GltfWriteOptions timed = options;
    timed.frame_times = animation.frame_times;
    return WriteGltfAnimation(animation.num_vertices, animation.num_frames, animation.triangles,
                              animation.attributes, mesh::CopyFramesOf(animation), path, timed);
  }
  return WriteGltfAnimation(animation.num_vertices, animation.num_frames, animation.triangles,
                            animation.attributes, mesh::CopyFramesOf(animation), path, options);
}

Status WriteGltfAnimation(uint32_t num_vertices, uint32_t num_frames,
                          const std::vector<uint32_t>& triangles, const MeshAttributes& attributes,
                          const FrameProducer& produce, const std::string& path,
                          const GltfWriteOptions& options) {
  try {
    std::vector<float> times;
    if (Status s =
            mesh::CheckRequest(num_vertices, num_frames, triangles, attributes, options, &times);
        !s.ok()) {
      return s;
    }
    mesh::GlbContent content;
    content.split = mesh::SplitForGltf(num_vertices, triangles, attributes);
    content.attributes = &attributes;
    const mesh::GlbLayout layout = mesh::LayOut(content, num_frames);
    const std::string json = mesh::GltfJson(layout, content, mesh::Bounds(6 * size_t{num_frames}),
                                            times.front(), times.back());
    if (Status s = mesh::CheckSize(layout, json.size()); !s.ok()) return s;
    return mesh::WriteFileViaTemporary(path, options.overwrite, [&](int fd) {
      return mesh::WriteGlb(fd, layout, content, json, times, produce, num_vertices, path);
    });
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory writing " + path);
  }
}

}  // namespace ddc
