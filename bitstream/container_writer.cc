// SPDX-License-Identifier: Apache-2.0
#include "bitstream/container_writer.h"

#include <xxhash.h>

#include <cassert>

namespace ddc::bitstream {

ContainerWriter::ContainerWriter(const ContainerHeader& header) {
  out_.WriteBytes(kContainerMagic, sizeof(kContainerMagic));
  assert(header.format_version >= 1 && header.format_version <= kContainerFormatVersion);
  out_.WriteU16(header.format_version);
  out_.WriteU32(header.flags);
  out_.WriteU32(header.num_vertices);
  out_.WriteU32(header.num_triangles);
  out_.WriteU32(header.num_frames);
  out_.WriteU32(header.basis_size);
  out_.WriteU64(XXH64(out_.data(), out_.size(), 0));
}

void ContainerWriter::AppendChunk(uint32_t id, uint32_t flags, const uint8_t* data, size_t size) {
  const size_t start = out_.size();
  out_.WriteU32(id);
  out_.WriteU32(flags);
  out_.WriteU32(static_cast<uint32_t>(size));
  out_.WriteU32(static_cast<uint32_t>(XXH64(out_.data() + start, 12, 0)));
  out_.WriteBytes(data, size);
  out_.WriteU64(XXH64(data, size, 0));
}

Status ContainerWriter::AddChunk(uint32_t id, uint32_t flags, const uint8_t* data, size_t size) {
  if (finished_) return Status(StatusCode::kInvalidArgument, "AddChunk after Finish");
  if (id == kEndChunkId) {
    return Status(StatusCode::kInvalidArgument, "chunk id 0 is reserved for the end chunk");
  }
  if (size > UINT32_MAX) {
    return Status(StatusCode::kInvalidArgument, "chunk payload of 2^32 bytes or more");
  }
  AppendChunk(id, flags, data, size);
  ++num_chunks_;
  return OkStatus();
}

std::vector<uint8_t> ContainerWriter::Finish() {
  if (finished_) return {};
  uint8_t end[kEndChunkPayloadBytes];
  StoreLe32(num_chunks_, end);
  StoreLe64(XXH64(out_.data(), out_.size(), 0), end + 4);
  AppendChunk(kEndChunkId, kChunkRequired, end, sizeof(end));
  finished_ = true;
  return out_.Take();
}

}  // namespace ddc::bitstream
