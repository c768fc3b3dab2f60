#include "viewer/app/menu_bar.h"

#include <imgui.h>

#include <string>

#include "cage/gltf.h"

namespace squashpose::viewer {

namespace {

// A glTF scene's clips, the one shown checked: another one shows the same
// instances on it, as `bake --clip` does.
void clipMenu(Session& session, WidgetHooks* hooks) {
  const scene::GltfSource& gltf = session.document().scene().animation.gltf;
  if (gltf.empty() || gltf.character->clips.empty()) return;
  const bool open = ImGui::BeginMenu("Clip");
  noteWidget(hooks, "clip.menu");
  if (!open) return;
  std::string chosen;
  for (int k = 0; k < static_cast<int>(gltf.character->clips.size()); ++k) {
    const std::string label = cage::gltfClipLabel(*gltf.character, k);
    if (ImGui::MenuItem(label.c_str(), nullptr, label == gltf.clip)) chosen = label;
    noteWidget(hooks, "clip." + label);
  }
  ImGui::EndMenu();
  if (!chosen.empty()) session.showClip(chosen);  // after the menu: it replaces the scene `gltf` is in
}

}  // namespace

void MenuBar::draw(Session& session, Controller& c, ViewOptions& v, FileDialogs& files, WidgetHooks* hooks) {
  Document& doc = session.document();
  Sculpt& sculpt = session.sculpt();
  if (!ImGui::BeginMainMenuBar()) return;
  height_ = ImGui::GetWindowSize().y;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New from cage...", nullptr)) {
      files.askNew();
    }
    if (ImGui::MenuItem("Open...", nullptr)) {
      files.askOpen(doc.scene().path);
    }
    if (ImGui::MenuItem("Save", "Ctrl+S", false, doc.hasScene())) c.saveRequested = true;
    if (ImGui::MenuItem("Save As...", nullptr, false, doc.hasScene())) files.requestSaveAs(doc);
    if (ImGui::MenuItem("Reload from disk", nullptr, false,
                        doc.hasScene() && !doc.scene().path.empty() && !doc.untitled()))
      files.requestOpen(doc, doc.scene().path);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) files.requestClose(doc);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, doc.canUndo())) doc.undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, doc.canRedo())) doc.redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Store pose instance", "I", false, doc.hasScene())) sculpt.storeInstance();
    if (ImGui::MenuItem("Null pose instance", "Shift+I", false, doc.hasScene())) sculpt.storeNullInstance();
    ImGui::Separator();
    if (ImGui::MenuItem("Select all", "A", false, doc.hasScene()))
      sculpt.changeSelection([](Selection& x) { x.selectAll(); });
    if (ImGui::MenuItem("Select none", "Alt+A", false, doc.hasScene()))
      sculpt.changeSelection([](Selection& x) { x.clear(); });
    if (ImGui::MenuItem("Reset selection to original", nullptr, false, doc.hasScene() && !sculpt.selection().empty()))
      sculpt.resetSelectionToOriginal();
    if (ImGui::MenuItem("Proportional editing", "O", sculpt.proportional().enabled))
      sculpt.proportional().enabled = !sculpt.proportional().enabled;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Frame object", "F")) c.frameObject();
    if (ImGui::MenuItem("Frame whole shot", "Home")) c.frameShot();
    ImGui::Separator();
    if (ImGui::MenuItem("Without deformation", "W", v.comparison == Comparison::Without))
      v.comparison = v.comparison == Comparison::Without ? Comparison::With : Comparison::Without;
    if (ImGui::MenuItem("Side by side", "Shift+W", v.comparison == Comparison::SideBySide))
      v.comparison = v.comparison == Comparison::SideBySide ? Comparison::With : Comparison::SideBySide;
    if (ImGui::MenuItem("X-ray", "Alt+Z", v.xray)) v.xray = !v.xray;
    if (ImGui::MenuItem("Sidebar (Item)", "N", v.itemPanel)) v.itemPanel = !v.itemPanel;
    ImGui::Separator();
    if (ImGui::MenuItem("Save screenshot", "F12")) captureRequest_ = true;
    ImGui::EndMenu();
  }
  if (doc.hasScene()) clipMenu(session, hooks);
  if (doc.hasScene()) {
    const std::string title =
        (doc.scene().path.empty() ? std::string("(unsaved scene)") : doc.scene().path) + (doc.modified() ? "  *" : "");
    ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 16);
    ImGui::TextDisabled("%s", title.c_str());
  }
  ImGui::EndMainMenuBar();
}

}  // namespace squashpose::viewer
