// SPDX-License-Identifier: Apache-2.0
// Quantization and coding of fitted DD weights (thesis §5.4).
#ifndef DDC_CODEC_DD_WEIGHT_ENCODER_H_
#define DDC_CODEC_DD_WEIGHT_ENCODER_H_

#include <cstdint>
#include <vector>

#include "bitstream/byte_io.h"
#include "codec/dd_weight_coding_shared.h"
#include "ddcodec/status.h"

namespace ddc::codec {

// Fixed-point weights: round(w * 2^weight_bits), clamped to ±kMaxQuantizedMagnitude.
std::vector<int32_t> QuantizeWeights(const std::vector<double>& weights, int32_t weight_bits);

// Appends one range-coded block with the weights in the order of the layout's traversal:
// per edge (graph.edges order) for kSymmetricPerEdge, per CSR slot (graph.edge_ids order)
// for kAsymmetricPerSlot. Nothing is appended on error: kNumericalFailure when a weight's
// residual against its unit-sum prediction does not fit 32 bits (weights near the clamp of an
// ill-conditioned fit; the decoder could not rebuild them).
Status EncodeWeights(const IncidentEdges& graph, WeightLayout layout, int32_t weight_bits,
                     const std::vector<int32_t>& weights, bitstream::ByteWriter* out);

}  // namespace ddc::codec

#endif  // DDC_CODEC_DD_WEIGHT_ENCODER_H_
