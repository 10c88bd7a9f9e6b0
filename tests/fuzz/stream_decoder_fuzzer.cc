// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the whole .ddm decoder (PeekStreamInfo, InspectStream, ReadStreamMetadata,
// Decode, DecodeFrames) on hostile bytes, with small DecoderLimits so that no input may make it
// allocate much (libFuzzer's -malloc_limit_mb catches any that does).
//
// Every chunk is checksummed, so nearly every mutation of a real stream dies at the container
// checksums. The target therefore decodes the input twice: as given (the checksum paths), and
// "resealed": its framing is read leniently (checksums ignored, lengths clamped to the input)
// and re-written with ContainerWriter, so mutated header counts and payload bytes reach the
// chunk decoders, the solver and the frame materialization.
//
// Invariants checked (std::abort otherwise):
//   - a successful Decode returns the shape its header declares (V, F, 3 indices per
//     triangle in range, F x V x 3 positions) and frame names empty or one per frame;
//   - DecodeFrames on a sub-range returns the same frames as Decode (within float rounding);
//   - InspectStream, PeekStreamInfo and Decode agree on the header's counts.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "bitstream/container_shared.h"
#include "bitstream/container_writer.h"
#include "ddcodec/decoder.h"
#include "ddcodec/inspect.h"

namespace {

ddc::DecoderLimits SmallLimits() {
  ddc::DecoderLimits limits;
  limits.max_vertices = 4096;
  limits.max_triangles = 8192;
  limits.max_frames = 256;
  limits.max_basis_size = 64;
  limits.max_output_bytes = uint64_t{64} << 20;
  return limits;
}

uint32_t LoadU32(const uint8_t* p) {
  return uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
}

// Reads the header fields and chunk framing without verifying any checksum and writes the same
// header and chunks back with valid checksums. Empty when the input has no header.
std::vector<uint8_t> Reseal(const uint8_t* data, size_t size) {
  using namespace ddc::bitstream;  // NOLINT: a fuzz target
  if (size < kContainerHeaderBytes) return {};
  ContainerHeader header;
  header.format_version = static_cast<uint16_t>(data[4] | data[5] << 8);
  if (header.format_version == 0 || header.format_version > kContainerFormatVersion) return {};
  header.flags = LoadU32(data + 6);
  header.num_vertices = LoadU32(data + 10);
  header.num_triangles = LoadU32(data + 14);
  header.num_frames = LoadU32(data + 18);
  header.basis_size = LoadU32(data + 22);
  ContainerWriter writer(header);
  size_t pos = kContainerHeaderBytes;
  for (int chunks = 0; chunks < 64 && size - pos >= kChunkHeaderBytes; ++chunks) {
    const uint32_t id = LoadU32(data + pos);
    const uint32_t flags = LoadU32(data + pos + 4);
    size_t length = LoadU32(data + pos + 8);
    pos += kChunkHeaderBytes;
    if (id == kEndChunkId) break;
    if (length > size - pos) length = size - pos;
    (void)writer.AddChunk(id, flags, data + pos, length);
    pos += length;
    pos += std::min(kChunkTrailerBytes, size - pos);
  }
  return writer.Finish();
}

bool Near(float a, float b) {
  if (!std::isfinite(a) || !std::isfinite(b)) return true;  // hostile deltas may overflow
  return std::fabs(a - b) <= 1e-4f * (1.0f + std::fabs(a));
}

void CheckDecoded(const ddc::AnimatedMesh& m, const ddc::StreamInfo& info) {
  if (m.num_vertices != info.num_vertices || m.num_frames != info.num_frames) std::abort();
  if (m.triangles.size() != 3 * size_t{info.num_triangles}) std::abort();
  for (uint32_t t : m.triangles) {
    if (t >= m.num_vertices) std::abort();
  }
  if (m.positions.size() != size_t{m.num_frames} * m.num_vertices * 3) std::abort();
  if (!m.frame_names.empty() && m.frame_names.size() != m.num_frames) std::abort();
}

void DecodeAll(const uint8_t* data, size_t size) {
  const ddc::DecoderLimits limits = SmallLimits();
  const ddc::Result<ddc::StreamInfo> info = ddc::PeekStreamInfo(data, size);
  const ddc::Result<ddc::StreamLayout> layout = ddc::InspectStream(data, size, limits);
  if (layout.ok()) {
    if (!info.ok()) std::abort();
    if (layout.value().total_bytes != size) std::abort();
    if (layout.value().info.num_vertices != info.value().num_vertices) std::abort();
  }
  (void)ddc::ReadStreamMetadata(data, size, limits);
  const ddc::Result<ddc::AnimatedMesh> all = ddc::Decode(data, size, limits);
  if (!all.ok()) return;
  if (!info.ok() || !layout.ok()) std::abort();
  const ddc::AnimatedMesh& m = all.value();
  CheckDecoded(m, info.value());
  // A sub-range chosen from the size, so the fuzzer steers it.
  const uint32_t F = m.num_frames;
  const uint32_t first = static_cast<uint32_t>(size % F);
  const uint32_t count = 1 + static_cast<uint32_t>((size / 7) % (F - first));
  const ddc::Result<ddc::AnimatedMesh> part = ddc::DecodeFrames(data, size, first, count, limits);
  if (!part.ok() || part.value().num_frames != count || part.value().triangles != m.triangles)
    std::abort();
  const size_t frame_floats = size_t{m.num_vertices} * 3;
  for (uint32_t f = 0; f < count; ++f) {
    for (size_t i = 0; i < frame_floats; ++i) {
      if (!Near(part.value().frame(f)[i], m.frame(first + f)[i])) std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  DecodeAll(data, size);
  const std::vector<uint8_t> resealed = Reseal(data, size);
  if (!resealed.empty() &&
      (resealed.size() != size || std::memcmp(resealed.data(), data, size) != 0)) {
    DecodeAll(resealed.data(), resealed.size());
  }
  return 0;
}
