// SPDX-License-Identifier: Apache-2.0
// When an animation is sampled: the rule GltfReadOptions::fps and AssimpReadOptions::fps
// document, shared by both readers. Free of any importer's headers.
#ifndef DDC_MESH_SAMPLE_TIMES_H_
#define DDC_MESH_SAMPLE_TIMES_H_

#include <string>
#include <vector>

#include "ddcodec/status.h"

namespace ddc::mesh {

// More keyframe times than this, with fps = 0, are sampled at kFallbackSampleFps instead.
inline constexpr size_t kMaxKeyframeTimes = 10000;
inline constexpr double kFallbackSampleFps = 30;

// keys: the animation's keyframe times in seconds (any order, repeats allowed, at least one).
// fps > 0: start + k / fps (k = 0, 1, ...) up to the last key. fps = 0: the sorted,
// deduplicated keys, or kFallbackSampleFps when they are more than kMaxKeyframeTimes.
// kInvalidArgument ("<what> at <fps> fps gives too many frames") above 1e8 frames.
Result<std::vector<double>> SampleTimes(std::vector<double> keys, double fps,
                                        const std::string& what);

}  // namespace ddc::mesh

#endif  // DDC_MESH_SAMPLE_TIMES_H_
