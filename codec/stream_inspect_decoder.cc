// SPDX-License-Identifier: Apache-2.0
// InspectStream: the container's chunk table, verified but not decoded.
#include <string>

#include "base/status_macros.h"
#include "bitstream/container_reader.h"
#include "bitstream/container_shared.h"
#include "codec/chunk_table_decoder.h"
#include "ddcodec/inspect.h"

namespace ddc {

Result<StreamLayout> InspectStream(const uint8_t* data, size_t size, const DecoderLimits& limits) {
  DDC_FAIL_IF(data == nullptr && size > 0, kInvalidArgument, "null data with nonzero size");
  DDC_ASSIGN_OR_RETURN(const bitstream::ContainerView view,
                       codec::ReadCodecContainer(data, size, limits));
  StreamLayout layout;
  DDC_ASSIGN_OR_RETURN(layout.info, PeekStreamInfo(data, size));
  layout.total_bytes = size;
  layout.header_bytes = bitstream::kContainerHeaderBytes;
  layout.end_chunk_bytes = bitstream::kChunkOverheadBytes + bitstream::kEndChunkPayloadBytes;
  uint64_t listed = layout.header_bytes + layout.end_chunk_bytes;
  for (const bitstream::ChunkView& chunk : view.chunks) {
    StreamChunk out;
    out.id = chunk.id;
    out.name = codec::KnownChunkName(chunk.id);
    out.required = chunk.required();
    out.offset = chunk.offset;
    out.payload_bytes = chunk.size;
    out.total_bytes = chunk.size + bitstream::kChunkOverheadBytes;
    listed += out.total_bytes;
    layout.chunks.push_back(std::move(out));
  }
  DDC_FAIL_IF(listed > size, kInternal, "chunk sizes exceed the stream");
  layout.unknown_chunk_bytes = size - listed;
  layout.unknown_chunk_ids = view.skipped_chunk_ids;
  return layout;
}

}  // namespace ddc
