// SPDX-License-Identifier: Apache-2.0
// The metadata chunk the encoder writes (docs/FORMAT.md, "Metadata keys").
#ifndef DDC_CODEC_STREAM_METADATA_ENCODER_H_
#define DDC_CODEC_STREAM_METADATA_ENCODER_H_

#include <string>
#include <vector>

#include "bitstream/metadata_shared.h"
#include "codec/stream_metadata_shared.h"
#include "ddcodec/options.h"

namespace ddc::codec {

// frame_names (empty or one per frame; names must not contain '\n'), frame_times (empty or
// valid per base::CheckFrameTimes), the library version and every encoder option, as
// "option.<name>" = value.
bitstream::Metadata StreamMetadata(const std::vector<std::string>& frame_names,
                                   const std::vector<double>& frame_times,
                                   const EncoderOptions& options, const EncodeStats& stats);

// The kFrameTimesKey value of valid times: the uniform form when it reproduces them (to a
// millionth of the step plus float32 rounding), else the list.
std::string FrameTimesValue(const std::vector<double>& times);

}  // namespace ddc::codec

#endif  // DDC_CODEC_STREAM_METADATA_ENCODER_H_
