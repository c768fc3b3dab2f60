#include "viewer/core/session.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "base/error.h"
#include "base/stale_files.h"
#include "deformer/diagnostics.h"
#include "scene/scene_edits.h"
#include "scene/scene_io.h"
#include "scene/starter_scene.h"
#include "viewer/core/session_caches.h"

namespace squashpose::viewer {

using session_detail::kNaN;

Session::Session() : caches_(std::make_unique<Caches>()) {}
Session::~Session() = default;

// ------------------------------------------------------------------ scene

namespace {

bool isCageFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".obj" || ext == ".off" || ext == ".ply";
}

/// The surface the viewport draws: triangulated, at `level`, limit or not.
std::unique_ptr<subdiv::Refiner> displayRefiner(const cage::Cage& cage, int level, bool limit) {
  subdiv::RefinerOptions ro;
  ro.level = level;
  ro.limit = limit;
  ro.triangulate = true;
  return std::make_unique<subdiv::Refiner>(cage, ro);
}

}  // namespace

bool Session::open(const std::string& path) {
  if (isCageFile(path)) return openCage(path);
  try {
    // A save of this scene killed while moving its files into place is
    // completed first, and dead saves' temporaries removed, as `squashpose
    // clean` would: what is read is then the old scene or the new one, whole.
    const std::filesystem::path file(path);
    removeStaleLeftovers(file.parent_path().empty() ? "." : file.parent_path().string(), file.stem().string());
    scene::Scene scene = scene::loadScene(path);
    return setScene(std::move(scene));
  } catch (const InputError& e) {
    error_ = e.what();
    return false;
  }
}

bool Session::openCage(const std::string& cagePath) {
  scene::Scene scene;
  try {
    // Where `squashpose init` would write it: beside the cage, with its name.
    const std::string suggested = std::filesystem::path(cagePath).replace_extension(".json").string();
    scene = scene::makeStarterScene(cagePath, suggested);
  } catch (const InputError& e) {
    error_ = e.what();
    return false;
  }
  if (!setScene(std::move(scene))) return false;
  untitled_ = true;
  modified_ = true;  // nothing of it is on disk yet
  autosaved_ = false;
  message_ = "new scene from " + cagePath + ": File > Save As to keep it";
  return true;
}

bool Session::setScene(scene::Scene scene) {
  // Build everything aside first, so a failure leaves the session as it was.
  std::unique_ptr<deformer::Rig> rig;
  std::unique_ptr<subdiv::Refiner> refiner;
  DisplaySettings display = display_;  // the policy while moving carries over
  display.level = std::clamp(scene.output.viewportLevel.value_or(scene.output.level), 0, 5);
  display.limit = scene.output.limit;
  try {
    deformer::RigOptions options;
    options.buildRefiner = false;  // the display refiner is the viewer's own
    rig = std::make_unique<deformer::Rig>(deformer::Rig::compile(scene, options));
    refiner = displayRefiner(scene.cage, display.level, display.limit);
  } catch (const InputError& e) {
    error_ = e.what();
    return false;
  }
  scene_ = std::move(scene);
  rig_ = std::move(rig);
  workspace_ = rig_->makeWorkspace();
  forgetMovingSurface();
  refiner_ = std::move(refiner);
  display_ = display;
  triangles_.assign(refiner_->outputFaceIndices().begin(), refiner_->outputFaceIndices().end());
  ++topologyVersion_;
  timeline_.setRange(rig_->frames().first, rig_->frames().last, rig_->fps());
  timeline_.stop();
  timeline_.setFrame(rig_->frames().first);
  activeLayer_ = 0;
  editPending_ = false;
  editDelta_.resize(0, 3);
  tool_.cancel();
  undo_.clear();
  continuousBefore_.reset();
  modified_ = false;
  untitled_ = false;
  autosaved_ = true;
  error_.clear();
  message_ = scene_.path.empty() ? "scene loaded" : "opened " + scene_.path;
  *caches_ = Caches{};
  undeformedVolumes_.clear();
  invalidateRig();
  selection_ = Selection{};
  evaluate();
  return true;
}

std::vector<std::string> Session::warnings() const {
  if (!rig_) return {};
  return deformer::shotWarnings(scene_, *rig_);
}

bool Session::setDisplay(const DisplaySettings& display, bool keepInScene) {
  if (!rig_) return false;
  DisplaySettings d = display;
  d.level = std::clamp(d.level, 0, 5);
  try {
    auto refiner = displayRefiner(scene_.cage, d.level, d.limit);
    forgetMovingSurface();
    refiner_ = std::move(refiner);
  } catch (const InputError& e) {
    error_ = e.what();
    return false;
  }
  display_ = d;
  if (keepInScene && d.level != scene_.output.viewportLevel.value_or(scene_.output.level)) {
    scene_.output.viewportLevel = d.level;
    modified_ = true;
    autosaved_ = false;
  }
  triangles_.assign(refiner_->outputFaceIndices().begin(), refiner_->outputFaceIndices().end());
  surfaceChanged();
  return true;
}

void Session::setMotionPolicy(MotionPolicy policy, int movingLevel) {
  const int level = std::clamp(movingLevel, 0, 5);
  if (policy == display_.whileMoving && level == display_.movingLevel) return;
  const bool wasLowered = lowered_;
  forgetMovingSurface();
  display_.whileMoving = policy;
  display_.movingLevel = level;
  if (wasLowered) surfaceChanged();
  followMotion();
}

void Session::forgetMovingSurface() {
  // While lowered the display surface is the parked one: bring it back first.
  if (lowered_) {
    std::swap(refiner_, parkedRefiner_);
    std::swap(triangles_, parkedTriangles_);
    lowered_ = false;
  }
  parkedRefiner_.reset();
  parkedTriangles_.clear();
}

void Session::followMotion() {
  if (!rig_) return;
  const bool lower = timeline_.moving() && display_.whileMoving == MotionPolicy::LowerLevel &&
                     display_.movingLevel < display_.level;
  if (lower == lowered_) return;
  if (!parkedRefiner_) {
    try {
      parkedRefiner_ = displayRefiner(scene_.cage, display_.movingLevel, display_.limit);
    } catch (const InputError& e) {
      error_ = e.what();
      return;
    }
    parkedTriangles_.assign(parkedRefiner_->outputFaceIndices().begin(), parkedRefiner_->outputFaceIndices().end());
  }
  std::swap(refiner_, parkedRefiner_);
  std::swap(triangles_, parkedTriangles_);
  lowered_ = lower;
  surfaceChanged();
}

void Session::surfaceChanged() {
  ++topologyVersion_;
  cageDirty_ = true;
  undeformedFrame_ = -1;
  std::fill(volumeCurve_.begin(), volumeCurve_.end(), kNaN);
  std::fill(undeformedVolumes_.begin(), undeformedVolumes_.end(), kNaN);
  evaluate();
}

// ------------------------------------------------------------------- time

bool Session::setFrame(int frame) {
  if (!rig_) return false;
  const int f = std::clamp(frame, timeline_.first(), timeline_.last());
  if (f == timeline_.frame()) return false;
  if (tool_.active()) cancelTransform();
  if (editPending_) pushUndo("leave the unstored sculpt at frame " + std::to_string(timeline_.frame()));
  editPending_ = false;
  timeline_.setFrame(f);
  evaluate();
  return true;
}

bool Session::tick(double seconds) {
  followMotion();
  if (!rig_ || !timeline_.playing()) return false;
  const int before = timeline_.frame();
  if (!timeline_.tick(seconds)) return false;
  const int now = timeline_.frame();
  timeline_.setFrame(before);  // let setFrame do its bookkeeping
  return setFrame(now);
}

std::vector<int> Session::instanceFrames() const {
  std::vector<int> frames;
  if (!rig_ || activeLayer_ >= static_cast<int>(scene_.layers.size())) return frames;
  for (const scene::PoseInstance& p : scene_.layers[activeLayer_].instances) frames.push_back(p.frame);
  return frames;
}

// ----------------------------------------------------------------- layers

void Session::setActiveLayer(int layer) {
  if (!rig_ || layer < 0 || layer >= static_cast<int>(scene_.layers.size()) || layer == activeLayer_)
    return;
  if (tool_.active()) cancelTransform();
  if (editPending_) pushUndo("leave the unstored sculpt of layer " + scene_.layers[activeLayer_].name);
  editPending_ = false;
  activeLayer_ = layer;
  evaluate();
}

bool Session::activeIsLattice() const { return activeLattice() != nullptr; }

const deformer::Lattice* Session::activeLattice() const {
  if (!rig_ || activeLayer_ >= rig_->layerCount()) return nullptr;
  return rig_->lattice(activeLayer_);
}

}  // namespace squashpose::viewer
