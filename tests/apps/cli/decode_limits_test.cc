// SPDX-License-Identifier: Apache-2.0
// apps/cli/decode_limits: --max-frames / --max-memory, the DecoderLimits they give and the
// model check.
#include "apps/cli/decode_limits.h"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <cstdint>

namespace ddc::cli {
namespace {

TEST(CliDecodeLimitsTest, OptionsMapToDecoderLimitsAndTheModelCheck) {
  CLI::App app;
  DecodeLimitOptions options;
  AddDecodeLimitOptions(&app, &options);
  const char* argv[] = {"tool", "--max-frames", "100", "--max-memory", "3M"};
  app.parse(5, const_cast<char**>(argv));
  EXPECT_EQ(options.max_frames, 100u);
  EXPECT_EQ(options.max_memory, uint64_t{3} << 20);
  const DecoderLimits limits = ToDecoderLimits(options);
  EXPECT_EQ(limits.max_frames, 100u);
  EXPECT_EQ(limits.max_output_bytes, uint64_t{3} << 20);
  StreamInfo info;
  info.num_vertices = 1000;
  info.num_frames = 100;
  info.basis_size = 400;  // (1000 + 3 x 100) x 400 x 8 bytes = 4.2 MB > 3 MiB
  const Status over = CheckModelMemory(info, options);
  EXPECT_EQ(over.code(), StatusCode::kLimitExceeded);
  EXPECT_NE(WithLimitHint(over).message().find("(raise --max-frames / --max-memory)"),
            std::string::npos);
  info.basis_size = 100;
  EXPECT_TRUE(CheckModelMemory(info, options).ok());
  EXPECT_EQ(DecodeLimitOptions().max_frames, 65536u);  // the documented defaults
  EXPECT_EQ(DecodeLimitOptions().max_memory, uint64_t{2} << 30);
}

}  // namespace
}  // namespace ddc::cli
