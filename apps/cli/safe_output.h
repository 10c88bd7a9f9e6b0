// SPDX-License-Identifier: Apache-2.0
// Outputs that are complete or absent: files and folders written into a hidden temporary
// beside the output and renamed into place, never replacing an output without force, and
// removed on any error or signal (signals.h). apps/README.md, "Outputs".
#ifndef DDC_APPS_CLI_SAFE_OUTPUT_H_
#define DDC_APPS_CLI_SAFE_OUTPUT_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ddcodec/status.h"

namespace ddc::cli {

// Fails early (kIoError) when `path` exists and force is false, or is a folder or another
// non-regular file (device, FIFO, socket; a symbolic link is replaced, not followed), or its
// folder is missing or not writable; so that a tool refuses before doing the work, not after.
// WriteFileAtomically checks again.
Status CheckOutputFile(const std::string& path, bool force);

// Writes bytes to path atomically: into a temporary file in the same folder (mkstemp), fsync,
// then renamed onto path; without force, an existing path is never replaced (link(2), so a
// file created meanwhile is not clobbered either). On any error the temporary file is
// removed and path is untouched; a signal during the write removes it too (see
// InstallSignalHandling).
// Errors: kIoError naming the path and the system error.
Status WriteFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes, bool force);

// Fails early (kIoError) when the output folder `path` cannot be written: it is empty or ends
// in ".", ".." or "/" alone, exists and is not a folder, is a non-empty folder and force is
// false, or its nearest existing ancestor is not writable (missing folders in between are
// created by the write).
Status CheckOutputFolder(const std::string& path, bool force);

// Writes a folder atomically. write(temp) must create the folder `temp` (inside a fresh
// private hidden sibling of path, ".NAME.tmp-PID[-N]/NAME", holding the writer's own
// temporaries too) and fill it. Then temp is moved onto path: a missing path is renamed into
// place; an existing one (empty, or any with force) is swapped with it atomically (renameat2
// RENAME_EXCHANGE, with a move-aside fallback) and the old content removed, so path always
// holds either the old or the new folder, even under SIGKILL. A signal during write() ends
// the process at once after removing the hidden folder (path untouched); during the move it
// waits until the move is done. On error everything created, missing parents included, is
// removed and path is untouched.
// Errors: CheckOutputFolder's, write()'s, and kIoError when the move fails (naming path).
Status WriteFolderAtomically(const std::string& path, bool force,
                             const std::function<Status(const std::string& temp)>& write);

// Writes several files of one folder as a unit (dddec's point cache and its base mesh): each
// path is checked as CheckOutputFile does; write(temps) must create temps[i] for paths[i],
// inside a fresh private hidden folder beside them (".NAME.tmp-PID[-N]", NAME the first
// path's), removed on error or signal as WriteFolderAtomically's. Then each file is moved
// into place in order (rename with force, link(2) without, so an existing file is never
// replaced), as one critical section: if one move fails, the files already moved are
// removed again (with force, the old files they replaced are then gone too).
// Errors: CheckOutputFile's, write()'s, and kIoError when a move fails (naming the path).
Status WriteFilesAtomically(
    const std::vector<std::string>& paths, bool force,
    const std::function<Status(const std::vector<std::string>& temps)>& write);

// Test hook: the value of the environment variable DDC_TEST_PAUSE_WRITE_MS (0 when unset or
// not a number of ms up to 600000). When positive, WriteFileAtomically sleeps that long after
// the first 4 KiB (at most half) of its temporary file are written, and WriteFolderAtomically
// after write() returned, before the complete folder is moved into place: tests signal or kill
// a tool mid-write deterministically (tests/apps/no_data_loss_test.sh). No effect when unset.
unsigned TestPauseMs();

}  // namespace ddc::cli

#endif  // DDC_APPS_CLI_SAFE_OUTPUT_H_
