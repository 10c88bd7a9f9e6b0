// SPDX-License-Identifier: Apache-2.0
#include "decode_limits.h"

#include <string>

namespace ddc::cli {

void AddDecodeLimitOptions(CLI::App* app, DecodeLimitOptions* options) {
  app->add_option(
         "--max-frames", options->max_frames,
         "refuse streams with more frames (a stream of a few hundred bytes can declare millions)")
      ->capture_default_str();
  app->add_option(
         "--max-memory", options->max_memory,
         "refuse streams whose decoded positions (F x V x 12 bytes) or model ((V + 3F) x r x 8 "
         "bytes) exceed this; k, M, G suffixes (powers of 1024); default 2G")
      ->transform(CLI::AsSizeValue(false));
}

DecoderLimits ToDecoderLimits(const DecodeLimitOptions& options) {
  DecoderLimits limits;
  limits.max_frames = options.max_frames;
  limits.max_output_bytes = options.max_memory;
  return limits;
}

Status CheckModelMemory(const StreamInfo& info, const DecodeLimitOptions& options) {
  const uint64_t model_bytes = (uint64_t{info.num_vertices} + 3 * uint64_t{info.num_frames}) *
                               info.basis_size * sizeof(double);
  if (model_bytes <= options.max_memory) return OkStatus();
  return Status(StatusCode::kLimitExceeded,
                "header: the model, (V + 3F) x r doubles = " + std::to_string(model_bytes) +
                    " bytes, exceeds --max-memory " + std::to_string(options.max_memory));
}

Status WithLimitHint(const Status& status) {
  if (status.code() != StatusCode::kLimitExceeded) return status;
  return Status(status.code(), status.message() + " (raise --max-frames / --max-memory)");
}

}  // namespace ddc::cli
