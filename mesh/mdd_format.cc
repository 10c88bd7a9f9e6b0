// SPDX-License-Identifier: Apache-2.0
// MDD (LightWave Motion Designer; Blender's io_shape_mdd), big endian:
//   int32 numFrames, int32 numPoints, numFrames float32 times (seconds), then
//   numFrames x numPoints x 3 float32.
#include <cmath>
#include <string>

#include "base/status_builders.h"
#include "mesh/point_cache_format.h"

namespace ddc::mesh {
namespace {

constexpr size_t kCountBytes = 8;
// Without frame times, frame f is written at f / kWrittenFramesPerSecond seconds (documented
// in animation_io.h).
constexpr float kWrittenFramesPerSecond = 30.0f;

}  // namespace

Status ParseMddHeader(const unsigned char* data, size_t size, const std::string& path,
                      PointCacheLayout* layout) {
  if (Status s = CheckHeaderFits(size, kCountBytes, "MDD", path); !s.ok()) return s;
  const int32_t num_frames = static_cast<int32_t>(LoadUint32(data, true));
  const int32_t num_points = static_cast<int32_t>(LoadUint32(data + 4, true));
  layout->big_endian = true;
  Status status = CheckPointCacheSize(num_points, num_frames, kCountBytes, 4, size, path, layout);
  if (!status.ok() && num_points > 0 && num_frames > 0) {
    // Blender's export_mdd.py writes a rest frame between the times and the numFrames frames
    // (its importer skips it): a file exactly one frame longer is that layout.
    const uint64_t rest_frame = uint64_t{static_cast<uint32_t>(num_points)} * 12;
    if (size > rest_frame &&
        CheckPointCacheSize(num_points, num_frames, kCountBytes, 4, size - rest_frame, path, layout)
            .ok()) {
      layout->positions_offset += rest_frame;
      status = OkStatus();
    }
  }
  if (!status.ok()) return status;
  layout->times.resize(layout->num_frames);
  for (uint32_t f = 0; f < layout->num_frames; ++f) {
    const float time = LoadFloat(data + kCountBytes + size_t{f} * 4, true);
    if (!std::isfinite(time)) {
      return InvalidArgument(path + ": MDD time of frame " + std::to_string(f) +
                             " is NaN or infinite");
    }
    layout->times[f] = time;
  }
  return OkStatus();
}

std::string MddHeader(uint32_t num_points, uint32_t num_frames, const std::vector<double>& times) {
  std::string out;
  out.reserve(kCountBytes + size_t{num_frames} * 4);
  AppendUint32(&out, num_frames, true);
  AppendUint32(&out, num_points, true);
  for (uint32_t f = 0; f < num_frames; ++f) {
    AppendFloat32(&out,
                  times.empty() ? static_cast<float>(f) / kWrittenFramesPerSecond
                                : static_cast<float>(times[f]),
                  true);
  }
  return out;
}

}  // namespace ddc::mesh
