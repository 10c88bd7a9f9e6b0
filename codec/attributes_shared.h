// SPDX-License-Identifier: Apache-2.0
// The attributes chunk (docs/FORMAT.md, "Attributes chunk (id 8)"): the content bits, the
// parameter ranges and the coding rules both sides share.
#ifndef DDC_CODEC_ATTRIBUTES_SHARED_H_
#define DDC_CODEC_ATTRIBUTES_SHARED_H_

#include <cstdint>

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

}  // namespace ddc::codec

#endif  // DDC_CODEC_ATTRIBUTES_SHARED_H_
