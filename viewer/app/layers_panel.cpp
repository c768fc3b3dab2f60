#include "viewer/app/layers_panel.h"

#include <imgui.h>

#include <cstdio>

#include "scene/names.h"
#include "scene/scene_edits.h"
#include "viewer/app/imgui_helpers.h"

namespace squashpose::viewer {

void LayersPanel::draw(Session& s, WidgetHooks* hooks) {
  const bool open = ImGui::CollapsingHeader("Layers", ImGuiTreeNodeFlags_DefaultOpen);
  noteWidget(hooks, "layers");
  if (!open) return;
  layerRows(s, hooks);
  activeLayerRow(s, hooks);
  newLayerPopup(s, hooks);
  warnings(s);
}

void LayersPanel::layerRows(Session& s, WidgetHooks* hooks) {
  const auto& layers = s.scene().layers;
  for (int l = 0; l < static_cast<int>(layers.size()); ++l) {
    ImGui::PushID(l);
    bool enabled = layers[l].enabled;
    if (ImGui::Checkbox("##on", &enabled))
      s.editLayer(l, [&](scene::Layer& x) { x.enabled = enabled; }, (enabled ? "enable " : "disable ") + layers[l].name);
    noteWidget(hooks, "layers.enable." + std::to_string(l));
    ImGui::SameLine();
    const std::string label = layers[l].name + "  (" + std::to_string(layers[l].instances.size()) + " instances, " +
                              std::string(nameOf(scene::kCarrierNames, layers[l].carrier)) + ")";
    if (ImGui::Selectable(label.c_str(), s.activeLayer() == l)) s.setActiveLayer(l);
    noteWidget(hooks, "layers.row." + std::to_string(l));
    ImGui::PopID();
  }
}

// Add, remove, up, down; the active layer's name.
void LayersPanel::activeLayerRow(Session& s, WidgetHooks* hooks) {
  const int active = s.activeLayer();
  const int count = static_cast<int>(s.scene().layers.size());
  if (ImGui::SmallButton("+ layer")) {
    newLayer_ = {};
    std::snprintf(newName_, sizeof newName_, "%s", scene::unusedLayerName(s.scene(), "layer").c_str());
    ImGui::OpenPopup("New layer");
  }
  noteWidget(hooks, "layers.add");
  ImGui::SameLine();
  ImGui::BeginDisabled(count <= 1);
  if (ImGui::SmallButton("remove")) s.removeLayer(active);
  noteWidget(hooks, "layers.remove");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(active == 0);
  if (ImGui::SmallButton("up")) s.moveLayer(active, active - 1);
  noteWidget(hooks, "layers.up");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(active + 1 >= count);
  if (ImGui::SmallButton("down")) s.moveLayer(active, active + 1);
  noteWidget(hooks, "layers.down");
  ImGui::EndDisabled();

  // (The buttons may have removed or moved the layer: the active one now.)
  const int now = s.activeLayer();
  const std::string name = s.scene().layers[now].name;
  if (renameLayer_ != now || renameFor_ != name) {
    std::snprintf(rename_, sizeof rename_, "%s", name.c_str());
    renameLayer_ = now;
    renameFor_ = name;
  }
  ImGui::SetNextItemWidth(200);
  if (ImGui::InputText("layer name", rename_, sizeof rename_,
                       ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll))
    if (!s.renameLayer(now, rename_)) renameLayer_ = -1;  // refused: show the name again
  noteWidget(hooks, "layers.name");
}

// The new layer's name and carrier. Its pose space is the starter one
// (height, vertical direction, speed), edited in Pose space afterwards.
void LayersPanel::newLayerPopup(Session& s, WidgetHooks* hooks) {
  if (!ImGui::BeginPopup("New layer")) return;
  ImGui::SetNextItemWidth(200);
  ImGui::InputText("name", newName_, sizeof newName_);
  noteWidget(hooks, "layers.new.name");
  int carrier = static_cast<int>(newLayer_.carrier);
  ImGui::RadioButton(nameOf(scene::kCarrierNames, scene::CarrierKind::Cage).data(), &carrier,
                     static_cast<int>(scene::CarrierKind::Cage));
  noteWidget(hooks, "layers.new.cage");
  ImGui::SameLine();
  ImGui::RadioButton(nameOf(scene::kCarrierNames, scene::CarrierKind::Lattice).data(), &carrier,
                     static_cast<int>(scene::CarrierKind::Lattice));
  noteWidget(hooks, "layers.new.lattice");
  newLayer_.carrier = static_cast<scene::CarrierKind>(carrier);
  if (newLayer_.carrier == scene::CarrierKind::Lattice) {
    scene::LatticeSpec& lattice = newLayer_.lattice;
    ImGui::SetNextItemWidth(160);
    ImGui::InputInt3("points", lattice.points.data());
    noteWidget(hooks, "layers.new.points");
    float padding = static_cast<float>(lattice.padding);
    ImGui::SetNextItemWidth(160);
    if (ImGui::InputFloat("padding", &padding, 0.01f, 0.1f, "%.3f")) lattice.padding = padding;
    ImGui::SetNextItemWidth(160);
    tableCombo("basis", scene::kLatticeBasisNames, lattice.basis);
  }
  ImGui::TextDisabled("pose space: height, vertical direction, speed");
  if (ImGui::Button("Add", ImVec2(100, 0))) {
    newLayer_.name = newName_;
    s.addLayer(newLayer_);  // a refusal shows in the error box
    ImGui::CloseCurrentPopup();
  }
  noteWidget(hooks, "layers.new.add");
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(100, 0))) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

// Every layer's warnings (deformer::shotWarnings), each naming its layer.
void LayersPanel::warnings(Session& s) {
  for (const std::string& w : s.warnings()) {
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 200, 90, 255));
    ImGui::TextWrapped("%s", w.c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace squashpose::viewer
