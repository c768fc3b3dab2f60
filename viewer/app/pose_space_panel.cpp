#include "viewer/app/pose_space_panel.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "scene/names.h"
#include "viewer/app/imgui_helpers.h"

namespace squashpose::viewer {

void PoseSpacePanel::draw(Document& doc, Sculpt& sculpt, const FrameView& view, Status& status, WidgetHooks* hooks) {
  trackerRow(doc, sculpt, hooks);
  featureRows(doc, sculpt.activeLayer(), view.frame(), status);
  normalisationRows(doc, sculpt.activeLayer());
  sigmaLambdaRows(doc, sculpt.activeLayer(), hooks);
  recurrenceRows(doc, sculpt);  // last: its button re-solves the layer
}

// Where each sculpt comes back by itself, with one click to stop it at a
// span's peak frame (a null instance there), as the diagnostics suggest.
void PoseSpacePanel::recurrenceRows(const Document& doc, Sculpt& sculpt) {
  const deformer::LayerDiagnostics& diag = doc.rig().diagnostics(sculpt.activeLayer());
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
  if (nullAt >= 0 && sculpt.setFrame(nullAt)) sculpt.storeNullInstance();
}

namespace {

// The joints of a glTF scene's skin, in the skin's order; none for another cage.
std::vector<std::string> jointNames(const scene::Scene& scene) {
  std::vector<std::string> names;
  if (const auto& character = scene.animation.gltf.character)
    for (int node : character->jointNodes) names.push_back(character->nodes[static_cast<std::size_t>(node)].name);
  return names;
}

}  // namespace

// The tracker (origin, vertex, centroid, a glTF skin's joint) and "track selection".
void PoseSpacePanel::trackerRow(Document& doc, const Sculpt& sculpt, WidgetHooks* hooks) {
  const int li = sculpt.activeLayer();
  const scene::PoseSpaceSpec& ps = doc.scene().layers[li].poseSpace;
  const auto edit = [&](const std::string& label, auto&& change) { doc.editLayer(li, change, label); };
  // Tracker.
  scene::TrackerKind tracker = ps.tracker.kind;
  ImGui::SetNextItemWidth(110);
  const std::vector<std::string> joints = jointNames(doc.scene());
  if (tableCombo("tracker", scene::kTrackerNames, tracker)) {
    edit("tracker", [&](scene::Layer& x) {
      x.poseSpace.tracker.kind = tracker;
      if (tracker == scene::TrackerKind::Joint) {
        // The skin's first joint to start from (a scene without a skin refuses it, saying why).
        if (x.poseSpace.tracker.joint.empty() && !joints.empty()) x.poseSpace.tracker.joint = joints.front();
        x.poseSpace.tracker.vertices.clear();
        return;
      }
      if (tracker != scene::TrackerKind::Origin && x.poseSpace.tracker.vertices.empty())
        x.poseSpace.tracker.vertices = {0};
      if (tracker == scene::TrackerKind::Vertex) x.poseSpace.tracker.vertices.resize(1);
    });
  }
  if (ps.tracker.kind == scene::TrackerKind::Joint) {
    // The skin's joints by name, as `{"joint": "NAME"}` names them.
    ImGui::SameLine();
    ImGui::SetNextItemWidth(140);
    const bool open = ImGui::BeginCombo("##joint", ps.tracker.joint.c_str());
    noteWidget(hooks, "tracker.joint");
    if (open) {
      std::string chosen;
      for (const std::string& name : joints) {
        if (ImGui::Selectable(name.c_str(), name == ps.tracker.joint)) chosen = name;
        noteWidget(hooks, "tracker.joint." + name);
      }
      ImGui::EndCombo();
      if (!chosen.empty() && chosen != ps.tracker.joint)
        edit("track joint " + chosen, [&](scene::Layer& x) { x.poseSpace.tracker.joint = chosen; });
    }
  } else if (ps.tracker.kind != scene::TrackerKind::Origin) {
    ImGui::SameLine();
    std::string verts;
    for (std::size_t i = 0; i < ps.tracker.vertices.size() && i < 6; ++i) {
      if (i) verts += ',';
      verts += std::to_string(ps.tracker.vertices[i]);
    }
    if (ps.tracker.vertices.size() > 6) verts += ",...";
    ImGui::TextDisabled("[%s]", verts.c_str());
  }
  if (!sculpt.activeIsLattice() && !sculpt.selection().empty()) {
    // Beside the vertex list when it fits in the sidebar, else on the next line.
    const float button = ImGui::CalcTextSize("track selection").x + 2 * ImGui::GetStyle().FramePadding.x;
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + button <= right) ImGui::SameLine();
    if (ImGui::SmallButton("track selection")) {
      const std::vector<int> sel = sculpt.selection().indices();
      edit("track the selection", [&](scene::Layer& x) {
        x.poseSpace.tracker.kind = sel.size() == 1 ? scene::TrackerKind::Vertex : scene::TrackerKind::Centroid;
        x.poseSpace.tracker.vertices = sel;
      });
    }
  }
}

// One row per feature: its kind, X/Y/Z mask or channel, remove; then "+ feature".
void PoseSpacePanel::featureRows(Document& doc, int li, int frame, Status& status) {
  const scene::PoseSpaceSpec& ps = doc.scene().layers[li].poseSpace;
  const auto edit = [&](const std::string& label, auto&& change) { doc.editLayer(li, change, label); };
  // Features with their X/Y/Z masks.
  int remove = -1;
  for (int f = 0; f < static_cast<int>(ps.features.size()); ++f) {
    const scene::Feature& feat = ps.features[f];
    ImGui::PushID(f);
    scene::FeatureKind kind = feat.kind;
    ImGui::SetNextItemWidth(110);
    if (tableCombo("##kind", scene::kFeatureKindNames, kind) && kind != feat.kind) {
      // A channel feature reads an existing channel, or a new one made for it.
      const auto& channels = doc.scene().animation.channels;
      if (kind == scene::FeatureKind::Channel)
        doc.readChannel(li, f, channels.empty() ? std::string() : channels.begin()->first, frame);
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
            status.error.clear();
          } else {
            edit(std::string(scene::featureKindName(feat.kind)) + " mask",
                 [&](scene::Layer& x) { x.poseSpace.features[f].mask = m; });
          }
        }
      }
    } else if (feat.kind == scene::FeatureKind::Channel) {
      ImGui::SameLine();
      ImGui::SetNextItemWidth(110);
      if (ImGui::BeginCombo("##channel", feat.channel.c_str())) {
        std::string chosen;
        bool fresh = false;
        for (const auto& [name, curve] : doc.scene().animation.channels)
          if (ImGui::Selectable(name.c_str(), name == feat.channel)) chosen = name;
        if (ImGui::Selectable("+ new channel")) fresh = true;
        ImGui::EndCombo();
        if ((!chosen.empty() && chosen != feat.channel) || fresh) {
          doc.readChannel(li, f, fresh ? std::string() : chosen, frame);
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
    edit("remove a feature",
         [&](scene::Layer& x) { x.poseSpace.features.erase(x.poseSpace.features.begin() + remove); });
  if (ImGui::SmallButton("+ feature"))
    edit("add a feature", [&](scene::Layer& x) {
      scene::Feature f;
      f.kind = scene::FeatureKind::Speed;
      x.poseSpace.features.push_back(f);
    });
}

// The normalisation, and each dimension's scale (editable when explicit).
void PoseSpacePanel::normalisationRows(Document& doc, int li) {
  const scene::PoseSpaceSpec& ps = doc.scene().layers[li].poseSpace;
  const auto edit = [&](const std::string& label, auto&& change) { doc.editLayer(li, change, label); };
  // How velocity is taken (and so speed and direction), in scene::VelocityDifference's order.
  int difference = static_cast<int>(ps.difference);
  const char* differences[] = {"central", "backward (arriving)", "forward (leaving)"};
  ImGui::SetNextItemWidth(160);
  if (ImGui::Combo("velocity", &difference, differences, 3))
    edit(std::string("velocity ") + differences[difference],
         [&](scene::Layer& x) { x.poseSpace.difference = static_cast<scene::VelocityDifference>(difference); });
  // Normalisation, in scene::Normalisation's order.
  int norm = static_cast<int>(ps.normalisation);
  const char* norms[] = {"standard deviation", "none", "explicit scales", "instance spread"};
  ImGui::SetNextItemWidth(160);
  if (ImGui::Combo("normalise", &norm, norms, 4)) {
    const deformer::PoseSpaceInfo& info = doc.rig().poseSpace(li);
    edit(std::string("normalise by ") + norms[norm], [&](scene::Layer& x) {
      x.poseSpace.normalisation = static_cast<scene::Normalisation>(norm);
      if (norm == 2) x.poseSpace.scales.assign(info.scales.data(), info.scales.data() + info.scales.size());
    });
  }
  const deformer::PoseSpaceInfo& info = doc.rig().poseSpace(li);
  for (int d = 0; d < static_cast<int>(info.dimensionNames.size()); ++d) {
    ImGui::PushID(1000 + d);
    if (ps.normalisation == scene::Normalisation::Explicit && d < static_cast<int>(ps.scales.size())) {
      float scale = static_cast<float>(ps.scales[d]);
      ImGui::SetNextItemWidth(110);
      if (ImGui::DragFloat(info.dimensionNames[d].c_str(), &scale, 0.005f, 1e-4f, 1e4f, "%.4g",
                           ImGuiSliderFlags_Logarithmic))
        edit("scale of " + info.dimensionNames[d], [&](scene::Layer& x) { x.poseSpace.scales[d] = scale; });
      if (ImGui::IsItemActivated()) doc.beginContinuousEdit("scale of " + info.dimensionNames[d]);
      if (ImGui::IsItemDeactivated()) doc.endContinuousEdit();
    } else {
      ImGui::TextDisabled("  %s / %.4g", info.dimensionNames[d].c_str(), info.scales[d]);
    }
    ImGui::PopID();
  }
}

// σ with the suggestion marked on its slider, λ, the condition and the warnings.
void PoseSpacePanel::sigmaLambdaRows(Document& doc, int li, WidgetHooks* hooks_) {
  const scene::Layer& layer = doc.scene().layers[li];
  const auto edit = [&](const std::string& label, auto&& change) { doc.editLayer(li, change, label); };
  // σ with the suggested value marked on the slider, λ.
  const deformer::LayerDiagnostics& diag = doc.rig().diagnostics(li);
  float sigma = static_cast<float>(diag.sigma);
  const float lo = 0.05f, hi = 10.0f;
  ImGui::SetNextItemWidth(220);
  const bool changed = ImGui::SliderFloat("sigma", &sigma, lo, hi, "%.3f", ImGuiSliderFlags_Logarithmic);
  const ImVec2 smin = ImGui::GetItemRectMin(), smax = ImGui::GetItemRectMax();
  if (ImGui::IsItemActivated()) doc.beginContinuousEdit("sigma");
  if (changed) edit("sigma", [&](scene::Layer& x) { x.sigma = sigma; });
  if (ImGui::IsItemDeactivated()) doc.endContinuousEdit();
  if (diag.suggestedSigma > 0) {
    // Where the suggestion sits on the logarithmic slider (the widget's own mapping).
    const float w = smax.x - smin.x - ImGui::GetStyle().GrabMinSize;
    const float t = std::clamp(static_cast<float>(std::log(diag.suggestedSigma / lo) / std::log(hi / lo)), 0.0f, 1.0f);
    const float x = smin.x + ImGui::GetStyle().GrabMinSize * 0.5f + t * w;
    ImGui::GetWindowDrawList()->AddTriangleFilled(ImVec2(x - 4, smax.y + 5), ImVec2(x + 4, smax.y + 5),
                                                  ImVec2(x, smax.y - 1), IM_COL32(120, 230, 140, 255));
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
  helpMarker(
      "exact: the paper's interpolation, which can go below 0 (a sculpt inverted) or above 1; "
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
  if (ImGui::IsItemActivated()) doc.beginContinuousEdit("lambda");
  if (lchanged) edit("lambda", [&](scene::Layer& x) { x.lambda = std::max(0.0f, lambda); });
  if (ImGui::IsItemDeactivated()) doc.endContinuousEdit();
  helpMarker(
      "lambda > 0 regularises the RBF solve: instances are then approximated, not matched, "
      "which tames overshoot between instances with nearly the same pose.");
  ImGui::TextDisabled("condition ~%.3g (warnings: under Layers)", diag.conditionEstimate);
}

}  // namespace squashpose::viewer
