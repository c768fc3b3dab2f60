#pragma once
// For scripted tests (--test-hooks): where named widgets are on screen, so a
// test clicks them with real X events instead of guessing pixel positions.
// A panel names the widget it just drew (note()); once per frame the window
// prints a line for each widget that appeared, moved or went away:
//   widget NAME x y w h     (window pixels; NAME has no spaces)
//   widget NAME -           (not drawn this frame: collapsed, scrolled away, closed)
#include <map>
#include <set>
#include <string>
#include <vector>

namespace squashpose::viewer {

class WidgetHooks {
 public:
  /// The last ImGui item drawn is `name`; counted only when its whole height
  /// is visible (not clipped by its window or scrolled out of it), and
  /// reported as the part of it inside its window.
  void note(const std::string& name);
  /// The lines for what changed since the last call; starts the next frame.
  std::vector<std::string> takeChanges();

 private:
  std::map<std::string, std::string> shown_, thisFrame_;
};

/// note() on `hooks` when there are hooks (nullptr outside --test-hooks).
inline void noteWidget(WidgetHooks* hooks, const std::string& name) {
  if (hooks) hooks->note(name);
}

}  // namespace squashpose::viewer
