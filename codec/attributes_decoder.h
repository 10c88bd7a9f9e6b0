// SPDX-License-Identifier: Apache-2.0
// Decodes the attributes chunk (docs/FORMAT.md, "Attributes chunk (id 8)") against the decoded
// triangles: polygons rebuilt, texture coordinates, colours and labels in output order.
#ifndef DDC_CODEC_ATTRIBUTES_DECODER_H_
#define DDC_CODEC_ATTRIBUTES_DECODER_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ddcodec/mesh_attributes.h"
#include "ddcodec/status.h"

namespace ddc::codec {

struct DecodedAttributes {
  MeshAttributes attributes;
  // The output triangles: the decoded ones regrouped into the polygons' fans (the same as the
  // decoded triangles when the stream has no polygons).
  std::vector<uint32_t> triangles;
};

// Decodes exactly the payload [data, data + size) for the connectivity's num_vertices and
// triangles (in the decoder's order). Errors: kCorruptData (unknown content bits, a parameter
// outside its range, a coded value the rules exclude, flags that do not make fan polygons,
// trailing or missing coded bytes), kTruncated (the payload ends inside a field). Safe on
// untrusted input: allocation is proportional to the triangle count and the payload's size.
Result<DecodedAttributes> DecodeAttributes(const uint8_t* data, size_t size, uint32_t num_vertices,
                                           const std::vector<uint32_t>& triangles);

}  // namespace ddc::codec

#endif  // DDC_CODEC_ATTRIBUTES_DECODER_H_
