#include "viewer/app/viewport_overlays.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "viewer/app/imgui_helpers.h"

namespace squashpose::viewer {

void ViewportOverlays::draw(Session& s, const Controller& c, const ViewOptions& v, const OrbitCamera& camera,
                            const FrameStats& stats, const Viewport& vp, const Viewport& right) {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const ImU32 text = IM_COL32(225, 225, 230, 255), dim = IM_COL32(160, 160, 168, 255);
  auto shadowText = [&](ImVec2 p, ImU32 col, const std::string& str) {
    dl->AddText(ImVec2(p.x + 1, p.y + 1), IM_COL32(0, 0, 0, 160), str.c_str());
    dl->AddText(p, col, str.c_str());
  };
  if (!s.hasScene()) {
    const std::string msg = s.error().empty() ? "No scene open" : "Could not open the scene:";
    shadowText(ImVec2(static_cast<float>(vp.x + 24), static_cast<float>(vp.y + 24)), text, msg);
    if (!s.error().empty())
      shadowText(ImVec2(static_cast<float>(vp.x + 24), static_cast<float>(vp.y + 44)), IM_COL32(255, 120, 110, 255),
                 s.error());
    shadowText(ImVec2(static_cast<float>(vp.x + 24), static_cast<float>(vp.y + 70)), dim,
               "File > Open, or drop a scene file on the window.");
    return;
  }
  // Header: the layer, the frame, the tool.
  char head[256];
  std::snprintf(head, sizeof head, "frame %d   layer \"%s\"%s", s.view().frame(),
                s.document().scene().layers[s.sculpt().activeLayer()].name.c_str(),
                s.sculpt().activeIsLattice() ? " (lattice)" : "");
  shadowText(ImVec2(static_cast<float>(vp.x + 12), static_cast<float>(vp.y + 8)), text, head);
  const std::string hint = c.headerText();
  if (!hint.empty())
    shadowText(ImVec2(static_cast<float>(vp.x + 12), static_cast<float>(vp.y + 28)), IM_COL32(255, 200, 100, 255),
               hint);
  if (v.comparison == Comparison::SideBySide) {
    shadowText(ImVec2(static_cast<float>(vp.x + vp.width - 60), static_cast<float>(vp.y + 8)), dim, "with");
    shadowText(ImVec2(static_cast<float>(right.x + 12), static_cast<float>(right.y + 8)), dim, "without");
    dl->AddLine(ImVec2(static_cast<float>(right.x), static_cast<float>(right.y)),
                ImVec2(static_cast<float>(right.x), static_cast<float>(right.y + right.height)),
                IM_COL32(10, 10, 12, 255), 2.0f);
  } else if (v.comparison == Comparison::Without) {
    shadowText(ImVec2(static_cast<float>(vp.x + vp.width - 170), static_cast<float>(vp.y + 8)),
               IM_COL32(255, 200, 100, 255), "without deformation (W)");
  }
  statsLines(s, v, stats, vp, right);
  // Errors stay until dismissed or replaced: a refused edit must be seen.
  if (!s.error().empty()) {
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(vp.x + 12), static_cast<float>(vp.y + 50)));
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(std::min(vp.width - 24, 720.0)), 0));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(90, 26, 26, 235));
    ImGui::Begin("##error", nullptr, kFixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(s.error().c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::SmallButton("dismiss")) s.clearError();
    ImGui::End();
    ImGui::PopStyleColor();
  }
  for (const std::string& w : s.document().warnings()) {
    (void)w;  // shown in the pose-space section; here only a hint that there are some
    // Above the message line, which sits over the stats line when they do not fit side by side.
    shadowText(ImVec2(static_cast<float>(vp.x + 12), static_cast<float>(vp.y + vp.height - 62)),
               IM_COL32(255, 200, 90, 255), "warnings: see Layers");
    break;
  }
  // Proportional editing: the radius around the selection, as Blender draws it.
  const TransformTool& tool = s.sculpt().tool();
  if (tool.active() && tool.proportional().enabled) {
    const ScreenPoint centre = camera.project(tool.centre(), vp);
    if (centre.inFront) {
      const double px = tool.proportional().radius / camera.worldPerPixel(centre.depth, vp);
      dl->PushClipRect(ImVec2(static_cast<float>(vp.x), static_cast<float>(vp.y)),
                       ImVec2(static_cast<float>(vp.x + vp.width), static_cast<float>(vp.y + vp.height)));
      dl->AddCircle(ImVec2(static_cast<float>(centre.pixel.x()), static_cast<float>(centre.pixel.y())),
                    static_cast<float>(px), IM_COL32(255, 255, 255, 110), 64, 1.5f);
      dl->PopClipRect();
    }
  }
  if (c.boxActive()) {
    const Eigen::Vector2d a = c.boxStart(), b = c.mouse();
    const ImVec2 lo(static_cast<float>(std::min(a.x(), b.x())), static_cast<float>(std::min(a.y(), b.y())));
    const ImVec2 hi(static_cast<float>(std::max(a.x(), b.x())), static_cast<float>(std::max(a.y(), b.y())));
    dl->AddRectFilled(lo, hi, IM_COL32(255, 255, 255, 20));
    dl->AddRect(lo, hi, IM_COL32(255, 255, 255, 180), 0.0f, 0, 1.0f);
  }
}

// The stats line at the foot of the viewport (both halves, side by side),
// right-aligned and wrapped onto more lines rather than cut when the window is
// narrow; the last message sits left of it, or above it when they would meet.
void ViewportOverlays::statsLines(Session& s, const ViewOptions& v, const FrameStats& stats, const Viewport& vp,
                                  const Viewport& right) {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const ImU32 dim = IM_COL32(160, 160, 168, 255);
  auto shadowText = [&](float x, float y, const std::string& str) {
    dl->AddText(ImVec2(x + 1, y + 1), IM_COL32(0, 0, 0, 160), str.c_str());
    dl->AddText(ImVec2(x, y), dim, str.c_str());
  };
  auto textWidth = [](const std::string& t) { return static_cast<double>(ImGui::CalcTextSize(t.c_str()).x); };
  const float left = static_cast<float>(vp.x + 12);
  const float rightEdge = static_cast<float>((right.width > 0 ? right.x + right.width : vp.x + vp.width) - 12);
  const float bottom = static_cast<float>(vp.y + vp.height - 22);
  const float lineH = ImGui::GetTextLineHeightWithSpacing();
  const std::vector<std::string> lines = wrapParts(statsParts(s.view(), v, stats), "   ", rightEdge - left, textWidth);
  float widest = 0;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const float w = static_cast<float>(textWidth(lines[k]));
    widest = std::max(widest, w);
    const float y = bottom - lineH * static_cast<float>(lines.size() - 1 - k);
    shadowText(std::max(left, rightEdge - w), y, lines[k]);
  }
  if (s.message().empty()) return;
  const bool fits = lines.size() == 1 && textWidth(s.message()) < rightEdge - widest - 12 - left;
  shadowText(left, fits ? bottom : bottom - lineH * static_cast<float>(lines.size()), s.message());
}

}  // namespace squashpose::viewer
