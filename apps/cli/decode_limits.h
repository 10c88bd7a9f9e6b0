// SPDX-License-Identifier: Apache-2.0
// The decoder's limits as the tools that decode (dddec, ddinfo --verify) offer them, for
// streams from untrusted sources: a few hundred bytes can declare a million frames
// (docs/FORMAT.md, "Decoding cost").
#ifndef DDC_APPS_CLI_DECODE_LIMITS_H_
#define DDC_APPS_CLI_DECODE_LIMITS_H_

#include <CLI/CLI.hpp>
#include <cstdint>

#include "ddcodec/decoder.h"
#include "ddcodec/status.h"

namespace ddc::cli {

struct DecodeLimitOptions {
  uint32_t max_frames = 1u << 16;           // --max-frames
  uint64_t max_memory = uint64_t{2} << 30;  // --max-memory, bytes
};
// Adds --max-frames N and --max-memory SIZE (with k, M, G suffixes, powers of 1024).
void AddDecodeLimitOptions(CLI::App* app, DecodeLimitOptions* options);
// DecoderLimits with max_frames and max_output_bytes (the decoded positions, F x V x 3 floats)
// from the options; the other limits stay the library's.
DecoderLimits ToDecoderLimits(const DecodeLimitOptions& options);
// kLimitExceeded when the model the decoder would hold, (V + 3F) x r doubles (coefficients
// and basis), exceeds --max-memory: checked from the header before decoding, since
// DecoderLimits bounds it only loosely (4 x max_output_bytes + 1 GiB).
Status CheckModelMemory(const StreamInfo& info, const DecodeLimitOptions& options);
// A kLimitExceeded status gets " (raise --max-frames / --max-memory)" appended.
Status WithLimitHint(const Status& status);

}  // namespace ddc::cli

#endif  // DDC_APPS_CLI_DECODE_LIMITS_H_
