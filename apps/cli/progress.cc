// SPDX-License-Identifier: Apache-2.0
#include "progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <thread>

namespace ddc::cli {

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
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 10 &&
      line.size() >= size.ws_col) {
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

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace ddc::cli
