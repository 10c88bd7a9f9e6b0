// SPDX-License-Identifier: Apache-2.0
#include "codec/stream_metadata_shared.h"

#include "base/frame_names.h"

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

}  // namespace ddc::codec
