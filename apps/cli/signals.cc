// SPDX-License-Identifier: Apache-2.0
#include "signals.h"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <mutex>
#include <system_error>
#include <thread>

namespace ddc::cli {

namespace {

// See InstallSignalHandling in the header. State shared with the watcher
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

}  // namespace

void SetSignalCleanupFile(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_signal_mutex);
  g_temp_file = path;
}

void SetSignalCleanupFolder(const std::string& path, const std::vector<std::string>& parents) {
  std::lock_guard<std::mutex> lock(g_signal_mutex);
  g_temp_folder = path;
  g_temp_parents.assign(parents.rbegin(), parents.rend());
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

}  // namespace ddc::cli
