// SPDX-License-Identifier: Apache-2.0
// When frames are shown. One rule for AnimatedMesh::frame_times serves the readers and writers
// (glTF key times, MDD times), the encoder (which refuses what its decoder would) and the
// decoder (which refuses streams whose times a player could not use).
#ifndef DDC_BASE_FRAME_TIMES_H_
#define DDC_BASE_FRAME_TIMES_H_

#include <cstdint>
#include <vector>

#include "ddcodec/status.h"

namespace ddc::base {

// kInvalidArgument, naming the frame, unless there are num_frames times, each finite and
// greater than the one before.
Status CheckFrameTimes(const std::vector<double>& times, uint32_t num_frames);

}  // namespace ddc::base

#endif  // DDC_BASE_FRAME_TIMES_H_
