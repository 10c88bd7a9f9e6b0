// SPDX-License-Identifier: Apache-2.0
#include "tests/bitstream/golden_content.h"

#include <cstdlib>
#include <limits>

#include "bitstream/adaptive_models.h"
#include "bitstream/byte_io.h"
#include "bitstream/container_writer.h"
#include "bitstream/metadata_encoder.h"
#include "bitstream/range_decoder.h"
#include "bitstream/range_encoder.h"

namespace ddc::bitstream::golden {

ContainerHeader Header() {
  ContainerHeader h;
  h.format_version = 1;  // the golden file is a version-1 stream
  h.flags = 0;
  h.num_vertices = 8;
  h.num_triangles = 12;
  h.num_frames = 5;
  h.basis_size = 3;
  return h;
}

std::vector<int32_t> Integers() {
  uint64_t x = 0x243F6A8885A308D3ull;  // PCG-style LCG, fixed constants
  std::vector<int32_t> out;
  for (int i = 0; i < 300; ++i) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    const uint32_t r = static_cast<uint32_t>(x >> 32);
    // Magnitude class from the top bits (mostly small), sign and mantissa from the rest.
    const uint32_t shift = 8 + (r >> 27);  // 8..39
    const int32_t v = static_cast<int32_t>(r << 5) >> (shift > 31 ? 31 : shift);
    out.push_back(v);
  }
  out.push_back(std::numeric_limits<int32_t>::min());
  out.push_back(std::numeric_limits<int32_t>::max());
  out.push_back(0);
  out.push_back(-1);
  return out;
}

Metadata MetadataPairs() {
  return {{"encoder", "ddcodec bitstream golden generator"},
          {"format", "ddm v1"},
          {"frame.0", "rest"},
          {"frame.1", "lift"},
          {"units", "m"},
          {"empty", ""}};
}

std::vector<uint8_t> CodedPayload() {
  ByteWriter out;
  RangeEncoder enc(&out);
  AdaptiveIntegerModel ints;
  AdaptiveBitModel positive;
  AdaptiveFrequencyModel residue(6);
  for (int32_t v : Integers()) {
    ints.Encode(enc, v);
    positive.Encode(enc, v > 0);
    const uint32_t m = v < 0 ? 0u - static_cast<uint32_t>(v) : static_cast<uint32_t>(v);
    residue.Encode(enc, m % 6);
    enc.EncodeBits(static_cast<uint32_t>(v) & 127u, 7);
  }
  enc.Finish();
  return out.Take();
}

bool DecodeCodedPayload(const uint8_t* data, size_t size, std::vector<int32_t>* values) {
  RangeDecoder dec(data, size);
  AdaptiveIntegerModel ints;
  AdaptiveBitModel positive;
  AdaptiveFrequencyModel residue(6);
  bool same = true;
  values->clear();
  for (int32_t expected : Integers()) {
    const int32_t v = ints.Decode(dec);
    values->push_back(v);
    const uint32_t m = v < 0 ? 0u - static_cast<uint32_t>(v) : static_cast<uint32_t>(v);
    same &= v == expected;
    same &= positive.Decode(dec) == static_cast<uint32_t>(v > 0);
    same &= residue.Decode(dec) == m % 6;
    same &= dec.DecodeBits(7) == (static_cast<uint32_t>(v) & 127u);
  }
  return dec.Finish().ok() && same;
}

std::vector<uint8_t> VarintPayload() {
  ByteWriter w;
  w.WriteU8(0xAB);
  w.WriteU16(0xCDEF);
  w.WriteU32(0x01234567u);
  w.WriteU64(0x89ABCDEF01234567ull);
  for (uint64_t v : {uint64_t{0}, uint64_t{127}, uint64_t{128}, uint64_t{300},
                     std::numeric_limits<uint64_t>::max()})
    w.WriteVarint(v);
  for (int64_t v :
       {int64_t{0}, int64_t{-1}, int64_t{1}, int64_t{-1000}, std::numeric_limits<int64_t>::min()})
    w.WriteSignedVarint(v);
  return w.Take();
}

std::vector<uint8_t> Stream() {
  ContainerWriter w(Header());
  const uint8_t unknown[] = {'s', 'k', 'i', 'p', ' ', 'm', 'e'};
  // The payloads are well-formed, so AddChunk cannot fail; abort loudly if it ever does.
  if (!w.AddChunk(kCodedChunkId, kChunkRequired, CodedPayload()).ok() ||
      !w.AddChunk(kUnknownChunkId, 0, unknown, sizeof(unknown)).ok() ||
      !w.AddChunk(kMetadataChunkId, 0, EncodeMetadata(MetadataPairs())).ok() ||
      !w.AddChunk(kVarintChunkId, kChunkRequired, VarintPayload()).ok()) {
    std::abort();
  }
  return w.Finish();
}

}  // namespace ddc::bitstream::golden
