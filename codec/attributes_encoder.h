// SPDX-License-Identifier: Apache-2.0
// Encodes an animation's MeshAttributes as the attributes chunk (docs/FORMAT.md, "Attributes
// chunk (id 8)"), in the order the decoder will see the triangles and vertices.
#ifndef DDC_CODEC_ATTRIBUTES_ENCODER_H_
#define DDC_CODEC_ATTRIBUTES_ENCODER_H_

#include <cstdint>
#include <vector>

#include "ddcodec/mesh_attributes.h"
#include "ddcodec/status.h"

namespace ddc::codec {

// Where the decoder's triangles come from (connectivity::ConnectivityEncoding): decoded face j
// is input face face_order[j] (identity when empty), rotated; decoded vertex n is input vertex
// vertex_order[n] (identity when empty).
struct DecodedOrder {
  const std::vector<uint32_t>* decoded_triangles = nullptr;
  const std::vector<uint32_t>* face_order = nullptr;
  const std::vector<uint32_t>* vertex_order = nullptr;
};

struct AttributeEncoding {
  std::vector<uint8_t> payload;  // empty when the attributes are empty: no chunk
  // Input polygons the stream cannot rebuild (e.g. one with a repeated corner, or a diagonal
  // on a non-manifold edge): they come back as their triangles.
  uint32_t polygons_triangulated = 0;
};

// texcoord_bits: 0 (float32 exactly) or 1..24; color_bits 1..16. `attributes` must satisfy
// base::CheckMeshAttributes for input_triangles. Errors: kInternal when the decoded order does
// not match the input (a connectivity coder defect).
Result<AttributeEncoding> EncodeAttributes(const MeshAttributes& attributes, uint32_t num_vertices,
                                           const std::vector<uint32_t>& input_triangles,
                                           const DecodedOrder& order, uint32_t texcoord_bits,
                                           uint32_t color_bits);

}  // namespace ddc::codec

#endif  // DDC_CODEC_ATTRIBUTES_ENCODER_H_
