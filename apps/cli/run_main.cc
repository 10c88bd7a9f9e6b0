// SPDX-License-Identifier: Apache-2.0
#include "run_main.h"

#include <exception>
#include <new>
#include <string>

#include "exit_codes.h"
#include "signals.h"

namespace ddc::cli {

int RunMain(const char* tool, int (*body)(int, char**), int argc, char** argv) {
  InstallSignalHandling();
  try {
    return body(argc, argv);
  } catch (const std::bad_alloc&) {
    return Fail(tool, ExitCode::kCodecFailure, "out of memory");
  } catch (const std::exception& e) {
    return Fail(tool, ExitCode::kInternal, std::string("unexpected exception: ") + e.what());
  }
}

}  // namespace ddc::cli
