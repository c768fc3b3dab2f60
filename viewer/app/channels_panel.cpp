#include "viewer/app/channels_panel.h"

#include <imgui.h>

#include <cstdio>

#include "scene/names.h"
#include "scene/scene_edits.h"
#include "viewer/app/imgui_helpers.h"

namespace squashpose::viewer {

namespace {

const scene::ScalarKey* keyAt(const scene::ScalarCurve& curve, int frame) {
  for (const scene::ScalarKey& k : curve.keys)
    if (k.frame == frame) return &k;
  return nullptr;
}

}  // namespace

void ChannelsPanel::draw(Document& doc, const FrameView& view, WidgetHooks* hooks) {
  const auto& channels = doc.scene().animation.channels;
  // The chosen channel stays chosen while it exists (renamed: see below).
  if (!channels.count(selected_)) selected_ = channels.empty() ? std::string() : channels.begin()->first;
  const bool open = ImGui::CollapsingHeader("Channels", ImGuiTreeNodeFlags_DefaultOpen);
  noteWidget(hooks, "channels");
  if (!open) return;
  channelRows(doc, hooks);
  if (ImGui::SmallButton("+ channel")) {
    std::snprintf(newName_, sizeof newName_, "%s", scene::unusedChannelName(doc.scene(), "channel").c_str());
    newValue_ = 0.0;
    newInterpolation_ = scene::kNewSceneInterpolation;
    ImGui::OpenPopup("New channel");
  }
  noteWidget(hooks, "channels.add");
  newChannelPopup(doc, view, hooks);
  if (!selected_.empty()) selectedChannel(doc, view, hooks);
}

void ChannelsPanel::channelRows(const Document& doc, WidgetHooks* hooks) {
  const auto& channels = doc.scene().animation.channels;
  if (channels.empty()) ImGui::TextDisabled("no channels: a channel feature reads one");
  int row = 0;
  for (const auto& [name, curve] : channels) {
    const std::string label = name + "  (" + std::to_string(curve.keys.size()) +
                              (curve.keys.size() == 1 ? " key, " : " keys, ") +
                              std::string(nameOf(scene::kInterpolationNames, curve.interpolation)) + ")";
    ImGui::PushID(row);
    if (ImGui::Selectable(label.c_str(), name == selected_)) selected_ = name;
    noteWidget(hooks, "channels.row." + std::to_string(row));
    ImGui::PopID();
    ++row;
  }
}

// The chosen channel: name, interpolation, the value at this frame with
// key / delete key, and delete.
void ChannelsPanel::selectedChannel(Document& doc, const FrameView& view, WidgetHooks* hooks) {
  // A copy: an edit below may replace the scene's channels while this is drawn.
  const scene::ScalarCurve curve = doc.scene().animation.channels.at(selected_);
  ImGui::Separator();
  if (renameFor_ != selected_) {
    std::snprintf(rename_, sizeof rename_, "%s", selected_.c_str());
    renameFor_ = selected_;
  }
  ImGui::SetNextItemWidth(170);
  if (ImGui::InputText("channel name", rename_, sizeof rename_,
                       ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll)) {
    const std::string to = rename_;
    if (doc.renameChannel(selected_, to)) selected_ = to;
    renameFor_.clear();  // refill from the (new or kept) name
  }
  noteWidget(hooks, "channels.name");
  scene::Interpolation interpolation = curve.interpolation;
  ImGui::SetNextItemWidth(170);
  if (tableCombo("interpolation", scene::kInterpolationNames, interpolation))
    doc.setChannelInterpolation(selected_, interpolation);
  noteWidget(hooks, "channels.interpolation");

  // The value here: the curve's, or what is being typed (Enter keys it).
  const std::vector<double> values = view.channelCurve(selected_);
  const int i = view.frame() - view.timeline().first();
  double value = i >= 0 && i < static_cast<int>(values.size()) ? values[static_cast<std::size_t>(i)] : 0.0;
  const scene::ScalarKey* key = keyAt(curve, view.frame());
  ImGui::SetNextItemWidth(120);
  char label[64];
  std::snprintf(label, sizeof label, "at frame %d%s###value", view.frame(), key ? " (key)" : "");
  if (ImGui::InputDouble(label, &value, 0.0, 0.0, "%.6g",
                         ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll))
    doc.keyChannel(selected_, view.frame(), value);
  noteWidget(hooks, "channels.value");
  if (ImGui::SmallButton("key")) doc.keyChannel(selected_, view.frame(), value);
  noteWidget(hooks, "channels.key");
  ImGui::SameLine();
  ImGui::BeginDisabled(!key || curve.keys.size() <= 1);
  if (ImGui::SmallButton("delete key")) doc.removeChannelKey(selected_, view.frame());
  noteWidget(hooks, "channels.unkey");
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::SmallButton("delete channel")) doc.removeChannel(selected_);  // refused while read: says by what
  noteWidget(hooks, "channels.remove");
  std::string frames;
  for (const scene::ScalarKey& k : curve.keys) {
    char f[32];
    std::snprintf(f, sizeof f, "%s%g", frames.empty() ? "" : ", ", k.frame);
    frames += f;
  }
  ImGui::TextDisabled("keys at %s", frames.c_str());
  const std::vector<std::string> readers = scene::channelReaders(doc.scene(), selected_);
  if (readers.empty()) ImGui::TextDisabled("no feature reads it yet (Pose space: + feature, channel)");
}

void ChannelsPanel::newChannelPopup(Document& doc, const FrameView& view, WidgetHooks* hooks) {
  if (!ImGui::BeginPopup("New channel")) return;
  ImGui::SetNextItemWidth(170);
  ImGui::InputText("name", newName_, sizeof newName_);
  noteWidget(hooks, "channels.new.name");
  ImGui::SetNextItemWidth(120);
  char label[48];
  std::snprintf(label, sizeof label, "value at frame %d", view.frame());
  ImGui::InputDouble(label, &newValue_, 0.0, 0.0, "%.6g", ImGuiInputTextFlags_AutoSelectAll);
  noteWidget(hooks, "channels.new.value");
  ImGui::SetNextItemWidth(170);
  tableCombo("interpolation", scene::kInterpolationNames, newInterpolation_);
  if (ImGui::Button("Create", ImVec2(100, 0))) {
    if (doc.addChannel(newName_, view.frame(), newValue_, newInterpolation_)) selected_ = newName_;
    ImGui::CloseCurrentPopup();
  }
  noteWidget(hooks, "channels.new.create");
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(100, 0))) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace squashpose::viewer
