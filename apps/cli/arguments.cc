// SPDX-License-Identifier: Apache-2.0
#include "arguments.h"

#include <cstdio>
#include <string>

#include "ddcodec/version.h"
#include "exit_codes.h"

namespace ddc::cli {

int ParseCommandLine(CLI::App* app, const char* tool, int argc, char** argv) {
  app->set_version_flag("--version", std::string(tool) + " (ddcodec " + kVersionString + ")");
  const std::string footer = app->get_footer();
  app->footer((footer.empty() ? "" : footer + "\n\n") + ExitCodeHelp());
  try {
    app->parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app->exit(e);
    if (code == 0) return 0;
    std::fprintf(stderr, "Run with --help for more information.\n");
    return static_cast<int>(ExitCode::kUsage);
  }
  return -1;
}

}  // namespace ddc::cli
