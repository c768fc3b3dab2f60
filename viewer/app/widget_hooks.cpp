#include "viewer/app/widget_hooks.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>

namespace squashpose::viewer {

void WidgetHooks::note(const std::string& name) {
  if (!ImGui::IsItemVisible()) return;
  // Only what is inside its window's visible area can be clicked.
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  const ImVec2 clipLo = ImGui::GetWindowDrawList()->GetClipRectMin();
  const ImVec2 clipHi = ImGui::GetWindowDrawList()->GetClipRectMax();
  if (lo.x < clipLo.x || lo.y < clipLo.y || hi.x > clipHi.x || hi.y > clipHi.y) return;
  char rect[96];
  std::snprintf(rect, sizeof rect, "%.0f %.0f %.0f %.0f", std::floor(lo.x), std::floor(lo.y),
                std::floor(hi.x - lo.x), std::floor(hi.y - lo.y));
  thisFrame_[name] = rect;
}

std::vector<std::string> WidgetHooks::takeChanges() {
  std::vector<std::string> lines;
  for (const auto& [name, rect] : thisFrame_) {
    const auto was = shown_.find(name);
    if (was == shown_.end() || was->second != rect) lines.push_back("widget " + name + " " + rect);
  }
  for (const auto& [name, rect] : shown_)
    if (!thisFrame_.count(name)) lines.push_back("widget " + name + " -");
  shown_ = std::move(thisFrame_);
  thisFrame_.clear();
  return lines;
}

}  // namespace squashpose::viewer
