// SPDX-License-Identifier: Apache-2.0
#include "safe_output.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <thread>

#include "files.h"
#include "signals.h"

namespace ddc::cli {

namespace {

// Moves the complete folder temp onto path (see WriteFolderAtomically). temp is then missing
// or holds the old folder; on failure it is left for the caller to remove and path is as it
// was.
Status MoveFolderIntoPlace(const std::string& temp, const std::string& path, bool force) {
  if (PathExists(path) && !IsDirectory(path)) {
    return Status(StatusCode::kIoError, "output " + path + " exists and is not a folder");
  }
  if (!force && !IsMissingOrEmptyDirectory(path)) {  // filled meanwhile
    return Status(StatusCode::kIoError,
                  "output folder " + path + " is not empty (use --force to replace it)");
  }
  if (!PathExists(path)) {
    if (::rename(temp.c_str(), path.c_str()) != 0)
      return IoError("cannot rename onto", path, errno);
    return OkStatus();
  }
  // Atomic swap: path now names the new folder, temp the old one.
  if (::renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, path.c_str(), RENAME_EXCHANGE) == 0) {
    return OkStatus();  // the caller removes temp, now the old folder
  }
  if (errno != EINVAL && errno != ENOSYS) return IoError("cannot replace", path, errno);
  // No RENAME_EXCHANGE on this file system: move the old folder aside first.
  const std::string backup = temp + ".old";
  if (::rename(path.c_str(), backup.c_str()) != 0) return IoError("cannot move aside", path, errno);
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::rename(backup.c_str(), path.c_str());
    return IoError("cannot rename onto", path, error);
  }
  std::error_code ec;
  std::filesystem::remove_all(backup, ec);
  return OkStatus();
}

// Creates the private hidden folder "PARENT/.LEAF.tmp-PID[-N]" (mode 0700).
Status MakePrivateHolder(const std::string& parent, const std::string& leaf, std::string* holder) {
  const std::string pid = std::to_string(::getpid());
  *holder = parent + "/." + leaf + ".tmp-" + pid;
  int error = 0;
  for (int n = 1; n < 1000; ++n) {
    if (::mkdir(holder->c_str(), 0700) == 0) return OkStatus();
    error = errno;
    if (error != EEXIST) break;
    *holder = parent + "/." + leaf + ".tmp-" + pid + "-" + std::to_string(n);
  }
  return IoError("cannot create a temporary folder in", parent, error);
}

}  // namespace

unsigned TestPauseMs() {
  const char* text = std::getenv("DDC_TEST_PAUSE_WRITE_MS");
  if (text == nullptr || *text == '\0') return 0;
  char* end = nullptr;
  const unsigned long ms = std::strtoul(text, &end, 10);
  if (*end != '\0' || ms > 600000) return 0;
  return static_cast<unsigned>(ms);
}

Status CheckOutputFile(const std::string& path, bool force) {
  if (path.empty()) return Status(StatusCode::kIoError, "empty output path");
  if (IsDirectory(path)) return Status(StatusCode::kIoError, "output " + path + " is a folder");
  struct stat st;
  if (::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode)) {
    // A device, FIFO or socket would be replaced by a plain file (e.g. /dev/null by root).
    return Status(StatusCode::kIoError, "output " + path + " exists and is not a regular file");
  }
  if (!force && PathExists(path)) {
    return Status(StatusCode::kIoError, "output " + path + " exists (use --force to replace it)");
  }
  const std::string parent = ParentFolder(path);
  if (!IsDirectory(parent)) {
    return Status(StatusCode::kIoError, "output folder " + parent + " does not exist");
  }
  if (::access(parent.c_str(), W_OK) != 0) return IoError("cannot write into", parent, errno);
  return OkStatus();
}

Status WriteFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes, bool force) {
  if (Status s = CheckOutputFile(path, force); !s.ok()) return s;
  const std::string parent = ParentFolder(path);
  const size_t slash = path.find_last_of('/');
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string temp = parent + "/." + base + ".tmp-XXXXXX";
  std::vector<char> name(temp.begin(), temp.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) return IoError("cannot create a temporary file in", parent, errno);
  temp = name.data();
  SetSignalCleanupFile(temp);
  struct Unregister {
    std::string path;
    bool keep = false;
    ~Unregister() {
      if (!keep) ::unlink(path.c_str());
      SetSignalCleanupFile("");
    }
  } guard{temp};
  // The test hook (see TestPauseMs) pauses once the first bytes are in the temporary file.
  const unsigned pause_ms = TestPauseMs();
  const size_t first_chunk =
      pause_ms > 0 ? std::min<size_t>((bytes.size() + 1) / 2, 4096) : bytes.size();
  size_t done = 0;
  bool paused = false;
  while (done < bytes.size()) {
    const size_t limit = paused ? bytes.size() : first_chunk;
    const ssize_t n = done < limit ? ::write(fd, bytes.data() + done, limit - done) : 0;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      return IoError("cannot write", path, error);
    }
    done += static_cast<size_t>(n);
    if (!paused && done >= first_chunk) {
      paused = true;
      if (pause_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(pause_ms));
    }
  }
  // mkstemp makes the file 0600; give it the permissions a new file would get.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  if (::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    return IoError("cannot flush", path, error);
  }
  if (::close(fd) != 0) return IoError("cannot write", path, errno);
  if (force) {
    if (::rename(temp.c_str(), path.c_str()) != 0) {
      return IoError("cannot rename onto", path, errno);
    }
  } else if (::link(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    if (error == EEXIST) {
      return Status(StatusCode::kIoError, "output " + path + " exists (use --force to replace it)");
    }
    return IoError("cannot create", path, error);
  }
  if (!force) {
    ::unlink(temp.c_str());  // path now names the data; drop the temporary name
  }
  guard.keep = true;
  return OkStatus();
}

Status CheckOutputFolder(const std::string& path, bool force) {
  if (path.empty()) return Status(StatusCode::kIoError, "empty output path");
  std::string leaf = path;
  while (leaf.size() > 1 && leaf.back() == '/') leaf.pop_back();
  leaf = leaf.substr(leaf.find_last_of('/') == std::string::npos ? 0 : leaf.find_last_of('/') + 1);
  if (leaf.empty() || leaf == "." || leaf == "..") {
    return Status(StatusCode::kIoError, "bad output folder '" + path + "': name a folder");
  }
  if (PathExists(path) && !IsDirectory(path)) {
    return Status(StatusCode::kIoError, "output " + path + " exists and is not a folder");
  }
  if (!force && !IsMissingOrEmptyDirectory(path)) {
    return Status(StatusCode::kIoError,
                  "output folder " + path + " is not empty (use --force to replace it)");
  }
  std::string ancestor = ParentFolder(path);
  while (!PathExists(ancestor) && ancestor != "/" && ancestor != ".")
    ancestor = ParentFolder(ancestor);
  if (!IsDirectory(ancestor)) {
    return Status(StatusCode::kIoError,
                  "cannot create output folder " + path + ": " + ancestor + " is not a folder");
  }
  if (::access(ancestor.c_str(), W_OK) != 0) return IoError("cannot write into", ancestor, errno);
  return OkStatus();
}

Status WriteFolderAtomically(const std::string& path, bool force,
                             const std::function<Status(const std::string& temp)>& write) {
  if (Status s = CheckOutputFolder(path, force); !s.ok()) return s;
  std::string leaf = path;
  while (leaf.size() > 1 && leaf.back() == '/') leaf.pop_back();
  const std::string parent = ParentFolder(leaf);
  leaf = leaf.substr(leaf.find_last_of('/') == std::string::npos ? 0 : leaf.find_last_of('/') + 1);
  // Missing parents: created now, removed again (if still empty) when nothing is written.
  std::vector<std::string> created;
  for (std::string p = parent; !PathExists(p); p = ParentFolder(p))
    created.insert(created.begin(), p);
  for (const std::string& p : created) {
    if (::mkdir(p.c_str(), 0777) != 0 && errno != EEXIST) {
      const int error = errno;
      for (auto it = created.rbegin(); it != created.rend(); ++it) ::rmdir(it->c_str());
      return IoError("cannot create folder", p, error);
    }
  }
  // A private hidden folder holds everything being written (the writer's own temporaries
  // too), so that one removal undoes it all, also from the signal watcher.
  std::string holder;
  if (Status s = MakePrivateHolder(parent, leaf, &holder); !s.ok()) {
    for (auto it = created.rbegin(); it != created.rend(); ++it) ::rmdir(it->c_str());
    return s;
  }
  SetSignalCleanupFolder(holder, created);
  const auto clean_up = [&] {
    SetSignalCleanupFolder("", {});
    std::error_code ec;
    std::filesystem::remove_all(holder, ec);
    for (auto it = created.rbegin(); it != created.rend(); ++it) ::rmdir(it->c_str());
  };
  const std::string temp = holder + "/" + leaf;
  Status status = write(temp);  // a signal now ends the process and removes holder
  if (status.ok() && !IsDirectory(temp)) {
    status = Status(StatusCode::kInternal, "the folder writer created no " + temp);
  }
  if (!status.ok()) {
    clean_up();
    return status;
  }
  if (const unsigned ms = TestPauseMs(); ms > 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
  }
  {
    // A signal now waits for the (quick) move, then removes holder (by then the old folder
    // or nothing): the output is complete either way.
    CriticalSection section(nullptr);
    status = MoveFolderIntoPlace(temp, path, force);
    if (status.ok()) {
      SetSignalCleanupFolder("", {});
      std::error_code ec;
      std::filesystem::remove_all(holder, ec);  // empty, or the old folder after a swap
    } else {
      clean_up();
    }
  }
  return status;
}

Status WriteFilesAtomically(
    const std::vector<std::string>& paths, bool force,
    const std::function<Status(const std::vector<std::string>& temps)>& write) {
  if (paths.empty()) return Status(StatusCode::kInternal, "WriteFilesAtomically: no paths");
  for (const std::string& path : paths) {
    if (Status s = CheckOutputFile(path, force); !s.ok()) return s;
  }
  const auto leaf_of = [](const std::string& path) {
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
  };
  std::string holder;
  if (Status s = MakePrivateHolder(ParentFolder(paths[0]), leaf_of(paths[0]), &holder); !s.ok()) {
    return s;
  }
  SetSignalCleanupFolder(holder, {});
  const auto clean_up = [&] {
    SetSignalCleanupFolder("", {});
    std::error_code ec;
    std::filesystem::remove_all(holder, ec);
  };
  std::vector<std::string> temps;
  for (const std::string& path : paths) temps.push_back(holder + "/" + leaf_of(path));
  Status status = write(temps);  // a signal now ends the process and removes holder
  for (size_t i = 0; status.ok() && i < temps.size(); ++i) {
    if (!IsRegularFile(temps[i])) {
      status = Status(StatusCode::kInternal, "the file writer created no " + temps[i]);
    }
  }
  if (!status.ok()) {
    clean_up();
    return status;
  }
  if (const unsigned ms = TestPauseMs(); ms > 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
  }
  CriticalSection section(nullptr);  // the moves complete (or are undone) before a signal acts
  for (size_t i = 0; i < paths.size() && status.ok(); ++i) {
    const bool moved = force ? ::rename(temps[i].c_str(), paths[i].c_str()) == 0
                             : ::link(temps[i].c_str(), paths[i].c_str()) == 0;
    if (moved) continue;
    const int error = errno;
    status = !force && error == EEXIST
                 ? Status(StatusCode::kIoError,
                          "output " + paths[i] + " exists (use --force to replace it)")
                 : IoError("cannot create", paths[i], error);
    for (size_t j = 0; j < i; ++j) ::unlink(paths[j].c_str());
  }
  clean_up();
  return status;
}

}  // namespace ddc::cli
