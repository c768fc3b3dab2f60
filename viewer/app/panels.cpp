#include "viewer/app/panels.h"

#include <imgui.h>

#include "viewer/app/imgui_helpers.h"

namespace squashpose::viewer {

void Panels::draw(Session& s, Controller& c, ViewOptions& v, OrbitCamera& cam, const FrameStats& stats,
                  const Viewport& viewport, const Viewport& right, bool showUi) {
  if (showUi) {
    menu_.draw(s, c, v, files_, hooks_);
    sidebar(s, c, v);
    shot_.draw(s.document(), s.sculpt(), s.view(), channels_.selected());
    if (v.itemPanel && s.hasScene()) item_.draw(s.sculpt(), viewport, hooks_);
  }
  overlays_.draw(s, c, v, cam, stats, viewport, right);
  files_.draw(s.document());
}

void Panels::sidebar(Session& s, Controller& c, ViewOptions& v) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float top = menu_.height();
  ImGui::SetNextWindowPos(ImVec2(0, top));
  ImGui::SetNextWindowSize(ImVec2(kSidebarWidth, display.y - top - kBottomHeight));
  ImGui::Begin("Authoring", nullptr, kFixed);
  if (!s.hasScene()) {
    ImGui::TextWrapped(
        "No scene open. File > Open a scene or a cage, File > New from cage, or drop a "
        "scene (.json) or cage (.obj, .off, .ply, .gltf, .glb) on the window.");
    ImGui::End();
    return;
  }
  Document& doc = s.document();
  Sculpt& sculpt = s.sculpt();
  display_.draw(s.view(), v);
  if (ImGui::CollapsingHeader("Sculpt", ImGuiTreeNodeFlags_DefaultOpen)) sculpt_.draw(sculpt, s.view(), hooks_);
  layers_.draw(doc, sculpt, hooks_);
  channels_.draw(doc, s.view(), hooks_);
  if (ImGui::CollapsingHeader("Instances", ImGuiTreeNodeFlags_DefaultOpen)) instances_.draw(doc, sculpt, s.view(), c);
  if (ImGui::CollapsingHeader("Pose space", ImGuiTreeNodeFlags_DefaultOpen))
    poseSpace_.draw(doc, sculpt, s.view(), s.status(), hooks_);
  if (ImGui::CollapsingHeader("Carrier")) carrier_.draw(doc, sculpt.activeLayer());
  ImGui::End();
}

}  // namespace squashpose::viewer
