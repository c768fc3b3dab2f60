#include "viewer/app/item_panel.h"

#include <imgui.h>

#include <array>

namespace squashpose::viewer {

void ItemPanel::draw(Sculpt& sculpt, const Viewport& vp, WidgetHooks* hooks) {
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(vp.x + vp.width) - kWidth - 8, static_cast<float>(vp.y) + 48));
  ImGui::SetNextWindowSize(ImVec2(kWidth, 0));
  ImGui::SetNextWindowBgAlpha(0.88f);
  ImGui::Begin("Item", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize);
  const std::optional<Eigen::Vector3d> median = sculpt.selectionMedian();
  if (!median) {
    ImGui::TextDisabled("nothing selected (click, B, A)");
    ImGui::End();
    return;
  }
  const int n = sculpt.selection().count();
  ImGui::Text("%s (%d %s, global)", n == 1 ? "Vertex" : "Median", n, n == 1 ? "point" : "points");
  static constexpr std::array<const char*, 3> kAxes = {"X", "Y", "Z"};
  static constexpr std::array<const char*, 3> kHooks = {"item.x", "item.y", "item.z"};
  for (int a = 0; a < 3; ++a) {
    double value = (*median)[a];
    ImGui::SetNextItemWidth(kWidth - 50);
    // Enter moves the selection; the field shows the median again the next frame.
    if (ImGui::InputDouble(kAxes[static_cast<std::size_t>(a)], &value, 0.0, 0.0, "%.5f",
                           ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll)) {
      Eigen::Vector3d target = *median;
      target[a] = value;
      sculpt.setSelectionMedian(target);
    }
    noteWidget(hooks, kHooks[static_cast<std::size_t>(a)]);
  }
  if (ImGui::Button("reset to original")) sculpt.resetSelectionToOriginal();
  noteWidget(hooks, "item.reset");
  ImGui::End();
}

}  // namespace squashpose::viewer
