// SPDX-License-Identifier: Apache-2.0
#include "base/frame_times.h"

#include <cmath>
#include <sstream>
#include <string>

#include "base/status_builders.h"

namespace ddc::base {

Status CheckFrameTimes(const std::vector<double>& times, uint32_t num_frames) {
  if (times.size() != num_frames) {
    return InvalidArgument(std::to_string(times.size()) + " frame times for " +
                           std::to_string(num_frames) + " frames");
  }
  for (size_t f = 0; f < times.size(); ++f) {
    if (!std::isfinite(times[f])) {
      return InvalidArgument("frame " + std::to_string(f) + ": time is not finite");
    }
    if (f > 0 && !(times[f] > times[f - 1])) {
      std::ostringstream message;
      message.precision(17);
      message << "frame " << f << ": time " << times[f] << " s is not after frame " << f - 1
              << "'s " << times[f - 1] << " s (times must increase)";
      return InvalidArgument(message.str());
    }
  }
  return OkStatus();
}

}  // namespace ddc::base
