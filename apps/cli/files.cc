// SPDX-License-Identifier: Apache-2.0
#include "files.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ddc::cli {

bool PathExists(const std::string& path) {
  struct stat st;
  return ::lstat(path.c_str(), &st) == 0;
}

bool IsDirectory(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool IsRegularFile(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool IsMissingOrEmptyDirectory(const std::string& path) {
  if (!PathExists(path)) return true;
  DIR* dir = ::opendir(path.c_str());
  if (dir == nullptr) return false;
  bool empty = true;
  while (const dirent* entry = ::readdir(dir)) {
    if (std::strcmp(entry->d_name, ".") != 0 && std::strcmp(entry->d_name, "..") != 0) {
      empty = false;
      break;
    }
  }
  ::closedir(dir);
  return empty;
}

namespace {

// Everything fd holds, until end of file; closes fd unless it is the standard input.
Result<std::vector<uint8_t>> ReadAll(int fd, const std::string& path) {
  std::vector<uint8_t> bytes;
  struct stat st;
  if (::fstat(fd, &st) == 0 && st.st_size > 0) bytes.reserve(static_cast<size_t>(st.st_size));
  uint8_t buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      if (fd != STDIN_FILENO) ::close(fd);
      return IoError("cannot read", path, error);
    }
    if (n == 0) break;
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  if (fd != STDIN_FILENO) ::close(fd);
  return bytes;
}

}  // namespace

Result<std::vector<uint8_t>> ReadFileBytes(const std::string& path) {
  if (IsDirectory(path)) {
    return Status(StatusCode::kInvalidArgument, path + " is a folder, not a .ddm file");
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return IoError("cannot open", path, errno);
  return ReadAll(fd, path);
}

Result<std::vector<uint8_t>> ReadFileOrStdin(const std::string& path) {
  if (IsStandardStream(path)) return ReadAll(STDIN_FILENO, "stdin");
  return ReadFileBytes(path);
}

Status WriteToStdout(const std::vector<uint8_t>& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(STDOUT_FILENO, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return IoError("cannot write", "stdout", errno);
    }
    done += static_cast<size_t>(n);
  }
  return OkStatus();
}

std::string ParentFolder(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

Status IoError(const std::string& what, const std::string& path, int error) {
  return Status(StatusCode::kIoError, what + " " + path + ": " + std::strerror(error));
}

}  // namespace ddc::cli
