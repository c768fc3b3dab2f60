#include "viewer/app/layers_panel.h"

#include <imgui.h>

#include <cstdio>

#include "scene/names.h"
#include "scene/pose_dimensions.h"
#include "scene/scene_edits.h"
#include "scene/starter_scene.h"
#include "viewer/app/imgui_helpers.h"

namespace squashpose::viewer {

namespace {

// "pose space: velocity.y, speed, acceleration.y": what a new layer starts
// with, named from the one source of it.
const std::string& starterPoseSpaceText() {
  static const std::string text = [] {
    std::string out = "pose space:";
    const char* separator = " ";
    for (const scene::Feature& f : scene::makeStarterLayer("").poseSpace.features)
      for (const std::string& name : scene::featureDimensionNames(f)) {
        out += separator + name;
        separator = ", ";
      }
    return out;
  }();
  return text;
}

}  // namespace

void LayersPanel::draw(Document& doc, Sculpt& sculpt, WidgetHooks* hooks) {
  const bool open = ImGui::CollapsingHeader("Layers", ImGuiTreeNodeFlags_DefaultOpen);
  noteWidget(hooks, "layers");
  if (!open) return;
  layerRows(doc, sculpt, hooks);
  activeLayerRow(doc, sculpt, hooks);
  newLayerPopup(doc, hooks);
  warnings(doc);
}

void LayersPanel::layerRows(Document& doc, Sculpt& sculpt, WidgetHooks* hooks) {
  const auto& layers = doc.scene().layers;
  for (int l = 0; l < static_cast<int>(layers.size()); ++l) {
    ImGui::PushID(l);
    bool enabled = layers[l].enabled;
    if (ImGui::Checkbox("##on", &enabled))
      doc.editLayer(
          l, [&](scene::Layer& x) { x.enabled = enabled; }, (enabled ? "enable " : "disable ") + layers[l].name);
    noteWidget(hooks, "layers.enable." + std::to_string(l));
    ImGui::SameLine();
    const std::string label = layers[l].name + "  (" + std::to_string(layers[l].instances.size()) + " instances, " +
                              std::string(nameOf(scene::kCarrierNames, layers[l].carrier)) + ")";
    if (ImGui::Selectable(label.c_str(), sculpt.activeLayer() == l)) sculpt.setActiveLayer(l);
    noteWidget(hooks, "layers.row." + std::to_string(l));
    ImGui::PopID();
  }
}

// Add, remove, up, down; the active layer's name.
void LayersPanel::activeLayerRow(Document& doc, Sculpt& sculpt, WidgetHooks* hooks) {
  const int active = sculpt.activeLayer();
  const int count = static_cast<int>(doc.scene().layers.size());
  if (ImGui::SmallButton("+ layer")) {
    newLayer_ = {};
    std::snprintf(newName_, sizeof newName_, "%s", scene::unusedLayerName(doc.scene(), "layer").c_str());
    ImGui::OpenPopup("New layer");
  }
  noteWidget(hooks, "layers.add");
  ImGui::SameLine();
  ImGui::BeginDisabled(count <= 1);
  if (ImGui::SmallButton("remove")) doc.removeLayer(active);
  noteWidget(hooks, "layers.remove");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(active == 0);
  if (ImGui::SmallButton("up")) doc.moveLayer(active, active - 1);
  noteWidget(hooks, "layers.up");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(active + 1 >= count);
  if (ImGui::SmallButton("down")) doc.moveLayer(active, active + 1);
  noteWidget(hooks, "layers.down");
  ImGui::EndDisabled();

  // (The buttons may have removed or moved the layer: the active one now.)
  const int now = sculpt.activeLayer();
  const std::string name = doc.scene().layers[now].name;
  if (renameLayer_ != now || renameFor_ != name) {
    std::snprintf(rename_, sizeof rename_, "%s", name.c_str());
    renameLayer_ = now;
    renameFor_ = name;
  }
  ImGui::SetNextItemWidth(200);
  if (ImGui::InputText("layer name", rename_, sizeof rename_,
                       ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll))
    if (!doc.renameLayer(now, rename_)) renameLayer_ = -1;  // refused: show the name again
  noteWidget(hooks, "layers.name");
}

// The new layer's name and carrier. Its pose space is the starter one
// (scene::makeStarterLayer), edited in Pose space afterwards.
void LayersPanel::newLayerPopup(Document& doc, WidgetHooks* hooks) {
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
  ImGui::TextDisabled("%s", starterPoseSpaceText().c_str());
  if (ImGui::Button("Add", ImVec2(100, 0))) {
    newLayer_.name = newName_;
    doc.addLayer(newLayer_);  // a refusal shows in the error box
    ImGui::CloseCurrentPopup();
  }
  noteWidget(hooks, "layers.new.add");
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(100, 0))) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

// Every layer's warnings (deformer::shotWarnings), each naming its layer.
void LayersPanel::warnings(const Document& doc) {
  for (const std::string& w : doc.warnings()) {
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 200, 90, 255));
    ImGui::TextWrapped("%s", w.c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace squashpose::viewer
