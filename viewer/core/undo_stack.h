#pragma once
// Undo by snapshots of the edited state (Blender's global undo works the same
// way): before every edit the caller pushes the state as it was; undo swaps the
// current state with the previous one, redo swaps it back. The authoring data of
// a shot is small (a cage's worth of deltas per instance), so whole snapshots are
// simpler and safer than inverse operations. Bounded: the oldest steps go first.
// Each state has an id, so that the document knows when undo or redo brings
// back the state it saved.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <utility>

namespace squashpose::viewer {

template <typename State>
class UndoStack {
 public:
  explicit UndoStack(std::size_t limit = 128) : limit_(limit < 1 ? 1 : limit) {}

  /// Records `before` (the state just before an edit named `label`); clears
  /// redo. `keepsContent`: the edit changes nothing the id stands for (a
  /// selection, for a document), so the state after it keeps the id.
  void push(State before, std::string label, bool keepsContent = false) {
    undo_.push_back({std::move(before), std::move(label), current_});
    if (!keepsContent) current_ = ++last_;
    if (undo_.size() > limit_) undo_.pop_front();
    redo_.clear();
  }

  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  const std::string& undoLabel() const { return undo_.back().label; }
  const std::string& redoLabel() const { return redo_.back().label; }
  std::size_t undoCount() const { return undo_.size(); }
  /// The id of the current state: a new one after every push that does not
  /// keep the content (ids are never reused, clear() included); undo and
  /// redo bring back the id of the state they restore.
  std::uint64_t currentId() const { return current_; }

  /// Replaces `current` with the previous state; returns the undone step's label
  /// (empty if there was nothing to undo).
  std::string undo(State& current) { return swapTop(undo_, redo_, current); }
  std::string redo(State& current) { return swapTop(redo_, undo_, current); }

  void clear() {
    undo_.clear();
    redo_.clear();
    current_ = ++last_;
  }

 private:
  struct Step {
    State state;
    std::string label;
    std::uint64_t id;
  };
  std::string swapTop(std::deque<Step>& from, std::deque<Step>& to, State& current) {
    if (from.empty()) return {};
    Step step = std::move(from.back());
    from.pop_back();
    std::swap(step.state, current);
    std::swap(step.id, current_);
    std::string label = step.label;
    to.push_back(std::move(step));
    return label;
  }

  std::size_t limit_;
  std::deque<Step> undo_, redo_;
  std::uint64_t current_ = 0, last_ = 0;
};

}  // namespace squashpose::viewer
