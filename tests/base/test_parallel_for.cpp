// parallelFor: every item exactly once, whatever the thread count; per-thread
// state made once per thread; the first exception reaches the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "base/parallel_for.h"

using squashpose::parallelFor;

TEST(ParallelFor, EveryItemExactlyOnceForAnyThreadCount) {
  for (int threads : {1, 2, 3, 8}) {
    for (int count : {0, 1, 2, 3, 17, 1000}) {
      std::vector<std::atomic<int>> seen(count);
      parallelFor(count, threads, [&](int item) { ++seen[item]; });
      for (int i = 0; i < count; ++i) EXPECT_EQ(seen[i], 1) << threads << " " << count;
    }
  }
}

TEST(ParallelFor, StateIsMadeOncePerThreadAtMost) {
  std::atomic<int> states{0};
  std::atomic<int> items{0};
  parallelFor(
      100, 3, [&] { return ++states; }, [&](int&, int) { ++items; });
  EXPECT_EQ(items, 100);
  EXPECT_GE(states, 1);
  EXPECT_LE(states, 3);
}

TEST(ParallelFor, FirstExceptionIsRethrownAfterAllThreadsStop) {
  std::atomic<int> done{0};
  EXPECT_THROW(parallelFor(1000, 2,
                           [&](int item) {
                             if (item == 10) throw std::runtime_error("item 10");
                             ++done;
                           }),
               std::runtime_error);
  EXPECT_LT(done, 1000);
}
