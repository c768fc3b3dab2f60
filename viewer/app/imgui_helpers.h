#pragma once
// Small Dear ImGui pieces the panels share: the flags of the fixed windows, a
// combo over one of scene/names.h's tables (so a panel spells each name as the
// scene file does) and the "(?)" help marker.
#include <imgui.h>

#include <array>
#include <cstddef>

namespace squashpose::viewer {

/// The window's panels do not move, resize, collapse or remember anything.
inline constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                           ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;

// Table names are string literals: .data() ends in '\0'.
template <typename Row, std::size_t N>
bool tableCombo(const char* label, const std::array<Row, N>& table, decltype(Row::value)& value) {
  std::array<const char*, N> items{};
  int current = 0;
  for (std::size_t i = 0; i < N; ++i) {
    items[i] = table[i].name.data();
    if (table[i].value == value) current = static_cast<int>(i);
  }
  if (!ImGui::Combo(label, &current, items.data(), static_cast<int>(N))) return false;
  value = table[static_cast<std::size_t>(current)].value;
  return true;
}

inline void helpMarker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

}  // namespace squashpose::viewer
