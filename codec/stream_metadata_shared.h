// SPDX-License-Identifier: Apache-2.0
// The metadata chunk's keys (docs/FORMAT.md, "Metadata keys").
#ifndef DDC_CODEC_STREAM_METADATA_SHARED_H_
#define DDC_CODEC_STREAM_METADATA_SHARED_H_

#include <string>
#include <vector>

#include "bitstream/metadata_shared.h"
#include "ddcodec/status.h"

namespace ddc::codec {

inline constexpr const char* kFrameNamesKey = "frame_names";  // names joined by '\n'
inline constexpr const char* kEncoderVersionKey = "encoder";

// The frame names stored under kFrameNamesKey: empty when absent; kCorruptData when the
// count differs from num_frames or a name breaks base::CheckFrameNames's rule.
Result<std::vector<std::string>> FrameNamesFromMetadata(const bitstream::Metadata& metadata,
                                                        uint32_t num_frames);

}  // namespace ddc::codec

#endif  // DDC_CODEC_STREAM_METADATA_SHARED_H_
