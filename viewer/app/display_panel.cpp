#include "viewer/app/display_panel.h"

#include <imgui.h>

#include <algorithm>
#include <string>

#include "viewer/app/imgui_helpers.h"

namespace squashpose::viewer {

void DisplayPanel::draw(FrameView& view, ViewOptions& v) {
  if (!ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) return;
  DisplaySettings d = view.display();
  ImGui::SetNextItemWidth(120);
  if (ImGui::SliderInt("level", &d.level, 0, 5)) view.setDisplay(d);
  ImGui::SameLine();
  if (ImGui::Checkbox("limit surface", &d.limit)) view.setDisplay(d);
  motionPolicyRow(view);
  ImGui::Checkbox("surface", &v.surface);
  ImGui::SameLine();
  ImGui::Checkbox("wire", &v.surfaceWireframe);
  ImGui::SameLine();
  ImGui::Checkbox("cage", &v.cage);
  ImGui::SameLine();
  ImGui::Checkbox("grid", &v.grid);
  ImGui::Checkbox("path", &v.path);
  ImGui::SameLine();
  ImGui::Checkbox("ghosts", &v.ghosts);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::SliderInt("nearest", &v.ghostCount, 0, 10, v.ghostCount <= 0 ? "all" : "%d");
  helpMarker(
      "Ghosts show the pose instances' sculpts at their frames (paper Fig. 5); only the k "
      "nearest in pose space to the current frame, so the view does not clutter.");
  int cmp = static_cast<int>(v.comparison);
  ImGui::RadioButton("with", &cmp, 0);
  ImGui::SameLine();
  ImGui::RadioButton("without", &cmp, 1);
  ImGui::SameLine();
  ImGui::RadioButton("side by side", &cmp, 2);
  v.comparison = static_cast<Comparison>(cmp);
  ImGui::SameLine();
  ImGui::Checkbox("x-ray", &v.xray);
}

// While playing or scrubbing: skip frames to keep time, or show a lower level.
void DisplayPanel::motionPolicyRow(FrameView& view) {
  const DisplaySettings& d = view.display();
  ImGui::SetNextItemWidth(120);
  if (ImGui::BeginCombo("while playing", std::string(nameOf(kMotionPolicyNames, d.whileMoving)).c_str())) {
    for (const auto& row : kMotionPolicyNames)
      if (ImGui::Selectable(std::string(row.name).c_str(), row.value == d.whileMoving))
        view.setMotionPolicy(row.value, d.movingLevel);
    ImGui::EndCombo();
  }
  if (d.whileMoving != MotionPolicy::LowerLevel) return;
  ImGui::SameLine();
  int level = d.movingLevel;
  ImGui::SetNextItemWidth(90);
  if (ImGui::SliderInt("moving level", &level, 0, std::max(0, d.level - 1))) view.setMotionPolicy(d.whileMoving, level);
}

}  // namespace squashpose::viewer
