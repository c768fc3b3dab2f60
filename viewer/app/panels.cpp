#include "viewer/app/panels.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "scene/names.h"
#include "viewer/app/imgui_helpers.h"
#include "viewer/core/instance_edits.h"

namespace squashpose::viewer {

namespace {

constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;

ImU32 seriesColour(int i, float alpha = 1.0f) {
  static const float kColours[][3] = {{0.95f, 0.45f, 0.35f}, {0.35f, 0.75f, 1.00f}, {0.55f, 0.90f, 0.40f},
                                      {1.00f, 0.80f, 0.30f}, {0.80f, 0.55f, 1.00f}, {0.30f, 0.90f, 0.85f},
                                      {1.00f, 0.55f, 0.80f}, {0.75f, 0.75f, 0.75f}};
  const float* c = kColours[i % 8];
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], alpha));
}

bool hasSculptedInstances(const scene::Layer& l) {
  for (const auto& i : l.instances)
    if (i.kind != scene::InstanceShape::Null) return true;
  return false;
}

}  // namespace

std::string Panels::takeOpenRequest() {
  std::string s;
  std::swap(s, openRequest_);
  return s;
}

bool Panels::requestClose(const Session& session) {
  if (closeConfirmed_) return true;
  return unsaved_.request(session, {DiscardingAction::Kind::Quit, {}});
}

void Panels::requestSaveAs(const Session& session) {
  saveAsDialog_ = true;
  std::snprintf(pathBuffer_, sizeof pathBuffer_, "%s", session.scene().path.c_str());
}

void Panels::requestOpen(const Session& session, const std::string& path) {
  // Opening another scene, or the same one again, throws the edits away too.
  if (unsaved_.request(session, {DiscardingAction::Kind::Open, path})) openRequest_ = path;
}

bool Panels::cancelQuestion(Session& session) {
  if (!unsaved_.asking()) return false;
  unsaved_.answer(session, UnsavedChangesGuard::Answer::Cancel);
  return true;
}

void Panels::carryOut(const std::optional<DiscardingAction>& action) {
  if (!action) return;
  if (action->kind == DiscardingAction::Kind::Quit)
    closeConfirmed_ = true;
  else
    openRequest_ = action->path;
}

void Panels::draw(Session& s, Controller& c, ViewOptions& v, OrbitCamera& cam, const FrameStats& stats,
                  const Viewport& viewport, const Viewport& right, bool showUi) {
  camera_ = &cam;
  if (showUi) {
    menuBar(s, c, v, cam);
    sidebar(s, c, v);
    bottomPanel(s, stats);
    if (v.itemPanel && s.hasScene()) item_.draw(s, viewport, hooks_);
  }
  overlays(s, c, v, stats, viewport, right);
  dialogs(s);
}

// ------------------------------------------------------------------ menu

void Panels::menuBar(Session& s, Controller& c, ViewOptions& v, OrbitCamera&) {
  if (!ImGui::BeginMainMenuBar()) return;
  menuHeight_ = ImGui::GetWindowSize().y;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New from cage...", nullptr)) {
      newDialog_ = true;
      pathBuffer_[0] = '\0';
    }
    if (ImGui::MenuItem("Open...", nullptr)) {
      openDialog_ = true;
      std::snprintf(pathBuffer_, sizeof pathBuffer_, "%s", s.scene().path.c_str());
    }
    if (ImGui::MenuItem("Save", "Ctrl+S", false, s.hasScene())) c.saveRequested = true;
    if (ImGui::MenuItem("Save As...", nullptr, false, s.hasScene())) requestSaveAs(s);
    if (ImGui::MenuItem("Reload from disk", nullptr, false, s.hasScene() && !s.scene().path.empty() && !s.untitled()))
      requestOpen(s, s.scene().path);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestClose(s);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, s.canUndo())) s.undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, s.canRedo())) s.redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Store pose instance", "I", false, s.hasScene())) s.storeInstance();
    if (ImGui::MenuItem("Null pose instance", "Shift+I", false, s.hasScene())) s.storeNullInstance();
    ImGui::Separator();
    if (ImGui::MenuItem("Select all", "A", false, s.hasScene())) s.changeSelection([](Selection& x) { x.selectAll(); });
    if (ImGui::MenuItem("Select none", "Alt+A", false, s.hasScene())) s.changeSelection([](Selection& x) { x.clear(); });
    if (ImGui::MenuItem("Reset selection to original", nullptr, false, s.hasScene() && !s.selection().empty()))
      s.resetSelectionToOriginal();
    if (ImGui::MenuItem("Proportional editing", "O", s.proportional().enabled)) s.proportional().enabled = !s.proportional().enabled;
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
  if (s.hasScene()) {
    const std::string title = (s.scene().path.empty() ? std::string("(unsaved scene)") : s.scene().path) +
                              (s.modified() ? "  *" : "");
    ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 16);
    ImGui::TextDisabled("%s", title.c_str());
  }
  ImGui::EndMainMenuBar();
}

// --------------------------------------------------------------- sidebar

void Panels::sidebar(Session& s, Controller& c, ViewOptions& v) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0, menuHeight_));
  ImGui::SetNextWindowSize(ImVec2(kSidebarWidth, display.y - menuHeight_ - kBottomHeight));
  ImGui::Begin("Authoring", nullptr, kFixed);
  if (!s.hasScene()) {
    ImGui::TextWrapped("No scene open. File > Open a scene or a cage, File > New from cage, or drop a "
                       "scene (.json) or cage (.obj, .off, .ply) on the window.");
    ImGui::End();
    return;
  }
  displaySection(s, v);
  if (ImGui::CollapsingHeader("Sculpt", ImGuiTreeNodeFlags_DefaultOpen)) sculptSection(s);
  layers_.draw(s, hooks_);
  channels_.draw(s, hooks_);
  if (ImGui::CollapsingHeader("Instances", ImGuiTreeNodeFlags_DefaultOpen)) instancesSection(s, c);
  if (ImGui::CollapsingHeader("Pose space", ImGuiTreeNodeFlags_DefaultOpen)) poseSpaceSection(s);
  if (ImGui::CollapsingHeader("Carrier")) carrierSection(s);
  ImGui::End();
}

// The pivot S and R turn about, and the 3D cursor (Blender's pivot point menu).
void Panels::sculptSection(Session& s) {
  Session::PivotSettings& pivot = s.pivot();
  const bool choosing = ImGui::BeginCombo("pivot", pivotModeName(pivot.mode).c_str());
  noteWidget(hooks_, "pivot");
  if (choosing) {
    for (const auto& [mode, name] : pivotModeNames()) {
      if (ImGui::Selectable(name.c_str(), mode == pivot.mode)) pivot.mode = mode;
      std::string hook = "pivot." + name;
      std::replace(hook.begin(), hook.end(), ' ', '-');
      noteWidget(hooks_, hook);
    }
    ImGui::EndCombo();
  }
  if (pivot.mode == PivotMode::Ground)
    ImGui::TextDisabled("the selection's lowest point: a squash keeps its feet down");
  if (pivot.mode == PivotMode::Cursor) {
    double cursor[3] = {pivot.cursor.x(), pivot.cursor.y(), pivot.cursor.z()};
    if (ImGui::InputScalarN("cursor", ImGuiDataType_Double, cursor, 3, nullptr, nullptr, "%.4f"))
      pivot.cursor = Eigen::Vector3d(cursor[0], cursor[1], cursor[2]);
    if (ImGui::Button("cursor to selection") && !s.selection().empty())
      pivot.cursor = selectionCentre(s.selection(), s.carrierWorld());
  }
  // Where the sculpt of a new instance starts (a frame without one).
  int start = static_cast<int>(s.sculptStart());
  const char* starts[] = {"current blend", "original"};
  ImGui::SetNextItemWidth(140);
  if (ImGui::Combo("new instance from", &start, starts, 2)) s.setSculptStart(static_cast<Session::SculptStart>(start));
  noteWidget(hooks_, "start");
  helpMarker("At a frame without an instance of the layer, the first move (or I) starts from what the "
             "layer's instances blend to there, or from the original shape (no delta). The frame "
             "shows the blend until then.");
}

// While playing or scrubbing: skip frames to keep time, or show a lower level.
void Panels::motionPolicyRow(Session& s) {
  const DisplaySettings& d = s.display();
  ImGui::SetNextItemWidth(120);
  if (ImGui::BeginCombo("while playing", std::string(nameOf(kMotionPolicyNames, d.whileMoving)).c_str())) {
    for (const auto& row : kMotionPolicyNames)
      if (ImGui::Selectable(std::string(row.name).c_str(), row.value == d.whileMoving))
        s.setMotionPolicy(row.value, d.movingLevel);
    ImGui::EndCombo();
  }
  if (d.whileMoving != MotionPolicy::LowerLevel) return;
  ImGui::SameLine();
  int level = d.movingLevel;
  ImGui::SetNextItemWidth(90);
  if (ImGui::SliderInt("moving level", &level, 0, std::max(0, d.level - 1))) s.setMotionPolicy(d.whileMoving, level);
}

void Panels::displaySection(Session& s, ViewOptions& v) {
  if (!ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) return;
  DisplaySettings d = s.display();
  ImGui::SetNextItemWidth(120);
  if (ImGui::SliderInt("level", &d.level, 0, 5)) s.setDisplay(d);
  ImGui::SameLine();
  if (ImGui::Checkbox("limit surface", &d.limit)) s.setDisplay(d);
  motionPolicyRow(s);
  ImGui::Checkbox("surface", &v.surface);
  ImGui::SameLine();
  ImGui::Checkbox("wire", &v.surfaceWireframe);
  ImGui::SameLine();
  ImGui::Checkbox("cage", &v.cage);
  ImGui::SameLine();
  ImGui::Checkbox("grid", &v.grid);
  ImGui::Checkbox("path", &v.path);
  ImGui::SameLine();
  ImGui::Checkbox("ghosts", &v.ghosts);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::SliderInt("nearest", &v.ghostCount, 0, 10, v.ghostCount <= 0 ? "all" : "%d");
  helpMarker("Ghosts show the pose instances' sculpts at their frames (paper Fig. 5); only the k "
             "nearest in pose space to the current frame, so the view does not clutter.");
  int cmp = static_cast<int>(v.comparison);
  ImGui::RadioButton("with", &cmp, 0);
  ImGui::SameLine();
  ImGui::RadioButton("without", &cmp, 1);
  ImGui::SameLine();
  ImGui::RadioButton("side by side", &cmp, 2);
  v.comparison = static_cast<Comparison>(cmp);
  ImGui::SameLine();
  ImGui::Checkbox("x-ray", &v.xray);
}

void Panels::poseSpaceSection(Session& s) {
  trackerRow(s);
  featureRows(s);
  normalisationRows(s);
  sigmaLambdaRows(s);
}

// The tracker (origin, vertex, centroid) and "track selection".
void Panels::trackerRow(Session& s) {
  const int li = s.activeLayer();
  const scene::PoseSpaceSpec& ps = s.scene().layers[li].poseSpace;
  const auto edit = [&](const std::string& label, auto&& change) { s.editLayer(li, change, label); };
  // Tracker.
  scene::TrackerKind tracker = ps.tracker.kind;
  ImGui::SetNextItemWidth(110);
  if (tableCombo("tracker", scene::kTrackerNames, tracker)) {
    edit("tracker", [&](scene::Layer& x) {
      x.poseSpace.tracker.kind = tracker;
      if (tracker != scene::TrackerKind::Origin && x.poseSpace.tracker.vertices.empty())
        x.poseSpace.tracker.vertices = {0};
      if (tracker == scene::TrackerKind::Vertex) x.poseSpace.tracker.vertices.resize(1);
    });
  }
  if (ps.tracker.kind != scene::TrackerKind::Origin) {
    ImGui::SameLine();
    std::string verts;
    for (std::size_t i = 0; i < ps.tracker.vertices.size() && i < 6; ++i) {
      if (i) verts += ',';
      verts += std::to_string(ps.tracker.vertices[i]);
    }
    if (ps.tracker.vertices.size() > 6) verts += ",...";
    ImGui::TextDisabled("[%s]", verts.c_str());
  }
  if (!s.activeIsLattice() && !s.selection().empty()) {
    // Beside the vertex list when it fits in the sidebar, else on the next line.
    const float button = ImGui::CalcTextSize("track selection").x + 2 * ImGui::GetStyle().FramePadding.x;
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + button <= right) ImGui::SameLine();
    if (ImGui::SmallButton("track selection")) {
      const std::vector<int> sel = s.selection().indices();
      edit("track the selection", [&](scene::Layer& x) {
        x.poseSpace.tracker.kind = sel.size() == 1 ? scene::TrackerKind::Vertex : scene::TrackerKind::Centroid;
        x.poseSpace.tracker.vertices = sel;
      });
    }
  }
}

// One row per feature: its kind, X/Y/Z mask or channel, remove; then "+ feature".
void Panels::featureRows(Session& s) {
  const int li = s.activeLayer();
  const scene::PoseSpaceSpec& ps = s.scene().layers[li].poseSpace;
  const auto edit = [&](const std::string& label, auto&& change) { s.editLayer(li, change, label); };
  // Features with their X/Y/Z masks.
  int remove = -1;
  for (int f = 0; f < static_cast<int>(ps.features.size()); ++f) {
    const scene::Feature& feat = ps.features[f];
    ImGui::PushID(f);
    scene::FeatureKind kind = feat.kind;
    ImGui::SetNextItemWidth(110);
    if (tableCombo("##kind", scene::kFeatureKindNames, kind) && kind != feat.kind) {
      // A channel feature reads an existing channel, or a new one made for it.
      const auto& channels = s.scene().animation.channels;
      if (kind == scene::FeatureKind::Channel)
        s.readChannel(li, f, channels.empty() ? std::string() : channels.begin()->first);
      else
        edit("feature " + std::string(scene::featureKindName(kind)), [&](scene::Layer& x) {
          x.poseSpace.features[f].kind = kind;
          x.poseSpace.features[f].channel.clear();
        });
      // The edit may have replaced the layers `feat` points into: the rest next frame.
      ImGui::PopID();
      return;
    }
    if (scene::featureTakesMask(feat.kind)) {
      static const char* axes[] = {"X", "Y", "Z"};
      for (int a = 0; a < 3; ++a) {
        ImGui::SameLine();
        bool on = feat.mask[a];
        if (ImGui::Checkbox(axes[a], &on)) {
          std::array<bool, 3> m = feat.mask;
          m[a] = on;
          if (!m[0] && !m[1] && !m[2]) {
            s.clearError();
          } else {
            edit(std::string(scene::featureKindName(feat.kind)) + " mask", [&](scene::Layer& x) { x.poseSpace.features[f].mask = m; });
          }
        }
      }
    } else if (feat.kind == scene::FeatureKind::Channel) {
      ImGui::SameLine();
      ImGui::SetNextItemWidth(110);
      if (ImGui::BeginCombo("##channel", feat.channel.c_str())) {
        std::string chosen;
        bool fresh = false;
        for (const auto& [name, curve] : s.scene().animation.channels)
          if (ImGui::Selectable(name.c_str(), name == feat.channel)) chosen = name;
        if (ImGui::Selectable("+ new channel")) fresh = true;
        ImGui::EndCombo();
        if ((!chosen.empty() && chosen != feat.channel) || fresh) {
          s.readChannel(li, f, fresh ? std::string() : chosen);
          ImGui::PopID();
          return;  // as above
        }
      }
    }
    if (ps.features.size() > 1) {
      ImGui::SameLine();
      if (ImGui::SmallButton("x")) remove = f;
    }
    ImGui::PopID();
  }
  if (remove >= 0)
    edit("remove a feature", [&](scene::Layer& x) { x.poseSpace.features.erase(x.poseSpace.features.begin() + remove); });
  if (ImGui::SmallButton("+ feature"))
    edit("add a feature", [&](scene::Layer& x) {
      scene::Feature f;
      f.kind = scene::FeatureKind::Speed;
      x.poseSpace.features.push_back(f);
    });
}

// The normalisation, and each dimension's scale (editable when explicit).
// Where each sculpt comes back by itself, with one click to stop it at a
// span's peak frame (a null instance there), as the diagnostics suggest.
void Panels::recurrenceRows(Session& s, const deformer::LayerDiagnostics& diag) {
  if (diag.recurrences.empty()) return;
  ImGui::TextDisabled("comes back (sculpts' weight >= 0.5):");
  int id = 0, nullAt = -1;
  for (const deformer::Recurrence& r : diag.recurrences)
    for (const deformer::FrameSpan& span : r.spans) {
      ImGui::PushID(5000 + id++);
      ImGui::BulletText("%s at %d..%d (%.2f at %d)", r.name.c_str(), span.first, span.last, span.peakWeight,
                        span.peakFrame);
      ImGui::SameLine();
      if (ImGui::SmallButton("null here")) nullAt = span.peakFrame;
      ImGui::PopID();
    }
  // After the loop: storing re-solves the layer, which replaces `diag`.
  if (nullAt >= 0 && s.setFrame(nullAt)) s.storeNullInstance();
}

void Panels::normalisationRows(Session& s) {
  const int li = s.activeLayer();
  const scene::PoseSpaceSpec& ps = s.scene().layers[li].poseSpace;
  const auto edit = [&](const std::string& label, auto&& change) { s.editLayer(li, change, label); };
  // How velocity is taken (and so speed and direction), in scene::VelocityDifference's order.
  int difference = static_cast<int>(ps.difference);
  const char* differences[] = {"central", "backward (arriving)", "forward (leaving)"};
  ImGui::SetNextItemWidth(160);
  if (ImGui::Combo("velocity", &difference, differences, 3))
    edit(std::string("velocity ") + differences[difference], [&](scene::Layer& x) {
      x.poseSpace.difference = static_cast<scene::VelocityDifference>(difference);
    });
  // Normalisation, in scene::Normalisation's order.
  int norm = static_cast<int>(ps.normalisation);
  const char* norms[] = {"standard deviation", "none", "explicit scales", "instance spread"};
  ImGui::SetNextItemWidth(160);
  if (ImGui::Combo("normalise", &norm, norms, 4)) {
    const deformer::PoseSpaceInfo& info = s.rig().poseSpace(li);
    edit(std::string("normalise by ") + norms[norm], [&](scene::Layer& x) {
      x.poseSpace.normalisation = static_cast<scene::Normalisation>(norm);
      if (norm == 2) x.poseSpace.scales.assign(info.scales.data(), info.scales.data() + info.scales.size());
    });
  }
  const deformer::PoseSpaceInfo& info = s.rig().poseSpace(li);
  for (int d = 0; d < static_cast<int>(info.dimensionNames.size()); ++d) {
    ImGui::PushID(1000 + d);
    if (ps.normalisation == scene::Normalisation::Explicit && d < static_cast<int>(ps.scales.size())) {
      float scale = static_cast<float>(ps.scales[d]);
      ImGui::SetNextItemWidth(110);
      if (ImGui::DragFloat(info.dimensionNames[d].c_str(), &scale, 0.005f, 1e-4f, 1e4f, "%.4g", ImGuiSliderFlags_Logarithmic))
        edit("scale of " + info.dimensionNames[d], [&](scene::Layer& x) { x.poseSpace.scales[d] = scale; });
      if (ImGui::IsItemActivated()) s.beginContinuousEdit("scale of " + info.dimensionNames[d]);
      if (ImGui::IsItemDeactivated()) s.endContinuousEdit();
    } else {
      ImGui::TextDisabled("  %s / %.4g", info.dimensionNames[d].c_str(), info.scales[d]);
    }
    ImGui::PopID();
  }
}

// σ with the suggestion marked on its slider, λ, the condition and the warnings.
void Panels::sigmaLambdaRows(Session& s) {
  const int li = s.activeLayer();
  const scene::Layer& layer = s.scene().layers[li];
  const auto edit = [&](const std::string& label, auto&& change) { s.editLayer(li, change, label); };
  // σ with the suggested value marked on the slider, λ.
  const deformer::LayerDiagnostics& diag = s.rig().diagnostics(li);
  float sigma = static_cast<float>(diag.sigma);
  const float lo = 0.05f, hi = 10.0f;
  ImGui::SetNextItemWidth(220);
  const bool changed = ImGui::SliderFloat("sigma", &sigma, lo, hi, "%.3f", ImGuiSliderFlags_Logarithmic);
  const ImVec2 smin = ImGui::GetItemRectMin(), smax = ImGui::GetItemRectMax();
  if (ImGui::IsItemActivated()) s.beginContinuousEdit("sigma");
  if (changed) edit("sigma", [&](scene::Layer& x) { x.sigma = sigma; });
  if (ImGui::IsItemDeactivated()) s.endContinuousEdit();
  if (diag.suggestedSigma > 0) {
    // Where the suggestion sits on the logarithmic slider (the widget's own mapping).
    const float w = smax.x - smin.x - ImGui::GetStyle().GrabMinSize;
    const float t = std::clamp(static_cast<float>(std::log(diag.suggestedSigma / lo) / std::log(hi / lo)), 0.0f, 1.0f);
    const float x = smin.x + ImGui::GetStyle().GrabMinSize * 0.5f + t * w;
    ImGui::GetWindowDrawList()->AddTriangleFilled(ImVec2(x - 4, smax.y + 5), ImVec2(x + 4, smax.y + 5), ImVec2(x, smax.y - 1),
                                                  IM_COL32(120, 230, 140, 255));
  }
  char sugg[64];
  std::snprintf(sugg, sizeof sugg, "use suggested %.3g", diag.suggestedSigma);
  if (ImGui::SmallButton(sugg)) edit("sigma suggested", [&](scene::Layer& x) { x.sigma.reset(); });
  if (!layer.sigma) {
    ImGui::SameLine();
    ImGui::TextDisabled("(following it)");
    // Following the suggestion, σ moves whenever an instance is added; locking
    // it keeps the falloff of the instances already made.
    char lock[64];
    std::snprintf(lock, sizeof lock, "lock sigma at %.3g", diag.sigma);
    if (ImGui::SmallButton(lock)) edit("lock sigma", [&](scene::Layer& x) { x.sigma = diag.sigma; });
    noteWidget(hooks_, "sigma.lock");
  }
  const std::string mode = scene::weightModeName(layer.weights);
  ImGui::SetNextItemWidth(200);
  if (ImGui::BeginCombo("weights", mode.c_str())) {
    for (const auto& row : scene::kWeightModeNames) {
      const std::string name(row.name);
      const scene::WeightMode value = row.value;
      if (ImGui::Selectable(name.c_str(), value == layer.weights))
        edit("weights " + name, [value](scene::Layer& x) { x.weights = value; });
    }
    ImGui::EndCombo();
  }
  helpMarker("exact: the paper's interpolation, which can go below 0 (a sculpt inverted) or above 1; "
             "clamped: each weight kept in [0, 1]; normalised: negatives cut, then divided by "
             "max(1, sum).");
  ImGui::TextDisabled("weights over the shot %.3g .. %.3g", diag.weightMin, diag.weightMax);
  if (layer.weights == scene::WeightMode::Exact && !diag.overshoots.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1.0f, 0.78f, 0.35f, 1.0f), "(beyond what was sculpted)");
    ImGui::TextWrapped("%s", deformer::overshootWarning(diag, layer.weights).c_str());
  }
  float lambda = static_cast<float>(layer.lambda);
  ImGui::SetNextItemWidth(200);
  const bool lchanged = ImGui::DragFloat("lambda", &lambda, 0.001f, 0.0f, 10.0f, "%.4f");
  if (ImGui::IsItemActivated()) s.beginContinuousEdit("lambda");
  if (lchanged) edit("lambda", [&](scene::Layer& x) { x.lambda = std::max(0.0f, lambda); });
  if (ImGui::IsItemDeactivated()) s.endContinuousEdit();
  helpMarker("lambda > 0 regularises the RBF solve: instances are then approximated, not matched, "
             "which tames overshoot between instances with nearly the same pose.");
  ImGui::TextDisabled("condition ~%.3g (warnings: under Layers)", diag.conditionEstimate);
  recurrenceRows(s, s.rig().diagnostics(li));  // last: its button re-solves the layer
}

void Panels::carrierSection(Session& s) {
  const int li = s.activeLayer();
  const scene::Layer& layer = s.scene().layers[li];
  const bool locked = hasSculptedInstances(layer);
  if (locked) {
    ImGui::TextWrapped("The sculpted instances' deltas belong to this carrier; remove them, or add a "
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
    s.editLayer(li, [&](scene::Layer& x) { x.carrier = static_cast<scene::CarrierKind>(carrier); },
                carrier ? "lattice carrier" : "cage carrier");
  if (layer.carrier == scene::CarrierKind::Lattice) {
    int pts[3] = {layer.lattice.points[0], layer.lattice.points[1], layer.lattice.points[2]};
    ImGui::SetNextItemWidth(160);
    if (ImGui::InputInt3("points", pts, ImGuiInputTextFlags_EnterReturnsTrue))
      s.editLayer(li, [&](scene::Layer& x) { x.lattice.points = {pts[0], pts[1], pts[2]}; }, "lattice divisions");
    float padding = static_cast<float>(layer.lattice.padding);
    ImGui::SetNextItemWidth(160);
    if (ImGui::InputFloat("padding", &padding, 0.01f, 0.1f, "%.3f", ImGuiInputTextFlags_EnterReturnsTrue))
      s.editLayer(li, [&](scene::Layer& x) { x.lattice.padding = padding; }, "lattice padding");
    scene::LatticeBasis basis = layer.lattice.basis;
    ImGui::SetNextItemWidth(160);
    if (tableCombo("basis", scene::kLatticeBasisNames, basis))
      s.editLayer(li, [&](scene::Layer& x) { x.lattice.basis = basis; },
                  "lattice basis");
  }
  if (locked) ImGui::EndDisabled();
}

void Panels::instancesSection(Session& s, Controller& c) {
  const int li = s.activeLayer();
  const scene::Layer& layer = s.scene().layers[li];
  // α of each enabled instance at this frame, by scene index.
  std::vector<double> alpha(layer.instances.size(), 0.0);
  Eigen::VectorXd a(s.rig().instanceCount(li));
  s.rig().alphas(li, s.frame(), a);
  for (int i = 0; i < a.size(); ++i) alpha[s.rig().instanceSceneIndex(li, i)] = a[i];

  if (ImGui::BeginTable("instances", 5, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingFixedFit)) {
    ImGui::TableSetupColumn("on");
    ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("frame");
    ImGui::TableSetupColumn("shape");
    ImGui::TableSetupColumn("alpha");
    ImGui::TableHeadersRow();
    for (int i = 0; i < static_cast<int>(layer.instances.size()); ++i) {
      const scene::PoseInstance& inst = layer.instances[i];
      ImGui::PushID(i);
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      bool on = inst.enabled;
      if (ImGui::Checkbox("##on", &on)) s.setInstanceEnabled(i, on);
      ImGui::TableNextColumn();
      const bool here = inst.frame == s.frame();
      if (ImGui::Selectable(inst.name.c_str(), c.chosenInstance == i || (c.chosenInstance < 0 && here),
                            ImGuiSelectableFlags_AllowDoubleClick)) {
        c.chosenInstance = i;
        if (ImGui::IsMouseDoubleClicked(0)) s.setFrame(inst.frame);
        renameFor_ = -1;
      }
      ImGui::TableNextColumn();
      ImGui::Text("%d", inst.frame);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(nameOf(scene::kInstanceShapeNames, inst.kind).data());
      ImGui::TableNextColumn();
      if (inst.enabled)
        ImGui::Text("%.3f", std::abs(alpha[i]) < 5e-4 ? 0.0 : alpha[i]);  // no "-0.000"
      else
        ImGui::TextDisabled("-");
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  ImGui::TextDisabled("I store · Shift+I null · Delete remove · double-click go to");

  const int chosen = c.chosenInstance >= 0 && c.chosenInstance < static_cast<int>(layer.instances.size())
                         ? c.chosenInstance : instanceAtFrame(layer, s.frame());
  if (chosen < 0) return;
  const scene::PoseInstance& inst = layer.instances[chosen];
  ImGui::Separator();
  if (renameFor_ != chosen) {
    std::snprintf(renameBuffer_, sizeof renameBuffer_, "%s", inst.name.c_str());
    renameFor_ = chosen;
  }
  ImGui::SetNextItemWidth(170);
  if (ImGui::InputText("name", renameBuffer_, sizeof renameBuffer_, ImGuiInputTextFlags_EnterReturnsTrue))
    if (!s.renameInstance(chosen, renameBuffer_)) renameFor_ = -1;
  int frame = inst.frame;
  ImGui::SetNextItemWidth(170);
  if (ImGui::InputInt("frame", &frame, 1, 10, ImGuiInputTextFlags_EnterReturnsTrue)) s.retimeInstance(chosen, frame);
  if (ImGui::Button("go to")) s.setFrame(inst.frame);
  ImGui::SameLine();
  if (ImGui::Button("make null")) {
    const int back = s.frame();
    s.setFrame(inst.frame);
    s.storeNullInstance();
    s.setFrame(back);
  }
  ImGui::SameLine();
  if (ImGui::Button("delete")) {
    s.removeInstance(chosen);
    c.chosenInstance = -1;
  }
}

// ------------------------------------------------------ plot and timeline

void Panels::bottomPanel(Session& s, const FrameStats&) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0, display.y - kBottomHeight));
  ImGui::SetNextWindowSize(ImVec2(display.x, kBottomHeight));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 6));
  ImGui::Begin("Pose space over time", nullptr, kFixed | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoTitleBar);
  ImGui::PopStyleVar();
  if (s.hasScene()) {
    plot(s, kBottomHeight - 62);
    timeline(s);
  }
  ImGui::End();
}

void Panels::plot(Session& s, float height) {
  const PosePlotData& data = s.posePlot();
  const std::vector<double>& volume = s.volumeCurve();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x;
  const ImVec2 p1(p0.x + width, p0.y + height);
  // The timeline under the plot uses these same two ends (one x scale for both).
  const float x0 = p0.x + kFrameAxisLeft, x1 = p1.x - kFrameAxisRight;
  frameAxis_ = {x0, x1};
  const int first = s.timeline().first(), last = s.timeline().last();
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
      channelCurve(s, dl, x0, x1, top, bottom);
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
          if (pts.size() > 1) dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(240, 200, 120, 255), 0, 1.5f);
          pts.clear();
          continue;
        }
        pts.emplace_back(xOf(first + i), yOf(volume[i], lo, hi));
      }
      if (pts.size() > 1) dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(240, 200, 120, 255), 0, 1.5f);
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * s.output().volumeRatio);
      dl->AddText(ImVec2(p0.x + 8, top + 16), IM_COL32(240, 200, 120, 255), buf);
    }
  }
  // Instance markers across the lanes, with their names.
  for (int n = 0; n < static_cast<int>(data.instanceFrames.size()); ++n) {
    const float x = xOf(data.instanceFrames[n]);
    dl->AddLine(ImVec2(x, p0.y + 4), ImVec2(x, p1.y - 4), seriesColour(n + 3, 0.55f), 1.0f);
    // Staggered, so the names of neighbouring instances do not overprint.
    dl->AddText(ImVec2(x + 3, p0.y + 4 + laneH + 2 + 13.0f * (n % 3)), seriesColour(n + 3, 0.9f), data.instanceNames[n].c_str());
  }
  // Current-frame cursor.
  const float cx = xOf(s.frame());
  dl->AddLine(ImVec2(cx, p0.y + 2), ImVec2(cx, p1.y - 2), IM_COL32(90, 160, 255, 255), 2.0f);

  // Click or drag to jump.
  ImGui::SetCursorScreenPos(ImVec2(x0, p0.y));
  ImGui::InvisibleButton("plot", ImVec2(std::max(1.0f, x1 - x0), height));
  if (ImGui::IsItemActive() || ImGui::IsItemClicked()) {
    const float mx = ImGui::GetIO().MousePos.x;
    const int f = static_cast<int>(std::lround(first + (mx - x0) / std::max(1.0f, x1 - x0) * (last - first)));
    s.setFrame(f);
  }
  if (ImGui::IsItemHovered()) {
    const float mx = ImGui::GetIO().MousePos.x;
    const int f = std::clamp(static_cast<int>(std::lround(first + (mx - x0) / std::max(1.0f, x1 - x0) * (last - first))), first, last);
    ImGui::BeginTooltip();
    ImGui::Text("frame %d", f);
    const int i = f - first;
    for (int d = 0; d < data.normalised.cols(); ++d)
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(seriesColour(d)), "%s %.3f", data.dimensionNames[d].c_str(), data.normalised(i, d));
    for (int n = 0; n < data.alphas.cols(); ++n)
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(seriesColour(n + 3)), "alpha %s %.3f", data.instanceNames[n].c_str(), data.alphas(i, n));
    if (i < static_cast<int>(volume.size()) && !std::isnan(volume[i])) ImGui::Text("volume %.2f%%", 100.0 * volume[i]);
    ImGui::EndTooltip();
  }
  ImGui::SetCursorScreenPos(ImVec2(p0.x, p1.y + 4));
}

// The channel chosen in the Channels panel, over the pose lane: its curve
// (dashed white, scaled to the lane as the dimensions are) and its keys.
void Panels::channelCurve(Session& s, ImDrawList* dl, float x0, float x1, float top, float bottom) {
  const std::string& name = channels_.selected();
  const std::vector<double> values = s.channelCurve(name);
  if (values.empty()) return;
  const int first = s.timeline().first(), last = s.timeline().last();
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
  for (const scene::ScalarKey& k : s.scene().animation.channels.at(name).keys)
    if (k.frame >= first && k.frame <= last) dl->AddCircleFilled(ImVec2(xOf(k.frame), yOf(k.value)), 3.5f, colour);
  dl->AddText(ImVec2(x1 - ImGui::CalcTextSize(name.c_str()).x - 70, top + 2), colour, ("channel " + name).c_str());
}

void Panels::timeline(Session& s) {
  Timeline& t = s.timeline();
  if (ImGui::Button(t.playing() ? "pause" : "play", ImVec2(60, 0))) t.togglePlay();
  ImGui::SameLine();
  int frame = s.frame();
  ImGui::SetNextItemWidth(70);
  if (ImGui::InputInt("##frame", &frame, 0, 0)) s.setFrame(frame);
  ImGui::SameLine();
  // The scrub bar: ticks, instance diamonds, the current frame; frames sit
  // exactly under the plot's (its ends are the plot's, inset by 6 pixels).
  ImDrawList* dl = ImGui::GetWindowDrawList();
  ImGui::SetCursorScreenPos(ImVec2(frameAxis_[0] - 6, ImGui::GetCursorScreenPos().y));
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float w = frameAxis_[1] - frameAxis_[0] + 12, h = ImGui::GetFrameHeight();
  const int first = t.first(), last = t.last();
  auto xOf = [&](double f) { return static_cast<float>(p0.x + 6 + (w - 12) * (f - first) / std::max(1, last - first)); };
  ImGui::InvisibleButton("scrub", ImVec2(std::max(1.0f, w), h));
  t.setScrubbing(ImGui::IsItemActive());
  if (ImGui::IsItemActive()) {
    const float mx = ImGui::GetIO().MousePos.x;
    s.setFrame(static_cast<int>(std::lround(first + (mx - p0.x - 6) / std::max(1.0f, w - 12) * (last - first))));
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
  for (const scene::PoseInstance& inst : s.scene().layers[s.activeLayer()].instances) {
    const float x = xOf(inst.frame), y = p0.y + h * 0.5f;
    const ImU32 c = !inst.enabled ? IM_COL32(100, 100, 105, 255)
                    : inst.kind == scene::InstanceShape::Null ? IM_COL32(190, 190, 200, 255)
                                                                 : IM_COL32(90, 240, 115, 255);
    dl->AddQuadFilled(ImVec2(x, y - 6), ImVec2(x + 5, y), ImVec2(x, y + 6), ImVec2(x - 5, y), c);
  }
  const float cx = xOf(s.frame());
  dl->AddRectFilled(ImVec2(cx - 1.5f, p0.y), ImVec2(cx + 1.5f, p0.y + h), IM_COL32(90, 160, 255, 255));
  ImGui::SameLine();
  ImGui::Text("%d-%d @ %g fps", first, last, t.fps());
}

// -------------------------------------------------------------- overlays

void Panels::overlays(Session& s, Controller& c, ViewOptions& v, const FrameStats& stats, const Viewport& vp,
                      const Viewport& right) {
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
      shadowText(ImVec2(static_cast<float>(vp.x + 24), static_cast<float>(vp.y + 44)), IM_COL32(255, 120, 110, 255), s.error());
    shadowText(ImVec2(static_cast<float>(vp.x + 24), static_cast<float>(vp.y + 70)), dim,
               "File > Open, or drop a scene file on the window.");
    return;
  }
  // Header: the layer, the frame, the tool.
  char head[256];
  std::snprintf(head, sizeof head, "frame %d   layer \"%s\"%s", s.frame(), s.scene().layers[s.activeLayer()].name.c_str(),
                s.activeIsLattice() ? " (lattice)" : "");
  shadowText(ImVec2(static_cast<float>(vp.x + 12), static_cast<float>(vp.y + 8)), text, head);
  const std::string hint = c.headerText();
  if (!hint.empty())
    shadowText(ImVec2(static_cast<float>(vp.x + 12), static_cast<float>(vp.y + 28)), IM_COL32(255, 200, 100, 255), hint);
  if (v.comparison == Comparison::SideBySide) {
    shadowText(ImVec2(static_cast<float>(vp.x + vp.width - 60), static_cast<float>(vp.y + 8)), dim, "with");
    shadowText(ImVec2(static_cast<float>(right.x + 12), static_cast<float>(right.y + 8)), dim, "without");
    dl->AddLine(ImVec2(static_cast<float>(right.x), static_cast<float>(right.y)),
                ImVec2(static_cast<float>(right.x), static_cast<float>(right.y + right.height)), IM_COL32(10, 10, 12, 255), 2.0f);
  } else if (v.comparison == Comparison::Without) {
    shadowText(ImVec2(static_cast<float>(vp.x + vp.width - 170), static_cast<float>(vp.y + 8)), IM_COL32(255, 200, 100, 255),
               "without deformation (W)");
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
  for (const std::string& w : s.warnings()) {
    (void)w;  // shown in the pose-space section; here only a hint that there are some
    // Above the message line, which sits over the stats line when they do not fit side by side.
    shadowText(ImVec2(static_cast<float>(vp.x + 12), static_cast<float>(vp.y + vp.height - 62)), IM_COL32(255, 200, 90, 255),
               "warnings: see Layers");
    break;
  }
  // Proportional editing: the radius around the selection, as Blender draws it.
  const TransformTool& tool = s.tool();
  if (tool.active() && tool.proportional().enabled) {
    const ScreenPoint centre = camera_->project(tool.centre(), vp);
    if (centre.inFront) {
      const double px = tool.proportional().radius / camera_->worldPerPixel(centre.depth, vp);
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
void Panels::statsLines(Session& s, const ViewOptions& v, const FrameStats& stats, const Viewport& vp,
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
  const std::vector<std::string> lines = wrapParts(statsParts(s, v, stats), "   ", rightEdge - left, textWidth);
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

// --------------------------------------------------------------- dialogs

// Asked before quitting, opening another scene or reloading this one.
void Panels::unsavedChangesDialog(Session& s) {
  if (unsaved_.asking() && !ImGui::IsPopupOpen("Unsaved changes")) ImGui::OpenPopup("Unsaved changes");
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  if (!unsaved_.asking()) {  // answered with Esc (cancelQuestion)
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  const std::string scene = s.scene().path.empty() ? "the scene" : s.scene().path;
  const DiscardingAction& action = unsaved_.pending();
  const std::string before = action.kind == DiscardingAction::Kind::Quit ? "closing"
                             : action.path == s.scene().path           ? "reloading it from disk"
                                                                       : "opening " + action.path;
  ImGui::Text("Save the changes to %s before %s?", scene.c_str(), before.c_str());
  std::optional<UnsavedChangesGuard::Answer> answer;
  if (ImGui::Button("Save", ImVec2(100, 0))) {
    if (s.untitled()) {
      // A scene from a bare cage has no file to save into: ask where, then
      // the artist repeats the action.
      unsaved_.answer(s, UnsavedChangesGuard::Answer::Cancel);
      ImGui::CloseCurrentPopup();
      ImGui::EndPopup();
      requestSaveAs(s);
      return;
    }
    answer = UnsavedChangesGuard::Answer::Save;
  }
  ImGui::SameLine();
  if (ImGui::Button("Don't save", ImVec2(100, 0))) answer = UnsavedChangesGuard::Answer::Discard;
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(100, 0))) answer = UnsavedChangesGuard::Answer::Cancel;
  if (answer) {
    carryOut(unsaved_.answer(s, *answer));
    if (!unsaved_.asking()) ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void Panels::dialogs(Session& s) {
  unsavedChangesDialog(s);
  // The three path dialogs: a scene or cage to open, a cage to start from, where to save.
  enum class PathDialog { Open, New, SaveAs };
  struct PathDialogText {
    PathDialog kind;
    const char* title;
    const char* action;
  };
  static constexpr PathDialogText kPathDialogs[] = {
      {PathDialog::Open, "Open scene or cage", "Open"},
      {PathDialog::New, "New scene from cage (.obj, .off, .ply)", "Create"},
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
        s.saveAs(pathBuffer_);
      else
        requestOpen(s, pathBuffer_);  // a cage opens as a new scene (Session::open)
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(100, 0))) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

}  // namespace squashpose::viewer
