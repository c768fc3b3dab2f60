#include "bake/export_obj_sequence_commits.h"

#include <algorithm>

namespace squashpose::bake::detail {

BackgroundCommits::BackgroundCommits(int committers, std::size_t maxPending, std::function<void()> committed)
    : maxPending_(maxPending < 1 ? 1 : maxPending),
      committed_(std::move(committed)),
      pool_(std::max(committers, 1) + 1) {  // the workers commit; the caller queues
  pool_.start(committer_);
}

BackgroundCommits::~BackgroundCommits() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    queue_.clear();  // AtomicFile's destructor removes each temporary
  }
  changed_.notify_all();
  pool_.wait();
}

void BackgroundCommits::add(std::unique_ptr<AtomicFile> file) {
  // The disk starts on this file now, while the files ahead of it commit.
  file->startWriteback();
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return failure_ || queue_.size() < maxPending_; });
  if (failure_) std::rethrow_exception(failure_);
  queue_.push_back(std::move(file));
  changed_.notify_all();
}

void BackgroundCommits::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return failure_ || (queue_.empty() && committing_ == 0); });
  if (failure_) std::rethrow_exception(failure_);
}

void BackgroundCommits::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    if (stopping_) return;
    std::unique_ptr<AtomicFile> file = std::move(queue_.front());
    queue_.pop_front();
    ++committing_;
    lock.unlock();
    std::exception_ptr failure;
    try {
      file->commit();
      if (committed_) {
        const std::lock_guard<std::mutex> report(reportMutex_);
        committed_();
      }
    } catch (...) {
      failure = std::current_exception();
    }
    file.reset();
    lock.lock();
    --committing_;
    if (failure && !failure_) failure_ = failure;
    if (failure_) queue_.clear();  // nothing after a failure is put in place
    changed_.notify_all();
  }
}

}  // namespace squashpose::bake::detail
