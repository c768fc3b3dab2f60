#include "viewer/app/file_dialogs.h"

#include <imgui.h>

#include <cstdio>

namespace squashpose::viewer {

std::string FileDialogs::takeOpenRequest() {
  std::string s;
  std::swap(s, openRequest_);
  return s;
}

bool FileDialogs::requestClose(const Document& doc) {
  if (closeConfirmed_) return true;
  return unsaved_.request(doc, {DiscardingAction::Kind::Quit, {}});
}

void FileDialogs::requestSaveAs(const Document& doc) {
  saveAsDialog_ = true;
  std::snprintf(pathBuffer_, sizeof pathBuffer_, "%s", doc.scene().path.c_str());
}

void FileDialogs::requestOpen(const Document& doc, const std::string& path) {
  // Opening another scene, or the same one again, throws the edits away too.
  if (unsaved_.request(doc, {DiscardingAction::Kind::Open, path})) openRequest_ = path;
}

bool FileDialogs::cancelQuestion(Document& doc) {
  if (!unsaved_.asking()) return false;
  unsaved_.answer(doc, UnsavedChangesGuard::Answer::Cancel);
  return true;
}

void FileDialogs::carryOut(const std::optional<DiscardingAction>& action) {
  if (!action) return;
  if (action->kind == DiscardingAction::Kind::Quit)
    closeConfirmed_ = true;
  else
    openRequest_ = action->path;
}

void FileDialogs::askOpen(const std::string& path) {
  openDialog_ = true;
  std::snprintf(pathBuffer_, sizeof pathBuffer_, "%s", path.c_str());
}

void FileDialogs::askNew() {
  newDialog_ = true;
  pathBuffer_[0] = '\0';
}

// Asked before quitting, opening another scene or reloading this one.
void FileDialogs::unsavedChangesDialog(Document& doc) {
  if (unsaved_.asking() && !ImGui::IsPopupOpen("Unsaved changes")) ImGui::OpenPopup("Unsaved changes");
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  if (!unsaved_.asking()) {  // answered with Esc (cancelQuestion)
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  const std::string scene = doc.scene().path.empty() ? "the scene" : doc.scene().path;
  const DiscardingAction& action = unsaved_.pending();
  const std::string before = action.kind == DiscardingAction::Kind::Quit ? "closing"
                             : action.path == doc.scene().path           ? "reloading it from disk"
                                                                         : "opening " + action.path;
  ImGui::Text("Save the changes to %s before %s?", scene.c_str(), before.c_str());
  std::optional<UnsavedChangesGuard::Answer> answer;
  if (ImGui::Button("Save", ImVec2(100, 0))) {
    if (doc.untitled()) {
      // A scene from a bare cage has no file to save into: ask where, then
      // the artist repeats the action.
      unsaved_.answer(doc, UnsavedChangesGuard::Answer::Cancel);
      ImGui::CloseCurrentPopup();
      ImGui::EndPopup();
      requestSaveAs(doc);
      return;
    }
    answer = UnsavedChangesGuard::Answer::Save;
  }
  ImGui::SameLine();
  if (ImGui::Button("Don't save", ImVec2(100, 0))) answer = UnsavedChangesGuard::Answer::Discard;
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(100, 0))) answer = UnsavedChangesGuard::Answer::Cancel;
  if (answer) {
    carryOut(unsaved_.answer(doc, *answer));
    if (!unsaved_.asking()) ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void FileDialogs::draw(Document& doc) {
  unsavedChangesDialog(doc);
  // The three path dialogs: a scene or cage to open, a cage to start from, where to save.
  enum class PathDialog { Open, New, SaveAs };
  struct PathDialogText {
    PathDialog kind;
    const char* title;
    const char* action;
  };
  static constexpr PathDialogText kPathDialogs[] = {
      {PathDialog::Open, "Open scene or cage", "Open"},
      {PathDialog::New, "New scene from cage (.obj, .off, .ply, .gltf, .glb)", "Create"},
      {PathDialog::SaveAs, "Save scene as", "Save"}};
  for (const PathDialogText& d : kPathDialogs) {
    bool& requested = d.kind == PathDialog::Open ? openDialog_ : d.kind == PathDialog::New ? newDialog_ : saveAsDialog_;
    if (requested) ImGui::OpenPopup(d.title);
    requested = false;
  }
  for (const PathDialogText& d : kPathDialogs) {
    if (!ImGui::BeginPopupModal(d.title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) continue;
    ImGui::SetNextItemWidth(520);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ImGui::InputText("path", pathBuffer_, sizeof pathBuffer_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::Button(d.action, ImVec2(100, 0)) || enter) {
      if (d.kind == PathDialog::SaveAs)
        doc.saveAs(pathBuffer_);
      else
        requestOpen(doc, pathBuffer_);  // a cage opens as a new scene (Session::open)
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(100, 0))) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

}  // namespace squashpose::viewer
