// SPDX-License-Identifier: Apache-2.0
#include "codec/stream_metadata_shared.h"

#include "base/frame_names.h"
#include "base/frame_times.h"
#include "bitstream/byte_io.h"
#include "codec/integer_math_shared.h"

namespace ddc::codec {
Result<std::vector<std::string>> FrameNamesFromMetadata(const bitstream::Metadata& metadata,
                                                        uint32_t num_frames) {
  std::vector<std::string> names;
  for (const auto& [key, value] : metadata) {
    if (key != kFrameNamesKey) continue;
    size_t begin = 0;
    while (true) {
      const size_t end = value.find('\n', begin);
      names.push_back(
          value.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
      if (names.size() > num_frames) break;
      if (end == std::string::npos) break;
      begin = end + 1;
    }
    if (names.size() != num_frames) {
      return Status(StatusCode::kCorruptData, "metadata: " + std::to_string(names.size()) +
                                                  " frame names for " + std::to_string(num_frames) +
                                                  " frames");
    }
  }
  // Names become file names: one the writer would refuse ("../x", hidden, '/' or a control
  // character inside) makes the stream invalid, whoever reads it.
  if (const Status valid = base::CheckFrameNames(names); !valid.ok()) {
    return Status(StatusCode::kCorruptData, "metadata: " + valid.message());
  }
  return names;
}

namespace {

double LoadFloat64(const char* p) {
  return BitsToDouble(bitstream::LoadLe64(reinterpret_cast<const uint8_t*>(p)));
}

Status CorruptTimes(const std::string& problem) {
  return Status(StatusCode::kCorruptData, "metadata: frame_times: " + problem);
}

}  // namespace

Result<std::vector<double>> FrameTimesFromMetadata(const bitstream::Metadata& metadata,
                                                   uint32_t num_frames) {
  std::vector<double> times;
  for (const auto& [key, value] : metadata) {
    if (key != kFrameTimesKey) continue;
    if (!times.empty()) return CorruptTimes("stored twice");
    if (value.empty()) return CorruptTimes("empty value");
    const uint8_t form = static_cast<uint8_t>(value[0]);
    const size_t num_values = (value.size() - 1) / 8;
    if ((value.size() - 1) % 8 != 0) return CorruptTimes("value is not whole float64s");
    if (form == kFrameTimesUniform) {
      if (num_values != 2)
        return CorruptTimes("uniform form holds " + std::to_string(num_values) +
                            " values, expected start and step");
      const double start = LoadFloat64(value.data() + 1);
      const double step = LoadFloat64(value.data() + 9);
      times.resize(num_frames);
      // Exactly this expression in every decoder (no fused multiply-add: FORMAT.md).
      for (uint32_t f = 0; f < num_frames; ++f) times[f] = start + static_cast<double>(f) * step;
    } else if (form == kFrameTimesList) {
      if (num_values != num_frames) {
        return CorruptTimes(std::to_string(num_values) + " times for " +
                            std::to_string(num_frames) + " frames");
      }
      times.resize(num_frames);
      for (uint32_t f = 0; f < num_frames; ++f) times[f] = LoadFloat64(value.data() + 1 + 8 * f);
    } else {
      return CorruptTimes("unknown form " + std::to_string(form));
    }
    if (const Status valid = base::CheckFrameTimes(times, num_frames); !valid.ok()) {
      return CorruptTimes(valid.message());
    }
  }
  return times;
}

}  // namespace ddc::codec
