// SPDX-License-Identifier: Apache-2.0
// The library's only threading: a parallel loop over independent items and a two-way
// fork/join, on plain std::thread (no pool, no global state, no OpenMP). Every module that
// takes a thread count reads it here, so "0 threads" means one thing everywhere. Results
// never depend on the thread count: work is cut by the data, not by the workers. Not installed.
#ifndef DDC_BASE_PARALLEL_H_
#define DDC_BASE_PARALLEL_H_

#include <cstddef>
#include <exception>
#include <functional>
#include <system_error>
#include <thread>
#include <utility>

#include "ddcodec/status.h"

namespace ddc {

// Threads for a requested count: 0 means std::thread::hardware_concurrency(); at least 1.
unsigned ResolveThreadCount(unsigned requested);

// Workers for a loop over num_items items: ResolveThreadCount(requested), at most
// max(1, num_items).
unsigned EffectiveThreads(unsigned requested, size_t num_items);

// Calls fn(item, worker) for every item in [0, num_items), on EffectiveThreads(threads,
// num_items) workers (the calling thread is worker 0; worker < that count, so per-worker
// scratch space can be indexed by it). Items are handed out in increasing order; which worker
// runs an item varies, so fn must write its result to a place owned by the item. Once an item
// fails, no item above it is started, and the Status returned is that of the lowest failing
// item: the result does not depend on the thread count or scheduling. std::bad_alloc thrown by
// fn becomes kResourceExhausted "out of memory"; fn must not throw anything else. If a thread
// cannot be started, fewer workers are used.
Status ParallelFor(size_t num_items, unsigned threads,
                   const std::function<Status(size_t item, unsigned worker)>& fn);

// Runs first() and second(), concurrently when ResolveThreadCount(threads) >= 2 (first on a
// new thread). The work is two fixed tasks whatever the thread count, so a caller that cuts
// it the same way for every count gets bit-identical results; more than two threads cannot
// help. An exception thrown by either task (e.g. std::bad_alloc from Eigen) is rethrown here
// after both ended. If no thread can be started, both run on the calling thread.
template <typename First, typename Second>
void RunTwo(unsigned threads, First&& first, Second&& second) {
  if (ResolveThreadCount(threads) < 2) {
    first();
    second();
    return;
  }
  std::exception_ptr first_error;
  std::thread worker;
  try {
    worker = std::thread([&] {
      try {
        first();
      } catch (...) {
        first_error = std::current_exception();
      }
    });
  } catch (const std::system_error&) {
    first();
    second();
    return;
  }
  std::exception_ptr second_error;
  try {
    second();
  } catch (...) {
    second_error = std::current_exception();
  }
  worker.join();
  if (first_error) std::rethrow_exception(first_error);
  if (second_error) std::rethrow_exception(second_error);
}

}  // namespace ddc

#endif  // DDC_BASE_PARALLEL_H_
