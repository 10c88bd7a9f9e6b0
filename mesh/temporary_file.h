// SPDX-License-Identifier: Apache-2.0
// One file written all or nothing: into a hidden temporary sibling, flushed, then moved into
// place. Shared by the single-file writers (point caches, glTF binary).
#ifndef DDC_MESH_TEMPORARY_FILE_H_
#define DDC_MESH_TEMPORARY_FILE_H_

#include <functional>
#include <string>

#include "ddcodec/status.h"

namespace ddc::mesh {

// strerror-like text of an errno value.
std::string ErrnoText(int error);

// Writes all of bytes to fd (retrying on EINTR); false with errno set on failure.
bool WriteAll(int fd, const char* bytes, size_t size);

// Creates ".NAME.tmp-PID-N" beside path, calls fill(fd) on it, fsyncs, and moves it onto path:
// rename(2) with overwrite, link(2) without (a file created meanwhile is never clobbered). On
// any error (fill's included, which is returned) the temporary is removed and path untouched.
// kIoError when path is a folder, exists and !overwrite, or cannot be written (naming it).
Status WriteFileViaTemporary(const std::string& path, bool overwrite,
                             const std::function<Status(int fd)>& fill);

}  // namespace ddc::mesh

#endif  // DDC_MESH_TEMPORARY_FILE_H_
