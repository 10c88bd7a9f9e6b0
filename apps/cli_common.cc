// SPDX-License-Identifier: Apache-2.0
#include "cli_common.h"

#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <new>
#include <thread>

#include "ddcodec/version.h"

namespace ddc::cli {

ExitCode ExitCodeFor(const Status& status, Phase phase) {
  switch (status.code()) {
    case StatusCode::kOk:
      return ExitCode::kOk;
    case StatusCode::kInvalidArgument:
      switch (phase) {
        case Phase::kUsage:
        case Phase::kReadStream:  // the caller's request (e.g. a frame range) was invalid
          return ExitCode::kUsage;
        case Phase::kReadInput:
        case Phase::kProcess:
          return ExitCode::kInput;
        case Phase::kWriteOutput:
          return ExitCode::kOutput;
      }
      return ExitCode::kInternal;
    case StatusCode::kTruncated:
    case StatusCode::kCorruptData:
    case StatusCode::kUnsupportedVersion:
    case StatusCode::kLimitExceeded:
      return ExitCode::kCorruptStream;
    case StatusCode::kNumericalFailure:
    case StatusCode::kResourceExhausted:
      return ExitCode::kCodecFailure;
    case StatusCode::kInternal:
      return ExitCode::kInternal;
    case StatusCode::kIoError:
      return phase == Phase::kWriteOutput ? ExitCode::kOutput : ExitCode::kInput;
  }
  return ExitCode::kInternal;
}

std::string ExitCodeHelp() {
  return "Exit status:\n"
         "  0  success\n"
         "  1  usage error (unknown option, bad value, wrong format name)\n"
         "  2  input error (missing or unreadable input, malformed mesh, animations that differ\n"
         "     in vertices, triangles or frames)\n"
         "  3  corrupt stream (truncated or damaged .ddm, newer format version, over limits)\n"
         "  4  output error (output exists without --force, or cannot be written)\n"
         "  5  rate control missed its target (ddenc; nothing written)\n"
         "  6  codec failure (numerical failure, out of memory)\n"
         "  7  internal error (a bug: please report it)\n";
}

int Fail(const char* tool, const Status& status, Phase phase) {
  std::fprintf(stderr, "%s: error: %s\n", tool, status.ToString().c_str());
  return static_cast<int>(ExitCodeFor(status, phase));
}

int Fail(const char* tool, ExitCode code, const std::string& message) {
  std::fprintf(stderr, "%s: error: %s\n", tool, message.c_str());
  return static_cast<int>(code);
}

int FailureReport::operator()(const Status& status, Phase phase) const {
  const int code = Fail(tool_, status, phase);
  PrintJson(static_cast<ExitCode>(code), StatusCodeName(status.code()), status.message());
  return code;
}

int FailureReport::operator()(ExitCode code, const std::string& message) const {
  const int exit_code = Fail(tool_, code, message);
  PrintJson(code, nullptr, message);
  return exit_code;
}

void FailureReport::PrintJson(ExitCode code, const char* status_name, const std::string& message) const {
  if (!json_) return;
  Json j;
  j.BeginObject().BeginObject("error");
  j.String("tool", tool_).Integer("exit_code", static_cast<uint64_t>(code));
  if (status_name != nullptr) j.String("status", status_name);
  j.String("message", message).EndObject().EndObject();
  std::printf("%s\n", j.str().c_str());
  std::fflush(stdout);
}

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

Status IoError(const std::string& what, const std::string& path, int error) {
  return Status(StatusCode::kIoError, what + " " + path + ": " + std::strerror(error));
}

// Signal handling (see InstallSignalHandling in the header). State shared with the watcher
// thread, under g_signal_mutex.
std::mutex g_signal_mutex;
std::string g_temp_file;  // being written by WriteFileAtomically; removed on a signal
// Being written by WriteFolderAtomically: removed on a signal, with the (empty) parent
// folders created for it, innermost first.
std::string g_temp_folder;
std::vector<std::string> g_temp_parents;
int g_critical_depth = 0;
int g_pending_signal = 0;
std::function<void()> g_on_interrupt;
sigset_t g_watched_signals;

// Ends the process as `sig`'s default action would, after removing the temporary file.
// Called by the watcher thread with g_signal_mutex held.
[[noreturn]] void DieBySignal(int sig) {
  if (!g_temp_file.empty()) ::unlink(g_temp_file.c_str());
  if (!g_temp_folder.empty()) {
    // Writer threads may still be creating files in it: rename it first, so that no new
    // path lookup reaches it, then remove it (again, should a create have raced the listing).
    const std::string doomed = g_temp_folder + ".removing";
    const std::string& victim =
        ::rename(g_temp_folder.c_str(), doomed.c_str()) == 0 ? doomed : g_temp_folder;
    for (int attempt = 0; attempt < 3; ++attempt) {
      std::error_code ec;
      std::filesystem::remove_all(victim, ec);
      if (!ec) break;
    }
    for (const std::string& p : g_temp_parents) ::rmdir(p.c_str());
  }
  std::signal(sig, SIG_DFL);
  sigset_t one;
  sigemptyset(&one);
  sigaddset(&one, sig);
  ::pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
  ::raise(sig);  // delivered to this thread at once: the process ends
  ::_exit(128 + sig);
}

void WatchSignals() {
  for (;;) {
    int sig = 0;
    if (::sigwait(&g_watched_signals, &sig) != 0) continue;
    std::lock_guard<std::mutex> lock(g_signal_mutex);
    if (g_critical_depth > 0) {
      g_pending_signal = sig;
      continue;
    }
    DieBySignal(sig);
  }
}

void SetTempFile(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_signal_mutex);
  g_temp_file = path;
}

void SetTempFolder(const std::string& path, const std::vector<std::string>& parents) {
  std::lock_guard<std::mutex> lock(g_signal_mutex);
  g_temp_folder = path;
  g_temp_parents.assign(parents.rbegin(), parents.rend());
}

std::string ParentFolder(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

}  // namespace

Result<std::vector<uint8_t>> ReadFileBytes(const std::string& path) {
  if (IsDirectory(path)) {
    return Status(StatusCode::kInvalidArgument, path + " is a folder, not a .ddm file");
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return IoError("cannot open", path, errno);
  std::vector<uint8_t> bytes;
  struct stat st;
  if (::fstat(fd, &st) == 0 && st.st_size > 0) bytes.reserve(static_cast<size_t>(st.st_size));
  uint8_t buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      return IoError("cannot read", path, error);
    }
    if (n == 0) break;
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  ::close(fd);
  return bytes;
}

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

Status WriteFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes,
                           bool force) {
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
  SetTempFile(temp);
  struct Unregister {
    std::string path;
    bool keep = false;
    ~Unregister() {
      if (!keep) ::unlink(path.c_str());
      SetTempFile("");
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

}  // namespace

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
  const std::string pid = std::to_string(::getpid());
  std::string holder = parent + "/." + leaf + ".tmp-" + pid;
  int error = 0;
  for (int n = 1; n < 1000; ++n) {
    if (::mkdir(holder.c_str(), 0700) == 0) {
      error = 0;
      break;
    }
    error = errno;
    if (error != EEXIST) break;
    holder = parent + "/." + leaf + ".tmp-" + pid + "-" + std::to_string(n);
  }
  if (error != 0) {
    for (auto it = created.rbegin(); it != created.rend(); ++it) ::rmdir(it->c_str());
    return IoError("cannot create a temporary folder in", parent, error);
  }
  SetTempFolder(holder, created);
  const auto clean_up = [&] {
    SetTempFolder("", {});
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
      SetTempFolder("", {});
      std::error_code ec;
      std::filesystem::remove_all(holder, ec);  // empty, or the old folder after a swap
    } else {
      clean_up();
    }
  }
  return status;
}

Progress::Progress(bool quiet) : enabled_(!quiet && ::isatty(STDERR_FILENO) == 1) {}

void Progress::Update(const std::string& label, double fraction, const std::string& detail) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(50)) return;
  last_draw_ = now;
  constexpr int kWidth = 24;
  char bar[kWidth + 1];
  if (fraction < 0) {
    for (int i = 0; i < kWidth; ++i) bar[i] = ' ';
    const int at = static_cast<int>(spin_++ % (2 * kWidth - 6));
    const int pos = at < kWidth - 3 ? at : 2 * kWidth - 6 - at;
    for (int i = 0; i < 3; ++i) bar[pos + i] = '=';
  } else {
    const int filled = static_cast<int>((fraction > 1 ? 1 : fraction) * kWidth + 0.5);
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
  }
  bar[kWidth] = '\0';
  // Keep the line shorter than the terminal, or a wrapped line breaks the redraw.
  std::string line = label;
  line.resize(std::max<size_t>(line.size(), 10), ' ');
  line += std::string(" [") + bar + "] " + detail;
  struct winsize size;
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 10 && line.size() >= size.ws_col) {
    line.resize(size.ws_col - 1);
  }
  std::fprintf(stderr, "\r\033[K%s", line.c_str());
  std::fflush(stderr);
}

void Progress::Done(const std::string& label, const std::string& detail) {
  if (!enabled_) return;
  std::fprintf(stderr, "\r\033[K%-10s done %s\n", label.c_str(), detail.c_str());
  std::fflush(stderr);
  last_draw_ = {};
}

void RunWithProgress(Progress* progress, const std::string& label, const SharedText* detail,
                     const std::function<void()>& work, const std::function<double()>& fraction) {
  if (!progress->enabled()) {
    work();
    return;
  }
  std::atomic<bool> done{false};
  std::thread worker([&] {
    work();
    done = true;
  });
  while (!done) {
    progress->Update(label, fraction ? fraction() : -1.0, detail ? detail->Get() : "");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  worker.join();
}

void InstallSignalHandling() {
  // A file-size limit (ulimit -f) would otherwise end the process by SIGXFSZ in the middle of
  // a write, leaving the temporary behind. Ignored, the write fails with EFBIG instead and
  // takes the ordinary error path: the temporary is removed and the tool exits with 4.
  std::signal(SIGXFSZ, SIG_IGN);
  sigemptyset(&g_watched_signals);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction current;
    // A signal the process was started ignoring (nohup, a background job) stays ignored.
    if (::sigaction(sig, nullptr, &current) == 0 && current.sa_handler != SIG_IGN) {
      sigaddset(&g_watched_signals, sig);
    }
  }
  if (::pthread_sigmask(SIG_BLOCK, &g_watched_signals, nullptr) != 0) return;
  std::thread(WatchSignals).detach();
}

CriticalSection::CriticalSection(std::function<void()> on_interrupt) {
  std::lock_guard<std::mutex> lock(g_signal_mutex);
  ++g_critical_depth;
  g_on_interrupt = std::move(on_interrupt);
}

CriticalSection::~CriticalSection() {
  std::lock_guard<std::mutex> lock(g_signal_mutex);
  if (--g_critical_depth > 0 || g_pending_signal == 0) return;
  if (g_on_interrupt) g_on_interrupt();
  DieBySignal(g_pending_signal);
}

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

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

namespace {

// Length of the well-formed UTF-8 sequence starting at s[i] (1 to 4; its value in
// *code_point), or 0 when none starts there.
size_t Utf8SequenceLength(const std::string& s, size_t i, uint32_t* code_point) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) {
    *code_point = lead;
    return 1;
  }
  size_t length;
  uint32_t value, min_value;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2, value = lead & 0x1Fu, min_value = 0x80;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3, value = lead & 0x0Fu, min_value = 0x800;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4, value = lead & 0x07u, min_value = 0x10000;
  } else {
    return 0;  // a continuation byte, an overlong lead (C0, C1) or beyond U+10FFFF (F5..FF)
  }
  if (s.size() - i < length) return 0;
  for (size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0u) != 0x80u) return 0;
    value = (value << 6) | (byte(i + k) & 0x3Fu);
  }
  // Overlong forms, UTF-16 surrogates and values past U+10FFFF are not UTF-8 (RFC 3629).
  if (value < min_value || (value >= 0xD800 && value <= 0xDFFF) || value > 0x10FFFF) return 0;
  *code_point = value;
  return length;
}

// C0, DEL and C1: what a terminal may obey rather than show.
bool IsControlCodePoint(uint32_t c) { return c < 0x20 || (c >= 0x7F && c <= 0x9F); }

}  // namespace

std::string DisplayText(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    uint32_t code_point = 0;
    const size_t length = Utf8SequenceLength(text, i, &code_point);
    if (length == 0 || IsControlCodePoint(code_point)) {
      // Every byte of the character: C1 controls are two bytes in UTF-8.
      for (size_t k = 0; k < std::max<size_t>(length, 1); ++k) {
        char buffer[8];
        std::snprintf(buffer, sizeof buffer, "\\x%02x", static_cast<unsigned char>(text[i + k]));
        out += buffer;
      }
      i += std::max<size_t>(length, 1);
    } else if (text[i] == '\\') {
      out += "\\\\";
      ++i;
    } else {
      out.append(text, i, length);
      i += length;
    }
  }
  return out;
}

void AddDecodeLimitOptions(CLI::App* app, DecodeLimitOptions* options) {
  app->add_option("--max-frames", options->max_frames,
                  "refuse streams with more frames (a stream of a few hundred bytes can declare millions)")
      ->capture_default_str();
  app->add_option("--max-memory", options->max_memory,
                  "refuse streams whose decoded positions (F x V x 12 bytes) or model ((V + 3F) x r x 8 "
                  "bytes) exceed this; k, M, G suffixes (powers of 1024); default 2G")
      ->transform(CLI::AsSizeValue(false));
}

DecoderLimits ToDecoderLimits(const DecodeLimitOptions& options) {
  DecoderLimits limits;
  limits.max_frames = options.max_frames;
  limits.max_output_bytes = options.max_memory;
  return limits;
}

Status CheckModelMemory(const StreamInfo& info, const DecodeLimitOptions& options) {
  const uint64_t model_bytes =
      (uint64_t{info.num_vertices} + 3 * uint64_t{info.num_frames}) * info.basis_size * sizeof(double);
  if (model_bytes <= options.max_memory) return OkStatus();
  return Status(StatusCode::kLimitExceeded, "header: the model, (V + 3F) x r doubles = " +
                                                std::to_string(model_bytes) + " bytes, exceeds --max-memory " +
                                                std::to_string(options.max_memory));
}

Status WithLimitHint(const Status& status) {
  if (status.code() != StatusCode::kLimitExceeded) return status;
  return Status(status.code(), status.message() + " (raise --max-frames / --max-memory)");
}

void Json::Prefix(const char* key) {
  if (!first_.empty()) {
    if (!first_.back()) out_ += ',';
    first_.back() = false;
  }
  if (key != nullptr) {
    Escape(key, &out_);
    out_ += ':';
  }
}

void Json::Prefix(const std::string& key) {
  Prefix(static_cast<const char*>(nullptr));
  Escape(key, &out_);
  out_ += ':';
}

void Json::Escape(const std::string& s, std::string* out) {
  *out += '"';
  for (size_t i = 0; i < s.size();) {
    const auto u = static_cast<unsigned char>(s[i]);
    uint32_t code_point = 0;
    const size_t length = Utf8SequenceLength(s, i, &code_point);
    if (length == 0) {
      *out += "\xEF\xBF\xBD";  // U+FFFD REPLACEMENT CHARACTER for a byte outside UTF-8
      ++i;
    } else if (u == '"' || u == '\\') {
      *out += '\\';
      *out += s[i++];
    } else if (IsControlCodePoint(code_point)) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(code_point));
      *out += buffer;
      i += length;
    } else {
      out->append(s, i, length);
      i += length;
    }
  }
  *out += '"';
}

Json& Json::BeginObject(const char* key) {
  Prefix(key);
  out_ += '{';
  first_.push_back(true);
  return *this;
}

Json& Json::EndObject() {
  out_ += '}';
  first_.pop_back();
  return *this;
}

Json& Json::BeginArray(const char* key) {
  Prefix(key);
  out_ += '[';
  first_.push_back(true);
  return *this;
}

Json& Json::EndArray() {
  out_ += ']';
  first_.pop_back();
  return *this;
}

Json& Json::String(const char* key, const std::string& value) {
  Prefix(key);
  Escape(value, &out_);
  return *this;
}

Json& Json::String(const std::string& key, const std::string& value) {
  Prefix(key);
  Escape(value, &out_);
  return *this;
}

Json& Json::Number(const char* key, double value) {
  Prefix(key);
  if (value != value || value - value != 0) {
    out_ += "null";
  } else {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", value);
    out_ += buffer;
  }
  return *this;
}

Json& Json::Integer(const char* key, uint64_t value) {
  Prefix(key);
  out_ += std::to_string(value);
  return *this;
}

Json& Json::Bool(const char* key, bool value) {
  Prefix(key);
  out_ += value ? "true" : "false";
  return *this;
}

}  // namespace ddc::cli
