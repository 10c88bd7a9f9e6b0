// SPDX-License-Identifier: Apache-2.0
// Layout constants and the header of the .ddm container, shared by ContainerWriter and
// ReadContainer. Normative description: docs/FORMAT.md, "Container". Chunk ids are opaque here:
// the codec owns the registry (append-only); only id 0 (the end chunk) is reserved by this layer.
#ifndef DDC_BITSTREAM_CONTAINER_SHARED_H_
#define DDC_BITSTREAM_CONTAINER_SHARED_H_

#include <cstddef>
#include <cstdint>

namespace ddc::bitstream {

// First bytes of every .ddm stream: 0x89 'D' 'D' 'M' (the high byte catches 7-bit channels,
// as in PNG). Magic and format version (the first 6 bytes) keep their place in every version.
inline constexpr uint8_t kContainerMagic[4] = {0x89, 'D', 'D', 'M'};
// The container format version this library writes and the newest it reads. Independent of the
// library version; bumped with every change of docs/FORMAT.md that alters bytes on the wire.
// History: 1 = container, metadata and entropy coding only; 2 = adds the codec's chunks (an
// animation); 3 = the parameters chunk carries the mean trajectory's origin; 4 = the order
// mode "vertex order kept, faces in the coder's order" (a header flag and a connectivity flag);
// 5 = the metadata key frame_times. The container layout itself is the same in all five.
inline constexpr uint16_t kContainerFormatVersion = 6;

// Header: magic[4], u16 version, u32 flags, u32 num_vertices, u32 num_triangles, u32 num_frames,
// u32 basis_size, u64 XXH64(seed 0) of the preceding 26 bytes.
inline constexpr size_t kContainerHeaderBytes = 34;
// Chunk framing: u32 id, u32 flags, u32 payload length, u32 header check (low 32 bits of
// XXH64(seed 0) of the 12 preceding bytes), payload, u64 XXH64(seed 0) of the payload.
inline constexpr size_t kChunkHeaderBytes = 16;
inline constexpr size_t kChunkTrailerBytes = 8;
inline constexpr size_t kChunkOverheadBytes = kChunkHeaderBytes + kChunkTrailerBytes;

// Chunk flag bit 0: a reader that does not know the chunk id must reject the stream
// (kUnsupportedVersion); without it the chunk is skipped. Bits 1..31 are reserved: writers set
// them to 0, readers ignore them.
inline constexpr uint32_t kChunkRequired = 1u << 0;

// The terminal chunk: flags kChunkRequired, payload u32 number of chunks before it, u64
// XXH64(seed 0) of every stream byte before it (header and all chunks). Nothing may follow it.
inline constexpr uint32_t kEndChunkId = 0;
inline constexpr size_t kEndChunkPayloadBytes = 12;

// Header fields. flags is opaque to the container (the codec defines its bits).
struct ContainerHeader {
  uint16_t format_version = kContainerFormatVersion;
  uint32_t flags = 0;
  uint32_t num_vertices = 0;
  uint32_t num_triangles = 0;
  uint32_t num_frames = 0;
  uint32_t basis_size = 0;  // r, the number of PCA basis vectors
};

inline bool operator==(const ContainerHeader& a, const ContainerHeader& b) {
  return a.format_version == b.format_version && a.flags == b.flags &&
         a.num_vertices == b.num_vertices && a.num_triangles == b.num_triangles &&
         a.num_frames == b.num_frames && a.basis_size == b.basis_size;
}

}  // namespace ddc::bitstream

#endif  // DDC_BITSTREAM_CONTAINER_SHARED_H_
