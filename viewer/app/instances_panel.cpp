#include "viewer/app/instances_panel.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "scene/names.h"
#include "viewer/core/instance_edits.h"

namespace squashpose::viewer {

void InstancesPanel::draw(Document& doc, Sculpt& sculpt, const FrameView& view, Controller& c) {
  const int li = sculpt.activeLayer();
  const scene::Layer& layer = doc.scene().layers[li];
  // α of each enabled instance at this frame, by scene index.
  std::vector<double> alpha(layer.instances.size(), 0.0);
  Eigen::VectorXd a(doc.rig().instanceCount(li));
  doc.rig().alphas(li, view.frame(), a);
  for (const deformer::EnabledInstanceIndex i : doc.rig().enabledInstances(li))
    alpha[static_cast<std::size_t>(doc.rig().instanceSceneIndex(li, i).value())] = a[i.value()];

  if (ImGui::BeginTable("instances", 5,
                        ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingFixedFit)) {
    ImGui::TableSetupColumn("on");
    ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("frame");
    ImGui::TableSetupColumn("shape");
    ImGui::TableSetupColumn("alpha");
    ImGui::TableHeadersRow();
    for (int i = 0; i < static_cast<int>(layer.instances.size()); ++i) {
      const scene::PoseInstance& inst = layer.instances[i];
      ImGui::PushID(i);
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      bool on = inst.enabled;
      if (ImGui::Checkbox("##on", &on)) doc.setInstanceEnabled(li, deformer::SceneInstanceIndex(i), on);
      ImGui::TableNextColumn();
      const bool here = inst.frame == view.frame();
      if (ImGui::Selectable(inst.name.c_str(), c.chosenInstance == i || (c.chosenInstance < 0 && here),
                            ImGuiSelectableFlags_AllowDoubleClick)) {
        c.chosenInstance = i;
        if (ImGui::IsMouseDoubleClicked(0)) sculpt.setFrame(inst.frame);
        renameFor_ = -1;
      }
      ImGui::TableNextColumn();
      ImGui::Text("%d", inst.frame);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(nameOf(scene::kInstanceShapeNames, inst.kind).data());
      ImGui::TableNextColumn();
      if (inst.enabled)
        ImGui::Text("%.3f", std::abs(alpha[i]) < 5e-4 ? 0.0 : alpha[i]);  // no "-0.000"
      else
        ImGui::TextDisabled("-");
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  ImGui::TextDisabled("I store · Shift+I null · Delete remove · double-click go to");

  const int chosen = c.chosenInstance >= 0 && c.chosenInstance < static_cast<int>(layer.instances.size())
                         ? c.chosenInstance
                         : instanceAtFrame(layer, view.frame());
  if (chosen < 0) return;
  const scene::PoseInstance& inst = layer.instances[chosen];
  ImGui::Separator();
  if (renameFor_ != chosen) {
    std::snprintf(renameBuffer_, sizeof renameBuffer_, "%s", inst.name.c_str());
    renameFor_ = chosen;
  }
  ImGui::SetNextItemWidth(170);
  if (ImGui::InputText("name", renameBuffer_, sizeof renameBuffer_, ImGuiInputTextFlags_EnterReturnsTrue))
    if (!doc.renameInstance(li, deformer::SceneInstanceIndex(chosen), renameBuffer_)) renameFor_ = -1;
  int frame = inst.frame;
  ImGui::SetNextItemWidth(170);
  if (ImGui::InputInt("frame", &frame, 1, 10, ImGuiInputTextFlags_EnterReturnsTrue))
    doc.retimeInstance(li, deformer::SceneInstanceIndex(chosen), frame);
  if (ImGui::Button("go to")) sculpt.setFrame(inst.frame);
  ImGui::SameLine();
  if (ImGui::Button("make null")) {
    const int back = view.frame();
    sculpt.setFrame(inst.frame);
    sculpt.storeNullInstance();
    sculpt.setFrame(back);
  }
  ImGui::SameLine();
  if (ImGui::Button("delete")) {
    doc.removeInstance(li, deformer::SceneInstanceIndex(chosen));
    c.chosenInstance = -1;
  }
}

}  // namespace squashpose::viewer
