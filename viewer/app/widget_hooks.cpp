#include "viewer/app/widget_hooks.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace squashpose::viewer {

void WidgetHooks::note(const std::string& name) {
  // A popup's first frame lays it out hidden, somewhere else: not yet clickable.
  if (!ImGui::IsItemVisible() || ImGui::IsWindowAppearing()) return;
  // Only the part inside its window's visible area can be clicked (a
  // selectable reaches into the window's padding; a scrolled field may be cut).
  const ImVec2 clipLo = ImGui::GetWindowDrawList()->GetClipRectMin();
  const ImVec2 clipHi = ImGui::GetWindowDrawList()->GetClipRectMax();
  const ImVec2 lo(std::max(ImGui::GetItemRectMin().x, clipLo.x), std::max(ImGui::GetItemRectMin().y, clipLo.y));
  const ImVec2 hi(std::min(ImGui::GetItemRectMax().x, clipHi.x), std::min(ImGui::GetItemRectMax().y, clipHi.y));
  // Whole rows only: a field half scrolled out is scrolled in first.
  if (hi.x - lo.x < 4 || hi.y - lo.y < ImGui::GetItemRectSize().y - 0.5f) return;
  char rect[96];
  std::snprintf(rect, sizeof rect, "%.0f %.0f %.0f %.0f", std::floor(lo.x), std::floor(lo.y), std::floor(hi.x - lo.x),
                std::floor(hi.y - lo.y));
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
