#pragma once
// The one way the viewer's caches know they are stale. Every source a cached
// value is computed from says when it changed: the Document's rig (a revision
// bumped at every compile and re-solve), the FrameView's surface (bumped when
// the display refiner changes), the Sculpt's carrier edit (bumped whenever
// the delta being sculpted changes), or is a plain value (the frame, the
// layer). A Cached<T> keeps the key of what it was built from and rebuilds
// only when asked with another one: nothing to reset by hand.
#include <cstdint>
#include <optional>
#include <utility>

namespace squashpose::viewer {

/// A source's revision: compared, never interpreted (a cache built for an
/// older value is stale). Starts at 0; each change of the source bumps it.
using Revision = std::uint64_t;

template <typename T, typename Key>
class Cached {
 public:
  /// The value built for `key`: `build(T&)` runs first when the value was
  /// built for another key or never (in place, so it may reuse buffers).
  template <typename Build>
  T& get(const Key& key, Build&& build) {
    if (!builtFor(key)) {
      std::forward<Build>(build)(value_);
      key_ = key;
    }
    return value_;
  }
  bool builtFor(const Key& key) const { return key_ && *key_ == key; }
  /// The next get() rebuilds, whatever its key.
  void forget() { key_.reset(); }
  /// The value as last built (or edited in place since).
  T& value() { return value_; }
  const T& value() const { return value_; }

 private:
  std::optional<Key> key_;
  T value_{};
};

}  // namespace squashpose::viewer
