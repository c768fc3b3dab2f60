// The thread pool: every thread index once per run, the caller as thread 0,
// runs that allocate nothing, workers started in the background and waited
// for. parallelFor: every item exactly once, whatever the thread count;
// per-thread state made once per thread; the first exception reaches the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "base/parallel.h"
#include "support/allocation_counter.h"

using squashpose::parallelFor;
using squashpose::ThreadPool;

TEST(ThreadPool, RunCallsEveryThreadIndexOnceTheCallerFirst) {
  for (int threads : {-1, 0, 1, 2, 5}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), std::max(threads, 1));
    for (int repeat = 0; repeat < 200; ++repeat) {
      std::vector<std::atomic<int>> calls(static_cast<std::size_t>(pool.size()));
      std::thread::id zero;
      auto job = [&](int t) {
        ++calls[static_cast<std::size_t>(t)];
        if (t == 0) zero = std::this_thread::get_id();
      };
      pool.run(job);
      for (int t = 0; t < pool.size(); ++t) ASSERT_EQ(calls[static_cast<std::size_t>(t)], 1) << threads << " " << t;
      ASSERT_EQ(zero, std::this_thread::get_id());
    }
  }
}

TEST(ThreadPool, RunAllocatesNothing) {
  ThreadPool pool(3);
  std::atomic<long> sum{0};
  auto job = [&](int t) { sum += t; };
  pool.run(job);  // warm
  const long before = squashpose::test::allocationCount();
  for (int k = 0; k < 100; ++k) pool.run(job);
  EXPECT_EQ(squashpose::test::allocationCount() - before, 0);
  EXPECT_EQ(sum, 101 * 3);
}

TEST(ThreadPool, StartRunsOnTheWorkersOnlyAndWaitWaitsForThem) {
  ThreadPool pool(4);
  std::mutex mutex;
  std::set<int> seen;
  std::set<std::thread::id> ids;
  std::atomic<bool> release{false};
  auto job = [&](int t) {
    while (!release) std::this_thread::yield();
    const std::lock_guard<std::mutex> lock(mutex);
    seen.insert(t);
    ids.insert(std::this_thread::get_id());
  };
  pool.start(job);  // returns while the workers still wait for `release`
  release = true;
  pool.wait();
  EXPECT_EQ(seen, (std::set<int>{1, 2, 3}));
  EXPECT_EQ(ids.size(), 3u);
  EXPECT_EQ(ids.count(std::this_thread::get_id()), 0u);
}

TEST(ParallelFor, OnAPoolEveryItemOnceAndStateOnlyWhereThereIsWork) {
  ThreadPool pool(4);
  for (int count : {0, 1, 2, 3, 17, 1000}) {
    std::vector<std::atomic<int>> seen(static_cast<std::size_t>(count));
    std::atomic<int> states{0};
    parallelFor(
        pool, count, [&] { return ++states; }, [&](int&, int item) { ++seen[static_cast<std::size_t>(item)]; });
    for (int i = 0; i < count; ++i) EXPECT_EQ(seen[static_cast<std::size_t>(i)], 1) << count;
    EXPECT_GE(states, 1);
    EXPECT_LE(states, std::max(1, std::min(count, pool.size())));
  }
}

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
