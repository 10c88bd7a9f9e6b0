// SPDX-License-Identifier: Apache-2.0
#include "codec/stream_metadata_encoder.h"

#include <charconv>

#include "ddcodec/version.h"

namespace ddc::codec {
namespace {

std::string Number(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

}  // namespace

bitstream::Metadata StreamMetadata(const std::vector<std::string>& frame_names,
                                   const EncoderOptions& options, const EncodeStats& stats) {
  bitstream::Metadata m;
  m.emplace_back(kEncoderVersionKey, std::string("ddcodec ") + kVersionString);
  m.emplace_back("option.laplacian", LaplacianKindName(options.laplacian));
  m.emplace_back("option.basis_size", std::to_string(stats.basis_size));
  m.emplace_back("option.basis_bits", std::to_string(options.basis_bits));
  m.emplace_back("option.delta_step", Number(stats.delta_step));
  m.emplace_back("option.delta_bits", std::to_string(options.delta_bits));
  m.emplace_back("option.anchor_count", std::to_string(stats.anchor_count));
  m.emplace_back("option.weight_bits", std::to_string(options.weight_bits));
  m.emplace_back("option.dd_ridge", Number(options.dd_ridge));
  m.emplace_back("option.average_frame_bits", std::to_string(options.average_frame_bits));
  m.emplace_back("option.keep_order", OrderModeName(options.keep_order));
  if (!frame_names.empty()) {
    std::string joined;
    for (size_t f = 0; f < frame_names.size(); ++f) {
      if (f > 0) joined += '\n';
      joined += frame_names[f];
    }
    m.emplace_back(kFrameNamesKey, std::move(joined));
  }
  return m;
}

}  // namespace ddc::codec
