#include <algorithm>

#include "base/error.h"
#include "scene/scene_edits.h"
#include "scene/starter_scene.h"
#include "viewer/core/document.h"

// Edits of the scene's structure, the Layers and Channels panels' work: adding,
// removing, renaming and reordering layers, and making, keying and removing
// channels. The rules are scene/scene_edits.h's; the document makes each one
// undo step and compiles the rig again (the layers' order and the channels'
// curves are read by every layer's compile).
namespace squashpose::viewer {

namespace {

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

}  // namespace

bool Document::editStructure(const std::function<void(scene::Scene&)>& change, const std::string& label,
                             int activeAfter, bool keepSculpt) {
  if (!rig_) return false;
  editor_->cancelTransform();
  const EditState undoState = snapshot();
  std::vector<scene::Layer> layersBefore = scene_.layers;
  std::map<std::string, scene::ScalarCurve> channelsBefore = scene_.animation.channels;
  std::string err;
  try {
    change(scene_);
  } catch (const InputError& e) {
    err = e.what();
  }
  // compileAll keeps the rig it had when the scene does not compile.
  if (err.empty()) compileAll(&err);
  if (!err.empty()) {
    scene_.layers = std::move(layersBefore);
    scene_.animation.channels = std::move(channelsBefore);
    status_.error = label + " refused: " + err;
    return false;
  }
  undo_.push(undoState, label);
  structureId_ = ++structureSerial_;
  markChanged();
  status_.error.clear();
  status_.message = label;
  // A sculpt in progress belongs to its layer; when that layer is no longer
  // the active one it is left behind (the undo step has it).
  editor_->edited(std::clamp(activeAfter, 0, static_cast<int>(scene_.layers.size()) - 1), keepSculpt);
  return true;
}

// ----------------------------------------------------------------- layers

bool Document::addLayer(const NewLayer& spec) {
  if (!rig_) return false;
  const std::string name = scene::unusedLayerName(scene_, spec.name.empty() ? "layer" : spec.name);
  const int at = editor_->activeLayer() + 1;
  return editStructure(
      [&](scene::Scene& s) {
        scene::Layer layer = scene::makeStarterLayer(name);
        layer.carrier = spec.carrier;
        layer.lattice = spec.lattice;
        scene::insertLayer(s, at, std::move(layer));
      },
      "add layer " + quoted(name), at, /*keepSculpt=*/false);
}

bool Document::removeLayer(int layer) {
  if (!validLayer(layer)) return false;
  const std::string label = "remove layer " + quoted(scene_.layers[layer].name);
  if (scene_.layers.size() == 1) {
    status_.error = label + " refused: it is the only layer (add another first)";
    return false;
  }
  const int current = editor_->activeLayer();
  const int active = layer < current ? current - 1 : std::min(current, static_cast<int>(scene_.layers.size()) - 2);
  return editStructure([&](scene::Scene& s) { scene::removeLayer(s, layer); }, label, active,
                       /*keepSculpt=*/layer != current);
}

bool Document::renameLayer(int layer, const std::string& name) {
  if (!validLayer(layer)) return false;
  if (scene_.layers[layer].name == name) return false;
  return editStructure([&](scene::Scene& s) { scene::renameLayer(s, layer, name); },
                       "rename layer " + quoted(scene_.layers[layer].name) + " to " + quoted(name),
                       editor_->activeLayer(), /*keepSculpt=*/true);
}

bool Document::moveLayer(int from, int to) {
  const int n = static_cast<int>(scene_.layers.size());
  if (!rig_ || from < 0 || from >= n || to < 0 || to >= n || from == to) return false;
  // Where the active layer ends up once layers[from] is at `to`.
  int active = editor_->activeLayer();
  if (active == from)
    active = to;
  else if (from < active && active <= to)
    --active;
  else if (to <= active && active < from)
    ++active;
  return editStructure([&](scene::Scene& s) { scene::moveLayer(s, from, to); },
                       "move layer " + quoted(scene_.layers[from].name) + (to < from ? " up" : " down"), active,
                       /*keepSculpt=*/true);
}

// --------------------------------------------------------------- channels

bool Document::addChannel(const std::string& name, int frame, double value, scene::Interpolation interpolation) {
  if (!rig_) return false;
  return editStructure([&](scene::Scene& s) { scene::addChannel(s, name, frame, value, interpolation); },
                       "add channel " + quoted(name), editor_->activeLayer(), /*keepSculpt=*/true);
}

bool Document::renameChannel(const std::string& from, const std::string& to) {
  if (from == to || !rig_) return false;
  return editStructure([&](scene::Scene& s) { scene::renameChannel(s, from, to); },
                       "rename channel " + quoted(from) + " to " + quoted(to), editor_->activeLayer(),
                       /*keepSculpt=*/true);
}

bool Document::removeChannel(const std::string& name) {
  if (!rig_) return false;
  return editStructure([&](scene::Scene& s) { scene::removeChannel(s, name); }, "remove channel " + quoted(name),
                       editor_->activeLayer(), /*keepSculpt=*/true);
}

bool Document::editChannel(const std::string& name, const std::function<void(scene::ScalarCurve&)>& change,
                           const std::string& label) {
  if (!rig_) return false;
  return editStructure(
      [&](scene::Scene& s) {
        const auto found = s.animation.channels.find(name);
        if (found == s.animation.channels.end()) throw InputError("no channel " + quoted(name));
        change(found->second);
      },
      label, editor_->activeLayer(), /*keepSculpt=*/true);
}

bool Document::keyChannel(const std::string& name, int frame, double value) {
  return editChannel(
      name, [&](scene::ScalarCurve& c) { scene::keyChannel(c, frame, value); },
      "key " + quoted(name) + " at frame " + std::to_string(frame));
}

bool Document::removeChannelKey(const std::string& name, int frame) {
  return editChannel(
      name, [&](scene::ScalarCurve& c) { scene::removeChannelKey(c, frame); },
      "remove the key of " + quoted(name) + " at frame " + std::to_string(frame));
}

bool Document::setChannelInterpolation(const std::string& name, scene::Interpolation interpolation) {
  return editChannel(
      name, [&](scene::ScalarCurve& c) { c.interpolation = interpolation; }, "interpolation of " + quoted(name));
}

bool Document::readChannel(int layer, int feature, const std::string& channel, int frame) {
  if (!validLayer(layer) || feature < 0 || feature >= static_cast<int>(scene_.layers[layer].poseSpace.features.size()))
    return false;
  const std::string name = channel.empty() ? scene::unusedChannelName(scene_, "channel") : channel;
  const std::string label =
      channel.empty() ? "new channel " + quoted(name) + " for a feature" : "feature reads channel " + quoted(name);
  return editStructure(
      [&](scene::Scene& s) {
        // Keyed 0 at this frame: a flat channel, for the artist to key.
        if (channel.empty()) scene::addChannel(s, name, frame, 0.0, scene::kNewSceneInterpolation);
        scene::Feature& f = s.layers[layer].poseSpace.features[feature];
        f.kind = scene::FeatureKind::Channel;
        f.channel = name;
      },
      label, editor_->activeLayer(), /*keepSculpt=*/true);
}

}  // namespace squashpose::viewer
