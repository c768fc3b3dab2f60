#pragma once
// Internal to the bake: the OBJ sequence's files put in place (flushed to
// disk, renamed) by threads of their own, so the threads formatting frames
// never wait on the disk: a frame's bytes go to its temporary (the page
// cache, the disk already started on them) and the next frame is formatted
// while the disk catches up. Several committers wait in fsync at once, so
// the files' flushes overlap instead of queueing one behind the other (a
// journalling file system also folds them into one commit); they sleep there
// and cost no CPU the formatting threads could use. Files are put in place
// in no particular order: the bake writes them into its staging folder,
// which shows all of them or none.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "base/atomic_file.h"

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
  std::vector<std::thread> threads_;
};

}  // namespace squashpose::bake::detail
