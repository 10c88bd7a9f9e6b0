// SPDX-License-Identifier: Apache-2.0
// A progress line on stderr when it is a terminal, and the timing the tools report.
#ifndef DDC_APPS_CLI_PROGRESS_H_
#define DDC_APPS_CLI_PROGRESS_H_

#include <chrono>
#include <functional>
#include <mutex>
#include <string>

namespace ddc::cli {

// A one-line progress bar on stderr, drawn only when stderr is a terminal and not quiet.
// Update() redraws at most every 50 ms; Done() ends the line with a final message.
class Progress {
 public:
  explicit Progress(bool quiet);
  bool enabled() const { return enabled_; }
  // fraction in [0, 1]; a negative fraction draws a spinner (unknown total).
  void Update(const std::string& label, double fraction, const std::string& detail = "");
  void Done(const std::string& label, const std::string& detail = "");

 private:
  bool enabled_ = false;
  unsigned spin_ = 0;
  std::chrono::steady_clock::time_point last_draw_{};
};

// A line of progress text written by one thread and drawn by another.
class SharedText {
 public:
  void Set(std::string text) {
    std::lock_guard<std::mutex> lock(mutex_);
    text_ = std::move(text);
  }
  std::string Get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return text_;
  }

 private:
  mutable std::mutex mutex_;
  std::string text_;
};

// Runs work() to completion. When the progress line is enabled, work() runs on a worker
// thread while this thread redraws `label` with a spinner (or the fraction fraction() returns,
// when given and >= 0) and detail->Get() every 100 ms; otherwise work() runs right here.
void RunWithProgress(Progress* progress, const std::string& label, const SharedText* detail,
                     const std::function<void()>& work,
                     const std::function<double()>& fraction = nullptr);

// Seconds since start.
double SecondsSince(std::chrono::steady_clock::time_point start);

}  // namespace ddc::cli

#endif  // DDC_APPS_CLI_PROGRESS_H_
