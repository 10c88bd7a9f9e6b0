// SPDX-License-Identifier: Apache-2.0
// Parses and verifies a .ddm container held in the caller's buffer. The result is a view:
// chunk payloads point into that buffer (no copies), so it must outlive the view.
// Safe on untrusted input: every field is bounds-checked, the header counts are checked against
// ContainerLimits before anything is sized from them, and every checksum is verified before a
// view is returned. Thread-safe (no shared state).
#ifndef DDC_BITSTREAM_CONTAINER_READER_H_
#define DDC_BITSTREAM_CONTAINER_READER_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bitstream/container_shared.h"
#include "ddcodec/status.h"

namespace ddc::bitstream {

// Upper bounds checked before any allocation (cf. zstd's windowTooLarge). Raise them for huge
// assets; lower them for fuzzing or untrusted servers.
struct ContainerLimits {
  uint32_t max_vertices = 1u << 24;
  uint32_t max_triangles = 1u << 25;
  uint32_t max_frames = 1u << 20;
  uint32_t max_basis_size = 1u << 16;
  uint64_t max_total_bytes = uint64_t{1} << 34;  // size of the whole stream
  uint32_t max_chunks = 1u << 16;                // chunks before the end chunk
};

struct ChunkView {
  uint32_t id = 0;
  uint32_t flags = 0;
  const uint8_t* data = nullptr;  // payload, inside the caller's buffer
  size_t size = 0;
  size_t offset = 0;   // of the chunk (its id field) from the start of the stream
  uint32_t index = 0;  // position among all chunks of the stream, from 0
  bool required() const { return (flags & kChunkRequired) != 0; }
};

struct ContainerView {
  ContainerHeader header;
  std::vector<ChunkView> chunks;            // known chunks, in stream order
  std::vector<uint32_t> skipped_chunk_ids;  // unknown skippable chunks, in stream order
  // First known chunk with this id, or null.
  const ChunkView* Find(uint32_t id) const;
};

// Reads and verifies only the header (magic, version, header checksum); no limits.
// Errors: kTruncated (fewer than the header's bytes, or a prefix of the magic), kCorruptData
// (bad magic, version 0, header checksum mismatch), kUnsupportedVersion (newer version).
Result<ContainerHeader> ReadContainerHeader(const uint8_t* data, size_t size);

// Parses one complete stream occupying exactly data[0..size). known_chunk_ids are the ids the
// caller understands; unknown chunks are skipped when their required flag is clear.
// Errors, in the order checked:
//   kLimitExceeded      size > max_total_bytes; header counts above the limits; more chunks
//                       than max_chunks;
//   kTruncated          the stream ends inside the header or a chunk, or before the end chunk
//                       (so every strict prefix of a valid stream fails);
//   kCorruptData        bad magic, header or chunk checksum mismatch (the message names the
//                       chunk index and, when its framing verified, its id), malformed end chunk,
//                       bytes after the end chunk;
//   kUnsupportedVersion newer format version, or an unknown chunk marked required.
Result<ContainerView> ReadContainer(const uint8_t* data, size_t size, const ContainerLimits& limits,
                                    const std::vector<uint32_t>& known_chunk_ids);

}  // namespace ddc::bitstream

#endif  // DDC_BITSTREAM_CONTAINER_READER_H_
