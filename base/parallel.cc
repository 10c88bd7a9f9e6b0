// SPDX-License-Identifier: Apache-2.0
#include "base/parallel.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <new>
#include <vector>

#include "base/status_builders.h"

namespace ddc {

unsigned ResolveThreadCount(unsigned requested) {
  const unsigned threads = requested != 0 ? requested : std::thread::hardware_concurrency();
  return std::max(threads, 1u);
}

unsigned EffectiveThreads(unsigned requested, size_t num_items) {
  const unsigned threads = ResolveThreadCount(requested);
  if (num_items < threads) return static_cast<unsigned>(std::max<size_t>(num_items, 1));
  return threads;
}

Status ParallelFor(size_t num_items, unsigned threads,
                   const std::function<Status(size_t item, unsigned worker)>& fn) {
  std::atomic<size_t> next{0};
  // Lowest failing item so far (num_items when none) and its status.
  std::atomic<size_t> first_failure{num_items};
  std::mutex failure_mutex;
  Status failure;

  auto work = [&](unsigned worker) {
    for (;;) {
      const size_t item = next.fetch_add(1);
      if (item >= num_items || item > first_failure.load()) return;
      Status status;
      try {
        status = fn(item, worker);
      } catch (const std::bad_alloc&) {
        status = OutOfMemory("out of memory");
      }
      if (!status.ok()) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (item < first_failure.load()) {
          first_failure.store(item);
          failure = std::move(status);
        }
      }
    }
  };

  threads = EffectiveThreads(threads, num_items);
  std::vector<std::thread> pool;
  try {
    pool.reserve(threads);
    for (unsigned w = 1; w < threads; ++w) pool.emplace_back(work, w);
  } catch (const std::exception&) {
    // std::system_error (no more threads) or std::bad_alloc: run with the workers we have.
  }
  work(0);
  for (std::thread& t : pool) t.join();
  return first_failure.load() < num_items ? failure : OkStatus();
}

}  // namespace ddc
