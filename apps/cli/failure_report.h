// SPDX-License-Identifier: Apache-2.0
// A failure reported on stderr and, for a tool's --json, also as JSON on stdout.
#ifndef DDC_APPS_CLI_FAILURE_REPORT_H_
#define DDC_APPS_CLI_FAILURE_REPORT_H_

#include <string>

#include "exit_codes.h"

namespace ddc::cli {

// A tool's failure report: always the Fail line on stderr; when `json` is set (the tool's
// --json), also one object on stdout, {"error": {"tool", "exit_code", "status" (the StatusCode
// name, for a Status), "message"}}, so that a script reading stdout learns why it failed.
class FailureReport {
 public:
  FailureReport(const char* tool, bool json) : tool_(tool), json_(json) {}
  int operator()(const Status& status, Phase phase) const;
  int operator()(ExitCode code, const std::string& message) const;

 private:
  void PrintJson(ExitCode code, const char* status_name, const std::string& message) const;
  const char* tool_;
  bool json_;
};

}  // namespace ddc::cli

#endif  // DDC_APPS_CLI_FAILURE_REPORT_H_
