// SPDX-License-Identifier: Apache-2.0
// Every tool's main(): signal handling first, and no exception escapes as a crash.
#ifndef DDC_APPS_CLI_RUN_MAIN_H_
#define DDC_APPS_CLI_RUN_MAIN_H_

namespace ddc::cli {

// Runs a tool's main body after InstallSignalHandling, mapping escaping exceptions (which the
// library never throws, but CLI11 or the standard library might) to kCodecFailure
// (std::bad_alloc) or kInternal.
int RunMain(const char* tool, int (*body)(int, char**), int argc, char** argv);

}  // namespace ddc::cli

#endif  // DDC_APPS_CLI_RUN_MAIN_H_
