// SPDX-License-Identifier: Apache-2.0
// The metadata chunk's keys (docs/FORMAT.md, "Metadata keys").
#ifndef DDC_CODEC_STREAM_METADATA_SHARED_H_
#define DDC_CODEC_STREAM_METADATA_SHARED_H_

#include <string>
#include <vector>

#include "bitstream/metadata_shared.h"
#include "ddcodec/options.h"
#include "ddcodec/status.h"

namespace ddc::codec {

inline constexpr const char* kFrameNamesKey = "frame_names";  // names joined by '\n'
inline constexpr const char* kEncoderVersionKey = "encoder";

// frame_names (empty or one per frame; names must not contain '\n'), the library version
// and every encoder option, as "option.<name>" = value.
bitstream::Metadata StreamMetadata(const std::vector<std::string>& frame_names,
                                   const EncoderOptions& options, const EncodeStats& stats);

// The frame names stored under kFrameNamesKey: empty when absent; kCorruptData when the
// count differs from num_frames or a name breaks mesh::CheckFrameNames's rule.
Result<std::vector<std::string>> FrameNamesFromMetadata(const bitstream::Metadata& metadata,
                                                        uint32_t num_frames);

}  // namespace ddc::codec

#endif  // DDC_CODEC_STREAM_METADATA_SHARED_H_
