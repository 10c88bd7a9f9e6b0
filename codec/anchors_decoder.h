// SPDX-License-Identifier: Apache-2.0
#ifndef DDC_CODEC_ANCHORS_DECODER_H_
#define DDC_CODEC_ANCHORS_DECODER_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ddcodec/status.h"

namespace ddc::codec {

struct DecodedAnchors {
  std::vector<uint32_t> indices;           // strictly increasing, < num_vertices
  Eigen::MatrixXi quantized_coefficients;  // num_anchors x basis_size
};

// Errors: kCorruptData (indices not increasing or out of range, damaged coefficients,
// trailing bytes), kTruncated. Safe on untrusted input.
Result<DecodedAnchors> DecodeAnchors(const uint8_t* data, size_t size, uint32_t num_anchors,
                                     uint32_t num_vertices, uint32_t basis_size);

}  // namespace ddc::codec

#endif  // DDC_CODEC_ANCHORS_DECODER_H_
