// SPDX-License-Identifier: Apache-2.0
// The deterministic content of tests/golden/v1/container_basic.ddm, shared by the generator
// (make_golden.cc, run once when the golden file was created) and the golden test, which checks
// that encoding this content again reproduces the committed bytes. Integer-only generation (no
// std:: distributions, whose output differs between standard libraries).
#ifndef DDC_TESTS_BITSTREAM_GOLDEN_CONTENT_H_
#define DDC_TESTS_BITSTREAM_GOLDEN_CONTENT_H_

#include <cstdint>
#include <vector>

#include "bitstream/container_shared.h"
#include "bitstream/metadata_shared.h"

namespace ddc::bitstream::golden {

// Chunk ids of the golden file. Test-only numbers: the codec's registry is separate.
inline constexpr uint32_t kCodedChunkId = 1;              // required: range-coded symbols
inline constexpr uint32_t kMetadataChunkId = 2;           // optional: EncodeMetadata payload
inline constexpr uint32_t kVarintChunkId = 3;             // required: ByteWriter fields
inline constexpr uint32_t kUnknownChunkId = 0x7FFF0001u;  // optional, unknown to the reader

ContainerHeader Header();
// Heavy-tailed integers with the int32 extremes mixed in.
std::vector<int32_t> Integers();
Metadata MetadataPairs();
// The range-coded payload of kCodedChunkId: for each value v of Integers(), in order:
// AdaptiveIntegerModel(v); AdaptiveBitModel(v > 0); AdaptiveFrequencyModel(6)(|v| mod 6);
// 7 raw bits (v & 127). Default adaptation shift everywhere.
std::vector<uint8_t> CodedPayload();
// Decodes CodedPayload's symbols; false if any differs or the decoder reports an error.
bool DecodeCodedPayload(const uint8_t* data, size_t size, std::vector<int32_t>* values);
// The payload of kVarintChunkId: u8, u16, u32, u64, varints and svarints of fixed values.
std::vector<uint8_t> VarintPayload();
// The whole stream: header; chunks coded, unknown, metadata, varint; end chunk.
std::vector<uint8_t> Stream();

}  // namespace ddc::bitstream::golden

#endif  // DDC_TESTS_BITSTREAM_GOLDEN_CONTENT_H_
