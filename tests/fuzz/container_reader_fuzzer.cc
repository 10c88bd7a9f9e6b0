// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the .ddm container reader on hostile bytes, and the decoders a codec runs on
// the chunks it finds (metadata, range-coded integers, byte-level fields). Invariants checked:
// no crash, overread or UB (ASan/UBSan), and canonical form: a stream that parses with no
// skipped chunks is re-written byte-identical by ContainerWriter.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "bitstream/adaptive_models.h"
#include "bitstream/byte_io.h"
#include "bitstream/container_reader.h"
#include "bitstream/container_writer.h"
#include "bitstream/metadata_decoder.h"
#include "bitstream/range_decoder.h"

namespace {

using namespace ddc::bitstream;  // NOLINT: a fuzz target

// Same ids as tests/golden/v1/container_basic.ddm, so the seed corpus reaches every decoder.
constexpr uint32_t kCodedChunkId = 1;
constexpr uint32_t kMetadataChunkId = 2;
constexpr uint32_t kVarintChunkId = 3;

void DecodeCoded(const uint8_t* data, size_t size) {
  RangeDecoder dec(data, size);
  AdaptiveIntegerModel ints;
  AdaptiveBitModel bit;
  AdaptiveFrequencyModel freq(6);
  // A codec knows its symbol count from the header; bound it by the payload size here.
  const size_t n = 4 * size + 8;
  for (size_t i = 0; i < n && dec.ok(); ++i) {
    (void)ints.Decode(dec);
    (void)bit.Decode(dec);
    if (freq.Decode(dec) >= 6) std::abort();
    (void)dec.DecodeBits(static_cast<int>(i % 33));
  }
  (void)dec.Finish();
}

void DecodeFields(const uint8_t* data, size_t size) {
  ByteReader r(data, size);
  while (!r.AtEnd()) {
    if (!r.ReadVarint().ok() && !r.ReadU8().ok()) break;
    if (r.position() > size) std::abort();
  }
  ByteReader b(data, size);
  while (b.ReadBlob().ok()) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // The chunk checksums stop most mutations from reaching the payload decoders, so they also
  // get the raw input directly.
  DecodeCoded(data, size);
  (void)DecodeMetadata(data, size, 1u << 20);
  DecodeFields(data, size);

  ContainerLimits limits;
  limits.max_vertices = 1u << 16;
  limits.max_triangles = 1u << 17;
  limits.max_frames = 1u << 12;
  limits.max_basis_size = 1u << 10;
  limits.max_total_bytes = 1u << 20;
  limits.max_chunks = 256;
  const ddc::Result<ContainerView> view =
      ReadContainer(data, size, limits, {kCodedChunkId, kMetadataChunkId, kVarintChunkId});
  if (!view.ok()) return 0;

  ContainerWriter writer(view.value().header);
  for (const ChunkView& c : view.value().chunks) {
    if (c.data < data || c.data + c.size > data + size) std::abort();
    if (!writer.AddChunk(c.id, c.flags, c.data, c.size).ok()) std::abort();
    switch (c.id) {
      case kCodedChunkId:
        DecodeCoded(c.data, c.size);
        break;
      case kMetadataChunkId:
        (void)DecodeMetadata(c.data, c.size, 1u << 20);
        break;
      default:
        DecodeFields(c.data, c.size);
    }
  }
  if (view.value().skipped_chunk_ids.empty()) {
    const std::vector<uint8_t> again = writer.Finish();
    if (again.size() != size || !std::equal(again.begin(), again.end(), data)) std::abort();
  }
  return 0;
}
