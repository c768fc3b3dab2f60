#pragma once
// The project's one threading module: a pool of persistent threads, and
// parallelFor, which spreads items over a pool. The Refiner evaluates every
// frame on a pool of its own (dispatching a frame neither starts threads nor
// allocates), the bake and the regression checks spread frames with
// parallelFor, and the OBJ sequence's committers are a pool's workers serving
// a queue. Work is split so that what callers produce never depends on the
// thread count: each item, or each precomputed range, has one thread.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace squashpose {

/// `threads` threads counting the caller: threads - 1 workers, started once and
/// kept until the pool is destroyed. A run hands the workers a function pointer
/// and its context, so dispatching allocates nothing (std::function could).
class ThreadPool {
 public:
  /// `threads` below 1 counts as 1 (no workers).
  explicit ThreadPool(int threads);
  /// Waits for a start()ed run to return, then stops the workers.
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return size_; }

  /// Calls f(t) for every t in [0, size()) concurrently, t = 0 on the caller,
  /// and returns when all have returned. f must not throw (parallelFor catches
  /// for its body). One run at a time: callers serialise.
  template <class F>
  void run(F& f) {
    if (size_ > 1) dispatch(&call<F>, &f);
    f(0);
    wait();
  }

  /// Calls f(t) for every t in [1, size()) on the workers and returns at once;
  /// wait() returns when all have returned. For workers serving a queue the
  /// caller fills. f must not throw, and must outlive the run.
  template <class F>
  void start(F& f) {
    if (size_ > 1) dispatch(&call<F>, &f);
  }
  /// Returns when the workers of the last run are done (at once if none is running).
  void wait();

 private:
  template <class F>
  static void call(void* f, int t) {
    (*static_cast<F*>(f))(t);
  }
  void dispatch(void (*job)(void*, int), void* context);
  void loop(int t);

  int size_;
  std::vector<std::thread> workers_;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
  void (*job_)(void*, int) = nullptr;
  void* context_ = nullptr;
};

/// Calls body(state, item) for every item in [0, count) on the pool's threads
/// (the calling thread is one of them): items are handed out one at a time
/// from a shared counter, so uneven items balance, and each is done by exactly
/// one thread. Each thread that gets a share first makes its own scratch with
/// makeState() (a workspace, buffers), so items allocate nothing; threads
/// beyond `count` make none. The first exception thrown stops the handing out
/// of further items and is rethrown here once every thread has finished.
template <typename MakeState, typename Body>
void parallelFor(ThreadPool& pool, int count, MakeState&& makeState, Body&& body) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failureMutex;
  const int threadsWithWork = std::max(1, count);
  auto worker = [&](int thread) {
    if (thread >= threadsWithWork) return;
    try {
      auto state = makeState();
      for (int item = next++; item < count; item = next++) body(state, item);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure) failure = std::current_exception();
      next = count;
    }
  };
  pool.run(worker);
  if (failure) std::rethrow_exception(failure);
}

/// The same on a pool of up to `threads` threads made for this call (no more
/// threads than items).
template <typename MakeState, typename Body>
void parallelFor(int count, int threads, MakeState&& makeState, Body&& body) {
  ThreadPool pool(std::clamp(threads, 1, std::max(1, count)));
  parallelFor(pool, count, makeState, body);
}

/// The same without per-thread state: body(item).
template <typename Body>
void parallelFor(ThreadPool& pool, int count, Body&& body) {
  parallelFor(
      pool, count, [] { return 0; }, [&](int&, int item) { body(item); });
}
template <typename Body>
void parallelFor(int count, int threads, Body&& body) {
  parallelFor(
      count, threads, [] { return 0; }, [&](int&, int item) { body(item); });
}

}  // namespace squashpose
