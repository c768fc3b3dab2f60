#pragma once
// Internal to the bake: the OBJ sequence's files flushed to disk and renamed
// by committer threads of their own, so the threads formatting frames never
// wait on the disk (why several, and why in no particular order:
// docs/bake.md, "How the files are written").
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>

#include "base/atomic_file.h"
#include "base/parallel.h"

namespace squashpose::bake::detail {

class BackgroundCommits {
 public:
  /// `committers` threads put files in place. `committed` is called after
  /// each file is in place, on a committing thread, never two calls at once.
  /// At most `maxPending` files wait at once (each holds a descriptor).
  BackgroundCommits(int committers, std::size_t maxPending, std::function<void()> committed);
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
  std::mutex reportMutex_;  ///< one `committed` call at a time
  std::condition_variable changed_;
  std::deque<std::unique_ptr<AtomicFile>> queue_;
  int committing_ = 0;  ///< files taken off the queue and not yet done
  bool stopping_ = false;
  std::exception_ptr failure_;
  /// What each of the pool's workers runs until the destructor stops it.
  struct Committer {
    BackgroundCommits* commits;
    void operator()(int) const { commits->run(); }
  } committer_{this};
  ThreadPool pool_;  ///< last: its workers stop before the members above go
};

}  // namespace squashpose::bake::detail
