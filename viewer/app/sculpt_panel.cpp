#include "viewer/app/sculpt_panel.h"

#include <imgui.h>

#include <algorithm>
#include <string>

#include "viewer/app/imgui_helpers.h"

namespace squashpose::viewer {

// The pivot S and R turn about, and the 3D cursor (Blender's pivot point menu).
void SculptPanel::draw(Sculpt& sculpt, const FrameView& view, WidgetHooks* hooks_) {
  Sculpt::PivotSettings& pivot = sculpt.pivot();
  const bool choosing = ImGui::BeginCombo("pivot", pivotModeName(pivot.mode).c_str());
  noteWidget(hooks_, "pivot");
  if (choosing) {
    for (const auto& [mode, name] : pivotModeNames()) {
      if (ImGui::Selectable(name.c_str(), mode == pivot.mode)) pivot.mode = mode;
      std::string hook = "pivot." + name;
      std::replace(hook.begin(), hook.end(), ' ', '-');
      noteWidget(hooks_, hook);
    }
    ImGui::EndCombo();
  }
  if (pivot.mode == PivotMode::Ground)
    ImGui::TextDisabled("the selection's lowest point: a squash keeps its feet down");
  if (pivot.mode == PivotMode::Cursor) {
    double cursor[3] = {pivot.cursor.x(), pivot.cursor.y(), pivot.cursor.z()};
    if (ImGui::InputScalarN("cursor", ImGuiDataType_Double, cursor, 3, nullptr, nullptr, "%.4f"))
      pivot.cursor = Eigen::Vector3d(cursor[0], cursor[1], cursor[2]);
    if (ImGui::Button("cursor to selection") && !sculpt.selection().empty())
      pivot.cursor = selectionCentre(sculpt.selection(), view.carrierWorld());
  }
  // Where the sculpt of a new instance starts (a frame without one).
  int start = static_cast<int>(sculpt.start());
  const char* starts[] = {"current blend", "original"};
  ImGui::SetNextItemWidth(140);
  if (ImGui::Combo("new instance from", &start, starts, 2)) sculpt.setStart(static_cast<Sculpt::Start>(start));
  noteWidget(hooks_, "start");
  helpMarker(
      "At a frame without an instance of the layer, the first move (or I) starts from what the "
      "layer's instances blend to there, or from the original shape (no delta). The frame "
      "shows the blend until then.");
}

}  // namespace squashpose::viewer
