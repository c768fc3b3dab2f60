#pragma once
// Internal: a tiny persistent worker pool for Refiner::evaluate(). Workers are
// started once; run() hands them a function pointer and context, so dispatching
// a frame allocates nothing (std::function could). Each call is a barrier.
#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

namespace squashpose::subdiv::detail {

class WorkerPool {
 public:
  /// `threads` >= 1 counts the calling thread; threads-1 workers are started.
  explicit WorkerPool(int threads) : size_(threads < 1 ? 1 : threads) {
    for (int t = 1; t < size_; ++t) workers_.emplace_back([this, t] { loop(t); });
  }
  ~WorkerPool() {
    stop_.store(true, std::memory_order_release);
    generation_.fetch_add(1, std::memory_order_acq_rel);
    generation_.notify_all();
    for (auto& w : workers_) w.join();
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return size_; }

  /// Calls f(t) for t in [0, size()) concurrently (t = 0 on the caller) and
  /// returns when all have finished. Not reentrant; callers serialise.
  template <class F>
  void run(F& f) {
    if (size_ == 1) {
      f(0);
      return;
    }
    job_ = [](void* ctx, int t) { (*static_cast<F*>(ctx))(t); };
    ctx_ = &f;
    pending_.store(size_ - 1, std::memory_order_release);
    generation_.fetch_add(1, std::memory_order_acq_rel);
    generation_.notify_all();
    f(0);
    for (int p = pending_.load(std::memory_order_acquire); p != 0; p = pending_.load(std::memory_order_acquire))
      pending_.wait(p, std::memory_order_acquire);
  }

 private:
  void loop(int t) {
    std::uint64_t seen = 0;
    for (;;) {
      generation_.wait(seen, std::memory_order_acquire);
      seen = generation_.load(std::memory_order_acquire);
      if (stop_.load(std::memory_order_acquire)) return;
      job_(ctx_, t);
      if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
    }
  }

  int size_;
  std::vector<std::thread> workers_;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
  void (*job_)(void*, int) = nullptr;
  void* ctx_ = nullptr;
};

}  // namespace squashpose::subdiv::detail
