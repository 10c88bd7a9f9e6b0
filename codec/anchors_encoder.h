// SPDX-License-Identifier: Apache-2.0
#ifndef DDC_CODEC_ANCHORS_ENCODER_H_
#define DDC_CODEC_ANCHORS_ENCODER_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "bitstream/byte_io.h"

namespace ddc::codec {

// Anchors chunk payload: the sorted anchor indices as varint gaps, then their quantized
// coefficients (A x r) column by column (EncodeIntegerColumns).
std::vector<uint8_t> EncodeAnchors(const std::vector<uint32_t>& sorted_indices,
                                   const Eigen::MatrixXi& quantized_coefficients);

}  // namespace ddc::codec

#endif  // DDC_CODEC_ANCHORS_ENCODER_H_
