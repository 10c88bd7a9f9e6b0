// SPDX-License-Identifier: Apache-2.0
#include "failure_report.h"

#include <cstdint>
#include <cstdio>

#include "json.h"

namespace ddc::cli {

int FailureReport::operator()(const Status& status, Phase phase) const {
  const int code = Fail(tool_, status, phase);
  PrintJson(static_cast<ExitCode>(code), StatusCodeName(status.code()), status.message());
  return code;
}

int FailureReport::operator()(ExitCode code, const std::string& message) const {
  const int exit_code = Fail(tool_, code, message);
  PrintJson(code, nullptr, message);
  return exit_code;
}

void FailureReport::PrintJson(ExitCode code, const char* status_name,
                              const std::string& message) const {
  if (!json_) return;
  Json j;
  j.BeginObject().BeginObject("error");
  j.String("tool", tool_).Integer("exit_code", static_cast<uint64_t>(code));
  if (status_name != nullptr) j.String("status", status_name);
  j.String("message", message).EndObject().EndObject();
  std::printf("%s\n", j.str().c_str());
  std::fflush(stdout);
}

}  // namespace ddc::cli
