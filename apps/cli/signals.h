// SPDX-License-Identifier: Apache-2.0
// SIGINT, SIGTERM and SIGHUP end a tool without leaving a partial output behind; SIGXFSZ is
// ignored so that a file-size limit is a write error.
#ifndef DDC_APPS_CLI_SIGNALS_H_
#define DDC_APPS_CLI_SIGNALS_H_

#include <functional>
#include <string>
#include <vector>

namespace ddc::cli {

// InstallSignalHandling (done by RunMain, before any other thread starts) blocks SIGINT,
// SIGTERM and SIGHUP in every thread and hands them to a watcher thread: outside a critical
// section the process then ends at once, as the signal's default action would, after removing
// the temporary file or folder WriteFileAtomically or WriteFolderAtomically may be writing
// (registered below); inside one the signal waits until the section ends, runs the section's
// on_interrupt (e.g. removing a folder just written) and then ends the process. Signals
// ignored at start stay ignored. SIGXFSZ is ignored, so that a file-size limit makes the write
// fail (EFBIG, exit 4) instead of killing the process.
void InstallSignalHandling();

class CriticalSection {
 public:
  explicit CriticalSection(std::function<void()> on_interrupt);
  ~CriticalSection();  // may end the process (see above)
  CriticalSection(const CriticalSection&) = delete;
  CriticalSection& operator=(const CriticalSection&) = delete;
};

// The temporary file being written, removed if a signal ends the process; "" for none.
void SetSignalCleanupFile(const std::string& path);
// The temporary folder being written and the (empty) parent folders created for it, outermost
// first, removed if a signal ends the process; "" and {} for none.
void SetSignalCleanupFolder(const std::string& path, const std::vector<std::string>& parents);

}  // namespace ddc::cli

#endif  // DDC_APPS_CLI_SIGNALS_H_
