// SPDX-License-Identifier: Apache-2.0
// WriteGltfAnimation: a binary glTF 2.0 file whose morph targets, one per frame after the
// first, are played by a one-hot LINEAR weights animation.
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
#include "base/status_builders.h"
#include "ddcodec/animation_io.h"
#include "mesh/copy_frames.h"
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
  uint32_t num_vertices = 0, num_frames = 0;
  size_t num_indices = 0;
  bool short_indices = false;
  uint64_t index_bytes = 0;  // unpadded
  uint64_t times_offset = 0, weights_offset = 0, positions_offset = 0;
  uint64_t frame_bytes = 0, bin_bytes = 0;
};

GlbLayout LayOut(uint32_t num_vertices, uint32_t num_frames, size_t num_indices) {
  GlbLayout l;
  l.num_vertices = num_vertices;
  l.num_frames = num_frames;
  l.num_indices = num_indices;
  l.short_indices = num_vertices < 65536;  // 65535 is primitive restart, never an index here
  l.index_bytes = uint64_t{num_indices} * (l.short_indices ? 2 : 4);
  l.times_offset = PadTo4(l.index_bytes);
  const uint64_t keys = num_frames > 1 ? num_frames : 0;
  l.weights_offset = l.times_offset + keys * 4;
  l.positions_offset = l.weights_offset + keys * (num_frames - 1) * 4;
  l.frame_bytes = uint64_t{num_vertices} * 12;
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

// The JSON chunk. Accessors and buffer views: 0 indices, 1 frame 0's positions, 2..F the
// morph targets, then the key times and the weights. bounds: 6 floats per POSITION accessor.
std::string GltfJson(const GlbLayout& l, const Bounds& bounds, float first_time, float last_time) {
  const uint32_t targets = l.num_frames - 1;
  std::string views, accessors;
  views += BufferView(0, l.index_bytes, kElementArrayBuffer);
  accessors +=
      Accessor(0, l.short_indices ? kUnsignedShort : kUnsignedInt, l.num_indices, "SCALAR") + "}";
  for (uint32_t f = 0; f < l.num_frames; ++f) {
    views += "," + BufferView(l.positions_offset + f * l.frame_bytes, l.frame_bytes, kArrayBuffer);
    accessors += "," + Accessor(static_cast<int>(f + 1), kFloat, l.num_vertices, "VEC3") +
                 ",\"min\":" + Vec3(&bounds[6 * f]) + ",\"max\":" + Vec3(&bounds[6 * f + 3]) + "}";
  }
  std::string primitive = "{\"attributes\":{\"POSITION\":1},\"indices\":0,\"mode\":4";
  std::string mesh;
  if (targets > 0) {
    primitive += ",\"targets\":[";
    std::string weights;
    for (uint32_t t = 0; t < targets; ++t) {
      primitive += std::string(t ? "," : "") + "{\"POSITION\":" + std::to_string(t + 2) + "}";
      weights += t ? ",0" : "0";
    }
    primitive += "]";
    mesh = ",\"weights\":[" + weights + "]";
  }
  std::string json =
      "{\"asset\":{\"version\":\"2.0\",\"generator\":\"ddcodec\"},\"scene\":0,"
      "\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],"
      "\"meshes\":[{\"primitives\":[" +
      primitive + "}]" + mesh + "}]";
  if (targets > 0) {
    const int times_view = static_cast<int>(l.num_frames + 1);
    views += "," + BufferView(l.times_offset, uint64_t{l.num_frames} * 4, 0);
    views += "," + BufferView(l.weights_offset, uint64_t{l.num_frames} * targets * 4, 0);
    accessors += "," + Accessor(times_view, kFloat, l.num_frames, "SCALAR") + ",\"min\":[" +
                 FixedWidthNumber(first_time) + "],\"max\":[" + FixedWidthNumber(last_time) + "]}";
    accessors +=
        "," + Accessor(times_view + 1, kFloat, uint64_t{l.num_frames} * targets, "SCALAR") + "}";
    json +=
        ",\"animations\":[{\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":"
        "\"weights\"}}],\"samplers\":[{\"input\":" +
        std::to_string(times_view) +
        ",\"interpolation\":\"LINEAR\",\"output\":" + std::to_string(times_view + 1) + "}]}]";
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

// The index, key time and weight data that precede the frames in the BIN chunk.
std::string StaticBinData(const GlbLayout& l, const std::vector<uint32_t>& triangles,
                          const std::vector<float>& times) {
  std::string bin;
  bin.reserve(l.positions_offset);
  for (const uint32_t index : triangles) {
    bin.push_back(static_cast<char>(index & 0xffu));
    bin.push_back(static_cast<char>((index >> 8) & 0xffu));
    if (!l.short_indices) {
      bin.push_back(static_cast<char>((index >> 16) & 0xffu));
      bin.push_back(static_cast<char>(index >> 24));
    }
  }
  bin.resize(l.times_offset, '\0');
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
                    const std::vector<uint32_t>& triangles, const GltfWriteOptions& options,
                    std::vector<float>* times) {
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
  if (Status s = KeyTimes(num_frames, options, times); !s.ok()) return s;
  const GlbLayout l = LayOut(num_vertices, num_frames, triangles.size());
  // The JSON is at most ~300 bytes per frame; 1 MiB more keeps the sum safely below 2^32.
  if (l.bin_bytes + uint64_t{num_frames} * 400 + (1u << 20) >
      std::numeric_limits<uint32_t>::max()) {
    return InvalidArgument(std::to_string(num_frames) + " frames of " +
                           std::to_string(num_vertices) +
                           " vertices do not fit a .glb file (4 GiB): write a point cache (.pc2)");
  }
  return OkStatus();
}

Status WriteGlb(int fd, const GlbLayout& l, const std::vector<uint32_t>& triangles,
                const std::vector<float>& times, const FrameProducer& produce,
                const std::string& path) {
  const auto write_error = [&path] {
    return IoError("cannot write " + path + ": " + ErrnoText(errno));
  };
  Bounds bounds(6 * size_t{l.num_frames}, 0.0f);
  const std::string json = GltfJson(l, bounds, times.front(), times.back());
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
  head += StaticBinData(l, triangles, times);
  if (!WriteAll(fd, head.data(), head.size())) return write_error();

  const size_t floats = size_t{l.num_vertices} * 3;
  std::vector<float> frame0(floats), frame(floats);
  std::string bytes;
  bytes.reserve(floats * 4);
  for (uint32_t f = 0; f < l.num_frames; ++f) {
    float* positions = f == 0 ? frame0.data() : frame.data();
    if (Status s = produce(f, positions); !s.ok()) return s;
    bytes.clear();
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
      const float value = f == 0 ? positions[i] : positions[i] - frame0[i];
      if (!std::isfinite(value)) {
        return InvalidArgument("frame " + std::to_string(f) + ", vertex " + std::to_string(i / 3) +
                               ": displacement from frame 0 overflows float32");
      }
      lo[i % 3] = std::min(lo[i % 3], value);
      hi[i % 3] = std::max(hi[i % 3], value);
      AppendFloat(&bytes, value);
    }
    if (!WriteAll(fd, bytes.data(), bytes.size())) return write_error();
  }
  const std::string final_json = GltfJson(l, bounds, times.front(), times.back());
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
                              mesh::CopyFramesOf(animation), path, timed);
  }
  return WriteGltfAnimation(animation.num_vertices, animation.num_frames, animation.triangles,
                            mesh::CopyFramesOf(animation), path, options);
}

Status WriteGltfAnimation(uint32_t num_vertices, uint32_t num_frames,
                          const std::vector<uint32_t>& triangles, const FrameProducer& produce,
                          const std::string& path, const GltfWriteOptions& options) {
  try {
    std::vector<float> times;
    if (Status s = mesh::CheckRequest(num_vertices, num_frames, triangles, options, &times);
        !s.ok()) {
      return s;
    }
    const mesh::GlbLayout layout = mesh::LayOut(num_vertices, num_frames, triangles.size());
    return mesh::WriteFileViaTemporary(path, options.overwrite, [&](int fd) {
      return mesh::WriteGlb(fd, layout, triangles, times, produce, path);
    });
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory writing " + path);
  }
}

}  // namespace ddc
