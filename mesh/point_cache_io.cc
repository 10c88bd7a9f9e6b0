// SPDX-License-Identifier: Apache-2.0
// ReadPointCache and WritePointCache: a PC2 / MDD file of positions beside a base mesh file
// of connectivity. The layouts are in pc2_format.cc and mdd_format.cc.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include "base/frame_times.h"
#include "base/status_builders.h"
#include "ddcodec/animation_io.h"
#include "mesh/copy_frames.h"
#include "mesh/file_buffer.h"
#include "mesh/point_cache_format.h"
#include "mesh/temporary_file.h"

namespace ddc::mesh {

uint32_t LoadUint32(const unsigned char* p, bool big_endian) {
  if (big_endian) {
    return uint32_t{p[0]} << 24 | uint32_t{p[1]} << 16 | uint32_t{p[2]} << 8 | uint32_t{p[3]};
  }
  return uint32_t{p[3]} << 24 | uint32_t{p[2]} << 16 | uint32_t{p[1]} << 8 | uint32_t{p[0]};
}

void AppendUint32(std::string* out, uint32_t value, bool big_endian) {
  for (int i = 0; i < 4; ++i) {
    const int shift = big_endian ? 24 - 8 * i : 8 * i;
    out->push_back(static_cast<char>((value >> shift) & 0xffu));
  }
}

float LoadFloat(const unsigned char* p, bool big_endian) {
  const uint32_t bits = LoadUint32(p, big_endian);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

void AppendFloat32(std::string* out, float value, bool big_endian) {
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  AppendUint32(out, bits, big_endian);
}

Status CheckHeaderFits(size_t size, size_t header_bytes, const char* format,
                       const std::string& path) {
  if (size >= header_bytes) return OkStatus();
  return InvalidArgument(path + ": " + format + " file of " + std::to_string(size) +
                         " bytes is shorter than its " + std::to_string(header_bytes) +
                         "-byte header");
}

Status CheckPointCacheSize(int32_t num_points, int32_t num_frames, size_t header_bytes,
                           size_t per_frame_header_bytes, size_t size, const std::string& path,
                           PointCacheLayout* layout) {
  if (num_points <= 0 || num_frames <= 0) {
    return InvalidArgument(path + ": header declares " + std::to_string(num_frames) +
                           " frames of " + std::to_string(num_points) +
                           " points (both must be positive)");
  }
  const uint64_t per_frame = per_frame_header_bytes + uint64_t{uint32_t(num_points)} * 12;
  const uint64_t frames = uint32_t(num_frames);
  const uint64_t max = std::numeric_limits<uint64_t>::max() - header_bytes;
  if (frames > max / per_frame) {
    return InvalidArgument(path + ": header's " + std::to_string(num_frames) + " frames of " +
                           std::to_string(num_points) + " points overflow a file size");
  }
  const uint64_t expected = header_bytes + frames * per_frame;
  if (expected != size) {
    return InvalidArgument(path + ": file is " +
                           std::string(size < expected ? "shorter" : "longer") +
                           " than its header says (" + std::to_string(size) + " bytes, " +
                           std::to_string(num_frames) + " frames of " + std::to_string(num_points) +
                           " points need " + std::to_string(expected) + ")");
  }
  layout->num_points = static_cast<uint32_t>(num_points);
  layout->num_frames = static_cast<uint32_t>(num_frames);
  layout->positions_offset = header_bytes + static_cast<size_t>(frames) * per_frame_header_bytes;
  return OkStatus();
}

namespace {

Result<AnimationReadResult> ReadCache(const std::string& cache_path, const std::string& mesh_path) {
  const Result<PointCacheFormat> format = PointCacheFormatForPath(cache_path);
  if (!format.ok()) return format.status();
  FileBuffer buffer;
  if (Status s = buffer.Read(cache_path); !s.ok()) return s;
  const auto* data = reinterpret_cast<const unsigned char*>(buffer.data());
  PointCacheLayout layout;
  Status status = format.value() == PointCacheFormat::kPc2
                      ? ParsePc2Header(data, buffer.size(), cache_path, &layout)
                      : ParseMddHeader(data, buffer.size(), cache_path, &layout);
  if (!status.ok()) return status;
  Result<AnimationReadResult> base = ReadMeshFile(mesh_path);
  if (!base.ok()) return base.status();
  AnimationReadResult result = std::move(base.value());
  AnimatedMesh& animation = result.animation;
  if (layout.num_points != animation.num_vertices) {
    return InvalidArgument(cache_path + " has " + std::to_string(layout.num_points) +
                           " points but base mesh " + mesh_path + " has " +
                           std::to_string(animation.num_vertices) + " vertices");
  }
  const size_t floats_per_frame = size_t{layout.num_points} * 3;
  animation.num_frames = layout.num_frames;
  animation.frame_names.clear();
  // MDD times become the frame times when a player could use them (some exporters write
  // zeros); PC2 counts in frames at an unknown rate, so it gives none.
  animation.frame_times.clear();
  if (base::CheckFrameTimes(layout.times, layout.num_frames).ok()) {
    animation.frame_times = std::move(layout.times);
  }
  animation.positions.assign(floats_per_frame * layout.num_frames, 0.0f);
  const unsigned char* in = data + layout.positions_offset;
  float* out = animation.positions.data();
  for (uint32_t f = 0; f < layout.num_frames; ++f) {
    for (size_t i = 0; i < floats_per_frame; ++i, in += 4) {
      const float x = LoadFloat(in, layout.big_endian);
      if (!std::isfinite(x)) {
        return InvalidArgument(cache_path + ": frame " + std::to_string(f) + ", point " +
                               std::to_string(i / 3) + ": coordinate is NaN or infinite");
      }
      *out++ = x;
    }
  }
  result.report.num_frames = layout.num_frames;
  result.report.bytes_read += buffer.size();
  return result;
}

// The frames into an open temporary file: the header, then each frame as produced.
Status WriteFrames(int fd, uint32_t num_vertices, uint32_t num_frames, const FrameProducer& produce,
                   const std::string& path, PointCacheFormat format,
                   const std::vector<double>& frame_times) {
  const bool big_endian = format == PointCacheFormat::kMdd;
  const std::string header = format == PointCacheFormat::kPc2
                                 ? Pc2Header(num_vertices, num_frames)
                                 : MddHeader(num_vertices, num_frames, frame_times);
  if (!WriteAll(fd, header.data(), header.size()))
    return IoError("cannot write " + path + ": " + ErrnoText(errno));
  const size_t floats_per_frame = size_t{num_vertices} * 3;
  std::vector<float> positions(floats_per_frame);
  std::string bytes;
  bytes.reserve(floats_per_frame * 4);
  for (uint32_t f = 0; f < num_frames; ++f) {
    if (Status s = produce(f, positions.data()); !s.ok()) return s;
    bytes.clear();
    for (size_t i = 0; i < floats_per_frame; ++i) {
      if (!std::isfinite(positions[i])) {
        return InvalidArgument("frame " + std::to_string(f) + ", vertex " + std::to_string(i / 3) +
                               ": coordinate is NaN or infinite");
      }
      AppendFloat32(&bytes, positions[i], big_endian);
    }
    if (!WriteAll(fd, bytes.data(), bytes.size()))
      return IoError("cannot write " + path + ": " + ErrnoText(errno));
  }
  return OkStatus();
}

Status WriteCache(uint32_t num_vertices, uint32_t num_frames, const FrameProducer& produce,
                  const std::string& path, PointCacheFormat format, bool overwrite,
                  const std::vector<double>& frame_times) {
  constexpr uint32_t kMaxCount = std::numeric_limits<int32_t>::max();
  if (num_vertices == 0 || num_frames == 0) {
    return InvalidArgument("a point cache needs at least one vertex and one frame");
  }
  if (num_vertices > kMaxCount || num_frames > kMaxCount) {
    return InvalidArgument(std::to_string(num_frames) + " frames of " +
                           std::to_string(num_vertices) +
                           " vertices do not fit a point cache's int32 counts");
  }
  if (!frame_times.empty()) {
    if (Status s = base::CheckFrameTimes(frame_times, num_frames); !s.ok()) return s;
  }
  return WriteFileViaTemporary(path, overwrite, [&](int fd) {
    return WriteFrames(fd, num_vertices, num_frames, produce, path, format, frame_times);
  });
}

}  // namespace
}  // namespace ddc::mesh

namespace ddc {

const char* PointCacheFormatName(PointCacheFormat format) {
  return format == PointCacheFormat::kMdd ? "mdd" : "pc2";
}

Result<PointCacheFormat> ParsePointCacheFormat(const std::string& name) {
  if (name == "pc2") return PointCacheFormat::kPc2;
  if (name == "mdd") return PointCacheFormat::kMdd;
  return Status(StatusCode::kInvalidArgument,
                "unknown point cache format '" + name + "' (expected pc2 or mdd)");
}

Result<PointCacheFormat> PointCacheFormatForPath(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".pc2") return PointCacheFormat::kPc2;
  if (extension == ".mdd") return PointCacheFormat::kMdd;
  return Status(StatusCode::kInvalidArgument,
                path + ": not a point cache file name (expected .pc2 or .mdd)");
}

Result<AnimationReadResult> ReadPointCache(const std::string& cache_path,
                                           const std::string& mesh_path, const ReadOptions&) {
  try {
    return mesh::ReadCache(cache_path, mesh_path);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory reading " + cache_path);
  }
}

Status WritePointCache(const AnimatedMesh& animation, const std::string& path,
                       PointCacheFormat format, bool overwrite) {
  const Status valid = ValidateAnimation(animation);
  if (!valid.ok()) return valid;
  return WritePointCache(animation.num_vertices, animation.num_frames,
                         mesh::CopyFramesOf(animation), path, format, overwrite,
                         animation.frame_times);
}

Status WritePointCache(uint32_t num_vertices, uint32_t num_frames, const FrameProducer& produce,
                       const std::string& path, PointCacheFormat format, bool overwrite,
                       const std::vector<double>& frame_times) {
  try {
    return mesh::WriteCache(num_vertices, num_frames, produce, path, format, overwrite,
                            frame_times);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("out of memory writing " + path);
  }
}

}  // namespace ddc
