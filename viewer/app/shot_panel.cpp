#include "viewer/app/shot_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "viewer/app/imgui_helpers.h"

namespace squashpose::viewer {

namespace {

ImU32 seriesColour(int i, float alpha = 1.0f) {
  static const float kColours[][3] = {{0.95f, 0.45f, 0.35f}, {0.35f, 0.75f, 1.00f}, {0.55f, 0.90f, 0.40f},
                                      {1.00f, 0.80f, 0.30f}, {0.80f, 0.55f, 1.00f}, {0.30f, 0.90f, 0.85f},
                                      {1.00f, 0.55f, 0.80f}, {0.75f, 0.75f, 0.75f}};
  const float* c = kColours[i % 8];
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], alpha));
}

}  // namespace

void ShotPanel::draw(const Document& doc, Sculpt& sculpt, FrameView& view, const std::string& channel) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0, display.y - kHeight));
  ImGui::SetNextWindowSize(ImVec2(display.x, kHeight));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 6));
  ImGui::Begin("Pose space over time", nullptr, kFixed | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoTitleBar);
  ImGui::PopStyleVar();
  if (doc.hasScene()) {
    plot(doc, sculpt, view, channel, kHeight - 62);
    timeline(doc, sculpt, view);
  }
  ImGui::End();
}

void ShotPanel::plot(const Document& doc, Sculpt& sculpt, FrameView& view, const std::string& channel, float height) {
  const PosePlotData& data = view.posePlot();
  const std::vector<double>& volume = view.volumeCurve();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x;
  const ImVec2 p1(p0.x + width, p0.y + height);
  // The timeline under the plot uses these same two ends (one x scale for both).
  const float x0 = p0.x + kFrameAxisLeft, x1 = p1.x - kFrameAxisRight;
  frameAxis_ = {x0, x1};
  const int first = view.timeline().first(), last = view.timeline().last();
  auto xOf = [&](double f) { return static_cast<float>(x0 + (x1 - x0) * (f - first) / std::max(1, last - first)); };
  dl->AddRectFilled(p0, p1, IM_COL32(24, 25, 28, 255), 4.0f);

  const char* laneNames[] = {"pose", "alpha", "volume"};
  const int lanes = 3;
  const float laneH = (height - 8) / lanes;
  for (int lane = 0; lane < lanes; ++lane) {
    const float top = p0.y + 4 + lane * laneH, bottom = top + laneH - 6;
    dl->AddRectFilled(ImVec2(x0, top), ImVec2(x1, bottom), IM_COL32(33, 35, 39, 255), 2.0f);
    dl->AddText(ImVec2(p0.x + 8, top + 2), IM_COL32(170, 170, 175, 255), laneNames[lane]);
    auto yOf = [&](double v, double lo, double hi) {
      return static_cast<float>(bottom - 2 - (bottom - top - 4) * (v - lo) / std::max(1e-12, hi - lo));
    };
    if (lane == 0) {
      // Each normalised dimension scaled to the lane (their units differ: the shape matters here).
      for (int d = 0; d < data.normalised.cols(); ++d) {
        const double lo = data.normalised.col(d).minCoeff(), hi = data.normalised.col(d).maxCoeff();
        const double pad = std::max(1e-9, 0.05 * (hi - lo));
        std::vector<ImVec2> pts;
        for (int i = 0; i < data.normalised.rows(); ++i)
          pts.emplace_back(xOf(first + i), yOf(data.normalised(i, d), lo - pad, hi + pad));
        dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), seriesColour(d), 0, 1.5f);
        dl->AddText(ImVec2(p0.x + 8, top + 16 + 13 * d), seriesColour(d), data.dimensionNames[d].c_str());
      }
      channelCurve(doc, view, channel, dl, x0, x1, top, bottom);
    } else if (lane == 1) {
      double lo = 0.0, hi = 1.0;
      if (data.alphas.size()) {
        lo = std::min(lo, data.alphas.minCoeff());
        hi = std::max(hi, data.alphas.maxCoeff());
      }
      dl->AddLine(ImVec2(x0, yOf(0, lo, hi)), ImVec2(x1, yOf(0, lo, hi)), IM_COL32(80, 80, 85, 255));
      for (int n = 0; n < data.alphas.cols(); ++n) {
        std::vector<ImVec2> pts;
        for (int i = 0; i < data.alphas.rows(); ++i) pts.emplace_back(xOf(first + i), yOf(data.alphas(i, n), lo, hi));
        dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), seriesColour(n + 3), 0, 1.5f);
      }
    } else {
      double lo = 0.9, hi = 1.1;
      for (double v : volume)
        if (!std::isnan(v)) lo = std::min(lo, v), hi = std::max(hi, v);
      dl->AddLine(ImVec2(x0, yOf(1, lo, hi)), ImVec2(x1, yOf(1, lo, hi)), IM_COL32(90, 90, 95, 255));
      std::vector<ImVec2> pts;
      for (int i = 0; i < static_cast<int>(volume.size()); ++i) {
        if (std::isnan(volume[i])) {
          if (pts.size() > 1)
            dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(240, 200, 120, 255), 0, 1.5f);
          pts.clear();
          continue;
        }
        pts.emplace_back(xOf(first + i), yOf(volume[i], lo, hi));
      }
      if (pts.size() > 1)
        dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(240, 200, 120, 255), 0, 1.5f);
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * view.output().volumeRatio);
      dl->AddText(ImVec2(p0.x + 8, top + 16), IM_COL32(240, 200, 120, 255), buf);
    }
  }
  // Instance markers across the lanes, with their names.
  for (int n = 0; n < static_cast<int>(data.instanceFrames.size()); ++n) {
    const float x = xOf(data.instanceFrames[n]);
    dl->AddLine(ImVec2(x, p0.y + 4), ImVec2(x, p1.y - 4), seriesColour(n + 3, 0.55f), 1.0f);
    // Staggered, so the names of neighbouring instances do not overprint.
    dl->AddText(ImVec2(x + 3, p0.y + 4 + laneH + 2 + 13.0f * (n % 3)), seriesColour(n + 3, 0.9f),
                data.instanceNames[n].c_str());
  }
  // Current-frame cursor.
  const float cx = xOf(view.frame());
  dl->AddLine(ImVec2(cx, p0.y + 2), ImVec2(cx, p1.y - 2), IM_COL32(90, 160, 255, 255), 2.0f);

  // Click or drag to jump.
  ImGui::SetCursorScreenPos(ImVec2(x0, p0.y));
  ImGui::InvisibleButton("plot", ImVec2(std::max(1.0f, x1 - x0), height));
  if (ImGui::IsItemActive() || ImGui::IsItemClicked()) {
    const float mx = ImGui::GetIO().MousePos.x;
    const int f = static_cast<int>(std::lround(first + (mx - x0) / std::max(1.0f, x1 - x0) * (last - first)));
    sculpt.setFrame(f);
  }
  if (ImGui::IsItemHovered()) {
    const float mx = ImGui::GetIO().MousePos.x;
    const int f = std::clamp(
        static_cast<int>(std::lround(first + (mx - x0) / std::max(1.0f, x1 - x0) * (last - first))), first, last);
    ImGui::BeginTooltip();
    ImGui::Text("frame %d", f);
    const int i = f - first;
    for (int d = 0; d < data.normalised.cols(); ++d)
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(seriesColour(d)), "%s %.3f", data.dimensionNames[d].c_str(),
                         data.normalised(i, d));
    for (int n = 0; n < data.alphas.cols(); ++n)
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(seriesColour(n + 3)), "alpha %s %.3f",
                         data.instanceNames[n].c_str(), data.alphas(i, n));
    if (i < static_cast<int>(volume.size()) && !std::isnan(volume[i])) ImGui::Text("volume %.2f%%", 100.0 * volume[i]);
    ImGui::EndTooltip();
  }
  ImGui::SetCursorScreenPos(ImVec2(p0.x, p1.y + 4));
}

// The channel chosen in the Channels panel, over the pose lane: its curve
// (dashed white, scaled to the lane as the dimensions are) and its keys.
void ShotPanel::channelCurve(const Document& doc, const FrameView& view, const std::string& name, ImDrawList* dl,
                             float x0, float x1, float top, float bottom) {
  const std::vector<double> values = view.channelCurve(name);
  if (values.empty()) return;
  const int first = view.timeline().first(), last = view.timeline().last();
  auto xOf = [&](double f) { return static_cast<float>(x0 + (x1 - x0) * (f - first) / std::max(1, last - first)); };
  const auto range = std::minmax_element(values.begin(), values.end());
  const double lo = *range.first, hi = *range.second;
  const double pad = std::max(1e-9, 0.05 * (hi - lo));
  auto yOf = [&](double v) {
    return static_cast<float>(bottom - 2 - (bottom - top - 4) * (v - (lo - pad)) / (hi - lo + 2 * pad));
  };
  const ImU32 colour = IM_COL32(235, 235, 240, 220);
  for (std::size_t i = 0; i + 1 < values.size(); i += 2)
    dl->AddLine(ImVec2(xOf(first + static_cast<double>(i)), yOf(values[i])),
                ImVec2(xOf(first + static_cast<double>(i + 1)), yOf(values[i + 1])), colour, 1.5f);
  for (const scene::ScalarKey& k : doc.scene().animation.channels.at(name).keys)
    if (k.frame >= first && k.frame <= last) dl->AddCircleFilled(ImVec2(xOf(k.frame), yOf(k.value)), 3.5f, colour);
  dl->AddText(ImVec2(x1 - ImGui::CalcTextSize(name.c_str()).x - 70, top + 2), colour, ("channel " + name).c_str());
}

void ShotPanel::timeline(const Document& doc, Sculpt& sculpt, FrameView& view) {
  Timeline& t = view.timeline();
  if (ImGui::Button(t.playing() ? "pause" : "play", ImVec2(60, 0))) t.togglePlay();
  ImGui::SameLine();
  int frame = view.frame();
  ImGui::SetNextItemWidth(70);
  if (ImGui::InputInt("##frame", &frame, 0, 0)) sculpt.setFrame(frame);
  ImGui::SameLine();
  // The scrub bar: ticks, instance diamonds, the current frame; frames sit
  // exactly under the plot's (its ends are the plot's, inset by 6 pixels).
  ImDrawList* dl = ImGui::GetWindowDrawList();
  ImGui::SetCursorScreenPos(ImVec2(frameAxis_[0] - 6, ImGui::GetCursorScreenPos().y));
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float w = frameAxis_[1] - frameAxis_[0] + 12, h = ImGui::GetFrameHeight();
  const int first = t.first(), last = t.last();
  auto xOf = [&](double f) {
    return static_cast<float>(p0.x + 6 + (w - 12) * (f - first) / std::max(1, last - first));
  };
  ImGui::InvisibleButton("scrub", ImVec2(std::max(1.0f, w), h));
  t.setScrubbing(ImGui::IsItemActive());
  if (ImGui::IsItemActive()) {
    const float mx = ImGui::GetIO().MousePos.x;
    sculpt.setFrame(static_cast<int>(std::lround(first + (mx - p0.x - 6) / std::max(1.0f, w - 12) * (last - first))));
  }
  dl->AddRectFilled(p0, ImVec2(p0.x + w, p0.y + h), IM_COL32(30, 31, 35, 255), 3.0f);
  const int step = std::max(1, (last - first) / 24);
  for (int f = first; f <= last; ++f) {
    const bool labelled = (f - first) % (step * 4) == 0;
    if ((f - first) % step) continue;
    const float x = xOf(f);
    dl->AddLine(ImVec2(x, p0.y + h - (labelled ? 9 : 5)), ImVec2(x, p0.y + h), IM_COL32(110, 110, 115, 255));
    if (labelled) dl->AddText(ImVec2(x + 2, p0.y + 1), IM_COL32(130, 130, 135, 255), std::to_string(f).c_str());
  }
  for (const scene::PoseInstance& inst : doc.scene().layers[sculpt.activeLayer()].instances) {
    const float x = xOf(inst.frame), y = p0.y + h * 0.5f;
    const ImU32 c = !inst.enabled                             ? IM_COL32(100, 100, 105, 255)
                    : inst.kind == scene::InstanceShape::Null ? IM_COL32(190, 190, 200, 255)
                                                              : IM_COL32(90, 240, 115, 255);
    dl->AddQuadFilled(ImVec2(x, y - 6), ImVec2(x + 5, y), ImVec2(x, y + 6), ImVec2(x - 5, y), c);
  }
  const float cx = xOf(view.frame());
  dl->AddRectFilled(ImVec2(cx - 1.5f, p0.y), ImVec2(cx + 1.5f, p0.y + h), IM_COL32(90, 160, 255, 255));
  ImGui::SameLine();
  ImGui::Text("%d-%d @ %g fps", first, last, t.fps());
}

}  // namespace squashpose::viewer
