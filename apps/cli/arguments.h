// SPDX-License-Identifier: Apache-2.0
// Command-line parsing with CLI11, the same way in every tool.
#ifndef DDC_APPS_CLI_ARGUMENTS_H_
#define DDC_APPS_CLI_ARGUMENTS_H_

#include <CLI/CLI.hpp>

namespace ddc::cli {

// Parses the command line. Returns -1 when the tool should go on; otherwise the exit code
// to return now (0 after --help / --version, kUsage after a parse error, message printed).
// Adds --version ("TOOL (ddcodec X.Y.Z)") and the exit-code table to the help footer.
int ParseCommandLine(CLI::App* app, const char* tool, int argc, char** argv);

}  // namespace ddc::cli

#endif  // DDC_APPS_CLI_ARGUMENTS_H_
