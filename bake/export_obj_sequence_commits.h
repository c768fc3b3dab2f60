#pragma once
// Internal to the bake: the OBJ sequence's files put in place (flushed to
// disk, renamed) by a thread of their own, in the order they were handed
// over, so the threads formatting frames never wait on the disk: a frame's
// bytes go to its temporary (the page cache) and the next frame is formatted
// while the disk catches up. The thread mostly sleeps in fsync and costs no
// CPU the formatting threads could use.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "base/atomic_file.h"

namespace squashpose::bake::detail {

class BackgroundCommits {
 public:
  /// `committed` is called on the committing thread after each file is in
  /// place. At most `maxPending` files wait at once (each holds a descriptor).
  BackgroundCommits(std::size_t maxPending, std::function<void()> committed);
  /// Without finish() (an exception on the way), the files not yet committed
  /// are dropped: their temporaries are removed, their destinations untouched.
  ~BackgroundCommits();
  BackgroundCommits(const BackgroundCommits&) = delete;
  BackgroundCommits& operator=(const BackgroundCommits&) = delete;

  /// Queues a written file for commit; waits while maxPending are queued.
  /// Rethrows the first commit failure (an InputError naming the file).
  void add(std::unique_ptr<AtomicFile> file);
  /// Waits until every file is committed; rethrows the first failure.
  void finish();

 private:
  void run();

  std::size_t maxPending_;
  std::function<void()> committed_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::unique_ptr<AtomicFile>> queue_;
  bool committing_ = false;  ///< the thread holds a file taken off the queue
  bool stopping_ = false;
  std::exception_ptr failure_;
  std::thread thread_;
};

}  // namespace squashpose::bake::detail
