// SPDX-License-Identifier: Apache-2.0
#ifndef DDC_CODEC_AVERAGE_FRAME_DECODER_H_
#define DDC_CODEC_AVERAGE_FRAME_DECODER_H_

#include <Eigen/Core>

#include "bitstream/byte_io.h"
#include "codec/average_frame_shared.h"
#include "ddcodec/status.h"

namespace ddc::codec {

// Reads what EncodeAverageFrame wrote: the grid and V integer coordinates
// (DequantizeAverageFrame gives the positions). Errors: kCorruptData for
// grid parameters out of range (bits outside 4..24, non-finite or non-positive cell) or
// damaged coded data; kTruncated when bytes run out. Safe on untrusted input.
Result<AverageFrameGridded> DecodeAverageFrame(const laplacian::MeshTopology& topology,
                                               bitstream::ByteReader* in);

}  // namespace ddc::codec

#endif  // DDC_CODEC_AVERAGE_FRAME_DECODER_H_
