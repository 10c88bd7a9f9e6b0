// SPDX-License-Identifier: Apache-2.0
// Reading inputs and asking about paths, with errors that name the path and the system error.
#ifndef DDC_APPS_CLI_FILES_H_
#define DDC_APPS_CLI_FILES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "ddcodec/status.h"

namespace ddc::cli {

// Whole file into memory. kIoError when it cannot be opened or read (the message names the
// path and the system error), kInvalidArgument when it is a folder.
Result<std::vector<uint8_t>> ReadFileBytes(const std::string& path);

// "-" names the standard input or output (a pipe): `ddenc ... -o - | dddec - -o out/`.
inline bool IsStandardStream(const std::string& path) { return path == "-"; }

// ReadFileBytes, or for "-" the whole standard input (until end of file), as stdin.
Result<std::vector<uint8_t>> ReadFileOrStdin(const std::string& path);

// All of bytes to the standard output, flushed. kIoError "cannot write stdout: …" on failure
// (a closed pipe included, once SIGPIPE is ignored).
Status WriteToStdout(const std::vector<uint8_t>& bytes);

bool PathExists(const std::string& path);  // anything, a dangling symbolic link included
bool IsDirectory(const std::string& path);
bool IsRegularFile(const std::string& path);
// A folder that does not exist or holds no entries.
bool IsMissingOrEmptyDirectory(const std::string& path);

// The folder holding path: "." for a bare name, "/" for a path in the root.
std::string ParentFolder(const std::string& path);

// kIoError "WHAT PATH: strerror(error)".
Status IoError(const std::string& what, const std::string& path, int error);

}  // namespace ddc::cli

#endif  // DDC_APPS_CLI_FILES_H_
