#pragma once
// The two ways a layer's pose instances are numbered. The scene lists every
// instance, enabled or not (scene.layers[l].instances); the Rig solves over the
// enabled ones only, in scene order: α's rows, instanceName, instanceFrame and
// the instance deltas count those. Each numbering has its own type, so that an
// index of one used where the other is meant does not compile;
// Rig::instanceSceneIndex maps an enabled instance to its place in the scene.
#include <compare>

namespace squashpose::deformer {

template <typename Space>
class InstanceIndex {
 public:
  constexpr InstanceIndex() = default;
  constexpr explicit InstanceIndex(int value) : value_(value) {}
  constexpr int value() const { return value_; }
  friend constexpr auto operator<=>(InstanceIndex, InstanceIndex) = default;

 private:
  int value_ = 0;
};

/// The i-th enabled instance of a layer: what Rig::instanceCount counts and α is indexed by.
using EnabledInstanceIndex = InstanceIndex<struct EnabledInstanceSpace>;
/// An index into scene.layers[l].instances: every instance, enabled or not.
using SceneInstanceIndex = InstanceIndex<struct SceneInstanceSpace>;

/// A layer's enabled instances in order, for a range-for (Rig::enabledInstances).
class EnabledInstances {
 public:
  class Iterator {
   public:
    constexpr explicit Iterator(int i) : i_(i) {}
    constexpr EnabledInstanceIndex operator*() const { return EnabledInstanceIndex(i_); }
    constexpr Iterator& operator++() {
      ++i_;
      return *this;
    }
    constexpr bool operator==(const Iterator&) const = default;

   private:
    int i_;
  };
  constexpr explicit EnabledInstances(int count) : count_(count) {}
  constexpr Iterator begin() const { return Iterator(0); }
  constexpr Iterator end() const { return Iterator(count_); }

 private:
  int count_;
};

}  // namespace squashpose::deformer
