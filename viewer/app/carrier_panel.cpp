#include "viewer/app/carrier_panel.h"

#include <imgui.h>

#include "scene/names.h"
#include "viewer/app/imgui_helpers.h"

namespace squashpose::viewer {

namespace {

bool hasSculptedInstances(const scene::Layer& l) {
  for (const auto& i : l.instances)
    if (i.kind != scene::InstanceShape::Null) return true;
  return false;
}

}  // namespace

void CarrierPanel::draw(Document& doc, int li) {
  const scene::Layer& layer = doc.scene().layers[li];
  const bool locked = hasSculptedInstances(layer);
  if (locked) {
    ImGui::TextWrapped(
        "The sculpted instances' deltas belong to this carrier; remove them, or add a "
        "layer with the carrier you want (Layers: + layer).");
    ImGui::BeginDisabled();
  }
  int carrier = static_cast<int>(layer.carrier);
  bool change = ImGui::RadioButton(nameOf(scene::kCarrierNames, scene::CarrierKind::Cage).data(), &carrier,
                                   static_cast<int>(scene::CarrierKind::Cage));
  ImGui::SameLine();
  change |= ImGui::RadioButton(nameOf(scene::kCarrierNames, scene::CarrierKind::Lattice).data(), &carrier,
                               static_cast<int>(scene::CarrierKind::Lattice));
  if (change && carrier != static_cast<int>(layer.carrier))
    doc.editLayer(
        li, [&](scene::Layer& x) { x.carrier = static_cast<scene::CarrierKind>(carrier); },
        carrier ? "lattice carrier" : "cage carrier");
  if (layer.carrier == scene::CarrierKind::Lattice) {
    int pts[3] = {layer.lattice.points[0], layer.lattice.points[1], layer.lattice.points[2]};
    ImGui::SetNextItemWidth(160);
    if (ImGui::InputInt3("points", pts, ImGuiInputTextFlags_EnterReturnsTrue))
      doc.editLayer(
          li,
          [&](scene::Layer& x) {
            x.lattice.points = {pts[0], pts[1], pts[2]};
          },
          "lattice divisions");
    float padding = static_cast<float>(layer.lattice.padding);
    ImGui::SetNextItemWidth(160);
    if (ImGui::InputFloat("padding", &padding, 0.01f, 0.1f, "%.3f", ImGuiInputTextFlags_EnterReturnsTrue))
      doc.editLayer(
          li, [&](scene::Layer& x) { x.lattice.padding = padding; }, "lattice padding");
    scene::LatticeBasis basis = layer.lattice.basis;
    ImGui::SetNextItemWidth(160);
    if (tableCombo("basis", scene::kLatticeBasisNames, basis))
      doc.editLayer(
          li, [&](scene::Layer& x) { x.lattice.basis = basis; }, "lattice basis");
  }
  if (locked) ImGui::EndDisabled();
}

}  // namespace squashpose::viewer
