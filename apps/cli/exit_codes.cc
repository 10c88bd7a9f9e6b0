// SPDX-License-Identifier: Apache-2.0
#include "exit_codes.h"

#include <cstdio>

namespace ddc::cli {

ExitCode ExitCodeFor(const Status& status, Phase phase) {
  switch (status.code()) {
    case StatusCode::kOk:
      return ExitCode::kOk;
    case StatusCode::kInvalidArgument:
      switch (phase) {
        case Phase::kUsage:
        case Phase::kReadStream:  // the caller's request (e.g. a frame range) was invalid
          return ExitCode::kUsage;
        case Phase::kReadInput:
        case Phase::kProcess:
          return ExitCode::kInput;
        case Phase::kWriteOutput:
          return ExitCode::kOutput;
      }
      return ExitCode::kInternal;
    case StatusCode::kTruncated:
    case StatusCode::kCorruptData:
    case StatusCode::kUnsupportedVersion:
    case StatusCode::kLimitExceeded:
      return ExitCode::kCorruptStream;
    case StatusCode::kNumericalFailure:
    case StatusCode::kResourceExhausted:
      return ExitCode::kCodecFailure;
    case StatusCode::kInternal:
      return ExitCode::kInternal;
    case StatusCode::kIoError:
      return phase == Phase::kWriteOutput ? ExitCode::kOutput : ExitCode::kInput;
  }
  return ExitCode::kInternal;
}

std::string ExitCodeHelp() {
  return "Exit status:\n"
         "  0  success\n"
         "  1  usage error (unknown option, bad value, wrong format name)\n"
         "  2  input error (missing or unreadable input, malformed mesh, animations that differ\n"
         "     in vertices, triangles or frames)\n"
         "  3  corrupt stream (truncated or damaged .ddm, newer format version, over limits)\n"
         "  4  output error (output exists without --force, or cannot be written)\n"
         "  5  rate control missed its target (ddenc; nothing written)\n"
         "  6  codec failure (numerical failure, out of memory)\n"
         "  7  internal error (a bug: please report it)\n";
}

int Fail(const char* tool, const Status& status, Phase phase) {
  std::fprintf(stderr, "%s: error: %s\n", tool, status.ToString().c_str());
  return static_cast<int>(ExitCodeFor(status, phase));
}

int Fail(const char* tool, ExitCode code, const std::string& message) {
  std::fprintf(stderr, "%s: error: %s\n", tool, message.c_str());
  return static_cast<int>(code);
}

}  // namespace ddc::cli
