// SPDX-License-Identifier: Apache-2.0
// PC2 ("POINTCACHE2", Blender's io_export_pc2 and Mesh Cache modifier, 3ds Max), little endian:
//   char[12] "POINTCACHE2\0", int32 version (1), int32 numPoints, float32 startFrame,
//   float32 sampleRate, int32 numSamples, then numSamples x numPoints x 3 float32.
#include <cmath>
#include <cstring>
#include <string>

#include "base/status_builders.h"
#include "mesh/point_cache_format.h"

namespace ddc::mesh {
namespace {

constexpr char kSignature[12] = {'P', 'O', 'I', 'N', 'T', 'C', 'A', 'C', 'H', 'E', '2', '\0'};
constexpr size_t kHeaderBytes = 32;

}  // namespace

Status ParsePc2Header(const unsigned char* data, size_t size, const std::string& path,
                      PointCacheLayout* layout) {
  if (Status s = CheckHeaderFits(size, kHeaderBytes, "PC2", path); !s.ok()) return s;
  if (std::memcmp(data, kSignature, sizeof kSignature) != 0) {
    return InvalidArgument(path + ": not a PC2 file (no \"POINTCACHE2\" signature)");
  }
  const int32_t version = static_cast<int32_t>(LoadUint32(data + 12, false));
  if (version != 1) {
    return InvalidArgument(path + ": PC2 version " + std::to_string(version) +
                           " (only version 1 is known)");
  }
  const float start_frame = LoadFloat(data + 20, false);
  const float sample_rate = LoadFloat(data + 24, false);
  if (!std::isfinite(start_frame) || !std::isfinite(sample_rate)) {
    return InvalidArgument(path + ": PC2 start frame or sample rate is NaN or infinite");
  }
  const int32_t num_points = static_cast<int32_t>(LoadUint32(data + 16, false));
  const int32_t num_samples = static_cast<int32_t>(LoadUint32(data + 28, false));
  layout->big_endian = false;
  return CheckPointCacheSize(num_points, num_samples, kHeaderBytes, 0, size, path, layout);
}

std::string Pc2Header(uint32_t num_points, uint32_t num_frames) {
  std::string out(kSignature, sizeof kSignature);
  AppendUint32(&out, 1, false);
  AppendUint32(&out, num_points, false);
  AppendFloat32(&out, 0.0f, false);  // start frame
  AppendFloat32(&out, 1.0f, false);  // sample rate: one sample per frame
  AppendUint32(&out, num_frames, false);
  return out;
}

}  // namespace ddc::mesh
