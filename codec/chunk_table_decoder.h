// SPDX-License-Identifier: Apache-2.0
// The codec's rules on the container's chunk table (docs/FORMAT.md, "Chunk ids"): which ids it
// knows, the flag each must carry, and that each appears at most once. Every reader of a stream
// (Decode, ReadStreamMetadata, InspectStream) reads the container through ReadCodecContainer,
// so that they all agree on which streams are valid.
#ifndef DDC_CODEC_CHUNK_TABLE_DECODER_H_
#define DDC_CODEC_CHUNK_TABLE_DECODER_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bitstream/container_reader.h"
#include "ddcodec/decoder.h"
#include "ddcodec/status.h"

namespace ddc::codec {

// The ids of codec/chunk_ids_shared.h, in registry order.
const std::vector<uint32_t>& KnownChunkIds();
// "parameters", "connectivity", "basis", "laplacian", "anchors", "deltas", "metadata", or
// "unknown" for an id outside the registry.
const char* KnownChunkName(uint32_t id);

bitstream::ContainerLimits ToContainerLimits(const DecoderLimits& limits);

// kCorruptData when a known id appears twice (the container allows repeats; the codec does
// not, and a reader taking the first copy would disagree with one taking the last) or a known
// chunk's `required` flag is not the registry's (parameters .. deltas required, metadata
// skippable). The message names both chunks' indices and the id.
Status CheckChunkTable(const bitstream::ContainerView& view);

// ReadContainer with the codec's known ids, then CheckChunkTable. Errors: ReadContainer's and
// CheckChunkTable's.
Result<bitstream::ContainerView> ReadCodecContainer(const uint8_t* data, size_t size,
                                                    const DecoderLimits& limits);

}  // namespace ddc::codec

#endif  // DDC_CODEC_CHUNK_TABLE_DECODER_H_
