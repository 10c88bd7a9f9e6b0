// SPDX-License-Identifier: Apache-2.0
// SampleTimes (mesh/sample_times.h).
#include "mesh/sample_times.h"

#include <algorithm>
#include <cmath>

#include "base/status_builders.h"

namespace ddc::mesh {

Result<std::vector<double>> SampleTimes(std::vector<double> keys, double fps,
                                        const std::string& what) {
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  if (fps == 0 && keys.size() <= kMaxKeyframeTimes) return keys;
  if (fps == 0) fps = kFallbackSampleFps;
  const double start = keys.front(), end = keys.back();
  const double count = std::floor((end - start) * fps + 1e-9) + 1;
  if (count > 1e8) {
    return InvalidArgument(what + " at " + std::to_string(fps) + " fps gives too many frames");
  }
  std::vector<double> times(static_cast<size_t>(count));
  for (size_t k = 0; k < times.size(); ++k) times[k] = start + static_cast<double>(k) / fps;
  return times;
}

}  // namespace ddc::mesh
