// SPDX-License-Identifier: Apache-2.0
// The attributes chunk (docs/FORMAT.md, "Attributes chunk (id 8)"): the content bits, the
// parameter ranges and the coding rules both sides share.
#ifndef DDC_CODEC_ATTRIBUTES_SHARED_H_
#define DDC_CODEC_ATTRIBUTES_SHARED_H_

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ddc::codec {

// The payload's first byte: which attributes follow.
enum AttributeContent : uint8_t {
  kHasPolygons = 1u << 0,
  kHasTexcoords = 1u << 1,
  kHasColors = 1u << 2,
  kHasGroups = 1u << 3,
  kHasMaterials = 1u << 4,
  kHasMaterialLibrary = 1u << 5,
  kKnownAttributeContent = (1u << 6) - 1,
};

// Texture coordinate bits: 0 stores float32 exactly, 1..24 quantizes over the bounding box.
inline constexpr uint32_t kMaxTexcoordBits = 24;
// Colour bits per channel, 1..16: value q / (2^bits - 1).
inline constexpr uint32_t kMinColorBits = 1;
inline constexpr uint32_t kMaxColorBits = 16;
// Label alphabets up to this size use an adaptive frequency model; larger ones raw bits.
inline constexpr uint32_t kMaxModelledLabels = 4096;

// Bits of a raw index below `count` (>= 1): ceil(log2(count)), 0 for count 1.
inline int IndexBits(uint32_t count) {
  int bits = 0;
  while (bits < 32 && (uint64_t{1} << bits) < count) ++bits;
  return bits;
}

// The prediction of a new texture coordinate's code on axis k (a quantized integer, or a float32
// bit pattern) at corner c, from the codes of the triangle's earlier corners, whose indices are
// known: corner 0 of a triangle predicts from the previous new coordinate (previous[k]), corner
// 1 from corner 0, corner 2 from the midpoint of corners 0 and 1 (FORMAT.md).
inline uint32_t PredictTexcoordCode(const uint32_t* corner_index, size_t c,
                                    const std::vector<uint32_t>& codes, const uint32_t* previous,
                                    int k) {
  const size_t first = c - c % 3;
  if (c == first) return previous[k];
  const uint64_t a = codes[2 * size_t{corner_index[first]} + k];
  if (c == first + 1) return static_cast<uint32_t>(a);
  const uint64_t b = codes[2 * size_t{corner_index[first + 1]} + k];
  return static_cast<uint32_t>((a + b) >> 1);
}

}  // namespace ddc::codec

#endif  // DDC_CODEC_ATTRIBUTES_SHARED_H_
