#pragma once
// The one way the project spreads work over threads: items 0..count-1 handed
// out one at a time from a shared counter, so uneven items balance, and each
// item is done by exactly one thread. Callers keep results per item, so what
// they produce never depends on the thread count.
// Two threads in the project are not loops over items and do not use it: the
// Refiner's persistent pool (subdiv/refiner_pool.h), which dispatches a frame
// without starting threads or allocating, and the bake's one background
// committer of written files (bake/export_obj_sequence_commits.h).
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace squashpose {

/// Calls body(state, item) for every item in [0, count) on up to `threads`
/// threads (the calling thread is one of them); each thread first makes its
/// own scratch with makeState() (a workspace, buffers), so items allocate
/// nothing. The first exception thrown stops the handing out of further items
/// and is rethrown here once every thread has finished.
template <typename MakeState, typename Body>
void parallelFor(int count, int threads, MakeState&& makeState, Body&& body) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto worker = [&] {
    try {
      auto state = makeState();
      for (int item = next++; item < count; item = next++) body(state, item);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure) failure = std::current_exception();
      next = count;
    }
  };
  const int threadCount = std::clamp(threads, 1, std::max(1, count));
  std::vector<std::thread> pool;
  for (int t = 1; t < threadCount; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

/// The same without per-thread state: body(item).
template <typename Body>
void parallelFor(int count, int threads, Body&& body) {
  parallelFor(
      count, threads, [] { return 0; }, [&](int&, int item) { body(item); });
}

}  // namespace squashpose
