// SPDX-License-Identifier: Apache-2.0
#include "mesh/temporary_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <system_error>

#include "base/status_builders.h"

namespace ddc::mesh {

namespace fs = std::filesystem;

std::string ErrnoText(int error) {
  return std::error_code(error, std::generic_category()).message();
}

bool WriteAll(int fd, const char* bytes, size_t size) {
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, bytes + done, size - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return true;
}

Status WriteFileViaTemporary(const std::string& path, bool overwrite,
                             const std::function<Status(int fd)>& fill) {
  std::error_code ec;
  const fs::path target(path);
  if (fs::is_directory(target, ec)) return IoError(path + " is a folder");
  if (fs::exists(fs::symlink_status(target, ec)) && !overwrite) {
    return IoError(path + " exists (not overwritten)");
  }
  const std::string parent = target.has_parent_path() ? target.parent_path().string() : ".";
  const std::string base = parent + "/." + target.filename().string() + ".tmp-" +
                           std::to_string(static_cast<long>(::getpid())) + "-";
  std::string temp;
  int fd = -1;
  for (unsigned n = 0; n < 10000 && fd < 0; ++n) {
    temp = base + std::to_string(n);
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) {
      return IoError("cannot create a temporary file beside " + path + ": " + ErrnoText(errno));
    }
  }
  if (fd < 0) return IoError("cannot find a free temporary name beside " + path);
  Status status = fill(fd);
  if (status.ok() && ::fsync(fd) != 0) {
    status = IoError("cannot flush " + path + ": " + ErrnoText(errno));
  }
  if (::close(fd) != 0 && status.ok()) {
    status = IoError("cannot write " + path + ": " + ErrnoText(errno));
  }
  if (status.ok()) {
    if (overwrite) {
      if (::rename(temp.c_str(), path.c_str()) != 0) {
        status = IoError("cannot rename into " + path + ": " + ErrnoText(errno));
      }
    } else if (::link(temp.c_str(), path.c_str()) != 0) {
      // link(2) never replaces: a file created meanwhile is not clobbered.
      status = errno == EEXIST ? IoError(path + " exists (not overwritten)")
                               : IoError("cannot create " + path + ": " + ErrnoText(errno));
    }
  }
  ::unlink(temp.c_str());  // after rename it is gone already; after link, a second name
  return status;
}

}  // namespace ddc::mesh
