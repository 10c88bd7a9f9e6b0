// SPDX-License-Identifier: Apache-2.0
// The byte layouts of the point-cache formats (PC2, MDD): header parsing against the file
// length, header writing, and the float32 payload in either byte order. One file per format
// (pc2_format.cc, mdd_format.cc); point_cache_io.cc does the files.
#ifndef DDC_MESH_POINT_CACHE_FORMAT_H_
#define DDC_MESH_POINT_CACHE_FORMAT_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ddcodec/status.h"

namespace ddc::mesh {

// Where a cache's positions are: num_frames x num_points x 3 float32 from positions_offset.
struct PointCacheLayout {
  uint32_t num_points = 0;
  uint32_t num_frames = 0;
  size_t positions_offset = 0;
  bool big_endian = false;
  std::vector<double> times;  // MDD: the stored times (seconds); PC2: empty
};

// Checks a PC2 / MDD header and that the file is exactly as long as it says; the messages
// (kInvalidArgument) start with path.
Status ParsePc2Header(const unsigned char* data, size_t size, const std::string& path,
                      PointCacheLayout* layout);
Status ParseMddHeader(const unsigned char* data, size_t size, const std::string& path,
                      PointCacheLayout* layout);

// Everything before the positions. Counts must fit an int32 (the caller checks).
std::string Pc2Header(uint32_t num_points, uint32_t num_frames);
// MDD: frame f's time is times[f] (rounded to float32) when times is not empty, else f / 30.
std::string MddHeader(uint32_t num_points, uint32_t num_frames, const std::vector<double>& times);

// kInvalidArgument "PATH: FORMAT file of N bytes is shorter than its H-byte header" when
// size < header_bytes.
Status CheckHeaderFits(size_t size, size_t header_bytes, const char* format,
                       const std::string& path);

// The shared checks of both parsers: nonzero counts that fit the formats' int32, and a file
// of exactly header_bytes + frames x points x 12 bytes (per_frame_header_bytes more per frame
// before the positions: MDD's times). Overflow-safe.
Status CheckPointCacheSize(int32_t num_points, int32_t num_frames, size_t header_bytes,
                           size_t per_frame_header_bytes, size_t size, const std::string& path,
                           PointCacheLayout* layout);

// 32-bit loads and stores in a given byte order, independent of the host's.
uint32_t LoadUint32(const unsigned char* p, bool big_endian);
void AppendUint32(std::string* out, uint32_t value, bool big_endian);
float LoadFloat(const unsigned char* p, bool big_endian);
void AppendFloat32(std::string* out, float value, bool big_endian);

}  // namespace ddc::mesh

#endif  // DDC_MESH_POINT_CACHE_FORMAT_H_
