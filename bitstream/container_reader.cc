// SPDX-License-Identifier: Apache-2.0
#include "bitstream/container_reader.h"

#include <xxhash.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "base/status_macros.h"
#include "bitstream/byte_io.h"

namespace ddc::bitstream {
namespace {

std::string ChunkName(uint32_t index) { return "chunk #" + std::to_string(index); }

std::string ChunkName(uint32_t index, uint32_t id) {
  return "chunk #" + std::to_string(index) + " (id " + std::to_string(id) + ")";
}

Status CheckLimit(const char* what, uint64_t value, uint64_t limit) {
  if (value <= limit) return OkStatus();
  return Status(StatusCode::kLimitExceeded, std::string(what) + " " + std::to_string(value) +
                                                " exceeds the limit " + std::to_string(limit));
}

}  // namespace

const ChunkView* ContainerView::Find(uint32_t id) const {
  for (const ChunkView& c : chunks) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

Result<ContainerHeader> ReadContainerHeader(const uint8_t* data, size_t size) {
  const size_t magic_bytes = std::min(size, sizeof(kContainerMagic));
  if (magic_bytes > 0 && std::memcmp(data, kContainerMagic, magic_bytes) != 0) {
    return Status(StatusCode::kCorruptData, "not a .ddm stream (bad magic)");
  }
  if (size < sizeof(kContainerMagic) + 2) {
    return Status(StatusCode::kTruncated, "stream shorter than the magic and version");
  }
  ContainerHeader h;
  h.format_version = LoadLe16(data + 4);
  if (h.format_version == 0) {
    return Status(StatusCode::kCorruptData, "format version 0 does not exist");
  }
  if (h.format_version > kContainerFormatVersion) {
    return Status(StatusCode::kUnsupportedVersion, "format version " +
                                                       std::to_string(h.format_version) +
                                                       " is newer than the newest supported, " +
                                                       std::to_string(kContainerFormatVersion));
  }
  if (size < kContainerHeaderBytes) {
    return Status(StatusCode::kTruncated, "stream shorter than the container header");
  }
  if (XXH64(data, kContainerHeaderBytes - 8, 0) != LoadLe64(data + kContainerHeaderBytes - 8)) {
    return Status(StatusCode::kCorruptData, "container header checksum mismatch");
  }
  h.flags = LoadLe32(data + 6);
  h.num_vertices = LoadLe32(data + 10);
  h.num_triangles = LoadLe32(data + 14);
  h.num_frames = LoadLe32(data + 18);
  h.basis_size = LoadLe32(data + 22);
  return h;
}

Result<ContainerView> ReadContainer(const uint8_t* data, size_t size, const ContainerLimits& limits,
                                    const std::vector<uint32_t>& known_chunk_ids) {
  DDC_RETURN_IF_ERROR(CheckLimit("stream size", size, limits.max_total_bytes));
  ContainerView view;
  DDC_ASSIGN_OR_RETURN(view.header, ReadContainerHeader(data, size));
  DDC_RETURN_IF_ERROR(CheckLimit("num_vertices", view.header.num_vertices, limits.max_vertices));
  DDC_RETURN_IF_ERROR(CheckLimit("num_triangles", view.header.num_triangles, limits.max_triangles));
  DDC_RETURN_IF_ERROR(CheckLimit("num_frames", view.header.num_frames, limits.max_frames));
  DDC_RETURN_IF_ERROR(CheckLimit("basis_size", view.header.basis_size, limits.max_basis_size));

  ByteReader in(data + kContainerHeaderBytes, size - kContainerHeaderBytes);
  for (uint32_t index = 0;; ++index) {
    const size_t offset = kContainerHeaderBytes + in.position();
    if (in.remaining() < kChunkHeaderBytes) {
      return Status(StatusCode::kTruncated,
                    in.AtEnd() ? "stream ends before its end chunk"
                               : "stream ends inside the header of " + ChunkName(index));
    }
    const uint8_t* const head = in.current();
    if (static_cast<uint32_t>(XXH64(head, 12, 0)) != LoadLe32(head + 12)) {
      return Status(StatusCode::kCorruptData, ChunkName(index) + " at offset " +
                                                  std::to_string(offset) +
                                                  ": chunk header checksum mismatch");
    }
    ChunkView chunk;
    chunk.id = LoadLe32(head);
    chunk.flags = LoadLe32(head + 4);
    chunk.size = LoadLe32(head + 8);
    chunk.offset = offset;
    chunk.index = index;
    (void)in.Skip(kChunkHeaderBytes);
    if (in.remaining() < kChunkTrailerBytes || in.remaining() - kChunkTrailerBytes < chunk.size) {
      return Status(StatusCode::kTruncated, ChunkName(index, chunk.id) + " declares " +
                                                std::to_string(chunk.size) + " payload bytes, " +
                                                std::to_string(in.remaining()) + " left");
    }
    chunk.data = in.current();
    (void)in.Skip(chunk.size);
    const uint64_t stored = LoadLe64(in.current());
    (void)in.Skip(kChunkTrailerBytes);
    if (XXH64(chunk.data, chunk.size, 0) != stored) {
      return Status(StatusCode::kCorruptData,
                    ChunkName(index, chunk.id) + ": payload checksum mismatch");
    }

    if (chunk.id == kEndChunkId) {
      if (chunk.size != kEndChunkPayloadBytes || chunk.flags != kChunkRequired) {
        return Status(StatusCode::kCorruptData, ChunkName(index) + ": malformed end chunk");
      }
      if (LoadLe32(chunk.data) != index) {
        return Status(StatusCode::kCorruptData,
                      "end chunk counts " + std::to_string(LoadLe32(chunk.data)) +
                          " chunks, the stream has " + std::to_string(index));
      }
      if (XXH64(data, offset, 0) != LoadLe64(chunk.data + 4)) {
        return Status(StatusCode::kCorruptData,
                      "stream checksum mismatch (chunks reordered, dropped or altered)");
      }
      if (!in.AtEnd()) {
        return Status(StatusCode::kCorruptData,
                      std::to_string(in.remaining()) + " bytes after the end chunk");
      }
      return view;
    }

    DDC_RETURN_IF_ERROR(CheckLimit("chunk count", uint64_t{index} + 1, limits.max_chunks));
    const bool known = std::find(known_chunk_ids.begin(), known_chunk_ids.end(), chunk.id) !=
                       known_chunk_ids.end();
    if (known) {
      view.chunks.push_back(chunk);
    } else if (chunk.required()) {
      return Status(StatusCode::kUnsupportedVersion,
                    ChunkName(index, chunk.id) + " is required but unknown to this decoder");
    } else {
      view.skipped_chunk_ids.push_back(chunk.id);
    }
  }
}

}  // namespace ddc::bitstream
