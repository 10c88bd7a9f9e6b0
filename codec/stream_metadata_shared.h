// SPDX-License-Identifier: Apache-2.0
// The metadata chunk's keys (docs/FORMAT.md, "Metadata keys").
#ifndef DDC_CODEC_STREAM_METADATA_SHARED_H_
#define DDC_CODEC_STREAM_METADATA_SHARED_H_

#include <cstdint>
#include <string>
#include <vector>

#include "bitstream/metadata_shared.h"
#include "ddcodec/status.h"

namespace ddc::codec {

inline constexpr const char* kFrameNamesKey = "frame_names";  // names joined by '\n'
inline constexpr const char* kEncoderVersionKey = "encoder";
// The frame times (FORMAT.md, "Frame times"): a form byte, then float64 little-endian values.
inline constexpr const char* kFrameTimesKey = "frame_times";
inline constexpr uint8_t kFrameTimesUniform = 0;  // start, step: t_f = start + f * step
inline constexpr uint8_t kFrameTimesList = 1;     // t_0 ... t_{F-1}

// The frame names stored under kFrameNamesKey: empty when absent; kCorruptData when the
// count differs from num_frames or a name breaks base::CheckFrameNames's rule.
Result<std::vector<std::string>> FrameNamesFromMetadata(const bitstream::Metadata& metadata,
                                                        uint32_t num_frames);

// The frame times stored under kFrameTimesKey: empty when absent; kCorruptData when the value
// is not one of the two forms, has a count other than num_frames, or gives times that are not
// finite and increasing (base::CheckFrameTimes).
Result<std::vector<double>> FrameTimesFromMetadata(const bitstream::Metadata& metadata,
                                                   uint32_t num_frames);

}  // namespace ddc::codec

#endif  // DDC_CODEC_STREAM_METADATA_SHARED_H_
