// SPDX-License-Identifier: Apache-2.0
#include "base/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <new>
#include <string>
#include <thread>
#include <vector>

namespace ddc {
namespace {

TEST(ParallelForTest, VisitsEveryItemOnce) {
  for (unsigned threads : {1u, 2u, 5u}) {
    std::vector<std::atomic<int>> visits(97);
    const Status status = ParallelFor(visits.size(), threads, [&](size_t item, unsigned worker) {
      EXPECT_LT(worker, threads);
      visits[item].fetch_add(1);
      return OkStatus();
    });
    EXPECT_TRUE(status.ok());
    for (size_t i = 0; i < visits.size(); ++i) EXPECT_EQ(visits[i].load(), 1) << i;
  }
}

TEST(ParallelForTest, ReportsTheLowestFailingItemWhateverTheThreadCount) {
  for (unsigned threads : {1u, 2u, 3u, 8u}) {
    const Status status = ParallelFor(40, threads, [](size_t item, unsigned) {
      if (item == 31 || item == 7 || item == 12) {
        return Status(StatusCode::kInvalidArgument, "item " + std::to_string(item));
      }
      return OkStatus();
    });
    EXPECT_EQ(status.message(), "item 7") << threads << " threads";
  }
}

TEST(ParallelForTest, MapsBadAllocToResourceExhausted) {
  const Status status = ParallelFor(3, 2, [](size_t item, unsigned) -> Status {
    if (item == 1) throw std::bad_alloc();
    return OkStatus();
  });
  EXPECT_EQ(status.code(), StatusCode::kResourceExhausted);
}

TEST(ParallelTest, ZeroThreadsMeansTheHardwareAndNeverLessThanOne) {
  const unsigned hardware = std::thread::hardware_concurrency();
  EXPECT_EQ(ResolveThreadCount(0), hardware != 0 ? hardware : 1u);
  EXPECT_EQ(ResolveThreadCount(1), 1u);
  EXPECT_EQ(ResolveThreadCount(7), 7u);
}

TEST(ParallelTest, RunTwoRunsBothTasksWhateverTheThreadCount) {
  for (unsigned threads : {0u, 1u, 2u, 8u}) {
    int first = 0, second = 0;
    RunTwo(
        threads, [&] { first = 1; }, [&] { second = 2; });
    EXPECT_EQ(first + second, 3) << threads << " threads";
  }
}

TEST(ParallelTest, RunTwoRethrowsAfterBothTasksEnded) {
  bool second_ran = false;
  EXPECT_THROW(RunTwo(
                   2, [] { throw std::bad_alloc(); }, [&] { second_ran = true; }),
               std::bad_alloc);
  EXPECT_TRUE(second_ran);
}

TEST(ParallelForTest, EffectiveThreadsIsBoundedByItems) {
  EXPECT_EQ(EffectiveThreads(8, 3), 3u);
  EXPECT_EQ(EffectiveThreads(2, 0), 1u);
  EXPECT_GE(EffectiveThreads(0, 100), 1u);
  EXPECT_EQ(EffectiveThreads(1, 100), 1u);
}

}  // namespace
}  // namespace ddc
